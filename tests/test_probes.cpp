// Probes: the <special><probes> reader and its errors, the Shepard interpolation against analytic
// fields, and probes.csv from a run (including a restart).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "SimHarness.h"
#include "app/ProbeSampler.h"
#include "app/RunCommand.h"
#include "case/CaseError.h"
#include "physics/Kernels.h"

namespace vrsph {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("vrsph_probes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int countLines(const std::string& s, std::size_t upTo) {
  int n = 1;
  for (std::size_t i = 0; i < upTo && i < s.size(); ++i) n += s[i] == '\n';
  return n;
}

/// The hydrostatic example with `special` (a <special> element) inserted right after
/// <execution>; returns the path and, through firstLine, the line of special's first line.
std::string hydrostaticWith(const fs::path& dir, const std::string& special, int* firstLine = nullptr) {
  std::string xml = readFile(test::sourcePath("examples/hydrostatic2d/hydrostatic2d.xml"));
  const std::string tag = "<execution>\n";
  const auto at = xml.find(tag);
  EXPECT_NE(at, std::string::npos);
  xml.insert(at + tag.size(), special);
  if (firstLine) *firstLine = countLines(xml, at + tag.size());
  const std::string path = (dir / "case.xml").string();
  std::ofstream(path) << xml;
  return path;
}

// ---- XML -------------------------------------------------------------------------------------

TEST(ProbesXml, ReadsPointsAndLines) {
  const auto dir = scratch("xml_good");
  int line0 = 0;
  const std::string path = hydrostaticWith(dir,
                                           "<special>\n"
                                           "  <probes interval=\"0.05\">\n"
                                           "    <point name=\"p1\" x=\"1\" y=\"0\" z=\"0.5\" />\n"
                                           "    <line name=\"wake\" x1=\"0.5\" y1=\"0\" z1=\"0\" x2=\"20\" "
                                           "y2=\"0\" z2=\"0\" points=\"196\" comment=\"along x\" />\n"
                                           "  </probes>\n"
                                           "</special>\n",
                                           &line0);
  const CaseDef c = readCaseXml(path);
  EXPECT_DOUBLE_EQ(c.probes.interval, 0.05);
  ASSERT_EQ(c.probes.probes.size(), 2u);
  const ProbeDef& p = c.probes.probes[0];
  EXPECT_EQ(p.name, "p1");
  EXPECT_FALSE(p.line);
  EXPECT_EQ(p.points, 1);
  EXPECT_DOUBLE_EQ(p.p1.x, 1);
  EXPECT_DOUBLE_EQ(p.p1.z, 0.5);
  EXPECT_EQ(p.loc.line, line0 + 2);
  const ProbeDef& l = c.probes.probes[1];
  EXPECT_EQ(l.name, "wake");
  EXPECT_TRUE(l.line);
  EXPECT_EQ(l.points, 196);
  EXPECT_DOUBLE_EQ(l.p1.x, 0.5);
  EXPECT_DOUBLE_EQ(l.p2.x, 20);
  EXPECT_EQ(l.loc.line, line0 + 3);
  EXPECT_EQ(c.probes.loc.line, line0 + 1);
  fs::remove_all(dir);
}

TEST(ProbesXml, IntervalDefaultsToZeroMeaningTimeOut) {
  const auto dir = scratch("xml_default");
  const CaseDef c =
      readCaseXml(hydrostaticWith(dir,
                                  "<special><probes><point name=\"a\" x=\"0\" y=\"0\" z=\"0\" /></probes>"
                                  "</special>\n"));
  EXPECT_EQ(c.probes.interval, 0);
  EXPECT_EQ(c.probes.probes.size(), 1u);
  fs::remove_all(dir);
}

TEST(ProbesXml, NoProbesElementMeansNoProbes) {
  const CaseDef c = readCaseXml(test::sourcePath("examples/hydrostatic2d/hydrostatic2d.xml"));
  EXPECT_TRUE(c.probes.probes.empty());
}

struct BadCase {
  const char* what;
  std::string probesBody;  // lines inside <probes ...>, one per line
  std::string probesAttrs;
  int badLine;  // relative to the <special> line (0)
  std::string message;
};

TEST(ProbesXml, ErrorsNameFileAndLine) {
  const std::vector<BadCase> cases = {
      {"duplicate name",
       "    <point name=\"a\" x=\"0\" y=\"0\" z=\"0\" />\n    <point name=\"a\" x=\"1\" y=\"0\" z=\"0\" />\n",
       "", 3, "duplicate probe name 'a'"},
      {"line with one point",
       "    <line name=\"l\" x1=\"0\" y1=\"0\" z1=\"0\" x2=\"1\" y2=\"0\" z2=\"0\" points=\"1\" />\n", "", 2,
       "points"},
      {"line without points",
       "    <line name=\"l\" x1=\"0\" y1=\"0\" z1=\"0\" x2=\"1\" y2=\"0\" z2=\"0\" />\n", "", 2,
       "missing attribute 'points'"},
      {"negative interval", "    <point name=\"a\" x=\"0\" y=\"0\" z=\"0\" />\n", " interval=\"-0.1\"", 1,
       "interval must be >= 0"},
      {"unknown attribute on a point", "    <point name=\"a\" x=\"0\" y=\"0\" z=\"0\" w=\"1\" />\n", "", 2,
       "unknown attribute 'w'"},
      {"unknown attribute on probes", "    <point name=\"a\" x=\"0\" y=\"0\" z=\"0\" />\n", " every=\"1\"", 1,
       "unknown attribute 'every'"},
      {"unknown element", "    <plane name=\"a\" />\n", "", 2, "unknown element <plane>"},
      {"missing name", "    <point x=\"0\" y=\"0\" z=\"0\" />\n", "", 2, "missing attribute 'name'"},
      {"comma in name", "    <point name=\"a,b\" x=\"0\" y=\"0\" z=\"0\" />\n", "", 2, "commas"},
      {"bad number", "    <point name=\"a\" x=\"0.1.2\" y=\"0\" z=\"0\" />\n", "", 2, "bad number"},
      {"no probes", "", "", 1, "at least one"},
  };
  for (const BadCase& b : cases) {
    SCOPED_TRACE(b.what);
    const auto dir = scratch("xml_bad");
    int line0 = 0;
    const std::string path = hydrostaticWith(
        dir, "<special>\n  <probes" + b.probesAttrs + ">\n" + b.probesBody + "  </probes>\n</special>\n",
        &line0);
    try {
      readCaseXml(path);
      ADD_FAILURE() << "expected a CaseError";
    } catch (const CaseError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("case.xml:" + std::to_string(line0 + b.badLine) + ":"), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.message), std::string::npos) << msg;
    }
    fs::remove_all(dir);
  }
}

