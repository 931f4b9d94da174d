#include "ProbeSeries.h"

#include <algorithm>
#include <fstream>
#include <unordered_map>

#include "CsvReader.h"

namespace vrsph::post {

ProbeSeries readProbesCsv(std::istream& in, const std::string& name,
                          const std::optional<std::string>& probe) {
  CsvReader csv(in, name);
  const std::size_t timeCol = csv.required("time"), probeCol = csv.required("probe");
  const std::size_t indexCol = csv.required("index");
  const std::array<std::size_t, 3> posCol = {csv.required("x"), csv.required("y"), csv.required("z")};
  std::array<std::size_t, kProbeFields.size()> fieldCol{};
  for (std::size_t f = 0; f < kProbeFields.size(); ++f) fieldCol[f] = csv.required(kProbeFields[f]);

  ProbeSeries s;
  std::unordered_map<std::string, std::size_t> id;
  std::vector<std::string> allNames;  // every probe seen, for the message when `probe` matches none
  while (csv.next()) {
    const std::string& p = csv.field(probeCol);
    if (p.empty()) throw InputError(csv.where() + "empty probe name");
    if (std::find(allNames.begin(), allNames.end(), p) == allNames.end()) allNames.push_back(p);
    if (probe && p != *probe) continue;
    auto it = id.find(p);
    if (it == id.end()) {
      it = id.emplace(p, s.names.size()).first;
      s.names.push_back(p);
    }
    s.probe.push_back(it->second);
    s.index.push_back(csv.index(indexCol));
    s.time.push_back(csv.number(timeCol));
    s.x.push_back(csv.number(posCol[0]));
    s.y.push_back(csv.number(posCol[1]));
    s.z.push_back(csv.number(posCol[2]));
    for (std::size_t f = 0; f < kProbeFields.size(); ++f)
      s.fields[f].push_back(csv.number(fieldCol[f], true));
  }
  if (probe && s.size() == 0) {
    std::string present;
    for (const std::string& n : allNames) present += (present.empty() ? "" : ", ") + n;
    throw InputError(name + ": no rows for probe '" + *probe +
                     "' (probes: " + (present.empty() ? "none" : present) + ")");
  }
  return s;
}

ProbeSeries readProbesFile(const std::string& path, const std::optional<std::string>& probe) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return readProbesCsv(in, path, probe);
}

}  // namespace vrsph::post
