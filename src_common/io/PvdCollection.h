// The .pvd collection that lets ParaView open all output times (and subdomains, as parts) of a
// run as one time series.
#pragma once
#include <string>
#include <vector>

namespace vrsph {

class PvdCollection {
 public:
  struct Entry {
    double time = 0;
    int part = 0;      // subdomain
    std::string file;  // relative to the .pvd's folder
  };

  void add(double time, int part, const std::string& relativeFile);
  // Writes the collection atomically, so ParaView (or a crash) never sees half a file.
  void write(const std::string& path) const;
  // Reads a collection written by write() (or by hand); throws std::runtime_error naming the
  // file, and the line where it applies, if it is not a VTK Collection.
  static PvdCollection read(const std::string& path);

  // Drops entries with time > t: after a restart at t, outputs past it are rewritten.
  void truncateAfter(double t);

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace vrsph