// ---- Interpolation ---------------------------------------------------------------------------

/// A uniform lattice of fluid particles filling [0, L]^dim (x-z plane in 2D) with fields from f.
struct Lattice {
  SnapshotData snap;
  SimParams params;
};

Lattice makeLattice(int dim, real dp, real length, KernelType kernel,
                    const std::function<void(Real3, Real3&, real&, real&)>& f) {
  Lattice l;
  SimParams& p = l.params;
  p.dim = dim;
  p.dp = dp;
  p.h = real(1.2) * std::sqrt(real(dim)) * dp;  // coefh 1.2, as the examples
  p.support = 2 * p.h;
  p.kernelNorm = kernel == KernelType::Cubic ? Kernel<KernelType::Cubic>::norm(dim, p.h)
                                             : Kernel<KernelType::Wendland>::norm(dim, p.h);
  p.rho0 = 1000;
  p.massFluid = p.rho0 * std::pow(dp, real(dim));
  const int n = int(std::lround(length / dp)) + 1;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < (dim == 3 ? n : 1); ++j)
      for (int i = 0; i < n; ++i) {
        const Real3 x = make3(i * dp, j * dp, k * dp);
        Real3 v;
        real rho = 0, press = 0;
        f(x, v, rho, press);
        l.snap.pos.push_back(x);
        l.snap.vel.push_back(v);
        l.snap.rho.push_back(rho);
        l.snap.press.push_back(press);
        l.snap.type.push_back(1);
      }
  // A wall particle with absurd values: the sampler must skip anything but fluid.
  l.snap.pos.push_back(make3(length / 2, dim == 3 ? length / 2 : 0, length / 2));
  l.snap.vel.push_back(make3(1e6, 1e6, 1e6));
  l.snap.rho.push_back(1);
  l.snap.press.push_back(1e9);
  l.snap.type.push_back(0);
  return l;
}

