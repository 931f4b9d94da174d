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
  const std::uint32_t section = beginOwnChecksum();
  pod(static_cast<std::uint64_t>(s.size()));
  put(s.data(), s.size());
  endOwnChecksum(section);
}

void BinaryWriter::put(const void* data, std::size_t n) {
  if (n == 0) return;
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
  if (!out_) {
    throw std::runtime_error(path_ + ": write failed at byte " + std::to_string(written_) + ": " +
                             std::strerror(errno));
  }
  written_ += n;
  if (checksums_) crc_ = crc32(crc_, data, n);
  if (!own_) pending_ = true;
}

void BinaryWriter::putChecksum(std::uint32_t crc) {
  if (!checksums_) return;
  out_.write(reinterpret_cast<const char*>(&crc), sizeof crc);
  if (!out_) {
    throw std::runtime_error(path_ + ": write failed at byte " + std::to_string(written_) + ": " +
                             std::strerror(errno));
  }
  written_ += sizeof crc;
}

std::uint32_t BinaryWriter::beginOwnChecksum() {
  const std::uint32_t section = crc_;
  crc_ = 0;
  own_ = true;
  return section;
}

void BinaryWriter::endOwnChecksum(std::uint32_t section) {
  putChecksum(crc_);
  crc_ = section;
  own_ = false;
}

void BinaryWriter::endSection() {
  putChecksum(crc_);
  crc_ = 0;
  pending_ = false;
}

void BinaryWriter::close() {
  if (checksums_ && pending_) {
    throw std::logic_error(path_ +
                           ": bytes written after the last section end have no checksum (call endSection)");
  }
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": write failed on close: " + std::strerror(errno));
}

BinaryReader::BinaryReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw std::runtime_error(path_ + ": cannot open for reading: " + std::strerror(errno));
  std::error_code ec;
  size_ = std::filesystem::file_size(path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot get file size: " + ec.message());
}

std::uint32_t BinaryReader::header(std::string_view magic, std::uint32_t newest, std::uint32_t oldest) {
  checkMagicLength(magic);
  char found[kMagicSize];
  get(found, kMagicSize, "file magic");
  if (std::string_view(found, kMagicSize) != magic) {
    throw std::runtime_error(path_ + ": not a " + std::string(magic) + " file (expected magic '" +
                             std::string(magic) + "', found '" + printable(found, kMagicSize) + "')");
  }
  const auto foundVersion = pod<std::uint32_t>("format version");
  if (foundVersion < oldest || foundVersion > newest) {
    throw std::runtime_error(path_ + ": " + std::string(magic) + " format version " +
                             std::to_string(foundVersion) + " is not supported (expected version " +
                             (oldest == newest ? "" : std::to_string(oldest) + " to ") +
                             std::to_string(newest) + ")");
  }
  return foundVersion;
}

std::string BinaryReader::string(const char* what) {
  const std::uint32_t section = beginOwnChecksum();
  std::string s(static_cast<std::size_t>(length(1, what)), '\0');
  get(s.data(), s.size(), what);
  endOwnChecksum(section, what);
  return s;
}

void BinaryReader::endSection(const std::string& what) {
  if (!checksums_) return;
  check(sectionStart_, what);
  crc_ = 0;
  pending_ = false;
  sectionStart_ = offset_;
}

void BinaryReader::expectEnd() const {
  if (offset_ != size_) {
    throw std::runtime_error(path_ + ": " + std::to_string(size_ - offset_) +
                             " unexpected bytes after the end at byte " + std::to_string(offset_));
  }
  if (checksums_ && pending_) {
    throw std::logic_error(path_ +
                           ": bytes read after the last section end were not checked (call endSection)");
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
  if (checksums_) crc_ = crc32(crc_, data, n);
  if (!own_) pending_ = true;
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
  // With checksums the length that asked for the bytes may itself be what is corrupt.
  throw std::runtime_error(path_ + ": truncated at byte " + std::to_string(size_) + " while reading " + what +
                           " (" + std::to_string(needed) + " bytes needed from byte " +
                           std::to_string(offset_) +
                           (checksums_ ? "; the file is cut short or corrupt)" : ")"));
}

std::uint32_t BinaryReader::beginOwnChecksum() {
  const std::uint32_t section = crc_;
  crc_ = 0;
  own_ = true;
  ownStart_ = offset_;
  return section;
}

void BinaryReader::endOwnChecksum(std::uint32_t section, const char* what) {
  own_ = false;
  if (checksums_) check(ownStart_, what);
  crc_ = section;
}

void BinaryReader::check(std::uint64_t from, const std::string& what) {
  const std::uint32_t computed = crc_;
  const std::uint64_t end = offset_;
  std::uint32_t stored = 0;
  const bool wasOwn = own_;
  own_ = true;  // the checksum word is in no checksum
  get(&stored, sizeof stored, ("checksum of " + what).c_str());
  own_ = wasOwn;
  if (stored != computed) {
    throw std::runtime_error(path_ + ": " + what + " (bytes " + std::to_string(from) + " to " +
                             std::to_string(end) + "): checksum mismatch (file corrupt)");
  }
}

}  // namespace vrsph
