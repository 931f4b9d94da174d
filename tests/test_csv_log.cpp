// CsvLog: header on a fresh file, buffered appends, and resume after a restart keeping only the
// rows up to the checkpoint time.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include "io/CsvLog.h"

namespace vrsph {
namespace {

namespace fs = std::filesystem;

class CsvLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("vrsph_test_csv_") + info->name() + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // Only the log itself: no atomic-write temporaries left behind.
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }

  fs::path dir_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

TEST_F(CsvLogTest, FreshFileHasHeaderEvenWithoutRows) {
  const std::string p = file("forces.csv");
  spit(p, "old,header\n1,2\n");
  { CsvLog log(p, "time,fx"); }
  EXPECT_EQ(slurp(p), "time,fx\n");
}

TEST_F(CsvLogTest, AppendIsBufferedUntilFlush) {
  const std::string p = file("forces.csv");
  CsvLog log(p, "time,fx");
  log.flush();
  log.append("0,1\n");
  log.append("0.1,2\n0.2,3\n");
  EXPECT_EQ(slurp(p), "time,fx\n");
  log.flush();
  EXPECT_EQ(slurp(p), "time,fx\n0,1\n0.1,2\n0.2,3\n");
  log.append("0.3,4\n");
  log.flush();
  log.flush();
  EXPECT_EQ(slurp(p), "time,fx\n0,1\n0.1,2\n0.2,3\n0.3,4\n");
}

TEST_F(CsvLogTest, StagedRowsWaitForCommitAndDiscardDropsThem) {
  const std::string p = file("forces.csv");
  {
    CsvLog log(p, "time,fx");
    log.stage("0,1\n");
    log.commit();
    log.stage("0.1,2\n");
    log.flush();  // a flush does not write what a repeated global step may still drop
    EXPECT_EQ(slurp(p), "time,fx\n0,1\n");
    log.discard();
    log.stage("0.1,5\n");
    log.commit();
    log.stage("0.2,6\n");  // never committed: the destructor drops it
  }
  EXPECT_EQ(slurp(p), "time,fx\n0,1\n0.1,5\n");
}

TEST_F(CsvLogTest, DestructorFlushes) {
  const std::string p = file("forces.csv");
  {
    CsvLog log(p, "time,fx");
    log.append("0,1\n");
  }
  EXPECT_EQ(slurp(p), "time,fx\n0,1\n");
}

TEST_F(CsvLogTest, LargeBufferFlushesByItself) {
  const std::string p = file("forces.csv");
  CsvLog log(p, "time,fx");
  const std::string row = "0.123456789012345,1.23456789e+10\n";
  std::size_t n = 0;
  while (n * row.size() < (std::size_t(1) << 20) + row.size()) {
    log.append(row);
    ++n;
  }
  EXPECT_GT(slurp(p).size(), std::size_t(1) << 20);
}

TEST_F(CsvLogTest, ResumeKeepsRowsUpToTimeAndDropsCutLine) {
  const std::string p = file("probes.csv");
  spit(p, "time,v\n0,1\n0.05,2\n0.1,3\n0.15,4\n0.2,5\n0.25,6");  // crash cut the last line
  {
    CsvLog log(p, "time,v");
    log.resume(0.15);
    EXPECT_EQ(slurp(p), "time,v\n0,1\n0.05,2\n0.1,3\n0.15,4\n");
    log.append("0.2,50\n");
  }
  EXPECT_EQ(slurp(p), "time,v\n0,1\n0.05,2\n0.1,3\n0.15,4\n0.2,50\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(CsvLogTest, ResumeToleratesPrintedTimeRounding) {
  const std::string p = file("probes.csv");
  const double t = 0.1 + 0.2;  // 0.30000000000000004, printed by %.15g as 0.3
  spit(p, "time,v\n0.3,1\n0.300000001,2\n");
  CsvLog log(p, "time,v");
  log.resume(t);
  EXPECT_EQ(slurp(p), "time,v\n0.3,1\n");
}

TEST_F(CsvLogTest, ResumeCutLineThatWouldBeKept) {
  const std::string p = file("probes.csv");
  spit(p, "time,v\n0,1\n0.05,2");
  CsvLog log(p, "time,v");
  log.resume(1.0);
  EXPECT_EQ(slurp(p), "time,v\n0,1\n");
}

TEST_F(CsvLogTest, ResumeWithMissingFileStartsFresh) {
  const std::string p = file("probes.csv");
  {
    CsvLog log(p, "time,v");
    log.resume(0.5);
    EXPECT_EQ(slurp(p), "time,v\n");
    log.append("0.55,1\n");
  }
  EXPECT_EQ(slurp(p), "time,v\n0.55,1\n");
}

TEST_F(CsvLogTest, ResumeWithOtherHeaderStartsFresh) {
  const std::string p = file("probes.csv");
  spit(p, "time,u\n0,1\n");
  CsvLog log(p, "time,v");
  log.resume(0.5);
  EXPECT_EQ(slurp(p), "time,v\n");
}

TEST_F(CsvLogTest, UnwritablePathThrowsNamingIt) {
  const std::string p = file("no_such_dir/forces.csv");
  CsvLog log(p, "time,fx");
  log.append("0,1\n");
  try {
    log.flush();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_THROW(log.resume(0.0), std::runtime_error);
}

// A disk that fills, as a file size limit: with SIGXFSZ ignored, a write past RLIMIT_FSIZE fails
// with EFBIG as one past a full disk fails with ENOSPC, without privileges or a mount.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    ok_ = setrlimit(RLIMIT_FSIZE, &lim) == 0;
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, oldHandler_);
  }
  bool ok() const { return ok_; }

 private:
  rlimit old_{};
  void (*oldHandler_)(int) = nullptr;
  bool ok_ = false;
};

std::string rows(int from, int to) {
  std::string r;
  for (int i = from; i < to; ++i) r += std::to_string(i) + ",1.5\n";
  return r;
}

// A write that fails half way leaves the rows before it, whole, and the destructor adds no second
// message (the run reports the first error once).
TEST_F(CsvLogTest, FailedWriteKeepsWholeRowsAndReportsOnce) {
  if (!FileSizeLimit(1 << 20).ok()) GTEST_SKIP() << "setrlimit(RLIMIT_FSIZE) refused";
  const std::string p = file("forces.csv");
  testing::internal::CaptureStderr();
  {
    CsvLog log(p, "time,fx");
    const FileSizeLimit limit(4096);
    log.append(rows(0, 100));
    log.flush();
    ASSERT_EQ(slurp(p), "time,fx\n" + rows(0, 100));
    log.append(rows(100, 1000));  // about 7 kB more: the write stops at 4096 bytes
    try {
      log.flush();
      ADD_FAILURE() << "expected the write to fail";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p + ": write failed: File too large"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(slurp(p), "time,fx\n" + rows(0, 100));
    log.append(rows(1000, 1001));
    EXPECT_THROW(log.flush(), std::runtime_error);  // nothing after a failed write
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(slurp(p), "time,fx\n" + rows(0, 100));
  // While another error unwinds, a destructor's failing flush stays silent too.
  const std::string q = file("probes.csv");
  testing::internal::CaptureStderr();
  try {
    const FileSizeLimit limit(4096);
    CsvLog log(q, "time,p");
    log.append(rows(0, 1000));
    throw std::runtime_error("the frame writer failed first");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(slurp(q), "");
}

}  // namespace
}  // namespace vrsph
