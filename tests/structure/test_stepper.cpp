// The structure's coupling step (StructuralStepper): subiterations from the committed state are
// exact repeats, commit advances, committed()/restore() reproduces the run, bad loads fail clearly;
// the nodal pressure field reduces to the uniform follower pressure.
#include <gtest/gtest.h>

#include <filesystem>

#include "structure_node/core/structural_stepper.hpp"

using namespace aero::structure;

namespace {
LinearShellModel plate() {
  ShellMesh mesh = rectangle_mesh(0.3, 0.2, 6, 4);
  for (int j = 0; j <= 4; ++j) mesh.clamped_nodes.push_back(j * 7);
  return LinearShellModel::clamped(mesh, ShellMaterial{2.07e11, 0.25, 8.89e-4, 7833.0}, {});
}
}  // namespace

TEST(StructuralStepper, UniformNodalPressureEqualsUniformFollowerPressure) {
  const LinearShellModel base = plate();
  const NonlinearShellModel m(base, ModelKind::corotational);
  ShellState s = m.initial_state();
  Eigen::VectorXd dq(m.n_free());
  for (int i = 0; i < dq.size(); ++i) dq(i) = 1e-3 * std::sin(0.7 * i);
  m.apply_increment(s, dq);
  Eigen::VectorXd f1, f2;
  m.pressure_force(s, 500.0, f1, nullptr);
  m.pressure_field_force(s, Eigen::VectorXd::Constant(base.mesh().n_nodes(), 500.0), f2, nullptr);
  EXPECT_LT((f1 - f2).norm(), 1e-14 * f1.norm());
}

TEST(StructuralStepper, SubiterationsRepeatExactlyCommitAdvancesCheckpointRestarts) {
  // Both time integrations (newmark.hpp): the generalized-alpha state carries g, which the restart
  // must bring back too.
  for (const TimeIntegration scheme : {TimeIntegration::average_acceleration(), TimeIntegration::generalized_alpha(0.8)}) {
    SCOPED_TRACE(scheme.averaged() ? "generalized-alpha" : "average acceleration");
    const LinearShellModel base = plate();
    const NonlinearShellModel m(base, ModelKind::corotational);
    SparseMatrix M = base.make_matrix();
    base.assemble_mass(M);
    StructuralStepper st(m, M, 0.0, 0.0, {}, nullptr, scheme);
    const double dt = 1e-3;
    const Eigen::VectorXd p1 = Eigen::VectorXd::Constant(base.mesh().n_nodes(), 300.0);
    const Eigen::VectorXd p2 = Eigen::VectorXd::Constant(base.mesh().n_nodes(), 900.0);
    Eigen::VectorXd t1, r1, t2, r2, t3, r3;
    for (int n = 0; n < 3; ++n) {
      st.subiterate(dt, p2);
      st.commit();
    }
    st.subiterate(dt, p1);
    st.nodal_motion(t1, r1);
    st.subiterate(dt, p2);
    st.nodal_motion(t2, r2);
    const StepStatus status = st.subiterate(dt, p1);
    st.nodal_motion(t3, r3);
    EXPECT_TRUE(t1 == t3 && r1 == r3) << "same loads from the same committed state: identical answers";
    EXPECT_FALSE(t1 == t2);
    EXPECT_GT(status.newton_iterations, 0);
    EXPECT_GT(t1(3 * 6 + 2), 0.0) << "positive pressure jump pushes the free corner up";
    const DynamicState saved = st.committed();  // what the node writes to its checkpoint
    st.commit();                                // step 4 with p1
    st.subiterate(dt, p2);
    Eigen::VectorXd ta, ra;
    st.nodal_motion(ta, ra);
    StructuralStepper st2(m, M, 0.0, 0.0, {}, nullptr, scheme);
    st2.restore(saved);  // back at step 3
    EXPECT_EQ(st2.committed().step, 3);
    st2.subiterate(dt, p1);
    st2.commit();
    st2.subiterate(dt, p2);
    Eigen::VectorXd tb, rb;
    st2.nodal_motion(tb, rb);
    EXPECT_TRUE(ta == tb && ra == rb) << "restart from the saved state reproduces the run exactly";
    DynamicState wrong = saved;
    wrong.v.resize(3);
    EXPECT_THROW(st2.restore(wrong), std::invalid_argument);
    DynamicState other = saved;  // a state of the other time integration
    other.g = scheme.averaged() ? Eigen::VectorXd() : Eigen::VectorXd::Zero(saved.v.size());
    EXPECT_THROW(st2.restore(other), std::invalid_argument);
    Eigen::VectorXd bad = p1;
    bad(5) = std::nan("");
    EXPECT_THROW(st.subiterate(dt, bad), std::runtime_error);
  }
}
