#include "io/AtomicFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#ifdef _WIN32
#include <process.h>
#define VRSPH_GETPID _getpid
#else
#include <signal.h>
#include <unistd.h>
#define VRSPH_GETPID getpid
#endif

namespace vrsph {

namespace fs = std::filesystem;

std::string atomicTempPath(const std::string& path) {
  // The pid keeps two processes writing the same output folder from sharing a temp file; the
  // same folder keeps the rename on one filesystem, where it is atomic.
  return path + ".tmp." + std::to_string(static_cast<long long>(VRSPH_GETPID()));
}

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& writer) {
  const std::string tmp = atomicTempPath(path);
  std::error_code ignored;
  try {
    writer(tmp);
  } catch (...) {
    fs::remove(tmp, ignored);
    throw;
  }
  if (!fs::exists(tmp, ignored)) {
    throw std::runtime_error(path + ": cannot write: the writer did not create " + tmp);
  }
  // No fsync: the guarantee sought is against the process dying mid-write, and the rename alone
  // gives it; syncing every output file would cost more than it protects here.
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ignored);
    throw std::runtime_error(path + ": cannot rename " + tmp + " to it: " + ec.message());
  }
}

std::size_t removeStaleTemps(const std::string& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at == 0 || !it->is_regular_file(ec)) continue;
    const std::string pid = name.substr(at + 5);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
#ifndef _WIN32
    // kill(pid, 0) probes without signalling: ESRCH means no such process (EPERM: one of another
    // user's, alive).
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) == 0 || errno != ESRCH) continue;
#endif
    std::error_code gone;
    if (fs::remove(it->path(), gone)) ++removed;
  }
  return removed;
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&text](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing: " + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error(tmp + ": write failed: " + std::strerror(errno));
  });
}

}  // namespace vrsph
