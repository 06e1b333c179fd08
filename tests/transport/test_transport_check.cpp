// The transport check's own checks: they must catch a wrong value, a short array and a command
// out of order (a check that cannot fail checks nothing).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/support/transport_check.hpp"

namespace aero::bus::check {
namespace {

using ::testing::HasSubstr;

TEST(TransportCheck, ValuesDifferBetweenSteps_Subiterations_AndEntries) {
  EXPECT_NE(value(Field::pressure_jump, 3, 1, 10), value(Field::pressure_jump, 3, 2, 10));
  EXPECT_NE(value(Field::pressure_jump, 3, 1, 10), value(Field::pressure_jump, 4, 1, 10));
  EXPECT_NE(value(Field::pressure_jump, 3, 1, 10), value(Field::pressure_jump, 3, 1, 11));
  EXPECT_NE(value(Field::pressure_jump, 3, 1, 10), value(Field::loads, 3, 1, 10));
  // Ranges documented in the header: [0, 1e4) Pa and [0, 0.01) m.
  for (std::size_t k = 0; k < 1000; ++k) {
    EXPECT_GE(value(Field::pressure_jump, 1, 1, k), 0.0);
    EXPECT_LT(value(Field::pressure_jump, 1, 1, k), 1e4);
    EXPECT_LT(value(Field::fluid_translation, 1, 1, k), 1e-2);
  }
}

TEST(TransportCheck, VerifyCatchesOneWrongValueAndAShortArray) {
  std::vector<double> v(300);
  fill(Field::loads, 7, 2, v);
  EXPECT_NO_THROW(verify(Field::loads, 7, 2, v, 300, "loads"));
  EXPECT_THROW(verify(Field::loads, 7, 3, v, 300, "loads"), std::runtime_error) << "stale subiteration accepted";
  v[123] = std::nextafter(v[123], 1e9);
  try {
    verify(Field::loads, 7, 2, v, 300, "structural loads");
    FAIL() << "a value one ulp off was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("structural loads at step 7 subiteration 2: value 123 is"));
  }
  v.pop_back();
  EXPECT_THROW(verify(Field::loads, 7, 2, v, 300, "loads"), std::runtime_error);
}

transport::Command cmd(transport::CommandKind k, std::int32_t step, std::int32_t sub) {
  transport::Command c;
  c.kind = k;
  c.header.step = step;
  c.header.subiteration = sub;
  return c;
}

TEST(TransportCheck, BookkeepingFollowsTheCommandSequence) {
  using transport::CommandKind;
  Bookkeeping b;
  b.on_command(cmd(CommandKind::init, 0, 0));
  b.on_command(cmd(CommandKind::subiterate, 1, 1));
  b.on_command(cmd(CommandKind::subiterate, 1, 2));
  b.on_command(cmd(CommandKind::commit, 1, 0));
  b.on_command(cmd(CommandKind::subiterate, 2, 1));
  EXPECT_EQ(b.committed_step(), 1);
  EXPECT_EQ(b.subiterations(), 3);
  EXPECT_THROW(b.on_command(cmd(CommandKind::subiterate, 2, 3)), std::runtime_error) << "skipped subiteration 2";
  Bookkeeping b2;
  EXPECT_THROW(b2.on_command(cmd(CommandKind::subiterate, 2, 1)), std::runtime_error) << "skipped step 1";
  Bookkeeping b3;
  EXPECT_THROW(b3.on_command(cmd(CommandKind::commit, 1, 0)), std::runtime_error) << "commit without subiteration";
}

TEST(TransportCheck, MeshesOfTheBaselineCase) {
  transport::InterfaceMesh m = structured_mesh(141, 109, std::vector<double>(3 * 141 * 109, 0.0));
  EXPECT_EQ(m.n_points(), 15369u);
  EXPECT_EQ(m.quads.size(), 4u * 140u * 108u);
  EXPECT_EQ((std::vector<std::int32_t>(m.quads.begin(), m.quads.begin() + 4)), (std::vector<std::int32_t>{0, 1, 142, 141}));
}

}  // namespace
}  // namespace aero::bus::check
