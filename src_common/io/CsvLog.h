// An appending CSV log for time series written during a run (forces.csv every step, probes.csv
// at each probe interval). Rows are staged (until the global step they belong to is final), buffered and
// written in one write per flush, so the file holds whole rows except, after a crash, possibly a cut last
// line, which resume() drops. A write that fails (a full disk) is cut back to the rows before it.
#pragma once
#include <cstdint>
#include <fstream>
#include <string>

namespace vrsph {

class CsvLog {
 public:
  /// Opens path for appending rows under `header` (one line, no trailing newline). Nothing is
  /// written before the first flush() or resume(), so that a restart can still read the previous
  /// run's rows: without resume(), the first flush truncates the file and writes the header.
  CsvLog(std::string path, std::string header);
  /// After a restart from a checkpoint at time t: keeps the header and the rows whose first
  /// column (time) is <= t (plus 1e-12 relative), drops a truncated last line, rewrites the file
  /// atomically, then appends after it. A missing file or one whose header differs starts fresh.
  /// The time column must be printed with >= 13 significant digits (e.g. "%.15g") so that a row
  /// written at t itself is kept.
  void resume(double t);
  /// Buffers complete rows (each ending in '\n'); flushes once the buffer passes ~1 MiB.
  void append(const std::string& rows);
  /// Holds complete rows back until commit(), which appends them, or discard(), which drops
  /// them: the rows of a global step that local time stepping may still repeat.
  void stage(const std::string& rows);
  void commit();
  void discard();
  /// Writes the buffered rows with one write and flushes them (staged rows stay staged). If that
  /// fails, the file is cut back to its size before it (whole rows) and std::runtime_error names
  /// the file and the reason; the log then writes nothing more.
  void flush();
  /// Flushes; errors are reported on stderr, since a destructor must not throw, unless an
  /// exception is already on its way (the error it carries is the one to report: a full disk
  /// that failed another file fails this one too) or a write failed before.
  ~CsvLog();

  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  const std::string& path() const { return path_; }

 private:
  void openForAppend();

  std::string path_;
  std::string header_;
  std::string buffer_;
  std::string staged_;
  std::ofstream out_;
  bool started_ = false;    // the file holds our header: later writes append
  std::uint64_t size_ = 0;  // bytes of whole rows in the file
  bool failed_ = false;
};

}  // namespace vrsph
