#pragma once
// Algebraic deformation of the H-H wing grid after Melville, Morton & Rizzetta (AIAA 97-2039,
// 1997), as used by the paper (section 2.2): the wing-surface displacement is spread over the
// wing plane and then blended to zero toward the outer boundaries along the grid lines.
//
//  1. Wing plane (the slot planes k_lower and k_lower + 1, which move together so the slot and
//     the wake cut stay closed): on the planform [i0, i1] x [j0, j1] the displacement is the
//     surface displacement. Off it, along the i lines (upstream of the leading edge, into the
//     wake) and then along the j lines (beyond the tip, all i), it is the cubic Hermite blend
//        d(s) = h00(s) d_e + h10(s) L (dd/ds)_e,   h00 = 1 - 3s^2 + 2s^3,  h10 = s (1 - s)^2,
//     of the edge value d_e and its outward arc-length slope (one-sided, from the last two edge
//     nodes), s in [0, 1] the arc length from the edge over the length L of the line to the
//     boundary in the reference grid. The extension is C1 across the planform edges and vanishes
//     with zero slope at the inflow, outflow and span boundaries.
//  2. Off the wing plane, along each zeta line: x = x_ref + h00(s) d_plane, s the arc length from
//     the wing plane over the length of the line to the lower (upper) boundary. h00 has zero
//     slope at s = 0, so the cells next to the wall translate almost rigidly and keep their
//     spacing (clustering) to O(s^2); the outer boundaries do not move.
//  The root plane j = 0 (symmetry) gets no y displacement, so its nodes stay in the plane; the
//  same for the far spanwise face when it is a symmetry plane (full-span plate, quasi-2D, where
//  the wing plane reaches j = n1 - 1 and there is no extension beyond the tip).
//
// Displacements arrive in metres at the wing-surface points (ordered j-major like
// geometry::wing_surface_points: point (i - i0) + n_chord (j - j0)) and are divided by the root
// chord here. Every deformation is checked: the smallest node volume 1/J (central differences,
// one-sided at faces and across the slot, as in metrics.cpp) is returned, and a non-positive one
// throws GridFoldError naming the node, its position and the displacement that caused it.
#include <array>
#include <stdexcept>
#include <vector>

#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

