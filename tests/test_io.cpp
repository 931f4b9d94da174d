// Output and restart files: exact round trips, clear errors on bad files, no half-written files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/Checkpoint.h"
#include "io/AtomicFile.h"
#include "io/BinaryStream.h"
#include "io/Checksum.h"
#include "io/PvdCollection.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

namespace vrsph {
namespace {

namespace fs = std::filesystem;

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("vrsph_test_io_") + info->name() + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // Names in the folder, to catch leftover temporaries.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

SnapshotData randomSnapshot(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<real> u(-10, 10);
  SnapshotData s;
  s.subdomain = 3;
  s.time = 1.2345678901234567;
  s.step = 9876543210LL;
  for (std::size_t i = 0; i < n; ++i) {
    s.pos.push_back(make3(u(rng), u(rng), u(rng)));
    s.vel.push_back(make3(u(rng), u(rng), u(rng)));
    s.rho.push_back(1000 + u(rng));
    s.press.push_back(u(rng) * 1e4);
    s.mk.push_back(static_cast<std::int32_t>(rng() % 20) - 5);
    s.id.push_back(static_cast<ParticleId>(rng()) << 20 | 7);
    s.type.push_back(static_cast<std::uint8_t>(rng() % 2));
  }
  return s;
}

// Bitwise, so -0.0 vs 0.0 or a NaN payload would not slip through an == comparison.
template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectThrowContaining(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << "[" << p << "] " << e.what();
  }
}

void expectSameSnapshot(const SnapshotData& a, const SnapshotData& b) {
  EXPECT_EQ(a.subdomain, b.subdomain);
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof(double)), 0);
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(sameBytes(a.pos, b.pos));
  EXPECT_TRUE(sameBytes(a.vel, b.vel));
  EXPECT_TRUE(sameBytes(a.rho, b.rho));
  EXPECT_TRUE(sameBytes(a.press, b.press));
  EXPECT_TRUE(sameBytes(a.mk, b.mk));
  EXPECT_TRUE(sameBytes(a.id, b.id));
  EXPECT_TRUE(sameBytes(a.type, b.type));
}

TEST_F(IoTest, SnapshotRoundTripIsBitExact) {
  const SnapshotData s = randomSnapshot(1000, 42);
  const std::string path = file("part_0000.vrs");
  writeSnapshot(path, s);
  EXPECT_EQ(listing(), std::vector<std::string>{"part_0000.vrs"});

  const SnapshotData r = readSnapshot(path);
  ASSERT_EQ(r.size(), 1000u);
  expectSameSnapshot(r, s);
}

TEST_F(IoTest, EmptySnapshotRoundTrips) {
  SnapshotData s;
  s.time = 0.5;
  writeSnapshot(file("empty.vrs"), s);
  const SnapshotData r = readSnapshot(file("empty.vrs"));
  EXPECT_EQ(r.size(), 0u);
  EXPECT_EQ(r.time, 0.5);
}

TEST_F(IoTest, SnapshotArraysEmbedInAnotherFile) {
  const SnapshotData s = randomSnapshot(50, 7);
  const std::string path = file("embed.bin");
  {
    BinaryWriter w(path);
    w.header("TESTCHKP", 2);
    w.string("before");
    writeSnapshotArrays(w, s);
    w.pod(std::int32_t{-17});
    w.endSection();
    w.close();
  }
  BinaryReader r(path);
  r.header("TESTCHKP", 2);
  EXPECT_EQ(r.string("label"), "before");
  SnapshotData back;
  readSnapshotArrays(r, back);
  EXPECT_EQ(r.pod<std::int32_t>("trailer"), -17);
  r.endSection("trailer");
  r.expectEnd();
  EXPECT_TRUE(sameBytes(back.pos, s.pos));
  EXPECT_TRUE(sameBytes(back.id, s.id));
}

TEST_F(IoTest, MismatchedArrayLengthsAreRefused) {
  SnapshotData s = randomSnapshot(10, 1);
  s.press.pop_back();
  EXPECT_THROW(writeSnapshot(file("bad.vrs"), s), std::invalid_argument);
  EXPECT_TRUE(listing().empty());
}

