#pragma once
// A child process for the integration tests: started with posix_spawn, stdout and stderr to a
// log file, waited for with a timeout, and killed (SIGKILL) and reaped when the handle goes, so
// that no test leaves a process behind.
#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <signal.h>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

// How many times slower the build under test runs than the default build: 10 in the sanitizer
// build (AEROELASTIC_SANITIZE, tests/CMakeLists.txt), 1 otherwise.
#ifndef AERO_TEST_SLOWDOWN
#define AERO_TEST_SLOWDOWN 1
#endif

namespace aero::test {

/// Deadlines (how long a test waits for a process, a node's timeout for its peers) are multiplied
/// by this; a duration that a test asserts (a detection within the lease) never is.
inline constexpr double kSlowdown = AERO_TEST_SLOWDOWN;

class Process {
 public:
  Process(const std::string& exe, const std::vector<std::string>& args, std::string log_path)
      : log_(std::move(log_path)) {
    std::vector<std::string> argv_s{exe};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const int rc = posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + exe);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      wait(10.0);
    }
  }

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] bool running() const { return !exited_; }

  /// Waits at most `timeout_s` (times kSlowdown); the exit code (128 + signal when killed), or -1
  /// on timeout.
  int wait(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s * kSlowdown);
    while (!exited_) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return code_;
  }

  void kill(int sig) { ::kill(pid_, sig); }

  /// Everything the process wrote so far.
  [[nodiscard]] std::string log() const {
    std::ifstream f(log_);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int code_ = -1;
};

}  // namespace aero::test
