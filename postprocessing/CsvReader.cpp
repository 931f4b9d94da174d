#include "CsvReader.h"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "ForceSeries.h"

namespace vrsph::post {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// The next line that is neither blank nor a '#' comment, trimmed; false at the end.
bool nextContentLine(std::istream& in, std::size_t& lineNo, std::string& out) {
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    out = trim(line);
    if (!out.empty() && out.front() != '#') return true;
  }
  return false;
}

}  // namespace

CsvReader::CsvReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {
  std::string line;
  if (!nextContentLine(in_, line_, line)) throw InputError(name_ + ": no header row");
  headerLine_ = line_;
  header_ = splitFields(line);
  for (std::string& h : header_) h = lower(h);
}

std::optional<std::size_t> CsvReader::find(const std::string& column) const {
  const std::string key = lower(column);
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == key) return i;
  }
  return std::nullopt;
}

std::size_t CsvReader::required(const std::string& column) const {
  const auto i = find(column);
  if (!i) {
    throw InputError(name_ + ":" + std::to_string(headerLine_) + ": missing column '" + column +
                     "' in the header");
  }
  return *i;
}

bool CsvReader::next() {
  std::string line;
  if (!nextContentLine(in_, line_, line)) return false;
  fields_ = splitFields(line);
  if (fields_.size() != header_.size()) {
    throw InputError(where() + "expected " + std::to_string(header_.size()) + " fields, found " +
                     std::to_string(fields_.size()));
  }
  return true;
}

double CsvReader::number(std::size_t column, bool allowNan) const {
  const std::string& text = fields_[column];
  if (text.empty()) malformed(column);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  // ERANGE also flags an underflow to a subnormal or zero (a solver may print -1.9e-309): that is
  // a number; an overflow is not.
  const bool overflow = errno == ERANGE && std::fabs(value) > DBL_MIN;
  const bool whole = end == text.c_str() + text.size() && !overflow;
  if (whole && (std::isfinite(value) || (allowNan && std::isnan(value)))) return value;
  malformed(column);
}

std::size_t CsvReader::index(std::size_t column) const {
  const std::string& text = fields_[column];
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) malformed(column);
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) malformed(column);
  return static_cast<std::size_t>(value);
}

std::string CsvReader::where() const {
  return name_ + ":" + std::to_string(line_) + ": ";
}

void CsvReader::malformed(std::size_t column) const {
  throw InputError(where() + "malformed value '" + fields_[column] + "' in column '" + header_[column] + "'");
}

}  // namespace vrsph::post
