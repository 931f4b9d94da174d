// Writing files so that a crash never leaves a half-written one behind: the content goes to a
// temporary name in the same folder and is renamed over the target only once complete.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

namespace vrsph {

// Calls writer(tmpPath), which must create, fill and close tmpPath, then renames tmpPath over
// path. If the writer throws or the rename fails, tmpPath is removed and path is left as it was;
// the writer's exception is rethrown, a failed rename throws std::runtime_error.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& writer);

// writeFileAtomically for a file whose whole content is already in memory.
void writeTextAtomically(const std::string& path, const std::string& text);

// The temporary name writeFileAtomically uses for path ("<path>.tmp.<pid>").
std::string atomicTempPath(const std::string& path);

// Removes the temporaries that a process killed mid-write (SIGKILL, power loss) left in folder:
// files named "<name>.tmp.<pid>" whose pid is no running process. A live writer's are kept. Returns
// how many were removed; a missing folder has none.
std::size_t removeStaleTemps(const std::string& folder);

}  // namespace vrsph
