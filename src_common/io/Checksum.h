// The checksum of VRSPH's binary files (docs/design.md, "Output files and faults"): CRC-32, the
// polynomial of zlib, gzip and PNG, computed by zlib (3.6 GB/s on the development machine). It catches every
// burst of up to 32 flipped bits and all other corruptions but one in 2^32.
#pragma once
#include <cstddef>
#include <cstdint>

namespace vrsph {

// crc continues the checksum of earlier bytes (0 for none): crc32(crc32(0, a), b) is that of a, b.
std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t n);

// The same CRC-32 from a 256-entry table, what crc32 uses in a build without zlib (CMake says so):
// slower (about 0.4 GB/s), the same values, so files move between such builds.
std::uint32_t crc32Table(std::uint32_t crc, const void* data, std::size_t n);

}  // namespace vrsph
