// Raw binary files for snapshots and checkpoints: PODs, strings and vectors written as their
// in-memory bytes (little-endian host assumed), vectors and strings with a uint64 length prefix.
// A file starts with an 8-byte magic and a uint32 format version.
//
// Checksums (docs/design.md, "Output files and faults"): every vector and string is followed by
// the CRC-32 of its length and bytes, and endSection() writes the CRC-32 of the other bytes since
// the previous section end (the header, PODs). Every byte of a file is covered by one checksum,
// and a reader checks a section before its values are used (a count, a precision), so that a
// corrupt file is refused as corrupt rather than misread. Formats from before checksums are read
// with setChecksums(false).
#pragma once
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/Checksum.h"

#if defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "VRSPH binary files are little-endian; this host is not"
#endif

namespace vrsph {

class BinaryWriter {
 public:
  // Opens (truncates) path; throws std::runtime_error naming the path if it cannot.
  explicit BinaryWriter(const std::string& path);
  BinaryWriter(const BinaryWriter&) = delete;
  BinaryWriter& operator=(const BinaryWriter&) = delete;

  // Magic must be exactly 8 characters.
  void header(std::string_view magic, std::uint32_t version);
  // Off: the layout of a format's versions before checksums (no checksum words at all).
  void setChecksums(bool on) { checksums_ = on; }

  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "pod() needs a trivially copyable type");
    put(&v, sizeof(T));
  }
  void string(const std::string& s);
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "vector() needs a trivially copyable element type");
    const std::uint32_t section = beginOwnChecksum();
    pod(static_cast<std::uint64_t>(v.size()));
    put(v.data(), v.size() * sizeof(T));
    endOwnChecksum(section);
  }
  // Writes the checksum of the bytes since the previous section end other than vectors and strings.
  void endSection();

  // Flushes and closes, throwing if any write failed (disk full...). Call it before handing the
  // file on (e.g. before writeFileAtomically renames it): the destructor cannot report errors.
  // Bytes after the last section end are a writer's mistake (std::logic_error).
  void close();

  std::uint64_t bytesWritten() const { return written_; }
  const std::string& path() const { return path_; }

 private:
  void put(const void* data, std::size_t n);
  void putChecksum(std::uint32_t crc);
  std::uint32_t beginOwnChecksum();
  void endOwnChecksum(std::uint32_t section);

  std::string path_;
  std::ofstream out_;
  std::uint64_t written_ = 0;
  bool checksums_ = true;
  std::uint32_t crc_ = 0;  // of the bytes being summed: a section's, or one vector's
  bool own_ = false;       // inside a vector or string, which has its own checksum
  bool pending_ = false;   // section bytes not yet covered by a checksum
};

class BinaryReader {
 public:
  // Opens path; throws std::runtime_error naming the path if it cannot.
  explicit BinaryReader(const std::string& path);

  // Reads and checks the header and returns the version, which must lie in [oldest, newest]; a
  // wrong magic or version throws naming the file, what was expected and what was found.
  std::uint32_t header(std::string_view magic, std::uint32_t newest, std::uint32_t oldest);
  std::uint32_t header(std::string_view magic, std::uint32_t version) {
    return header(magic, version, version);
  }
  // Off for a format's versions from before checksums (see BinaryWriter::setChecksums).
  void setChecksums(bool on) { checksums_ = on; }

  // Every read takes a label for the error message if the file ends before the value does or its
  // checksum does not match.
  template <class T>
  T pod(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>, "pod() needs a trivially copyable type");
    T v;
    get(&v, sizeof(T), what);
    return v;
  }
  std::string string(const char* what);
  template <class T>
  std::vector<T> vector(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>, "vector() needs a trivially copyable element type");
    const std::uint32_t section = beginOwnChecksum();
    const std::uint64_t n = length(sizeof(T), what);
    std::vector<T> v(static_cast<std::size_t>(n));
    get(v.data(), v.size() * sizeof(T), what);
    endOwnChecksum(section, what);
    return v;
  }
  // Checks the checksum of the section that ends here; `what` names it in the error.
  void endSection(const std::string& what);

  // Throws if bytes remain: a file longer than its content says is as suspect as a short one.
  // Section bytes left unchecked are a reader's mistake (std::logic_error).
  void expectEnd() const;

  std::uint64_t offset() const { return offset_; }
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  void get(void* data, std::size_t n, const char* what);
  // Reads a length prefix and checks that that many elements can still be in the file, so a
  // corrupt length gives "truncated" rather than an enormous allocation.
  std::uint64_t length(std::size_t elementSize, const char* what);
  [[noreturn]] void truncated(std::uint64_t needed, const char* what) const;
  std::uint32_t beginOwnChecksum();
  void endOwnChecksum(std::uint32_t section, const char* what);
  // Reads the stored checksum of the bytes from `from` and compares it with crc_.
  void check(std::uint64_t from, const std::string& what);

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  bool checksums_ = true;
  std::uint32_t crc_ = 0;
  std::uint64_t sectionStart_ = 0;  // where the bytes summed into the section's checksum began
  std::uint64_t ownStart_ = 0;      // where the vector or string being read began
  bool own_ = false;
  bool pending_ = false;
};

}  // namespace vrsph