ProbesDef pointsAt(const std::vector<Real3>& xs) {
  ProbesDef d;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    ProbeDef p;
    p.name = "p" + std::to_string(i);
    p.p1 = p.p2 = xs[i];
    d.probes.push_back(p);
  }
  return d;
}

// vel = (a + b x, 0, c z), rho and p linear in x and z.
void linearField(Real3 x, Real3& v, real& rho, real& p) {
  v = make3(1 + 2 * x.x, 0, 3 * x.z);
  rho = 1000 + 10 * x.x + 5 * x.z;
  p = 100 + 50 * x.x - 20 * x.z;
}

TEST(ProbeSampler, ReproducesLinearFieldInside2D) {
  const Lattice l = makeLattice(2, 0.01, 1.0, KernelType::Wendland, linearField);
  // Off-lattice points more than a support (0.034) from the edges. Tolerance 1e-3 relative: the
  // Shepard ratio is exact for constants; for a linear field its error is the gradient times the
  // normalised first moment sum V_j W (x_j - x), which cancels by symmetry on a uniform lattice
  // except for the small discrete-sum error and the 1.5% density variation in V_j.
  const std::vector<Real3> xs = {make3(0.4137, 0, 0.5523), make3(0.5, 0, 0.5), make3(0.1, 0.3, 0.9),
                                 make3(0.87, 0, 0.123)};
  const ProbeSampler s(pointsAt(xs), l.params, KernelType::Wendland);
  const auto v = s.sample(l.snap);
  ASSERT_EQ(v.size(), xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    SCOPED_TRACE(i);
    Real3 ve;
    real rhoe = 0, pe = 0;
    linearField(xs[i], ve, rhoe, pe);
    EXPECT_NEAR(v[i].vx, ve.x, 1e-3 * std::fabs(ve.x));
    EXPECT_NEAR(v[i].vy, 0, 1e-12);
    EXPECT_NEAR(v[i].vz, ve.z, 1e-3 * std::fabs(ve.z));
    EXPECT_NEAR(v[i].rho, rhoe, 1e-3 * rhoe);
    EXPECT_NEAR(v[i].p, pe, 1e-3 * std::fabs(pe));
    EXPECT_NEAR(v[i].shepard, 1, 0.01);  // the kernel sum is a partition of unity inside the fluid
  }
}

TEST(ProbeSampler, ReproducesLinearFieldInside3D) {
  const Lattice l = makeLattice(3, 0.02, 0.3, KernelType::Cubic, linearField);
  const std::vector<Real3> xs = {make3(0.151, 0.149, 0.1433), make3(0.12, 0.18, 0.2)};
  const ProbeSampler s(pointsAt(xs), l.params, KernelType::Cubic);
  const auto v = s.sample(l.snap);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    SCOPED_TRACE(i);
    Real3 ve;
    real rhoe = 0, pe = 0;
    linearField(xs[i], ve, rhoe, pe);
    EXPECT_NEAR(v[i].vx, ve.x, 1e-3 * std::fabs(ve.x));
    EXPECT_NEAR(v[i].vz, ve.z, 1e-3 * std::fabs(ve.z));
    EXPECT_NEAR(v[i].rho, rhoe, 1e-3 * rhoe);
    EXPECT_NEAR(v[i].p, pe, 1e-3 * std::fabs(pe));
    EXPECT_NEAR(v[i].shepard, 1, 0.03);
  }
}

