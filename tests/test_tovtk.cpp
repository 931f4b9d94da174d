// `vrsph tovtk`: a run's binary snapshots become .vtp files in a time-ordered parts.pvd.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/ToVtkCommand.h"
#include "io/PvdCollection.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

using namespace vrsph;

TEST(ToVtk, ConvertsSnapshotsIntoACollection) {
  if (!vtkAvailable()) GTEST_SKIP() << "VRSPH built without VTK: tovtk cannot write .vtp here";
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("vrsph_tovtk_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out / "particles");
  for (int k = 0; k < 3; ++k) {
    SnapshotData s;
    s.time = 0.1 * k;
    s.step = 10 * k;
    for (int i = 0; i < 5; ++i) {
      s.pos.push_back(make3(i, 0, k));
      s.vel.push_back(Real3{});
      s.rho.push_back(1000);
      s.press.push_back(0);
      s.mk.push_back(0);
      s.id.push_back(i);
      s.type.push_back(1);
    }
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

TEST(ToVtk, MissingFolderIsAnError) {
  EXPECT_EQ(tovtkCommand("/nonexistent/vrsph/out"), 4);
}
