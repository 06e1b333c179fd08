// The physics nodes' command rules (idl/support/command_rules.hpp, docs/protocol.md "One time
// step"), alone: every sequence the coupler sends is accepted with the right subiteration kind,
// and every rule refuses the command that breaks it with a protocol Failure (exit 7) naming the
// node, the command's step and subiteration.
#include <gtest/gtest.h>

#include <string>

#include "idl/support/command_rules.hpp"

using aero::bus::CommandRules;
using aero::bus::SubiterationKind;
using aero::transport::Command;
using aero::transport::CommandKind;

namespace {

constexpr double kDt = 1.0e-3;  // [s]

Command command(CommandKind kind, int step, int sub = 0, double dt = kDt) {
  Command c;
  c.kind = kind;
  c.header.step = step;
  c.header.subiteration = sub;
  c.dt_s = dt;
  return c;
}

/// check() then done(): the node answered it.
SubiterationKind answer(CommandRules& r, const Command& c) {
  const SubiterationKind k = r.check(c);
  r.done(c);
  return k;
}

/// The Failure that check(c) throws: its message, after checking its kind, node, step and subiteration.
std::string refusal(const CommandRules& r, const Command& c) {
  try {
    (void)r.check(c);
  } catch (const aero::Failure& f) {
    EXPECT_EQ(f.kind(), aero::ExitCode::protocol);
    EXPECT_EQ(f.node(), "test_node");
    EXPECT_EQ(f.step(), c.header.step);
    EXPECT_EQ(f.subiteration(), c.header.subiteration);
    return f.what();
  }
  ADD_FAILURE() << to_string(c.kind) << " step " << c.header.step << " subiteration " << c.header.subiteration
                << " was accepted";
  return "";
}

CommandRules fresh() { return CommandRules("test_node", kDt, "case.toml"); }

}  // namespace

TEST(CommandRules, TheCouplersSequencesAreAccepted) {
  CommandRules r = fresh();
  EXPECT_FALSE(r.started());
  answer(r, command(CommandKind::init, 0));
  EXPECT_TRUE(r.started());
  for (int step = 1; step <= 3; ++step) {
    EXPECT_EQ(answer(r, command(CommandKind::subiterate, step, 1)), SubiterationKind::first);
    EXPECT_EQ(answer(r, command(CommandKind::subiterate, step, 2)), SubiterationKind::next);
    EXPECT_EQ(answer(r, command(CommandKind::subiterate, step, 2)), SubiterationKind::repeat);
    EXPECT_EQ(answer(r, command(CommandKind::subiterate, step, 3)), SubiterationKind::next);
    EXPECT_EQ(answer(r, command(CommandKind::subiterate, step, 1)), SubiterationKind::first);  // the step again
    answer(r, command(CommandKind::commit, step));
    EXPECT_EQ(r.committed(), step);
    answer(r, command(CommandKind::checkpoint, step));
  }
  answer(r, command(CommandKind::stop, 3));

  CommandRules again = fresh();
  answer(again, command(CommandKind::restart, 4));
  EXPECT_EQ(again.committed(), 4);
  EXPECT_EQ(answer(again, command(CommandKind::subiterate, 5, 1)), SubiterationKind::first);
  answer(again, command(CommandKind::commit, 5));
  EXPECT_EQ(again.committed(), 5);
}

TEST(CommandRules, InitOrRestartOnceAtItsStep) {
  CommandRules r = fresh();
  EXPECT_NE(refusal(r, command(CommandKind::init, 2)).find("INIT for step 2 (expected 0)"), std::string::npos);
  EXPECT_NE(refusal(r, command(CommandKind::restart, 0)).find("RESTART needs the step of a checkpoint"), std::string::npos);
  answer(r, command(CommandKind::init, 0));
  EXPECT_NE(refusal(r, command(CommandKind::init, 0)).find("a second INIT/RESTART"), std::string::npos);
  EXPECT_NE(refusal(r, command(CommandKind::restart, 3)).find("a second INIT/RESTART"), std::string::npos);
}

TEST(CommandRules, TheTimeStepIsTheCaseFiles) {
  CommandRules r = fresh();
  const std::string m = refusal(r, command(CommandKind::init, 0, 0, 2.0e-3));
  EXPECT_NE(m.find("dt_s = 0.002000 s differs from [coupler] dt_s = 0.001000 s of case.toml"), std::string::npos) << m;
  EXPECT_FALSE(refusal(fresh(), command(CommandKind::restart, 2, 0, 2.0e-3)).empty());
  answer(r, command(CommandKind::init, 0));
  EXPECT_FALSE(refusal(r, command(CommandKind::subiterate, 1, 1, 2.0e-3)).empty());
}

TEST(CommandRules, SubiterateOnlyAfterTheStartOnTheNextStepInOrder) {
  CommandRules r = fresh();
  EXPECT_NE(refusal(r, command(CommandKind::subiterate, 1, 1)).find("SUBITERATE before INIT/RESTART"), std::string::npos);
  answer(r, command(CommandKind::init, 0));
  const std::string ahead = refusal(r, command(CommandKind::subiterate, 2, 1));
  EXPECT_NE(ahead.find("SUBITERATE of step 2 but step 0 is the last committed one (expected step 1)"), std::string::npos)
      << ahead;
  EXPECT_NE(refusal(r, command(CommandKind::subiterate, 1, 2)).find("SUBITERATE out of order"), std::string::npos);
  answer(r, command(CommandKind::subiterate, 1, 1));
  EXPECT_NE(refusal(r, command(CommandKind::subiterate, 1, 3)).find("subiteration 3 after subiteration 1"),
            std::string::npos);
  answer(r, command(CommandKind::commit, 1));
  EXPECT_FALSE(refusal(r, command(CommandKind::subiterate, 1, 1)).empty());  // committed already
  EXPECT_FALSE(refusal(r, command(CommandKind::subiterate, 2, 2)).empty());  // p = 2 of a new step
}

TEST(CommandRules, CommitAfterASubiterationOfItsStepAndCheckpointOfTheCommittedOne) {
  CommandRules r = fresh();
  EXPECT_FALSE(refusal(r, command(CommandKind::checkpoint, 0)).empty());  // before INIT
  answer(r, command(CommandKind::init, 0));
  EXPECT_NE(refusal(r, command(CommandKind::commit, 1)).find("COMMIT of step 1 without a completed SUBITERATE"),
            std::string::npos);
  answer(r, command(CommandKind::subiterate, 1, 1));
  EXPECT_FALSE(refusal(r, command(CommandKind::commit, 2)).empty());
  EXPECT_NE(refusal(r, command(CommandKind::checkpoint, 1)).find("CHECKPOINT of step 1 but step 0"), std::string::npos);
  answer(r, command(CommandKind::commit, 1));
  EXPECT_FALSE(refusal(r, command(CommandKind::commit, 1)).empty());  // twice
  answer(r, command(CommandKind::checkpoint, 1));
  // A SUBITERATE that failed is not done(): no COMMIT of its step.
  (void)r.check(command(CommandKind::subiterate, 2, 1));
  EXPECT_FALSE(refusal(r, command(CommandKind::commit, 2)).empty());
}

TEST(CommandRules, AbortIsNotACommandANodeAnswers) {
  // NodeLink turns ABORT into RunAborted before the rules see it; if one came through, it is refused.
  CommandRules r = fresh();
  answer(r, command(CommandKind::init, 0));
  EXPECT_NE(refusal(r, command(CommandKind::abort, 0)).find("unexpected command"), std::string::npos);
}