TEST(ProbeSampler, OutsideTheFluidIsNanWithZeroKernelSum) {
  const Lattice l = makeLattice(2, 0.01, 1.0, KernelType::Wendland, linearField);
  const ProbeSampler s(pointsAt({make3(2, 0, 0.5), make3(0.5, 0, 1.05), make3(-100, 0, -100)}), l.params,
                       KernelType::Wendland);
  const auto v = s.sample(l.snap);
  for (const auto& x : v) {
    EXPECT_TRUE(std::isnan(x.vx) && std::isnan(x.vy) && std::isnan(x.vz));
    EXPECT_TRUE(std::isnan(x.p) && std::isnan(x.rho));
    EXPECT_LT(x.shepard, 1e-12);
  }
  const std::string rows = s.csvRows(0.5, v);
  EXPECT_EQ(rows.substr(0, rows.find('\n')), "0.5,p0,0,2,0,0.5,nan,nan,nan,nan,nan,0");
}

TEST(ProbeSampler, LinePointsAreEvenlySpacedAndRowsFollowHeader) {
  ProbesDef d = pointsAt({make3(0.5, 0, 0.5)});
  ProbeDef line;
  line.name = "l";
  line.line = true;
  line.p1 = make3(0.2, 0, 0.1);
  line.p2 = make3(0.6, 0, 0.9);
  line.points = 5;
  d.probes.push_back(line);
  const Lattice l = makeLattice(2, 0.01, 1.0, KernelType::Wendland, linearField);
  const ProbeSampler s(d, l.params, KernelType::Wendland);
  ASSERT_EQ(s.points().size(), 6u);
  EXPECT_EQ(s.points()[3].probe, 1);
  EXPECT_EQ(s.points()[3].index, 2);
  EXPECT_NEAR(s.points()[3].pos.x, 0.4, 1e-15);
  EXPECT_NEAR(s.points()[3].pos.z, 0.5, 1e-15);
  EXPECT_EQ(std::string(ProbeSampler::csvHeader()), "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard");
  const std::string rows = s.csvRows(0.1, s.sample(l.snap));
  std::istringstream in(rows);
  std::string row;
  int n = 0;
  while (std::getline(in, row)) {
    int commas = 0;
    for (char ch : row) commas += ch == ',';
    EXPECT_EQ(commas, 11) << row;
    ++n;
  }
  EXPECT_EQ(n, 6);
  EXPECT_EQ(rows.substr(0, 9), "0.1,p0,0,");
  EXPECT_NE(rows.find("\n0.1,l,4,0.6,0,0.9,"), std::string::npos) << rows;
}

// ---- A run -----------------------------------------------------------------------------------

struct CsvRow {
  double time;
  std::string probe;
  int index;
  double z, p;
};

std::vector<CsvRow> readProbesCsv(const std::string& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<CsvRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    EXPECT_EQ(f.size(), 12u) << line;
    if (f.size() != 12) continue;
    rows.push_back(CsvRow{std::stod(f[0]), f[1], std::stoi(f[2]), std::stod(f[5]), std::stod(f[9])});
  }
  return rows;
}

