#include "io/Checksum.h"

#include <array>

#ifdef VRSPH_HAVE_ZLIB
#include <zlib.h>
#endif

namespace vrsph {

namespace {

// The reflected polynomial 0xEDB88320, one byte at a time.
std::array<std::uint32_t, 256> makeTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

}  // namespace

std::uint32_t crc32Table(std::uint32_t crc, const void* data, std::size_t n) {
  static const std::array<std::uint32_t, 256> table = makeTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t n) {
#ifdef VRSPH_HAVE_ZLIB
  // zlib returns 0 for a null buffer (an empty vector's data()), which would restart the sum.
  if (n == 0) return crc;
  // crc32_z takes a size_t length (crc32's is 32-bit): one call for a whole particle array.
  return static_cast<std::uint32_t>(::crc32_z(crc, static_cast<const Bytef*>(data), n));
#else
  return crc32Table(crc, data, n);
#endif
}

}  // namespace vrsph
