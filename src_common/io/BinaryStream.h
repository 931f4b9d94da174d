// Raw binary files for snapshots and checkpoints: PODs, strings and vectors written as their
// in-memory bytes (little-endian host assumed), vectors and strings with a uint64 length prefix.
// A file starts with an 8-byte magic and a uint32 format version.
#pragma once
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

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

  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "pod() needs a trivially copyable type");
    put(&v, sizeof(T));
  }
  void string(const std::string& s);
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "vector() needs a trivially copyable element type");
    pod(static_cast<std::uint64_t>(v.size()));
    put(v.data(), v.size() * sizeof(T));
  }

  // Flushes and closes, throwing if any write failed (disk full...). Call it before handing the
  // file on (e.g. before writeFileAtomically renames it): the destructor cannot report errors.
  void close();

  std::uint64_t bytesWritten() const { return written_; }
  const std::string& path() const { return path_; }

 private:
  void put(const void* data, std::size_t n);

  std::string path_;
  std::ofstream out_;
  std::uint64_t written_ = 0;
};

class BinaryReader {
 public:
  // Opens path; throws std::runtime_error naming the path if it cannot.
  explicit BinaryReader(const std::string& path);

  // Reads and checks the header; a wrong magic or version throws naming the file, what was
  // expected and what was found.
  void header(std::string_view magic, std::uint32_t version);

  // Every read takes a label for the error message if the file ends before the value does.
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
    const std::uint64_t n = length(sizeof(T), what);
    std::vector<T> v(static_cast<std::size_t>(n));
    get(v.data(), v.size() * sizeof(T), what);
    return v;
  }

  // Throws if bytes remain: a file longer than its content says is as suspect as a short one.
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

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace vrsph