// The hydrostatic tank is initialised with the water-column density (rhopgradient 2), so at t = 0
// the probed pressure is rho0 g (H - z) with H the top particles' height (0.3); the line stays
// two supports from the bottom and the surface, where the truncated kernel would bias it.
TEST(ProbesRun, HydrostaticProfileAndRestart) {
  const auto dir = scratch("run");
  RunOptions o;
  o.caseFile = hydrostaticWith(dir,
                               "<special><probes interval=\"0.01\">\n"
                               "  <point name=\"bottom\" x=\"0.2\" y=\"0\" z=\"0.05\" />\n"
                               "  <line name=\"column\" x1=\"0.2\" y1=\"0\" z1=\"0.06\" x2=\"0.2\" y2=\"0\" "
                               "z2=\"0.22\" points=\"5\" />\n"
                               "  <point name=\"air\" x=\"0.2\" y=\"0\" z=\"0.38\" />\n"
                               "</probes></special>\n");
  o.outDir = (dir / "out").string();
  o.timeMax = 0.02;
  o.quiet = true;
  ASSERT_EQ(runCommand(o), 0);

  std::string header;
  std::vector<CsvRow> rows = readProbesCsv(o.outDir + "/probes.csv", header);
  EXPECT_EQ(header, "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard");
  std::set<double> times;
  for (const CsvRow& r : rows) times.insert(r.time);
  // t = 0, then the steps that cross 0.01 and 0.02.
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(rows.size(), 3u * 7u);
  EXPECT_EQ(*times.begin(), 0.0);
  const double g = 9.81, rho0 = 1000, H = 0.3;
  int checked = 0;
  for (const CsvRow& r : rows) {
    if (r.time != 0) continue;
    if (r.probe == "air") {
      EXPECT_TRUE(std::isnan(r.p));
      continue;
    }
    const double ref = rho0 * g * (H - r.z);
    EXPECT_NEAR(r.p, ref, 0.01 * ref) << r.probe << " " << r.index << " z " << r.z;
    ++checked;
  }
  EXPECT_EQ(checked, 6);

  // Restart from the end and run on: the rows continue without repeating a time.
  RunOptions again = o;
  again.restartDir = o.outDir;
  again.timeMax = 0.04;
  ASSERT_EQ(runCommand(again), 0);
  rows = readProbesCsv(o.outDir + "/probes.csv", header);
  EXPECT_EQ(header, "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard");
  std::map<double, int> perTime;
  double last = -1;
  for (const CsvRow& r : rows) {
    EXPECT_GE(r.time, last);
    last = r.time;
    ++perTime[r.time];
  }
  EXPECT_EQ(perTime.size(), 5u);
  for (const auto& [t, n] : perTime) EXPECT_EQ(n, 7) << "t " << t;
  EXPECT_GE(last, 0.04);
  fs::remove_all(dir);
}

// Under local time stepping each point is sampled at the step ends of the subdomain holding it:
// with an interval shorter than any step, the point in the refined box (which takes two local
// steps per global step) gets twice the samples of the point in the root, every sample time is one
// of its subdomain's step ends, and no point repeats a time. With LTS off both get one per global
// step.
TEST(ProbesRun, LocalTimeSteppingSamplesEachPointAtItsOwnSubdomainsSteps) {
  const auto dir = scratch("lts");
  std::string xml = readFile(test::sourcePath("examples/vres2d/vres_periodic2d.xml"));
  const std::string tag = "<execution>\n";
  const auto at = xml.find(tag);
  ASSERT_NE(at, std::string::npos);
  xml.insert(at + tag.size(),
             "<special><probes interval=\"1e-9\">\n"
             "  <point name=\"box\" x=\"0.5\" y=\"0\" z=\"0.5\" />\n"
             "  <point name=\"root\" x=\"0.1\" y=\"0\" z=\"0.1\" />\n"
             "</probes></special>\n");
  const std::string path = (dir / "case.xml").string();
  std::ofstream(path) << xml;
  std::map<bool, std::map<std::string, std::vector<double>>> times;  // lts -> probe -> times
  for (const bool lts : {false, true}) {
    RunOptions o;
    o.caseFile = path;
    o.outDir = (dir / (lts ? "on" : "off")).string();
    o.timeMax = 0.01;
    o.quiet = true;
    o.lts = lts;
    ASSERT_EQ(runCommand(o), 0);
    std::string header;
    for (const CsvRow& r : readProbesCsv(o.outDir + "/probes.csv", header))
      times[lts][r.probe].push_back(r.time);
  }
  for (const bool lts : {false, true})
    for (const auto& [probe, t] : times[lts])
      for (std::size_t k = 1; k < t.size(); ++k) EXPECT_LT(t[k - 1], t[k]) << probe << (lts ? " on" : " off");
  EXPECT_EQ(times[false]["box"].size(), times[false]["root"].size());
  // t = 0 and then each step end: the box's 2n + 1 samples against the root's n + 1.
  const std::size_t nRoot = times[true]["root"].size() - 1, nBox = times[true]["box"].size() - 1;
  EXPECT_GT(nRoot, 5u);
  EXPECT_EQ(nBox, 2 * nRoot);
  // The root's sample times are every other one of the box's (their common step ends).
  for (std::size_t k = 0; k <= nRoot && 2 * k < times[true]["box"].size(); ++k)
    EXPECT_EQ(times[true]["root"][k], times[true]["box"][2 * k]) << k;
  fs::remove_all(dir);
}

