// `vrsph tovtk`: a run's binary snapshots become .vtp files in a time-ordered parts.pvd.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/ToVtkCommand.h"
#include "io/PvdCollection.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

using namespace vrsph;
namespace fs = std::filesystem;

namespace {

/// An empty run folder with its particles/ subfolder, named after the test and this process.
fs::path freshRunFolder(const std::string& name) {
  const fs::path out = fs::temp_directory_path() / ("vrsph_tovtk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out / "particles");
  return out;
}

/// One fluid particle at rest at x.
void addParticle(SnapshotData& s, Real3 x, int id) {
  s.pos.push_back(x);
  s.vel.push_back(Real3{});
  s.rho.push_back(1000);
  s.press.push_back(0);
  s.mk.push_back(0);
  s.id.push_back(id);
  s.type.push_back(1);
}

}  // namespace

TEST(ToVtk, ConvertsSnapshotsIntoACollection) {
  if (!vtkAvailable()) GTEST_SKIP() << "VRSPH built without VTK: tovtk cannot write .vtp here";
  const fs::path out = freshRunFolder("collection");
  for (int k = 0; k < 3; ++k) {
    SnapshotData s;
    s.time = 0.1 * k;
    s.step = 10 * k;
    for (int i = 0; i < 5; ++i) addParticle(s, make3(i, 0, k), i);
    writeSnapshot((out / "particles" / ("parts_sd0_0000" + std::to_string(k) + ".vrs")).string(), s);
  }
  ASSERT_EQ(tovtkCommand(out.string()), 0);
  const PvdCollection pvd = PvdCollection::read((out / "parts.pvd").string());
  ASSERT_EQ(pvd.entries().size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(pvd.entries()[k].time, 0.1 * k);
    EXPECT_TRUE(fs::exists(out / pvd.entries()[k].file));
  }
  fs::remove_all(out);
}

// A snapshot whose bytes changed on disk is refused with one line naming it, not converted.
TEST(ToVtk, CorruptSnapshotIsRefused) {
  if (!vtkAvailable()) GTEST_SKIP() << "VRSPH built without VTK: tovtk cannot write .vtp here";
  const fs::path out = freshRunFolder("corrupt");
  SnapshotData s;
  for (int i = 0; i < 50; ++i) addParticle(s, make3(0.25 * i, 0, 1), i);
  const std::string path = (out / "particles" / "parts_sd0_00000.vrs").string();
  writeSnapshot(path, s);
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(100);  // inside the positions
    f.write("junk", 4);
  }
  testing::internal::CaptureStderr();
  EXPECT_EQ(tovtkCommand(out.string()), 4);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.rfind("error: " + path + ": subdomain 0 pos", 0), 0u) << err;
  EXPECT_NE(err.find("checksum mismatch (file corrupt)"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out / "parts.pvd"));
  fs::remove_all(out);
}

TEST(ToVtk, MissingFolderIsAnError) {
  EXPECT_EQ(tovtkCommand("/nonexistent/vrsph/out"), 4);
}
