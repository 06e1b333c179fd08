#include "idl/support/command_rules.hpp"

namespace aero::bus {

using transport::Command;
using transport::CommandKind;

CommandRules::CommandRules(std::string node, double dt_s, std::string case_file)
    : node_(std::move(node)), dt_s_(dt_s), case_file_(std::move(case_file)) {}

void CommandRules::fail(const Command& c, const std::string& what) const {
  throw Failure(ExitCode::protocol, node_, c.header.step, c.header.subiteration, what);
}

SubiterationKind CommandRules::check(const Command& c) const {
  const std::int32_t step = c.header.step, sub = c.header.subiteration;
  const auto check_dt = [&] {
    if (c.dt_s != dt_s_)
      fail(c, "the coupler's dt_s = " + std::to_string(c.dt_s) + " s differs from [coupler] dt_s = " +
                  std::to_string(dt_s_) + " s of " + case_file_ + ": run every node with the same case file");
  };
  switch (c.kind) {
    case CommandKind::init:
    case CommandKind::restart:
      if (started_) fail(c, std::string("a second INIT/RESTART (") + to_string(c.kind) + "): the state is built already");
      if (c.kind == CommandKind::init && step != 0) fail(c, "INIT for step " + std::to_string(step) + " (expected 0)");
      if (c.kind == CommandKind::restart && step < 1) fail(c, "RESTART needs the step of a checkpoint (>= 1)");
      check_dt();
      return SubiterationKind::first;
    case CommandKind::subiterate:
      if (!started_) fail(c, "SUBITERATE before INIT/RESTART");
      if (step != committed_ + 1)
        fail(c, "SUBITERATE of step " + std::to_string(step) + " but step " + std::to_string(committed_) +
                    " is the last committed one (expected step " + std::to_string(committed_ + 1) + ")");
      check_dt();
      if (sub == 1) return SubiterationKind::first;
      if (subiterated_ > 0 && sub == subiterated_ + 1) return SubiterationKind::next;
      if (subiterated_ > 0 && sub == subiterated_) return SubiterationKind::repeat;
      fail(c, "SUBITERATE out of order: subiteration " + std::to_string(sub) + " after " +
                  (subiterated_ > 0 ? "subiteration " + std::to_string(subiterated_) : std::string("none")) +
                  " of step " + std::to_string(step) + " (expected 1, the next or the same one again)");
    case CommandKind::commit:
      if (step != committed_ + 1 || subiterated_ == 0)
        fail(c, "COMMIT of step " + std::to_string(step) + " without a completed SUBITERATE of it (last committed step " +
                    std::to_string(committed_) + ")");
      return SubiterationKind::first;
    case CommandKind::checkpoint:
      if (!started_ || step != committed_)
        fail(c, "CHECKPOINT of step " + std::to_string(step) + " but step " + std::to_string(committed_) +
                    " is the last committed one");
      return SubiterationKind::first;
    case CommandKind::stop:
      return SubiterationKind::first;
    default:
      fail(c, std::string("unexpected command ") + to_string(c.kind) + " in the coupled mode");
  }
}

void CommandRules::done(const Command& c) {
  switch (c.kind) {
    case CommandKind::init:
      started_ = true;
      committed_ = 0;
      subiterated_ = 0;
      break;
    case CommandKind::restart:
      started_ = true;
      committed_ = c.header.step;
      subiterated_ = 0;
      break;
    case CommandKind::subiterate:
      subiterated_ = c.header.subiteration;
      break;
    case CommandKind::commit:
      committed_ = c.header.step;
      subiterated_ = 0;
      break;
    default:
      break;
  }
}

}  // namespace aero::bus
