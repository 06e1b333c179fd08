// Thin-plate spline (coupler_node/core/mapping/thin_plate_spline.hpp).
// References: Harder & Desmarais, J. Aircraft 9(2), 1972 (the spline); Wendland, "Scattered Data
// Approximation", 2005, ch. 8 and 11 (polynomial reproduction, error estimates); Powell, Numer.
// Math. 68, 1994 (uniform convergence O(h |log h|) for thin plate splines in 2-D); Johnson,
// Constr. Approx. 14, 1998 (the L_inf order of TPS on a bounded domain saturates at 2);
// Buhmann, Constr. Approx. 6, 1990 (order h^4 of TPS cardinal interpolation on a grid).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "coupler_node/core/mapping/thin_plate_spline.hpp"
#include "tests/coupler/mapping_test_points.hpp"

using namespace aero::coupler;
using aero::coupler::test::grid_points;
using aero::coupler::test::random_points;

namespace {

Eigen::MatrixXd linear_fields(const Eigen::MatrixX2d& p) {
  Eigen::MatrixXd f(p.rows(), 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    f(i, 0) = 1.5;
    f(i, 1) = 2.0 - 3.0 * p(i, 0) + 0.5 * p(i, 1);
    f(i, 2) = -7.0 * p(i, 1) + 1e-3 * p(i, 0);
  }
  return f;
}

double smooth(double x, double y) { return std::sin(2.0 * x + 0.5) * std::cos(3.0 * y) + x * x * y; }

void expect_throws_with(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ThinPlateSpline, InterpolatesTheDataAtTheCentres) {
  const auto c = random_points(300, 1);
  const ThinPlateSpline tps(c);
  Eigen::MatrixXd f(300, 1);
  for (int i = 0; i < 300; ++i) f(i, 0) = smooth(c(i, 0), c(i, 1));
  const Eigen::MatrixXd s = tps.evaluate(tps.fit(f), c);
  EXPECT_LT((s - f).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ThinPlateSpline, ReproducesLinearFieldsExactly) {
  // The linear polynomial part makes linear fields exact (Wendland 2005, ch. 8): alpha = 0.
  const auto c = random_points(400, 2);
  const auto t = random_points(1000, 3, -0.2, 1.2);  // inside and outside the hull
  const ThinPlateSpline tps(c);
  const Eigen::MatrixXd exact = linear_fields(t);
  const TpsCoefficients k = tps.fit(linear_fields(c));
  EXPECT_LT((tps.evaluate(k, t) - exact).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::MatrixXd ht = tps.interpolation_matrix_transpose(t);
  EXPECT_LT((ht.transpose() * linear_fields(c) - exact).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ThinPlateSpline, MatrixOnTheFlyAndTransposeAgree) {
  const auto c = random_points(200, 4);
  const auto t = random_points(350, 5);
  const ThinPlateSpline tps(c);
  Eigen::MatrixXd f = Eigen::MatrixXd::Random(200, 6);
  Eigen::MatrixXd g = Eigen::MatrixXd::Random(350, 6);
  const Eigen::MatrixXd ht = tps.interpolation_matrix_transpose(t);
  const double scale_f = (ht.transpose() * f).cwiseAbs().maxCoeff();
  EXPECT_LT((ht.transpose() * f - tps.evaluate(tps.fit(f), t)).cwiseAbs().maxCoeff(),
            1e-10 * scale_f);
  const double scale_g = (ht * g).cwiseAbs().maxCoeff();
  EXPECT_LT((ht * g - tps.apply_transpose(t, g)).cwiseAbs().maxCoeff(), 1e-10 * scale_g);
}

TEST(ThinPlateSpline, SmoothFieldErrorDecreasesUnderRefinement) {
  // Uniform n x n grids on [0, 1]^2, h = 1/(n-1) = 1/8, 1/16, 1/32; max error over 2000 fixed
  // random points. Theory: O(h |log h|) at least (Powell 1994), at most O(h^2) in L_inf on a
  // bounded domain (Johnson 1998), the boundary limiting it. We require an observed order of
  // at least 1.5 on both refinements over the square; the interior error (points in
  // [0.25, 0.75]^2, away from the boundary layer) must converge faster: on a uniform grid the
  // TPS (cardinal interpolation on h Z^2) has order h^4 (Buhmann, "Multivariate cardinal
  // interpolation with radial-basis functions", Constr. Approx. 6, 1990); we require >= 3.
  const auto t = random_points(2000, 6);
  std::vector<double> err, err_in;
  for (int n : {9, 17, 33}) {
    const auto c = grid_points(n);
    Eigen::MatrixXd f(c.rows(), 1);
    for (Eigen::Index i = 0; i < c.rows(); ++i) f(i, 0) = smooth(c(i, 0), c(i, 1));
    const ThinPlateSpline tps(c);
    const Eigen::MatrixXd s = tps.evaluate(tps.fit(f), t);
    double e = 0.0, e_in = 0.0;
    for (Eigen::Index i = 0; i < t.rows(); ++i) {
      const double d = std::abs(s(i, 0) - smooth(t(i, 0), t(i, 1)));
      e = std::max(e, d);
      if ((t.row(i).array() - 0.5).abs().maxCoeff() <= 0.25) e_in = std::max(e_in, d);
    }
    err.push_back(e);
    err_in.push_back(e_in);
  }
  std::printf("TPS interior max error: %.3e %.3e %.3e  observed orders %.2f %.2f\n", err_in[0],
              err_in[1], err_in[2], std::log2(err_in[0] / err_in[1]),
              std::log2(err_in[1] / err_in[2]));
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  std::printf("TPS max error h=1/8: %.3e  h=1/16: %.3e  h=1/32: %.3e  observed orders %.2f %.2f\n",
              err[0], err[1], err[2], p1, p2);
  EXPECT_GE(p1, 1.5);
  EXPECT_GE(p2, 1.5);
  EXPECT_GE(std::log2(err_in[0] / err_in[1]), 3.0);
  EXPECT_GE(std::log2(err_in[1] / err_in[2]), 3.0);
}

TEST(ThinPlateSpline, DegenerateInputIsRefusedClearly) {
  Eigen::MatrixX2d two(2, 2);
  two << 0, 0, 1, 0;
  expect_throws_with([&] { ThinPlateSpline t(two); }, "at least 3 non-collinear");

  Eigen::MatrixX2d line(5, 2);
  for (int i = 0; i < 5; ++i) line.row(i) << 0.1 * i, 0.2 * i;
  expect_throws_with([&] { ThinPlateSpline t(line); }, "collinear");

  Eigen::MatrixX2d dup = random_points(20, 7);
  dup.row(13) = dup.row(4);
  expect_throws_with([&] { ThinPlateSpline t(dup); }, "points 4 and 13 coincide");

  Eigen::MatrixX2d nan = random_points(20, 8);
  nan(3, 1) = std::nan("");
  expect_throws_with([&] { ThinPlateSpline t(nan); }, "NaN");

  const ThinPlateSpline ok(random_points(10, 9));
  expect_throws_with([&] { (void)ok.fit(Eigen::MatrixXd::Zero(9, 1)); }, "9 values for 10 points");
}
