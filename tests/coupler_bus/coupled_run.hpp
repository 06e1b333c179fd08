#pragma once
// A coupled-mode run of the real coupler_node with the analytic stand-in nodes
// (standin_node.cpp) as processes over loopback DDS, in a fresh run folder of its own
// (removed when the test passed). Used by test_coupled_mode.cpp and test_coupled_restart.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include "tests/integration/process.hpp"

namespace aero::test {

inline const char* const kCoarseCase = AERO_SOURCE_DIR "/configs/delta_wing_coarse.toml";

class CoupledRun {
 public:
  /// `sets`: --set overrides (coupler.mode=coupled is added); `tag` tells two runs of one test apart.
  CoupledRun(int domain, std::vector<std::string> sets, const std::string& tag = "") : domain_(domain) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    run_id_ = std::string("cb-") + info->name() + tag + "-" + std::to_string(::getpid());
    dir_ = std::filesystem::temp_directory_path() / ("aero_" + run_id_);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    sets.insert(sets.begin(), "coupler.mode=coupled");
    // The case file's node timeout (30 s), unless the test sets one: a slower build gets it
    // kSlowdown times (under the sanitizers the coupler's dense mapping of this case alone took 31 s).
    if (kSlowdown != 1.0) sets.insert(sets.begin() + 1, "coupler.node_timeout_s=30");
    for (const auto& s : sets) add_set(s);
  }
  ~CoupledRun() {
    procs_.clear();
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir_);
  }
  CoupledRun(const CoupledRun&) = delete;
  CoupledRun& operator=(const CoupledRun&) = delete;

  /// A --set override for all three processes; a node timeout is multiplied by kSlowdown.
  void add_set(const std::string& s) {
    common_.push_back("--set");
    const std::string timeout = "coupler.node_timeout_s=";
    if (kSlowdown != 1.0 && s.starts_with(timeout))
      common_.push_back(timeout + std::to_string(std::stod(s.substr(timeout.size())) * kSlowdown));
    else
      common_.push_back(s);
  }
  /// Another DDS domain (and run id) for a later start in the same folder, e.g. a restart.
  void next_launch(int domain, const std::string& log_suffix) {
    procs_.clear();
    domain_ = domain;
    log_suffix_ = log_suffix;
    run_id_ += log_suffix;
  }
  Process& start(const std::string& name, const std::string& exe, std::vector<std::string> extra) {
    std::vector<std::string> a = {"--config", kCoarseCase, "--domain", std::to_string(domain_), "--run-id", run_id_,
                                  "--run-dir", dir_.string()};
    a.insert(a.end(), common_.begin(), common_.end());
    a.insert(a.end(), extra.begin(), extra.end());
    procs_[name] = std::make_unique<Process>(exe, a, (dir_ / (name + log_suffix_ + ".log")).string());
    return *procs_[name];
  }
  void start_all(bool coincident, std::vector<std::string> structure_extra = {}) {
    start("coupler_node", AERO_COUPLER_NODE, {});
    structure_extra.insert(structure_extra.begin(), {"--role", "structure"});
    start("structure", AERO_STANDIN, structure_extra);
    std::vector<std::string> f = {"--role", "fluid"};
    if (coincident) f.push_back("--coincident");
    start("fluid", AERO_STANDIN, f);
  }
  Process& operator[](const std::string& n) { return *procs_.at(n); }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  int domain_;
  std::string run_id_, log_suffix_;
  std::filesystem::path dir_;
  std::vector<std::string> common_;
  std::map<std::string, std::unique_ptr<Process>> procs_;
};

}  // namespace aero::test
