#include "app/ToVtkCommand.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>

#include "io/PvdCollection.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

namespace vrsph {

int tovtkCommand(const std::string& outDir) {
  namespace fs = std::filesystem;
  try {
    if (!vtkAvailable()) {
      std::cerr << "error: this vrsph was built without VTK; run tovtk on a machine that has it\n";
      return 4;
    }
    const fs::path dir = fs::path(outDir) / "particles";
    if (!fs::is_directory(dir)) {
      std::cerr << "error: " << dir.string() << ": no particles folder (is " << outDir
                << " a run's output?)\n";
      return 4;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".vrs") files.push_back(e.path());
    std::sort(files.begin(), files.end());  // parts_sd<k>_<NNNNN>: subdomain, then time order
    if (files.empty()) {
      std::cerr << "error: no .vrs snapshots in " << dir.string() << "\n";
      return 4;
    }
    PvdCollection pvd;
    std::vector<PvdCollection::Entry> entries;
    for (const fs::path& f : files) {
      const SnapshotData s = readSnapshot(f.string());
      fs::path out = f;
      out.replace_extension(".vtp");
      writeVtkParticles(out.string(), s);
      entries.push_back({s.time, s.subdomain, "particles/" + out.filename().string()});
    }
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.time < b.time; });
    for (const auto& e : entries) pvd.add(e.time, e.part, e.file);
    pvd.write((fs::path(outDir) / "parts.pvd").string());
    std::cout << "converted " << files.size() << " snapshots; open " << outDir << "/parts.pvd in ParaView\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace vrsph