TEST_F(IoTest, TruncatedSnapshotSaysTruncated) {
  const std::string path = file("cut.vrs");
  writeSnapshot(path, randomSnapshot(1000, 3));
  const auto full = fs::file_size(path);
  // Cut inside the arrays and inside the header-like scalars.
  for (const std::uintmax_t keep : {full - 1, full / 2, std::uintmax_t{20}, std::uintmax_t{4}}) {
    fs::resize_file(path, keep);
    expectThrowContaining([&] { readSnapshot(path); }, {path, "truncated", "byte " + std::to_string(keep)});
  }
}

TEST_F(IoTest, TrailingBytesAreAnError) {
  const std::string path = file("long.vrs");
  writeSnapshot(path, randomSnapshot(10, 4));
  std::ofstream(path, std::ios::binary | std::ios::app) << "x";
  expectThrowContaining([&] { readSnapshot(path); }, {path, "unexpected bytes"});
}

// A checkpoint restarts only in the precision of the build that wrote it: another one's is refused
// with the file, both precisions and what to do.
TEST_F(IoTest, CheckpointOfAnotherPrecisionIsRefused) {
  const std::string path = file("checkpoint.vrc");
  CheckpointData c;
  c.driver.time = 0.25;
  writeCheckpoint(path, c);
  EXPECT_EQ(readCheckpoint(path).precision, kPrecisionName);
  EXPECT_EQ(readCheckpoint(path).driver.time, 0.25);
  c.precision = std::string(kPrecisionName) == "double" ? "mixed" : "double";
  writeCheckpoint(path, c);
  expectThrowContaining([&] { readCheckpoint(path); }, {path, c.precision + "-precision build",
                                                        kPrecisionName, "-DVRSPH_PRECISION=" + c.precision});
}

// CRC-32's check value, continuation over pieces, and the built-in table (a build without zlib)
// agreeing with what this build uses, so that files move between the two.
TEST(Checksum, Crc32IsTheStandardOneInPiecesAndWithoutZlib) {
  EXPECT_EQ(crc32(0, "123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32Table(0, "123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32(0x1234u, nullptr, 0), 0x1234u);  // an empty vector's data() continues the sum
  EXPECT_EQ(crc32Table(0x1234u, nullptr, 0), 0x1234u);
  std::mt19937 rng(5);
  std::string bytes(100003, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  const std::uint32_t whole = crc32(0, bytes.data(), bytes.size());
  EXPECT_EQ(crc32Table(0, bytes.data(), bytes.size()), whole);
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{4096}, bytes.size()}) {
    EXPECT_EQ(crc32(crc32(0, bytes.data(), cut), bytes.data() + cut, bytes.size() - cut), whole) << cut;
    EXPECT_EQ(crc32Table(crc32Table(0, bytes.data(), cut), bytes.data() + cut, bytes.size() - cut), whole)
        << cut;
  }
}

// Checksums (docs/design.md, "Output files and faults"). The byte offset of the first occurrence
// of a value's bytes in a file, to corrupt that value.
template <class T>
std::size_t offsetOf(const std::string& path, const T& value) {
  const std::string text = slurp(path);
  const std::size_t at = text.find(std::string(reinterpret_cast<const char*>(&value), sizeof(T)));
  EXPECT_NE(at, std::string::npos);
  return at;
}

void overwrite(const std::string& path, std::size_t at, const std::string& bytes) {
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekp(static_cast<std::streamoff>(at));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(f.good());
}

// Writes path's bytes back after the test corrupted them.
class Restore {
 public:
  explicit Restore(std::string path) : path_(std::move(path)), bytes_(slurp(path_)) {}
  ~Restore() { std::ofstream(path_, std::ios::binary | std::ios::trunc) << bytes_; }

 private:
  std::string path_, bytes_;
};

const char* kCorrupt = "checksum mismatch (file corrupt)";

