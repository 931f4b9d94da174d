#include "io/CsvLog.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "io/AtomicFile.h"

namespace vrsph {

namespace {

constexpr std::size_t kFlushThreshold = std::size_t(1) << 20;

// The rows of text (after the header) that resume keeps: complete lines whose first column
// parses as a time <= limit. A line without its '\n' is the remains of an interrupted write.
std::string keptRows(const std::string& text, std::size_t from, double limit) {
  std::string kept;
  std::size_t start = from;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const char* begin = line.c_str();
    char* stop = nullptr;
    const double time = std::strtod(begin, &stop);
    const bool parsed = stop != begin && (*stop == ',' || *stop == '\0' || *stop == '\r');
    if (parsed && time <= limit) kept.append(line).push_back('\n');
  }
  return kept;
}

}  // namespace

CsvLog::CsvLog(std::string path, std::string header) : path_(std::move(path)), header_(std::move(header)) {}

CsvLog::~CsvLog() {
  if (failed_) return;
  const bool unwinding = std::uncaught_exceptions() > 0;
  try {
    flush();
  } catch (const std::exception& e) {
    if (!unwinding) std::cerr << "vrsph: " << e.what() << "\n";
  }
}

void CsvLog::openForAppend() {
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error(path_ + ": cannot open for appending: " + std::strerror(errno));
  started_ = true;
}

void CsvLog::resume(double t) {
  staged_.clear();
  if (out_.is_open()) {
    flush();
    out_.close();
  }
  std::string text;
  {
    std::ifstream in(path_, std::ios::binary);
    if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string content = header_ + "\n";
  const std::size_t eol = text.find('\n');
  if (eol != std::string::npos && text.compare(0, eol, header_) == 0) {
    content += keptRows(text, eol + 1, t + 1e-12 * std::abs(t));
  }
  writeTextAtomically(path_, content);
  openForAppend();
  size_ = content.size();
}

void CsvLog::append(const std::string& rows) {
  buffer_ += rows;
  if (buffer_.size() > kFlushThreshold) flush();
}

void CsvLog::stage(const std::string& rows) {
  staged_ += rows;
}

void CsvLog::commit() {
  if (staged_.empty()) return;
  append(staged_);
  staged_.clear();
}

void CsvLog::discard() {
  staged_.clear();
}

void CsvLog::flush() {
  if (failed_) throw std::runtime_error(path_ + ": not written after an earlier write failed");
  if (!started_) {
    // First write of a fresh run: truncate whatever an earlier run left.
    out_.open(path_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error(path_ + ": cannot open for writing: " + std::strerror(errno));
    started_ = true;
    size_ = 0;
    buffer_.insert(0, header_ + "\n");
  }
  if (buffer_.empty()) return;
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  out_.flush();
  if (!out_) {
    const int err = errno;
    failed_ = true;
    // Part of the rows may be on disk: cutting back (which needs no free space) leaves whole rows.
    out_.close();
    std::error_code ignored;
    std::filesystem::resize_file(path_, size_, ignored);
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(err));
  }
  size_ += buffer_.size();
  buffer_.clear();
}

}  // namespace vrsph
