#pragma once
// The one error type of the nodes: what failed, in which node, at which step and subiteration,
// and which kind of failure it is (the process exit code, docs/exit_codes.md). node_main prints
// it as the node's one final line,
//   <time> [fluid_node] ERROR step 12, subiteration 2: <what>
// and exits with exit_code(). Other exceptions are mapped to a kind by node_main.
#include <stdexcept>
#include <string>

namespace aero {

/// Process exit codes of every executable of the tool (docs/exit_codes.md). A process killed by
/// signal N exits 128 + N (SIGINT 130, SIGTERM 143, SIGKILL 137), as the shell reports it.
enum class ExitCode : int {
  completed = 0,
  internal = 1,   ///< an unexpected error (a defect of the tool: please report it)
  usage = 2,      ///< a bad command line or case file (key, value, range)
  input = 3,      ///< an input file is missing, damaged or does not fit the case (mesh, grid, checkpoint)
  numerical = 4,  ///< the solution failed (non-finite or non-positive state, Newton, folded grid, divergence)
  peer = 5,       ///< another node failed or vanished and the run was stopped because of it
  output = 6,     ///< an output could not be written (disk full, folder not writable)
  protocol = 7,   ///< the nodes disagree (another case, command out of order, timeout)
};

[[nodiscard]] constexpr int code(ExitCode c) { return static_cast<int>(c); }

class Failure : public std::runtime_error {
 public:
  /// `step` / `subiteration` < 0: not at a step (subiteration 0: none).
  Failure(ExitCode kind, std::string node, long step, int subiteration, const std::string& what)
      : std::runtime_error(what), kind_(kind), node_(std::move(node)), step_(step), subiteration_(subiteration) {}
  Failure(ExitCode kind, const std::string& what) : Failure(kind, "", -1, 0, what) {}

  [[nodiscard]] ExitCode kind() const { return kind_; }
  [[nodiscard]] const std::string& node() const { return node_; }
  [[nodiscard]] long step() const { return step_; }
  [[nodiscard]] int subiteration() const { return subiteration_; }
  /// "step 12, subiteration 2: <what>" (what() alone when not at a step).
  [[nodiscard]] std::string located() const {
    if (step_ < 0) return what();
    std::string s = "step " + std::to_string(step_);
    if (subiteration_ > 0) s += ", subiteration " + std::to_string(subiteration_);
    return s + ": " + what();
  }

 private:
  ExitCode kind_;
  std::string node_;
  long step_;
  int subiteration_;
};

}  // namespace aero
