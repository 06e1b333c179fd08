// Fold scan of the grid deformation variants (docs/fluid.md, "Deforming grid"): the wing bent in
// 10 mm steps of amplitude until the grid folds; prints, per variant, the fold amplitude, the
// smallest node-volume ratio and the largest skew (anywhere, and near the wall over the planform)
// at each amplitude with VERBOSE=1, and the CPU time of one deformation.
// usage: fluid_fold_scan coarse|medium arc|quad|TWIST VARIANT...
//   arc: inextensible bending about the root, slope theta(y) = theta_t y / b, theta_t = 2 a / b;
//   TWIST (a number): arc plus a nose-down twist TWIST a y / b [rad] about x = 0.7 c_r;
//   quad: z = a (y / b)^2 with an inward motion 0.42 a (y / b)^3 (the coupled 5.46 psi shape);
//   VARIANT: translate | turn[:l_r] | diffuse[:l_r[:a[:l_e]]].
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/grid_motion.hpp"

using namespace aero::fluid;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s coarse|medium arc|quad|TWIST VARIANT...\n", argv[0]);
    return 2;
  }
  const std::string grid = argv[1], shape = argv[2];
  DeltaWingGridSpec s;
  if (grid == "coarse") {
    s.n = {41, 31, 45};
    s.surface.n_chord = 21;
    s.surface.n_span = 17;
    s.wall_spacing = 2e-3;
  } else if (grid == "medium") {
    s.n = {71, 55, 81};
    s.surface.n_chord = 31;
    s.surface.n_span = 29;
    s.wall_spacing = 1e-3;
  } else {
    std::fprintf(stderr, "grid must be coarse or medium, not '%s'\n", grid.c_str());
    return 2;
  }
  const bool quad = shape == "quad";
  const double twist_per_m = (quad || shape == "arc") ? 0.0 : std::atof(shape.c_str());
  const auto g = make_delta_wing_grid(s);
  const auto [i_le, kl] = delta_wing_indices(s);
  const WingPlane w = Slot{kl, i_le, i_le + s.surface.n_chord - 1, 0, s.surface.n_span - 1};
  const double cr = 0.381;
  double ytip = 0.0;  // semispan [root chords]
  for (int j = w.j0; j <= w.j1; ++j) ytip = std::max(ytip, g.xyz[3 * g.index(w.i0, j, w.k_lower) + 1]);
  auto field = [&](double a) {
    const double theta_t = 2.0 * a / (ytip * cr);
    std::vector<double> d;
    for (int j = w.j0; j <= w.j1; ++j)
      for (int i = w.i0; i <= w.i1; ++i) {
        const double* x = g.xyz.data() + 3 * g.index(i, j, w.k_lower);
        const double eta = x[1] / ytip, y = x[1] * cr;
        if (quad) {
          d.insert(d.end(), {0.0, -0.42 * a * eta * eta * eta, a * eta * eta});
          continue;
        }
        const double th = theta_t * eta;  // arc of curvature theta_t / b
        const double yy = th > 0.0 ? y * std::sin(th) / th : y, zz = th > 0.0 ? y * (1.0 - std::cos(th)) / th : 0.0;
        const double tw = twist_per_m * a * eta, dx = (x[0] - 0.7) * cr;
        d.insert(d.end(), {dx * (std::cos(tw) - 1.0), yy - y, zz - dx * std::sin(tw)});
      }
    return d;
  };
  auto wall_skew = [&](const StructuredGrid& G) {  // over the planform within 3 nodes of the wing
    double best = 0.0;
    for (int j = w.j0 + 1; j < w.j1; ++j)
      for (int i = w.i0 + 1; i < w.i1; ++i)
        for (int k : {kl - 3, kl - 2, kl - 1, kl + 2, kl + 3, kl + 4}) {
          auto X = [&](int ii, int jj, int kk, int c) { return G.xyz[3 * G.index(ii, jj, kk) + static_cast<std::size_t>(c)]; };
          double t[3][3];
          for (int c = 0; c < 3; ++c) {
            t[0][c] = X(i + 1, j, k, c) - X(i - 1, j, k, c);
            t[1][c] = X(i, j + 1, k, c) - X(i, j - 1, k, c);
            t[2][c] = X(i, j, k + 1, c) - X(i, j, k - 1, c);
          }
          const double n[3] = {t[0][1] * t[1][2] - t[0][2] * t[1][1], t[0][2] * t[1][0] - t[0][0] * t[1][2], t[0][0] * t[1][1] - t[0][1] * t[1][0]};
          const double cc = std::abs(n[0] * t[2][0] + n[1] * t[2][1] + n[2] * t[2][2]) /
                            (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * std::sqrt(t[2][0] * t[2][0] + t[2][1] * t[2][1] + t[2][2] * t[2][2]));
          best = std::max(best, std::acos(std::min(1.0, cc)) * 180.0 / 3.14159265358979323846);
        }
    return best;
  };
  for (int v = 3; v < argc; ++v) {
    const std::string name = argv[v];
    DeformationOptions o;
    if (name.rfind("turn", 0) == 0) {
      o.kind = DeformationKind::kTurn;
      if (name.size() > 5) o.turn_length = std::atof(name.c_str() + 5);
    } else if (name.rfind("diffuse", 0) == 0) {
      o.kind = DeformationKind::kDiffuse;
      if (name.size() > 8) std::sscanf(name.c_str() + 8, "%lf:%lf:%lf", &o.turn_length, &o.diffusion_width, &o.edge_length);
    } else if (name != "translate") {
      std::fprintf(stderr, "unknown variant '%s'\n", name.c_str());
      return 2;
    }
    AlgebraicGridMotion mo(g, w, cr, o);
    StructuredGrid out = g;
    int last_ok = 0, fold = 0;
    for (int am = 20; am <= 300; am += 10) {
      try {
        const auto c = mo.deform(field(am * 1e-3), out);
        std::array<int, 3> at{};
        const double skew = max_skew_deg(out, at);
        last_ok = am;
        if (std::getenv("VERBOSE"))
          std::printf("  %s a=%d mm: ratio %.3f at (%d,%d,%d), skew %.1f deg at (%d,%d,%d), wall skew %.1f deg\n", name.c_str(), am,
                      c.min_jinv_ratio, c.at[0], c.at[1], c.at[2], skew, at[0], at[1], at[2], wall_skew(out));
      } catch (const GridFoldError& e) {
        fold = am;
        std::printf("  %s folds at %d mm: %.120s\n", name.c_str(), am, e.what());
        break;
      }
    }
    const auto d = field(0.15);
    const int reps = grid == "coarse" ? 40 : 10;
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    for (int r = 0; r < reps; ++r) mo.deform_unchecked(d, out);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    const double ms = (static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 + static_cast<double>(c1.tv_nsec - c0.tv_nsec) * 1e-6) / reps;
    std::printf("%-16s %s %s: last valid %d mm, %s; %.2f ms CPU per deform\n", name.c_str(), grid.c_str(), shape.c_str(), last_ok,
                fold ? ("folds at " + std::to_string(fold) + " mm").c_str() : "no fold to 300 mm", ms);
  }
  return 0;
}
