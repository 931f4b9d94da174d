#include "app/Checkpoint.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/BinaryStream.h"
#include "io/SnapshotIO.h"

namespace vrsph {

namespace {
constexpr const char* kMagic = "VRSPHCKP";
// 2: open-boundary state; 3: 64-bit particle ids; 4: coupler; 5: level history (local time stepping);
// 6: repeated global steps (local time stepping's guard); 7: the build's precision; 8: checksums
// (io/BinaryStream.h: version 7 has the same layout without them and still loads, unchecked); 9:
// the start's fluid mass
constexpr std::uint32_t kOldestVersion = 7;
constexpr std::uint32_t kFirstChecksummed = 8;
constexpr std::uint32_t kFirstWithStartMass = 9;
}  // namespace

void writeCheckpoint(const std::string& path, const CheckpointData& c, std::uint32_t version) {
  if (version < kOldestVersion || version > kCheckpointVersion)
    throw std::invalid_argument("writeCheckpoint: no layout for version " + std::to_string(version));
  writeFileAtomically(path, [&](const std::string& tmp) {
    BinaryWriter w(tmp);
    w.header(kMagic, version);
    w.setChecksums(version >= kFirstChecksummed);
    w.pod(c.caseHash);
    w.string(c.precision);
    w.endSection();
    const DriverState& d = c.driver;
    w.pod(d.time);
    w.pod(d.globalSteps);
    w.vector(d.localSteps);
    w.pod(d.dtMinSeen);
    w.pod(d.dtMaxSeen);
    w.pod(d.dtSum);
    w.pod(d.dtMinHits);
    w.pod(static_cast<std::uint8_t>(d.primed));
    w.vector(d.levelMin);
    w.vector(d.levelMax);
    w.vector(d.levelSum);
    w.pod(d.repeats);
    w.pod(c.nextFrame);
    w.pod(c.excludedTotal);
    w.pod(static_cast<std::uint64_t>(c.excludedFirst.size()));
    w.endSection();
    for (const ExcludedParticle& e : c.excludedFirst) {
      w.pod(e.id);
      w.pod(e.mk);
      w.pod(e.subdomain);
      w.pod(e.time);
      w.string(e.reason);
      w.pod(e.pos);
      w.pod(e.vel);
      w.pod(e.rho);
    }
    w.pod(static_cast<std::uint64_t>(c.subdomains.size()));
    w.endSection();
    for (const SubdomainState& s : c.subdomains) {
      writeSnapshotArrays(w, s.particles);
      w.vector(s.velM1);
      w.vector(s.rhoM1);
      w.pod(s.stepCount);
      w.pod(s.criteria);
      w.pod(s.excludedCount);
      w.vector(s.zone);
      w.pod(s.nextId);
      w.pod(s.time);
      w.pod(s.created);
      w.pod(s.removed);
      w.endSection();
    }
    w.vector(c.coupler);
    if (version >= kFirstWithStartMass) {
      w.pod(c.fluidMassStart);
      w.endSection();
    }
    w.close();
  });
}

CheckpointData readCheckpoint(const std::string& path) {
  BinaryReader r(path);
  const std::uint32_t version = r.header(kMagic, kCheckpointVersion, kOldestVersion);
  r.setChecksums(version >= kFirstChecksummed);
  CheckpointData c;
  c.caseHash = r.pod<std::uint64_t>("case hash");
  c.precision = r.string("precision");
  // Each section is checked before its values are used (here the precision, below the counts).
  r.endSection("header (magic, version, case hash)");
  if (c.precision != kPrecisionName)
    throw std::runtime_error(path + ": written by a " + c.precision + "-precision build, this one is " +
                             kPrecisionName + ": restart it with a build of the same precision (cmake " +
                             "-DVRSPH_PRECISION=" + c.precision + "), or start the case again");
  DriverState& d = c.driver;
  d.time = r.pod<double>("time");
  d.globalSteps = r.pod<std::int64_t>("global steps");
  d.localSteps = r.vector<std::int64_t>("local steps");
  d.dtMinSeen = r.pod<double>("dt min");
  d.dtMaxSeen = r.pod<double>("dt max");
  d.dtSum = r.pod<double>("dt sum");
  d.dtMinHits = r.pod<std::int64_t>("dtmin hits");
  d.primed = r.pod<std::uint8_t>("primed") != 0;
  d.levelMin = r.vector<int>("level min");
  d.levelMax = r.vector<int>("level max");
  d.levelSum = r.vector<std::int64_t>("level sum");
  d.repeats = r.pod<std::int64_t>("repeated global steps");
  c.nextFrame = r.pod<int>("next frame");
  c.excludedTotal = r.pod<std::uint64_t>("excluded total");
  const auto ne = r.pod<std::uint64_t>("excluded count");
  r.endSection("driver state (time, steps, levels, frame, excluded count)");
  for (std::uint64_t i = 0; i < ne; ++i) {
    ExcludedParticle e;
    e.id = r.pod<ParticleId>("excluded id");
    e.mk = r.pod<std::int32_t>("excluded mk");
    e.subdomain = r.pod<int>("excluded subdomain");
    e.time = r.pod<double>("excluded time");
    e.reason = r.string("excluded reason");
    e.pos = r.pod<Real3>("excluded pos");
    e.vel = r.pod<Real3>("excluded vel");
    e.rho = r.pod<real>("excluded rho");
    c.excludedFirst.push_back(e);
  }
  const auto ns = r.pod<std::uint64_t>("subdomain count");
  r.endSection("excluded particles and subdomain count");
  for (std::uint64_t i = 0; i < ns; ++i) {
    SubdomainState s;
    readSnapshotArrays(r, s.particles);
    s.velM1 = r.vector<Real3>("velM1");
    s.rhoM1 = r.vector<real>("rhoM1");
    s.stepCount = r.pod<std::int64_t>("step count");
    s.criteria = r.pod<StabilityCriteria>("criteria");
    s.excludedCount = r.pod<std::uint64_t>("excluded count");
    s.zone = r.vector<std::uint8_t>("zone");
    s.nextId = r.pod<ParticleId>("next id");
    s.time = r.pod<double>("time");
    s.created = r.pod<std::uint64_t>("created");
    s.removed = r.pod<std::uint64_t>("removed");
    r.endSection("subdomain " + std::to_string(i) + " state (step count, criteria, next id, time)");
    c.subdomains.push_back(std::move(s));
  }
  c.coupler = r.vector<double>("coupler");
  if (version >= kFirstWithStartMass) {
    c.fluidMassStart = r.pod<double>("start fluid mass");
    r.endSection("start fluid mass");
  }
  r.expectEnd();
  return c;
}

std::uint64_t hashFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace vrsph
