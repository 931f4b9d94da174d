#include "io/BinaryStream.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vrsph {

namespace {

constexpr std::size_t kMagicSize = 8;

// Shows a magic read from a possibly foreign file without dumping control bytes.
std::string printable(const char* s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

void checkMagicLength(std::string_view magic) {
  if (magic.size() != kMagicSize) {
    throw std::invalid_argument("binary file magic must be 8 characters, got '" + std::string(magic) + "'");
  }
}

}  // namespace

BinaryWriter::BinaryWriter(const std::string& path)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path_ + ": cannot open for writing: " + std::strerror(errno));
}

void BinaryWriter::header(std::string_view magic, std::uint32_t version) {
  checkMagicLength(magic);
  put(magic.data(), kMagicSize);
  pod(version);
}

void BinaryWriter::string(const std::string& s) {
  pod(static_cast<std::uint64_t>(s.size()));
  put(s.data(), s.size());
}

void BinaryWriter::put(const void* data, std::size_t n) {
  if (n == 0) return;
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
  if (!out_) {
    throw std::runtime_error(path_ + ": write failed at byte " + std::to_string(written_) + ": " +
                             std::strerror(errno));
  }
  written_ += n;
}

void BinaryWriter::close() {
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": write failed on close: " + std::strerror(errno));
}

BinaryReader::BinaryReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw std::runtime_error(path_ + ": cannot open for reading: " + std::strerror(errno));
  std::error_code ec;
  size_ = std::filesystem::file_size(path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot get file size: " + ec.message());
}

void BinaryReader::header(std::string_view magic, std::uint32_t version) {
  checkMagicLength(magic);
  char found[kMagicSize];
  get(found, kMagicSize, "file magic");
  if (std::string_view(found, kMagicSize) != magic) {
    throw std::runtime_error(path_ + ": not a " + std::string(magic) + " file (expected magic '" +
                             std::string(magic) + "', found '" + printable(found, kMagicSize) + "')");
  }
  const auto foundVersion = pod<std::uint32_t>("format version");
  if (foundVersion != version) {
    throw std::runtime_error(path_ + ": " + std::string(magic) + " format version " +
                             std::to_string(foundVersion) + " is not supported (expected version " +
                             std::to_string(version) + ")");
  }
}

std::string BinaryReader::string(const char* what) {
  std::string s(static_cast<std::size_t>(length(1, what)), '\0');
  get(s.data(), s.size(), what);
  return s;
}

void BinaryReader::expectEnd() const {
  if (offset_ != size_) {
    throw std::runtime_error(path_ + ": " + std::to_string(size_ - offset_) +
                             " unexpected bytes after the end at byte " + std::to_string(offset_));
  }
}

void BinaryReader::get(void* data, std::size_t n, const char* what) {
  if (n == 0) return;
  if (n > size_ - offset_) truncated(n, what);
  in_.read(static_cast<char*>(data), static_cast<std::streamsize>(n));
  if (!in_ || static_cast<std::size_t>(in_.gcount()) != n) {
    // The file shrank under us or the read failed.
    if (in_.eof()) truncated(n, what);
    throw std::runtime_error(path_ + ": read failed at byte " + std::to_string(offset_) + " while reading " +
                             what + ": " + std::strerror(errno));
  }
  offset_ += n;
}

std::uint64_t BinaryReader::length(std::size_t elementSize, const char* what) {
  const auto n = pod<std::uint64_t>(what);
  const std::uint64_t left = size_ - offset_;
  if (n > left / elementSize) {
    truncated(n > UINT64_MAX / elementSize ? UINT64_MAX : n * elementSize, what);
  }
  return n;
}

void BinaryReader::truncated(std::uint64_t needed, const char* what) const {
  throw std::runtime_error(path_ + ": truncated at byte " + std::to_string(size_) + " while reading " + what +
                           " (" + std::to_string(needed) + " bytes needed from byte " +
                           std::to_string(offset_) + ")");
}

}  // namespace vrsph