TEST_F(IoTest, CorruptSnapshotIsRefusedNamingTheArrayOrSection) {
  const SnapshotData s = randomSnapshot(1000, 11);
  const std::string path = file("parts_sd3_00007.vrs");
  writeSnapshot(path, s);
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, s.pos[500]) + 3, "XXXXXXX");  // 7 bytes inside the positions
    expectThrowContaining([&] { readSnapshot(path); }, {path, "subdomain 3 pos", kCorrupt});
  }
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, s.time), "\x01");  // the time, a scalar of the header section
    expectThrowContaining([&] { readSnapshot(path); }, {path, "snapshot header", kCorrupt});
  }
  {
    // A corrupt particle count is refused as corrupt, not as arrays of the wrong length.
    Restore keep(path);
    overwrite(path, offsetOf(path, std::uint64_t{1000}), "\x02");
    expectThrowContaining([&] { readSnapshot(path); }, {path, "snapshot header", kCorrupt});
  }
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, s.id[999]), "\xff");  // the last array but one
    expectThrowContaining([&] { readSnapshot(path); }, {path, "subdomain 3 id", kCorrupt});
  }
  expectSameSnapshot(readSnapshot(path), s);  // untouched again: loads bit for bit
}

CheckpointData sampleCheckpoint() {
  CheckpointData c;
  c.caseHash = 0x0123456789abcdefull;
  c.driver.time = 0.3141592653589793;
  c.driver.globalSteps = 4321;
  c.driver.localSteps = {4321, 8642};
  c.driver.dtMinSeen = 1e-5;
  c.driver.dtMaxSeen = 2e-5;
  c.driver.dtSum = 0.31;
  c.driver.primed = true;
  c.driver.levelMin = {0, 0};
  c.driver.levelMax = {1, 0};
  c.driver.levelSum = {4000, 0};
  c.driver.repeats = 3;
  c.nextFrame = 17;
  c.excludedTotal = 5;
  c.fluidMassStart = 784.25;
  for (int k = 0; k < 2; ++k) {
    ExcludedParticle e;
    e.id = 900 + k;
    e.reason = k ? "rhopmax" : "position";
    e.pos = make3(1, 2, 3 + k);
    c.excludedFirst.push_back(e);
  }
  for (int k = 0; k < 2; ++k) {
    SubdomainState st;
    st.particles = randomSnapshot(300 + 100 * k, 20 + k);
    st.particles.subdomain = k;
    st.velM1 = st.particles.vel;
    st.rhoM1 = st.particles.rho;
    st.stepCount = 55555 + k;
    st.criteria.aceMax = 12.5;
    st.zone.assign(st.particles.size(), 2);
    st.nextId = 123456789;
    st.time = c.driver.time;
    st.created = 7;
    c.subdomains.push_back(std::move(st));
  }
  c.coupler = {0.25, 1.5, -3};
  return c;
}

void expectSameCheckpoint(const CheckpointData& a, const CheckpointData& b) {
  EXPECT_EQ(a.caseHash, b.caseHash);
  EXPECT_EQ(a.precision, b.precision);
  EXPECT_EQ(std::memcmp(&a.driver.time, &b.driver.time, sizeof(double)), 0);
  EXPECT_EQ(a.driver.globalSteps, b.driver.globalSteps);
  EXPECT_EQ(a.driver.localSteps, b.driver.localSteps);
  EXPECT_EQ(a.driver.levelMax, b.driver.levelMax);
  EXPECT_EQ(a.driver.levelSum, b.driver.levelSum);
  EXPECT_EQ(a.driver.repeats, b.driver.repeats);
  EXPECT_EQ(a.nextFrame, b.nextFrame);
  EXPECT_EQ(a.excludedTotal, b.excludedTotal);
  ASSERT_EQ(a.excludedFirst.size(), b.excludedFirst.size());
  for (std::size_t i = 0; i < a.excludedFirst.size(); ++i) {
    EXPECT_EQ(a.excludedFirst[i].id, b.excludedFirst[i].id);
    EXPECT_EQ(a.excludedFirst[i].reason, b.excludedFirst[i].reason);
  }
  ASSERT_EQ(a.subdomains.size(), b.subdomains.size());
  for (std::size_t k = 0; k < a.subdomains.size(); ++k) {
    expectSameSnapshot(a.subdomains[k].particles, b.subdomains[k].particles);
    EXPECT_TRUE(sameBytes(a.subdomains[k].velM1, b.subdomains[k].velM1));
    EXPECT_TRUE(sameBytes(a.subdomains[k].rhoM1, b.subdomains[k].rhoM1));
    EXPECT_EQ(a.subdomains[k].stepCount, b.subdomains[k].stepCount);
    EXPECT_TRUE(sameBytes(a.subdomains[k].zone, b.subdomains[k].zone));
    EXPECT_EQ(a.subdomains[k].nextId, b.subdomains[k].nextId);
  }
  EXPECT_TRUE(sameBytes(a.coupler, b.coupler));
  EXPECT_EQ(a.fluidMassStart, b.fluidMassStart);
}

