// VRSPH's own binary particle snapshot: exact (bit for bit) and fast, for restarts and tools,
// unlike the VTK files, which are for looking at.
#pragma once
#include <string>

#include "core/SnapshotData.h"

namespace vrsph {

class BinaryWriter;
class BinaryReader;

inline constexpr char kSnapshotMagic[] = "VRSPHSNP";
// 2: 64-bit particle ids; 3: checksums (io/BinaryStream.h). Version 2 files still load, unchecked.
inline constexpr std::uint32_t kSnapshotVersion = 3;
inline constexpr std::uint32_t kSnapshotOldestVersion = 2;

// Header, then the block of writeSnapshotArrays; written atomically. A version other than the
// current one writes that version's layout (2: no checksums), for tests of reading old files.
void writeSnapshot(const std::string& path, const SnapshotData& data,
                   std::uint32_t version = kSnapshotVersion);
// Throws std::runtime_error naming the file on a wrong magic or version, truncation, a checksum
// mismatch (naming the array or section), arrays of inconsistent length, a real size other than
// this build's, or trailing bytes.
SnapshotData readSnapshot(const std::string& path);

// The snapshot block without the file header, so a checkpoint can embed it: subdomain, time,
// step, count, sizeof(real) (a section, with any header bytes before it), then pos, vel, rho,
// press, mk, id, type. All arrays must have data.size() elements (std::invalid_argument otherwise).
void writeSnapshotArrays(BinaryWriter& out, const SnapshotData& data);
void readSnapshotArrays(BinaryReader& in, SnapshotData& data);

}  // namespace vrsph
