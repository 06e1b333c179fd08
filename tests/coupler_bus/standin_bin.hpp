#pragma once
// A bin folder for scripts/run.sh (AEROELASTIC_BIN) whose fluid_node / structure_node are the
// analytic stand-ins of standin_node.cpp (extra arguments from the environment variables
// AERO_STANDIN_FLUID_ARGS / AERO_STANDIN_STRUCTURE_ARGS) beside the real coupler_node, postprocess
// and run_summary. The including test defines AERO_COUPLER_NODE, AERO_POSTPROCESS,
// AERO_RUN_SUMMARY and AERO_STANDIN (their paths).
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace aero::test {

class StandInBin {
 public:
  StandInBin()
      : dir_(std::filesystem::temp_directory_path() / ("aero_standin_bin_" + std::to_string(::getpid()))) {
    namespace fs = std::filesystem;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::create_symlink(AERO_COUPLER_NODE, dir_ / "coupler_node");
    fs::create_symlink(AERO_POSTPROCESS, dir_ / "postprocess");
    fs::create_symlink(AERO_RUN_SUMMARY, dir_ / "run_summary");
    wrapper("fluid_node", "--role fluid $AERO_STANDIN_FLUID_ARGS");
    wrapper("structure_node", "--role structure --memory 0.5 $AERO_STANDIN_STRUCTURE_ARGS");
  }
  ~StandInBin() { std::filesystem::remove_all(dir_); }
  StandInBin(const StandInBin&) = delete;
  StandInBin& operator=(const StandInBin&) = delete;
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  void wrapper(const std::string& name, const std::string& args) {
    namespace fs = std::filesystem;
    const fs::path p = dir_ / name;
    std::ofstream f(p);
    f << "#!/bin/sh\nexec " << AERO_STANDIN << " " << args << " \"$@\"\n";
    f.close();
    fs::permissions(p, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  }
  std::filesystem::path dir_;
};

}  // namespace aero::test
