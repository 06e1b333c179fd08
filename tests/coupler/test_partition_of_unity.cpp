// Partition-of-unity thin-plate-spline mapping (coupler_node/core/mapping/partition_of_unity.hpp)
// alone and through InterfaceMapping: interpolation at the source points, rigid motions and
// linear fields exact (polynomial reproduction of each patch's TPS, Wendland 2005 ch. 8, and
// sum_p w_p = 1), conservation by the transposed transfer, convergence under refinement
// (Wendland 2002 / Wendland 2005 section 15.4: the PU error is bounded by the patches' local
// errors), agreement with the dense TPS, the automatic choice by size, degenerate input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "coupler_node/core/mapping/partition_of_unity.hpp"
#include "coupler_node/core/mapping/thin_plate_spline.hpp"
#include "tests/coupler/mapping_test_points.hpp"

using namespace aero::coupler;
using aero::coupler::test::grid_points;
using aero::coupler::test::random_points;
using aero::coupler::test::wing;

namespace {

double smooth(double x, double y) { return std::sin(2.0 * x + 0.5) * std::cos(3.0 * y) + x * x * y; }

MappingOptions pu_options() {
  MappingOptions o;
  o.method = MappingMethod::kPartitionOfUnity;
  return o;
}

/// Translations u = (R - I) x + t of a rigid motion (rotation R of 20 deg about a skew axis
/// through the origin, then translation t) at the points [m].
Eigen::MatrixXd rigid_motion(const PointMatrix& p) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Eigen::Vector3d(0.3, -0.5, 0.8).normalized())
                                .toRotationMatrix();
  const Eigen::RowVector3d t(0.01, -0.02, 0.005);
  Eigen::MatrixXd u(p.rows(), 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) u.row(i) = p.row(i) * (r - Eigen::Matrix3d::Identity()).transpose() + t;
  return u;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(PartitionOfUnity, WendlandWeightIsC2WithUnitSupport) {
  // psi(r) = (1 - r)^4 (4 r + 1) (Wendland 1995): psi(0) = 1, psi'(0) = 0, psi = psi' = psi'' = 0 at r = 1.
  EXPECT_DOUBLE_EQ(wendland_c2(0.0), 1.0);
  EXPECT_DOUBLE_EQ(wendland_c2(1.0), 0.0);
  EXPECT_DOUBLE_EQ(wendland_c2(1.5), 0.0);
  EXPECT_NEAR(wendland_c2(0.5), 0.0625 * 3.0, 1e-15);
  const double e = 1e-4;
  EXPECT_NEAR((wendland_c2(e) - wendland_c2(0.0)) / e, 0.0, 1e-3);  // psi'(0) = 0
  EXPECT_NEAR(wendland_c2(1.0 - e) / (e * e), 0.0, 1e-2);           // double zero (and more)
  EXPECT_NEAR(wendland_c2(0.3), std::pow(0.7, 4) * 2.2, 1e-15);
}

TEST(PartitionOfUnity, InterpolatesTheDataAtTheSourcePoints) {
  // 3000 scattered points: s(x_i) = f_i exactly, since every patch's TPS interpolates its own
  // points and the weights sum to 1.
  const Eigen::MatrixX2d c = random_points(3000, 11);
  const PartitionOfUnityInterpolation pu(c, c);
  EXPECT_GT(pu.stats().patches, 20);
  Eigen::MatrixXd f(c.rows(), 2);
  for (Eigen::Index i = 0; i < c.rows(); ++i) f.row(i) << smooth(c(i, 0), c(i, 1)), 100.0 * c(i, 0) * c(i, 1);
  EXPECT_LT((pu.apply(f) - f).cwiseAbs().maxCoeff(), 1e-11 * f.cwiseAbs().maxCoeff());
}

