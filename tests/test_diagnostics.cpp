// diagnostics.csv (app/Diagnostics): a row per output time and subdomain with the fluid's count,
// energy, speed, density range and extent; a subdomain without fluid gets empty fields there, not
// the infinities of an empty minimum (no inf or nan in any output file).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/Diagnostics.h"

using namespace vrsph;

TEST(Diagnostics, RowsOfAFluidAndOfAnEmptySubdomain) {
  const auto path =
      std::filesystem::temp_directory_path() / ("vrsph_diag_" + std::to_string(::getpid()) + ".csv");
  Diagnostics d(path.string());
  SnapshotData s;
  s.time = 0.5;
  s.step = 12;
  s.pos = {Real3{0, 0, 0}, Real3{1, 0, 2}, Real3{-1, 0, 1}};
  s.vel = {Real3{0, 0, 0}, Real3{3, 0, 4}, Real3{0, 0, 1}};
  s.rho = {1000, 1010, 990};
  s.press = {0, 0, 0};
  s.type = {0, 1, 1};  // a wall particle and two fluid ones
  d.add(s, 2.0);
  SnapshotData empty;
  empty.subdomain = 1;
  empty.time = 0.5;
  empty.step = 12;
  d.add(empty, 0.5);
  std::ifstream in(path);
  std::string header, fluid, none;
  std::getline(in, header), std::getline(in, fluid), std::getline(in, none);
  EXPECT_EQ(header, "time,step,subdomain,fluid,ekin,vmax,rhop_min,rhop_max,xmin,xmax,ymin,ymax,zmin,zmax");
  // ekin = 1/2 m (25 + 1) = 26, vmax = 5; density and box over the two fluid particles only.
  EXPECT_EQ(fluid, "0.5,12,0,2,26,5,990,1010,-1,1,0,0,1,2");
  EXPECT_EQ(none, "0.5,12,1,0,0,0,,,,,,,,");
  std::filesystem::remove(path);
}
