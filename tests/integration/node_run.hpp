#pragma once
// One run of the three real executables for the integration tests: its folder, DDS domain and
// run id (partition), and the node processes. Each test has its own domain id (150 + index),
// so ctest -j runs them side by side; indices 0..9 are the transport-check tests
// (test_three_nodes.cpp, test_run_isolation.cpp), 10..29 the coupled runs (test_coupled_run.cpp),
// 40..45 the secure runs (test_security.cpp).
#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "tests/integration/process.hpp"

namespace aero::test {

inline const char* const kCase = AERO_SOURCE_DIR "/configs/delta_wing_coarse.toml";

class NodeRun {
 public:
  /// `tag` distinguishes several runs inside one test (its run id and folder); a non-empty
  /// `run_id` is used instead of the test's (e.g. a second run that claims a first one's id).
  explicit NodeRun(int index, const std::string& tag = "", const std::string& run_id = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    run_id_ = run_id.empty() ? std::string("it-") + info->name() + tag + "-" + std::to_string(getpid()) : run_id;
    domain_ = 150 + index;
    dir_ = std::filesystem::temp_directory_path() /
           ("aero_it-" + std::string(info->name()) + tag + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~NodeRun() {
    nodes_.clear();  // kills and reaps what is still running
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir_);
  }
  NodeRun(const NodeRun&) = delete;
  NodeRun& operator=(const NodeRun&) = delete;

  /// Starts `node` with the common flags and `extra` (e.g. --set overrides).
  Process& start(const std::string& node, const std::vector<std::string>& extra) {
    const std::string exe = node == "fluid_node"       ? AERO_FLUID_NODE
                            : node == "structure_node" ? AERO_STRUCTURE_NODE
                                                       : AERO_COUPLER_NODE;
    std::vector<std::string> args = {"--config", kCase, "--domain", std::to_string(domain_), "--run-id", run_id_,
                                     "--run-dir", dir_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    nodes_[node] = std::make_unique<Process>(exe, args, (dir_ / (node + ".log")).string());
    return *nodes_[node];
  }

  Process& operator[](const std::string& node) { return *nodes_.at(node); }
  [[nodiscard]] int domain() const { return domain_; }
  [[nodiscard]] const std::string& run_id() const { return run_id_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

  /// Waits until `node`'s log contains `text`; false after `timeout_s` (times kSlowdown).
  bool wait_for_log(const std::string& node, const std::string& text, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s * kSlowdown);
    while (std::chrono::steady_clock::now() < deadline) {
      if ((*this)[node].log().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

 private:
  std::string run_id_;
  int domain_ = 0;
  std::filesystem::path dir_;
  std::map<std::string, std::unique_ptr<Process>> nodes_;
};

/// {"a=1", "b=2"} -> {"--set", "a=1", "--set", "b=2"}.
inline std::vector<std::string> sets(std::initializer_list<std::string> kv) {
  std::vector<std::string> out;
  for (const auto& s : kv) {
    out.push_back("--set");
    out.push_back(s);
  }
  return out;
}

inline const std::vector<std::string> kNodes = {"fluid_node", "structure_node", "coupler_node"};

}  // namespace aero::test