TEST(PartitionOfUnity, RigidMotionsAndLinearFieldsAreExactOnTheWing) {
  // Structure 40 x 36 -> fluid 61 x 61 wing points and back (the coupler's two directions), and
  // the same meshes tilted 30 deg out of z = 0: a rigid translation + rotation is linear in the
  // plane's coordinates, so each patch's TPS reproduces it and the blend does too.
  const PointMatrix s0 = wing(40, 36, 0.3), f0 = wing(61, 61, 0.5);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(30.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int tilted = 0; tilted < 2; ++tilted) {
    const PointMatrix s = tilted ? PointMatrix(s0 * tilt.transpose()) : s0;
    const PointMatrix f = tilted ? PointMatrix(f0 * tilt.transpose()) : f0;
    for (int dir = 0; dir < 2; ++dir) {
      const PointMatrix& a = dir == 0 ? s : f;
      const PointMatrix& b = dir == 0 ? f : s;
      const InterfaceMapping m(a, b, pu_options());
      ASSERT_EQ(m.method(), MappingMethod::kPartitionOfUnity) << m.description();
      const Eigen::MatrixXd u = m.map_consistent(rigid_motion(a));
      const double scale = rigid_motion(b).cwiseAbs().maxCoeff();
      EXPECT_LT((u - rigid_motion(b)).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << (tilted ? "tilted, " : "") << (dir == 0 ? "structure -> fluid" : "fluid -> structure");
    }
  }
}

TEST(PartitionOfUnity, ConservativeTransferConservesForceAndMoment) {
  // F_s = H^T F_f with H 1 = 1 and H x = x (as for the dense TPS, docs/coupling.md):
  //   sum_s F_s = sum_f F_f,  sum_s x_s F_s = sum_f x_f F_f.
  const PointMatrix structure = wing(30, 26, 0.3), fluid = wing(71, 55, 0.5);
  const InterfaceMapping s2f(structure, fluid, pu_options());
  Eigen::MatrixXd ff(fluid.rows(), 3);
  for (Eigen::Index i = 0; i < fluid.rows(); ++i)
    ff.row(i) << 0.1, -0.2, 3.0 + std::sin(10.0 * fluid(i, 0)) * std::cos(7.0 * fluid(i, 1));
  const Eigen::MatrixXd fs = s2f.map_conservative(ff);
  test::expect_force_and_moment_conserved(structure, fluid, ff, fs);
  // And the transpose is the transpose: g^T (H f) = (H^T g)^T f.
  const Eigen::MatrixXd fv = Eigen::MatrixXd::Random(structure.rows(), 3);
  const double lhs = (ff.array() * s2f.map_consistent(fv).array()).sum(), rhs = (fs.array() * fv.array()).sum();
  EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs));
}

TEST(PartitionOfUnity, SmoothFieldErrorConvergesUnderRefinement) {
  // Uniform n x n grids on [0, 1]^2, h = 1/16, 1/32, 1/64, 1/128 (up to 16641 points); max error
  // over 2000 fixed random points. Each patch holds about the same number of points at every h,
  // so its diameter is O(h); its TPS reproduces linear fields, and |f - s| <= max_p |f - s_p|
  // (Wendland 2005, section 15.4) is then O(h^2 |D^2 f|) for a bounded local Lebesgue constant.
  // The patch layout changes from grid to grid (a greedy cover), so single refinements scatter
  // about 2 (measured 2.07, 3.03, 1.76); we require at least 1.9 over the three refinements
  // together and at least 1.5 at each.
  const Eigen::MatrixX2d t = random_points(2000, 6);
  std::vector<double> err;
  for (int n : {17, 33, 65, 129}) {
    const Eigen::MatrixX2d c = grid_points(n);
    Eigen::MatrixXd f(c.rows(), 1);
    for (Eigen::Index i = 0; i < c.rows(); ++i) f(i, 0) = smooth(c(i, 0), c(i, 1));
    const PartitionOfUnityInterpolation pu(c, t);
    const Eigen::MatrixXd s = pu.apply(f);
    double e = 0.0;
    for (Eigen::Index i = 0; i < t.rows(); ++i) e = std::max(e, std::abs(s(i, 0) - smooth(t(i, 0), t(i, 1))));
    err.push_back(e);
  }
  std::printf("PU-TPS max error h = 1/16 .. 1/128: %.3e %.3e %.3e %.3e, observed orders %.2f %.2f %.2f\n", err[0],
              err[1], err[2], err[3], std::log2(err[0] / err[1]), std::log2(err[1] / err[2]),
              std::log2(err[2] / err[3]));
  for (std::size_t k = 0; k + 1 < err.size(); ++k) EXPECT_GE(std::log2(err[k] / err[k + 1]), 1.5) << "refinement " << k + 1;
  EXPECT_GE(std::log2(err.front() / err.back()) / 3.0, 1.9);
}

