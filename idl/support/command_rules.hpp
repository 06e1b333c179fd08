#pragma once
// The rules a physics node enforces on the coupler's commands in the coupled mode
// (docs/protocol.md, "One time step"), written once for fluid_node and structure_node
// (node_command_loop.hpp runs them):
//   INIT (step 0) or RESTART k (k >= 1): once, before any other command -> READY;
//   the dt_s of INIT, RESTART and SUBITERATE equals [coupler] dt_s of the node's case file;
//   SUBITERATE (n+1, p), n the last committed step: p = 1 (from the committed state n), p = p' + 1
//   after SUBITERATE (n+1, p') (the next iterate), or p = p' again (a repeat, from the same iterate);
//   COMMIT n+1 after a completed SUBITERATE of n+1;
//   CHECKPOINT n of the last committed step n.
// A command that breaks a rule is an aero::Failure of kind protocol (exit 7) naming the node, the
// command's step and subiteration, and what was expected. No DDS here: unit-tested alone.
#include <cstdint>
#include <string>

#include "common/error/failure.hpp"
#include "idl/transport/messages.hpp"

namespace aero::bus {

/// Which SUBITERATE of its step a command is (CommandRules::check).
enum class SubiterationKind {
  first,   ///< p = 1: from the committed state
  next,    ///< p = p' + 1: from the iterate after p'
  repeat,  ///< p = p': again from the iterate p' started from
};

class CommandRules {
 public:
  /// `node`: the node's name for the messages; `dt_s`: its [coupler] dt_s [s]; `case_file`: the
  /// case file it was read from (named in the dt message).
  CommandRules(std::string node, double dt_s, std::string case_file);

  /// Throws Failure (kind protocol) when `c` breaks a rule. For SUBITERATE, returns its kind
  /// (for the others: first). Call before the node acts on `c`.
  SubiterationKind check(const transport::Command& c) const;
  /// Records that the node answered `c` (call after the node acted on it without an error).
  void done(const transport::Command& c);

  /// The last committed step (0 before INIT; k after RESTART k).
  [[nodiscard]] std::int64_t committed() const { return committed_; }
  /// INIT or RESTART was answered.
  [[nodiscard]] bool started() const { return started_; }

 private:
  [[noreturn]] void fail(const transport::Command& c, const std::string& what) const;

  std::string node_;
  double dt_s_;
  std::string case_file_;
  bool started_ = false;
  std::int64_t committed_ = 0;
  std::int32_t subiterated_ = 0;  ///< the last completed subiteration of step committed_ + 1 (0: none)
};

}  // namespace aero::bus