// The sampler bins only the particles near some probe (ProbeSampler::near): its sums must be the
// brute-force sums over every fluid particle, for points and for a line, in 2D and 3D.
TEST(ProbeSampler, OnlyFarParticlesAreLeftOutOfTheSums) {
  for (const int dim : {2, 3}) {
    SCOPED_TRACE(dim);
    const Lattice l = dim == 2 ? makeLattice(2, 0.01, 1.0, KernelType::Wendland, linearField)
                               : makeLattice(3, 0.02, 0.3, KernelType::Wendland, linearField);
    ProbesDef d = pointsAt({dim == 2 ? make3(0.4137, 0.7, 0.5523) : make3(0.151, 0.149, 0.1433)});
    ProbeDef line;
    line.name = "line";
    line.line = true;
    line.p1 = dim == 2 ? make3(0.1, 0, 0.2) : make3(0.05, 0.1, 0.1);
    line.p2 = dim == 2 ? make3(0.9, 0, 0.25) : make3(0.25, 0.12, 0.2);
    line.points = 17;
    d.probes.push_back(line);
    const ProbeSampler s(d, l.params, KernelType::Wendland);
    const auto v = s.sample(l.snap);
    std::size_t kept = 0;
    for (std::size_t j = 0; j < l.snap.size(); ++j) kept += l.snap.type[j] == 1 && s.near(l.snap.pos[j]);
    EXPECT_LT(kept, l.snap.size() * 3 / 4);  // the filter does leave fluid out
    const real h = l.params.h, r2max = l.params.support * l.params.support;
    ASSERT_EQ(v.size(), s.points().size());
    for (std::size_t n = 0; n < v.size(); ++n) {
      const Real3 x = s.points()[n].pos;
      real sw = 0, vx = 0;
      for (std::size_t j = 0; j < l.snap.size(); ++j) {
        if (l.snap.type[j] != 1) continue;
        const Real3 dx = x - l.snap.pos[j];
        const real r2 = dx.x * dx.x + (dim == 2 ? real(0) : dx.y * dx.y) + dx.z * dx.z;
        if (r2 >= r2max) continue;
        const real vw = l.params.massFluid / l.snap.rho[j] *
                        Kernel<KernelType::Wendland>::w(std::sqrt(r2) / h, l.params.kernelNorm);
        sw += vw;
        vx += l.snap.vel[j].x * vw;
      }
      EXPECT_NEAR(v[n].shepard, sw, 1e-12 * sw) << n;
      EXPECT_NEAR(v[n].vx, vx / sw, 1e-12 * std::fabs(vx / sw)) << n;
    }
  }
}

}  // namespace
}  // namespace vrsph