TEST(PartitionOfUnity, AgreesWithTheDenseThinPlateSplineOnTheWing) {
  // 30 x 26 structure points -> 71 x 55 fluid points (dense TPS still cheap here), field smooth on
  // the wing's scale: both interpolants approximate the same function; the PU error against the
  // exact field must stay within twice the dense TPS error, and the two must agree to a
  // small fraction of the field.
  const PointMatrix s = wing(30, 26, 0.3), f = wing(71, 55, 0.5);
  auto field = [](const PointMatrix& p) {
    Eigen::MatrixXd v(p.rows(), 1);
    for (Eigen::Index i = 0; i < p.rows(); ++i) v(i, 0) = std::sin(8.0 * p(i, 0)) * std::cos(11.0 * p(i, 1)) + 3.0 * p(i, 1) * p(i, 1);
    return v;
  };
  MappingOptions dense;
  dense.method = MappingMethod::kThinPlateSpline;
  const InterfaceMapping md(s, f, dense), mp(s, f, pu_options());
  const Eigen::MatrixXd exact = field(f), vd = md.map_consistent(field(s)), vp = mp.map_consistent(field(s));
  const double e_dense = (vd - exact).cwiseAbs().maxCoeff(), e_pu = (vp - exact).cwiseAbs().maxCoeff();
  const double diff = (vp - vd).cwiseAbs().maxCoeff(), scale = exact.cwiseAbs().maxCoeff();
  std::printf("wing 780 -> 3905: max error dense TPS %.3e, PU-TPS %.3e, |PU - dense| %.3e (field max %.3f)\n", e_dense,
              e_pu, diff, scale);
  EXPECT_LT(e_pu, 2.0 * e_dense);
  EXPECT_LT(diff, 1e-2 * scale);
}

TEST(PartitionOfUnity, AutomaticMethodChoosesByMeshSize) {
  // Coincident: identity; non-coincident and small: the dense TPS; a dense matrix beyond
  // dense_max_matrix_entries (4e6 entries, 32 MB): the partition of unity.
  const PointMatrix small_s = wing(15, 13, 0.3), small_f = wing(31, 25, 0.5);
  EXPECT_EQ(InterfaceMapping(small_s, small_s).method(), MappingMethod::kIdentity);
  EXPECT_EQ(InterfaceMapping(small_s, small_f).method(), MappingMethod::kThinPlateSpline);
  const PointMatrix s = wing(40, 36, 0.3), f = wing(61, 61, 0.5);  // 1440 x 3721 = 5.4e6 entries
  const InterfaceMapping big(s, f);
  EXPECT_EQ(big.method(), MappingMethod::kPartitionOfUnity);
  EXPECT_NE(big.description().find("partition-of-unity"), std::string::npos) << big.description();
  MappingOptions o;
  o.dense_max_matrix_entries = 1e7;
  EXPECT_EQ(InterfaceMapping(s, f, o).method(), MappingMethod::kThinPlateSpline);
  o.dense_max_source_points = 1000;
  EXPECT_EQ(InterfaceMapping(s, f, o).method(), MappingMethod::kPartitionOfUnity);
}

TEST(PartitionOfUnity, DegenerateInputIsRefusedClearly) {
  const PointMatrix s = wing(40, 36, 0.3), f = wing(61, 61, 0.5);
  PointMatrix dup = s;
  dup.row(900) = dup.row(17);
  EXPECT_NE(error_of([&] { InterfaceMapping m(dup, f, pu_options()); }).find("points 17 and 900 coincide"), std::string::npos)
      << error_of([&] { InterfaceMapping m(dup, f, pu_options()); });
  // A target far beyond the source surface: in no patch; named with its distance.
  PointMatrix far = f;
  far.row(123) << 2.0, 0.1, 0.0;
  const std::string e = error_of([&] { InterfaceMapping m(s, far, pu_options()); });
  EXPECT_NE(e.find("target point 123"), std::string::npos) << e;
  EXPECT_NE(e.find("lies in no patch"), std::string::npos) << e;
  PointMatrix nan = s;
  nan(5, 1) = std::nan("");
  EXPECT_NE(error_of([&] { InterfaceMapping m(nan, f, pu_options()); }).find("point 5 has a non-finite coordinate"),
            std::string::npos);
  PointMatrix line(50, 3);
  for (int i = 0; i < 50; ++i) line.row(i) << 0.01 * i, 0.0, 0.0;
  EXPECT_NE(error_of([&] { InterfaceMapping m(line, f, pu_options()); }).find("collinear"), std::string::npos);
  MappingOptions bad = pu_options();
  bad.partition_of_unity.min_points_per_patch = 2;
  EXPECT_NE(error_of([&] { InterfaceMapping m(s, f, bad); }).find("min_points_per_patch"), std::string::npos);
  EXPECT_NE(error_of([] { PartitionOfUnityInterpolation p(Eigen::MatrixX2d::Zero(2, 2), Eigen::MatrixX2d::Zero(1, 2)); })
                .find("at least 3 non-collinear"),
            std::string::npos);
}
