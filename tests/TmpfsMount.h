// Test helper: a small tmpfs mounted on a folder (a disk that fills, a read-only folder even for
// root, who writes through permission bits). Needs root and a system that allows the mount (a
// container may not): ok() says whether it is mounted, for GTEST_SKIP otherwise.
#pragma once
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace vrsph::test {

class TmpfsMount {
 public:
  /// options: tmpfs's mount data, e.g. "size=4m"; readOnly mounts it read-only.
  TmpfsMount(std::string dir, const std::string& options, bool readOnly = false) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
    if (geteuid() != 0) {
      why_ = "not root";
      return;
    }
    ok_ = mount("tmpfs", dir_.c_str(), "tmpfs", readOnly ? MS_RDONLY : 0, options.c_str()) == 0;
    if (!ok_) why_ = std::strerror(errno);
  }
  ~TmpfsMount() {
    if (ok_) umount2(dir_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;

  bool ok() const { return ok_; }
  /// Why the mount failed, for the skip message.
  std::string why() const { return "cannot mount a tmpfs on " + dir_ + ": " + why_; }
  /// Resizes it (remount), e.g. to give a full disk room again.
  bool resize(const std::string& options) {
    return mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, options.c_str()) == 0;
  }

 private:
  std::string dir_;
  bool ok_ = false;
  std::string why_;
};

}  // namespace vrsph::test