// A checkpoint with 7 bytes overwritten inside a position array used to restart silently.
TEST_F(IoTest, CorruptCheckpointIsRefusedNamingTheSection) {
  const CheckpointData c = sampleCheckpoint();
  const std::string path = file("checkpoint.vrc");
  writeCheckpoint(path, c);
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, c.subdomains[1].particles.pos[200]) + 1, "7 bytes");
    expectThrowContaining([&] { readCheckpoint(path); }, {path, "subdomain 1 pos", kCorrupt});
  }
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, c.driver.time) + 7, "\x40");
    expectThrowContaining([&] { readCheckpoint(path); }, {path, "driver state", kCorrupt});
  }
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, c.caseHash), std::string(1, '\0'));
    expectThrowContaining([&] { readCheckpoint(path); }, {path, "header", kCorrupt});
  }
  {
    // Checked before it is believed: a corrupt precision is not "written by another build".
    Restore keep(path);
    overwrite(path, slurp(path).find(kPrecisionName), "x");
    expectThrowContaining([&] { readCheckpoint(path); }, {path, "precision", kCorrupt});
  }
  {
    Restore keep(path);
    overwrite(path, offsetOf(path, c.subdomains[0].stepCount), "\x09");
    expectThrowContaining([&] { readCheckpoint(path); }, {path, "subdomain 0 state", kCorrupt});
  }
  expectSameCheckpoint(readCheckpoint(path), c);
}

// Every byte of a checkpoint is covered: one flipped bit anywhere is refused with an error (a
// checksum, a magic or version, or a length that runs past the end), never loaded or crashed on.
TEST_F(IoTest, EveryFlippedBitOfACheckpointIsRefused) {
  CheckpointData c = sampleCheckpoint();
  for (SubdomainState& st : c.subdomains) {
    st.particles = randomSnapshot(6, 30);
    st.velM1 = st.particles.vel;
    st.rhoM1 = st.particles.rho;
    st.zone.assign(6, 1);
  }
  const std::string path = file("checkpoint.vrc");
  writeCheckpoint(path, c);
  const std::string good = slurp(path);
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);  // in place: no truncation
  const auto put = [&f](std::size_t at, char byte) {
    f.seekp(static_cast<std::streamoff>(at));
    f.put(byte);
    f.flush();
  };
  for (std::size_t at = 0; at < good.size(); ++at) {
    put(at, static_cast<char>(good[at] ^ (1 << (at % 8))));
    EXPECT_THROW(readCheckpoint(path), std::runtime_error) << "bit " << at % 8 << " of byte " << at;
    put(at, good[at]);
  }
  EXPECT_EQ(slurp(path), good);
}

