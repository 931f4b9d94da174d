// The run log: every line goes to the console and to OUT/run.log as it happens.
#pragma once
#include <fstream>
#include <iostream>
#include <string>

namespace vrsph {

class Log {
 public:
  Log() = default;
  /// False when path cannot be opened (the log then goes to the console only).
  bool open(const std::string& path, bool append) {
    file_.open(path, append ? std::ios::app : std::ios::trunc);
    return file_.is_open();
  }
  void info(const std::string& line) {
    if (!quiet_) std::cout << line << std::endl;
    write(line);
  }
  void warn(const std::string& line) {
    std::cerr << "warning: " << line << std::endl;
    write("warning: " + line);
  }
  void error(const std::string& line) {
    std::cerr << "error: " << line << std::endl;
    write("error: " + line);
  }
  /// The progress line: console only, overwritten in place on a terminal.
  void progress(const std::string& line) {
    if (!quiet_) std::cerr << line << std::endl;
    write(line);
  }
  void setQuiet(bool q) { quiet_ = q; }

 private:
  void write(const std::string& line) {
    if (file_) file_ << line << '\n' << std::flush;
  }
  std::ofstream file_;
  bool quiet_ = false;
};

}  // namespace vrsph
