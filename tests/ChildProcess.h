// Test helper: the vrsph program run as a child process, for what only a process shows (its exit
// code and stderr, a SIGKILL, a file size limit), with a time limit so that a hang fails the test.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace vrsph::test {

/// The vrsph program: the environment's VRSPH_BINARY where set (programs packed for another
/// machine), else the one built with the tests; empty if it is not there.
inline std::string vrsphBinary() {
  const char* env = std::getenv("VRSPH_BINARY");
  const std::string path = env != nullptr && *env != '\0' ? env : VRSPH_BINARY;
  return std::filesystem::exists(path) ? path : std::string();
}

class ChildProcess {
 public:
  /// Starts `program args...` with stdout to /dev/null and stderr to stderrPath; fileSizeLimit > 0
  /// sets RLIMIT_FSIZE with SIGXFSZ ignored, so that a write past it fails with EFBIG (as a write
  /// to a full disk fails with ENOSPC).
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::string& stderrPath, long fileSizeLimit = 0) {
    std::vector<std::string> all{program};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    rlimit lim{};
    getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = static_cast<rlim_t>(fileSizeLimit);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      const int null = open("/dev/null", O_WRONLY);
      const int err = open(stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (null < 0 || err < 0 || dup2(null, 1) < 0 || dup2(err, 2) < 0) _exit(126);
      if (fileSizeLimit > 0) {
        sigaction(SIGXFSZ, &ignore, nullptr);  // an ignored signal stays ignored across exec
        if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(126);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits at most `seconds`: the exit code (127: it could not start), 128 + N if signal N ended
  /// it, -1 if it was still running (it is then killed with SIGKILL).
  int wait(double seconds) {
    if (pid_ <= 0) return 127;  // fork failed
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > end) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        done_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    done_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
};

}  // namespace vrsph::test
