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

TEST_F(IoTest, SnapshotRoundTripIsBitExact) {
  const SnapshotData s = randomSnapshot(1000, 42);
  const std::string path = file("part_0000.vrs");
  writeSnapshot(path, s);
  EXPECT_EQ(listing(), std::vector<std::string>{"part_0000.vrs"});

  const SnapshotData r = readSnapshot(path);
  EXPECT_EQ(r.subdomain, s.subdomain);
  EXPECT_EQ(std::memcmp(&r.time, &s.time, sizeof(double)), 0);
  EXPECT_EQ(r.step, s.step);
  ASSERT_EQ(r.size(), 1000u);
  EXPECT_TRUE(sameBytes(r.pos, s.pos));
  EXPECT_TRUE(sameBytes(r.vel, s.vel));
  EXPECT_TRUE(sameBytes(r.rho, s.rho));
  EXPECT_TRUE(sameBytes(r.press, s.press));
  EXPECT_TRUE(sameBytes(r.mk, s.mk));
  EXPECT_TRUE(sameBytes(r.id, s.id));
  EXPECT_TRUE(sameBytes(r.type, s.type));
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
    w.close();
  }
  BinaryReader r(path);
  r.header("TESTCHKP", 2);
  EXPECT_EQ(r.string("label"), "before");
  SnapshotData back;
  readSnapshotArrays(r, back);
  EXPECT_EQ(r.pod<std::int32_t>("trailer"), -17);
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

TEST_F(IoTest, WrongMagicNamesFileAndBothMagics) {
  const std::string path = file("other.bin");
  {
    BinaryWriter w(path);
    w.header("NOTASNAP", 1);
    w.close();
  }
  expectThrowContaining([&] { readSnapshot(path); }, {path, "VRSPHSNP", "NOTASNAP"});
}

TEST_F(IoTest, WrongVersionNamesBothVersions) {
  const std::string path = file("future.vrs");
  {
    BinaryWriter w(path);
    w.header("VRSPHSNP", 99);
    w.close();
  }
  expectThrowContaining([&] { readSnapshot(path); }, {path, "version 99", "expected version 2"});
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
