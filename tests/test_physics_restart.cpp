// A run stopped at T1 and restarted from its checkpoint to T2 ends bit for bit where a run
// straight to T2 ends (same particles in the same order, same time and step count).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "SimHarness.h"
#include "app/Checkpoint.h"
#include "app/RunCommand.h"

using namespace vrsph;

namespace {

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

RunOptions options(const std::string& out, double tmax) {
  RunOptions o;
  o.caseFile = test::sourcePath("examples/dambreak2d/dambreak2d.xml");
  o.outDir = out;
  o.timeMax = tmax;
  o.quiet = true;
  o.gpu = test::testOnGpu();
  return o;
}

}  // namespace

TEST(Restart, BitIdenticalToUninterruptedRun) {
  const auto tmp = std::filesystem::temp_directory_path() / ("vrsph_restart_" + std::to_string(::getpid()));
  std::filesystem::remove_all(tmp);
  const std::string straight = (tmp / "straight").string(), split = (tmp / "split").string();
  const double t1 = 0.04, t2 = 0.08;

  ASSERT_EQ(runCommand(options(straight, t2)), 0);
  ASSERT_EQ(runCommand(options(split, t1)), 0);
  const CheckpointData mid = readCheckpoint(split + "/checkpoint.vrc");
  RunOptions again = options(split, t2);
  again.restartDir = split;
  ASSERT_EQ(runCommand(again), 0);

  const CheckpointData a = readCheckpoint(straight + "/checkpoint.vrc");
  const CheckpointData b = readCheckpoint(split + "/checkpoint.vrc");
  EXPECT_GT(mid.driver.globalSteps, 0);
  EXPECT_LT(mid.driver.globalSteps, a.driver.globalSteps);  // the split really stopped half way
  EXPECT_EQ(a.driver.globalSteps, b.driver.globalSteps);
  EXPECT_EQ(std::memcmp(&a.driver.time, &b.driver.time, sizeof(double)), 0);
  ASSERT_EQ(a.subdomains.size(), b.subdomains.size());
  const SnapshotData& pa = a.subdomains[0].particles;
  const SnapshotData& pb = b.subdomains[0].particles;
  EXPECT_TRUE(sameBytes(pa.pos, pb.pos));
  EXPECT_TRUE(sameBytes(pa.vel, pb.vel));
  EXPECT_TRUE(sameBytes(pa.rho, pb.rho));
  EXPECT_TRUE(sameBytes(pa.id, pb.id));
  // The restarted run continued the frame numbering and the ParaView collection.
  EXPECT_EQ(a.nextFrame, b.nextFrame);
  EXPECT_TRUE(std::filesystem::exists(split + "/run.json"));
  std::filesystem::remove_all(tmp);
}