// The previous formats, which had no checksums, still load (checkpoints written before this
// version restart; snapshots of earlier runs convert).
TEST_F(IoTest, FilesFromBeforeChecksumsStillLoad) {
  const CheckpointData c = sampleCheckpoint();
  writeCheckpoint(file("v7.vrc"), c, 7);
  writeCheckpoint(file("v8.vrc"), c, 8);
  writeCheckpoint(file("v9.vrc"), c);
  CheckpointData withoutMass = c;  // versions 7 and 8 did not keep the start's fluid mass
  withoutMass.fluidMassStart = 0;
  expectSameCheckpoint(readCheckpoint(file("v7.vrc")), withoutMass);
  expectSameCheckpoint(readCheckpoint(file("v8.vrc")), withoutMass);
  expectSameCheckpoint(readCheckpoint(file("v9.vrc")), c);
  EXPECT_EQ(fs::file_size(file("v9.vrc")) - fs::file_size(file("v8.vrc")),
            sizeof(double) + 4 /* its checksum */);
  // Version 8 is version 7's layout plus one 4-byte checksum per section, vector and string.
  EXPECT_EQ(fs::file_size(file("v8.vrc")) - fs::file_size(file("v7.vrc")),
            4u * (3 /* sections: header, driver, excluded */ + 1 /* precision */ + 2 /* excluded reasons */ +
                  4 /* driver vectors */ + 2 * (2 + 7 + 3) /* per subdomain: sections, arrays, vectors */ +
                  1 /* coupler */));
  const SnapshotData s = randomSnapshot(100, 12);
  writeSnapshot(file("v2.vrs"), s, 2);
  expectSameSnapshot(readSnapshot(file("v2.vrs")), s);
  writeSnapshot(file("v3.vrs"), s);
  EXPECT_EQ(fs::file_size(file("v3.vrs")) - fs::file_size(file("v2.vrs")), 4u * (1 + 7));
}

TEST_F(IoTest, WrongMagicNamesFileAndBothMagics) {
  const std::string path = file("other.bin");
  {
    BinaryWriter w(path);
    w.header("NOTASNAP", 1);
    w.endSection();
    w.close();
  }
  expectThrowContaining([&] { readSnapshot(path); }, {path, "VRSPHSNP", "NOTASNAP"});
}

TEST_F(IoTest, WrongVersionNamesBothVersions) {
  const std::string path = file("future.vrs");
  {
    BinaryWriter w(path);
    w.header("VRSPHSNP", 99);
    w.endSection();
    w.close();
  }
  expectThrowContaining([&] { readSnapshot(path); }, {path, "version 99", "expected version 2 to 3"});
}

TEST_F(IoTest, MissingFileNamesPath) {
  expectThrowContaining([&] { readSnapshot(file("nope.vrs")); }, {"nope.vrs", "cannot open"});
}

TEST_F(IoTest, AtomicWriteReplacesTargetAndLeavesNoTemp) {
  const std::string path = file("a.txt");
  writeTextAtomically(path, "first");
  writeTextAtomically(path, "second");
  EXPECT_EQ(slurp(path), "second");
  EXPECT_EQ(listing(), std::vector<std::string>{"a.txt"});
}

TEST_F(IoTest, AtomicWriteFailureKeepsTargetAndRemovesTemp) {
  const std::string path = file("keep.txt");
  writeTextAtomically(path, "original");
  std::string seenTmp;
  EXPECT_THROW(writeFileAtomically(path,
                                   [&](const std::string& tmp) {
                                     seenTmp = tmp;
                                     std::ofstream(tmp) << "half a fi";
                                     throw std::runtime_error("writer died");
                                   }),
               std::runtime_error);
  EXPECT_EQ(fs::path(seenTmp).parent_path(), dir_) << "temp must be in the target's folder";
  EXPECT_NE(seenTmp, path);
  EXPECT_EQ(slurp(path), "original");
  EXPECT_EQ(listing(), std::vector<std::string>{"keep.txt"});
}

TEST_F(IoTest, AtomicWriteIntoMissingFolderNamesPath) {
  expectThrowContaining([&] { writeTextAtomically(file("no/such/dir/x.txt"), "x"); },
                        {"x.txt", "cannot open"});
}

