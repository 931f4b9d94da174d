// Line-by-line reader of the solver's CSV outputs (forces.csv, probes.csv): header lookup and field
// parsing with "FILE:LINE: ..." errors, shared by the readers of each file kind.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace vrsph::post {

class CsvReader {
 public:
  // Reads the header: the first line that is neither blank nor starts with '#'. Throws InputError when
  // there is none. `name` prefixes error messages.
  CsvReader(std::istream& in, std::string name);

  // Position of a column (case-insensitive). required(): InputError "NAME:LINE: missing column 'C'".
  std::optional<std::size_t> find(const std::string& column) const;
  std::size_t required(const std::string& column) const;

  // Next data row (blank and '#' lines skipped); false at the end. Throws InputError when the row's
  // field count differs from the header's.
  bool next();
  const std::string& field(std::size_t column) const { return fields_[column]; }

  // Field parsed as a finite double; allowNan also accepts nan (any case and sign). InputError
  // "NAME:LINE: malformed value 'V' in column 'C'" otherwise.
  double number(std::size_t column, bool allowNan = false) const;
  // Field parsed as a non-negative integer.
  std::size_t index(std::size_t column) const;

  const std::string& name() const { return name_; }
  std::size_t line() const { return line_; }
  // "NAME:LINE: " of the current line, for callers' own errors.
  std::string where() const;

 private:
  [[noreturn]] void malformed(std::size_t column) const;

  std::istream& in_;
  std::string name_;
  std::size_t line_ = 0, headerLine_ = 0;
  std::vector<std::string> header_, fields_;
};

}  // namespace vrsph::post