/// Thrown when a deformation folds the grid; what() names the node, x, and the displacement.
class GridFoldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The wing plane: the slot rectangle [i0, i1] x [j0, j1] between k_lower and k_lower + 1 (the
/// grid's Slot; a grid without wing can name the same rectangle to be deformed like one).
using WingPlane = Slot;

/// How the wing-plane displacement is spread into the grid (see the file comment). kTranslate is
/// the scheme described above (Melville et al. 1997): Hermite extension beyond the edges, every
/// zeta line translated by its wing-plane node's displacement. kTurn keeps the near-wall cells
/// attached to the deformed surface at large slopes:
///  - beyond the edges, a monotone decay with a bounded slope continuation instead of the
///    Hermite slope term (which lifts the planes outboard of the tip to about 1.5 times the tip
///    deflection): d(x) = h00(s) [d_e + (dd/dx)_e l_e (1 - exp(-x / l_e))], x the arc length from
///    the edge, so d stays C1 at the edge and exceeds d_e by at most |dd/dx|_e l_e;
///  - along each zeta line the offset from its wing-plane node is also turned with the wing:
///    x = x_ref + h00(s) d_plane + h00(min(1, z / l_r)) (R - I)(x_ref - x_plane,ref), z the
///    distance from the plane, so grid lines leave the wall along its normal and blend back into
///    pure translation at the distance l_r. On the planform R is the smallest rotation that takes
///    the reference normal of the wing surface to the deformed one; beyond the edges its rotation
///    vector decays as h00(min(1, x / l_r)) along the same lines as the displacement, so that the
///    turn varies no faster than over l_r (a faster change folds the turned lines).
/// kDiffuse keeps the near-wall turn and makes the displacement's gradients decay with the
/// distance from the wing plane, as those of a harmonic extension do (the Poisson kernel of the
/// half space spreads the boundary data over a width ~ z at the distance z):
///  - the turned offset never turns back: x_ref - x_plane,ref (unit vector e, distance z) is turned
///    by R over the distance G(z) = l_r phi(z / l_r), phi(u) = u - u^3 + u^4 / 2 for u <= 1 and
///    1/2 beyond (phi' = h00 >= 0). The kTurn blend turns it back (G = z h00(z / l_r) falls beyond
///    z = l_r / 3), and in a bent plane with slope theta and curvature kappa the volume ratio is
///    about (1 - G kappa)(cos theta + G'(1 - cos theta)): G' < 0 folds the cells once
///    cos theta < -G'(1 - cos theta), at theta ~ 70 deg for the kTurn blend;
///  - the rotation continues ahead of the leading edge and into the wake with the displacement's
///    own factor h00(s) (the plane there carries the edge's bending; a rotation that decays over
///    l_r while the plane does not shears the swept j lines in y and folds them); beyond the tip it
///    decays over l_r as in kTurn;
///  - the field D(z) = d_plane + T(z), T(z) = (R - I) e G(z), is diffused laterally (in the i-j
///    surfaces, physical arc lengths) to a width sigma = a z, marched level by level away from the
///    plane: D_k = (I - t_k L_j)^-1 (I - t_k L_i)^-1 (D_{k-1} + T_k - T_{k-1}), L the second
///    difference along the grid line on nonuniform spacing and t_k = a^2 (z_k^2 - z_{k-1}^2) / 2
///    (one implicit heat step adds the variance 2 t, so the variances sum to (a z)^2: a discrete
///    heat-kernel (Gauss-Weierstrass) smoothing, each increment of the turn smoothed from the
///    level where it enters). The operator is an M-matrix with unit row sums: constant and linear
///    fields (rigid plunge, small pitch) pass unchanged away from the outer faces, no overshoot
///    (maximum principle); the end rows are held: the outer faces stay at zero, and the root
///    plane is smoothed along i only (its y displacement stays 0 on a symmetry plane);
///  - x = x_ref + h00(s) D_k (the outer boundaries stay fixed).
/// The line factorizations are computed once in the constructor (9 doubles per node).
enum class DeformationKind { kTranslate,
                             kTurn,
                             kDiffuse };

struct DeformationOptions {
  DeformationKind kind = DeformationKind::kTranslate;
  double edge_length = 0.05;      ///< l_e [root chords], kTurn/kDiffuse: slope continuation length beyond the edges
  double turn_length = 0.3;       ///< l_r [root chords], kTurn/kDiffuse: distance over which the grid lines turn
  double diffusion_width = 0.75;  ///< a [-], kDiffuse: lateral smoothing width per unit distance from the plane
};

/// Result of one deformation check.
struct DeformationCheck {
  double min_jinv = 0.0;                  ///< smallest node volume 1/J of the deformed grid [root chord^3]
  double min_jinv_ratio = 0.0;            ///< smallest ratio of deformed to reference 1/J [-]
  std::array<int, 3> at{0, 0, 0};         ///< node of the smallest ratio
  double max_surface_displacement = 0.0;  ///< largest |d| on the wing surface [root chords]
};

/// Smallest node volume 1/J of `g` and its node (no allocation; OpenMP over k).
double min_node_volume(const StructuredGrid& g, std::array<int, 3>& at);
/// Node volume 1/J at (i, j, k) with the differences of metrics.cpp.
double node_volume(const StructuredGrid& g, int i, int j, int k);
/// Largest skew of `g` [deg]: at each node the angle between the zeta grid line and the normal
/// of the xi-eta grid surface through it (0 for the undeformed H-H grid, whose zeta lines are
/// normal to the wing plane), and its node.
double max_skew_deg(const StructuredGrid& g, std::array<int, 3>& at);

class AlgebraicGridMotion {
 public:
  /// `reference`: the undeformed grid (coordinates in root chords); `plane`: the wing plane;
  /// `root_chord_m`: the length scale [m] of the incoming displacements.
  AlgebraicGridMotion(const StructuredGrid& reference, WingPlane plane, double root_chord_m,
                      DeformationOptions options = {});

  [[nodiscard]] int surface_points() const { return nc_ * ns_; }
  [[nodiscard]] int n_chord() const { return nc_; }
  [[nodiscard]] int n_span() const { return ns_; }
  [[nodiscard]] const WingPlane& plane() const { return plane_; }
  [[nodiscard]] const std::vector<double>& reference_coordinates() const { return x0_; }
  /// Size of the (whole) grid it deforms.
  [[nodiscard]] const std::array<int, 3>& grid_size() const { return n_; }
  [[nodiscard]] double root_chord_m() const { return cr_; }
  [[nodiscard]] const DeformationOptions& options() const { return opt_; }

  /// Sets out.xyz = reference + blended displacement of `surface_displacement_m` (3 per surface
  /// point [m]) and checks the result. Throws std::invalid_argument on a wrong size and
  /// GridFoldError on a non-positive volume (out.xyz then holds the folded grid).
  /// Allocation-free after the first call.
  DeformationCheck deform(const std::vector<double>& surface_displacement_m, StructuredGrid& out);
  /// deform() without the volume pass (for a caller that gets 1/J from the metric update anyway
  /// and calls check() only when that fails); min_jinv and min_jinv_ratio are left at 0.
  DeformationCheck deform_unchecked(const std::vector<double>& surface_displacement_m, StructuredGrid& out);
  /// The volume check of deform() on `g` (deformed by the last deform call); throws GridFoldError.
  DeformationCheck check(const StructuredGrid& g) const;
  /// Reference node volumes 1/J (per node).
  [[nodiscard]] const std::vector<double>& reference_volumes() const { return jinv0_; }

  /// Displacement of the wing plane after the last deform() (3 per plane node (i, j), i fastest)
  /// [root chords].
  [[nodiscard]] const std::vector<double>& plane_displacement() const { return dplane_; }

 private:
  struct Extension {                    ///< d(node) = a d(edge) + b (d(edge) - d(inner)); kTurn: omega(node) = r omega(edge)
    int node = 0, edge = 0, inner = 0;  // plane indices i + n0 j
    double a = 0.0, b = 0.0, r = 0.0;
  };
  /// The rotation of each wing-plane node (kTurn, kDiffuse): 9 per plane node (row-major R - I).
  void plane_rotations();
  /// kDiffuse: the turn increments and the line factorizations (constructor).
  void prepare_diffusion(const StructuredGrid& ref);
  /// kDiffuse: march D away from the plane and write out.xyz.
  void diffuse_blend(StructuredGrid& out);

  std::array<int, 3> n_{0, 0, 0};
  WingPlane plane_;
  DeformationOptions opt_;
  double cr_ = 1.0;
  int nc_ = 0, ns_ = 0;
  std::vector<double> x0_;     ///< reference coordinates, 3 per node
  std::vector<double> jinv0_;  ///< reference node volumes
  std::vector<double> sz_;     ///< arc-length fraction s of each node along its zeta line
  std::vector<double> omega_;  ///< kTurn: rotation vector (axis x angle) per plane node [rad]
  std::vector<double> rot_;    ///< kTurn: R - I per plane node (9, row-major)
  std::vector<Extension> ext_i_, ext_j_;
  // kDiffuse (per node; unused on the slot planes):
  std::vector<double> dturn_;   ///< G(z_k) e_k - G(z_{k-1}) e_{k-1}, 3 per node [root chords]
  std::vector<double> fac_i_;   ///< i-line factorization: a/pivot, 1/pivot, c/pivot (Thomas), 3 per node
  std::vector<double> fac_j_;   ///< j-line factorization, 3 per node
  std::vector<double> dlevel_;  ///< D of the level being marched, 3 per plane node
  std::vector<double> dplane_;  ///< 3 per plane node
  bool symmetry_root_ = false;  ///< symmetry plane at j = 0: no y displacement there
  bool symmetry_side_ = false;  ///< symmetry plane at j = n1 - 1 (quasi-2D plate)
};

}  // namespace aero::fluid