// What a process killed mid-write leaves (io/AtomicFile.h): its temporaries go at the next run's
// start, a live process's and other files stay.
TEST_F(IoTest, StaleTempsOfDeadProcessesAreRemoved) {
  const std::string live = atomicTempPath("b.vrs");  // this process's pid
  for (const std::string& name : {std::string("a.vrs.tmp.999999999"), live, std::string("c.vrs"),
                                  std::string("d.tmp.12x"), std::string("checkpoint.vrc.tmp.999999998")})
    writeTextAtomically(file(name), "x");
  EXPECT_EQ(removeStaleTemps(dir_.string()), 2u);  // pids above Linux's pid_max (2^22)
  EXPECT_EQ(listing(), (std::vector<std::string>{live, "c.vrs", "d.tmp.12x"}));
  EXPECT_EQ(removeStaleTemps(file("no_such_folder")), 0u);
}

TEST_F(IoTest, PvdRoundTripAndTruncate) {
  PvdCollection pvd;
  for (int k = 0; k < 5; ++k) {
    for (int part = 0; part < 2; ++part) {
      pvd.add(0.1 * k, part, "sub" + std::to_string(part) + "/Part_" + std::to_string(k) + ".vtp");
    }
  }
  const std::string path = file("run.pvd");
  pvd.write(path);
  EXPECT_EQ(listing(), std::vector<std::string>{"run.pvd"});
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("timestep=\"0.1\""), std::string::npos) << text;

  PvdCollection back = PvdCollection::read(path);
  ASSERT_EQ(back.entries().size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(back.entries()[i].time, pvd.entries()[i].time);  // exact: shortest round-trip text
    EXPECT_EQ(back.entries()[i].part, pvd.entries()[i].part);
    EXPECT_EQ(back.entries()[i].file, pvd.entries()[i].file);
  }

  back.truncateAfter(0.2);
  ASSERT_EQ(back.entries().size(), 6u);  // times 0, 0.1, 0.2 for two parts
  for (const auto& e : back.entries()) EXPECT_LE(e.time, 0.2);
  back.add(0.25, 0, "sub0/Part_restart.vtp");
  back.write(path);
  EXPECT_EQ(PvdCollection::read(path).entries().size(), 7u);
}

TEST_F(IoTest, PvdReadRejectsNonCollection) {
  const std::string path = file("bad.pvd");
  writeTextAtomically(path, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"/>\n");
  expectThrowContaining([&] { PvdCollection::read(path); }, {path, "Collection"});
  writeTextAtomically(path,
                      "<VTKFile type=\"Collection\"><Collection>\n<DataSet file=\"a.vtp\"/>"
                      "</Collection></VTKFile>");
  expectThrowContaining([&] { PvdCollection::read(path); }, {path + ":2", "timestep"});
  writeTextAtomically(path, "<VTKFile");
  expectThrowContaining([&] { PvdCollection::read(path); }, {path});
}

TEST_F(IoTest, VtkParticlesFile) {
  const SnapshotData s = randomSnapshot(200, 5);
  const std::string path = file("Part_0001.vtp");
  if (!vtkAvailable()) {
    expectThrowContaining([&] { writeVtkParticles(path, s); }, {"built without VTK"});
    EXPECT_TRUE(listing().empty());
    GTEST_SKIP() << "VTK is not built into VRSPH (VRSPH_WITH_VTK=OFF or VTK not found)";
  }
  writeVtkParticles(path, s);
  EXPECT_EQ(listing(), std::vector<std::string>{"Part_0001.vtp"});
  // The test links only vrsph_lib, not VTK, so check the XML head rather than reading it back.
  const std::string text = slurp(path);
  ASSERT_FALSE(text.empty());
  EXPECT_TRUE(text.rfind("<?xml", 0) == 0 || text.rfind("<VTKFile", 0) == 0);
  for (const char* needle :
       {"type=\"PolyData\"", "NumberOfPoints=\"200\"", "NumberOfVerts=\"200\"", "Name=\"Vel\"",
        "Name=\"Rhop\"", "Name=\"Press\"", "Name=\"Type\"", "Name=\"Mk\"", "Name=\"Idp\"",
        "Name=\"Subdomain\"", "Name=\"TimeValue\"", "vtkZLibDataCompressor", "format=\"appended\""}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle;
  }
}

}  // namespace
}  // namespace vrsph
