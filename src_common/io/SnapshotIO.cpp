#include "io/SnapshotIO.h"

#include <stdexcept>
#include <string_view>

#include "io/AtomicFile.h"
#include "io/BinaryStream.h"

namespace vrsph {

static_assert(sizeof(Real3) == 3 * sizeof(real), "Real3 is written as three packed reals");

namespace {

template <class T>
void checkLength(const std::vector<T>& v, std::size_t n, const char* name) {
  if (v.size() != n) {
    throw std::invalid_argument("snapshot array '" + std::string(name) + "' has " + std::to_string(v.size()) +
                                " elements, expected " + std::to_string(n) + " (one per particle)");
  }
}

template <class T>
std::vector<T> readArray(BinaryReader& in, std::uint64_t n, const char* name, int subdomain) {
  // In a checkpoint of several subdomains the label says whose array it is.
  const std::string label = "subdomain " + std::to_string(subdomain) + " " + name;
  auto v = in.vector<T>(label.c_str());
  if (v.size() != n) {
    throw std::runtime_error(in.path() + ": snapshot array '" + name + "' has " + std::to_string(v.size()) +
                             " elements, expected " + std::to_string(n));
  }
  return v;
}

}  // namespace

void writeSnapshotArrays(BinaryWriter& out, const SnapshotData& data) {
  const std::size_t n = data.size();
  checkLength(data.vel, n, "vel");
  checkLength(data.rho, n, "rho");
  checkLength(data.press, n, "press");
  checkLength(data.mk, n, "mk");
  checkLength(data.id, n, "id");
  checkLength(data.type, n, "type");
  out.pod(static_cast<std::int32_t>(data.subdomain));
  out.pod(data.time);
  out.pod(data.step);
  out.pod(static_cast<std::uint64_t>(n));
  // Recorded so a single-precision build refuses a double-precision file instead of misreading it.
  out.pod(static_cast<std::uint32_t>(sizeof(real)));
  out.endSection();
  out.vector(data.pos);
  out.vector(data.vel);
  out.vector(data.rho);
  out.vector(data.press);
  out.vector(data.mk);
  out.vector(data.id);
  out.vector(data.type);
}

void readSnapshotArrays(BinaryReader& in, SnapshotData& data) {
  data.subdomain = in.pod<std::int32_t>("subdomain");
  data.time = in.pod<double>("time");
  data.step = in.pod<std::int64_t>("step");
  const auto n = in.pod<std::uint64_t>("particle count");
  const auto realSize = in.pod<std::uint32_t>("real size");
  // Checked before the count and the real size are believed.
  in.endSection("snapshot header (subdomain, time, step, particle count)");
  if (realSize != sizeof(real)) {
    throw std::runtime_error(in.path() + ": snapshot was written with " + std::to_string(realSize) +
                             "-byte reals, this build uses " + std::to_string(sizeof(real)) +
                             "-byte reals (a build of another real type)");
  }
  data.pos = readArray<Real3>(in, n, "pos", data.subdomain);
  data.vel = readArray<Real3>(in, n, "vel", data.subdomain);
  data.rho = readArray<real>(in, n, "rho", data.subdomain);
  data.press = readArray<real>(in, n, "press", data.subdomain);
  data.mk = readArray<std::int32_t>(in, n, "mk", data.subdomain);
  data.id = readArray<ParticleId>(in, n, "id", data.subdomain);
  data.type = readArray<std::uint8_t>(in, n, "type", data.subdomain);
}

void writeSnapshot(const std::string& path, const SnapshotData& data, std::uint32_t version) {
  if (version < kSnapshotOldestVersion || version > kSnapshotVersion)
    throw std::invalid_argument("writeSnapshot: no layout for version " + std::to_string(version));
  writeFileAtomically(path, [&data, version](const std::string& tmp) {
    BinaryWriter out(tmp);
    out.header(kSnapshotMagic, version);
    out.setChecksums(version >= 3);
    writeSnapshotArrays(out, data);
    out.close();
  });
}

SnapshotData readSnapshot(const std::string& path) {
  BinaryReader in(path);
  in.setChecksums(in.header(kSnapshotMagic, kSnapshotVersion, kSnapshotOldestVersion) >= 3);
  SnapshotData data;
  readSnapshotArrays(in, data);
  in.expectEnd();
  return data;
}

}  // namespace vrsph
