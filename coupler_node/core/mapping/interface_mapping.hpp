#pragma once
// Mapping of fields between two interface meshes: identity where the meshes match, otherwise
// the thin-plate spline (paper section 3; Beckert & Wendland 2001): dense for small meshes,
// localised by a partition of unity (partition_of_unity.hpp) for large ones.
//
// A mapping is built from a SOURCE mesh to a TARGET mesh on their undeformed positions:
//   consistent    f_target = H f_source        (values: displacements, rotations, pressures)
//   conservative  F_source = H^T F_target      (forces: sum F and sum x × F are preserved)
// with H the thin-plate-spline interpolation matrix (thin_plate_spline.hpp), the sparse
// partition-of-unity one (partition_of_unity.hpp) or the permutation of identity_mapping.hpp.
// For the coupler:
//   structure -> fluid   InterfaceMapping s2f(structure, fluid):  d_f = s2f.map_consistent(d_s)
//   fluid -> structure   InterfaceMapping f2s(fluid, structure):  p_s = f2s.map_consistent(p_f)
//   forces, conserving   F_s = s2f.map_conservative(F_f)   (transpose of the displacement map)
//
// Field layout: one row per point, one column per component, mapped component by component,
// e.g. (ux, uy, uz [m], theta_x, theta_y, theta_z [rad]) as 6 columns, or a pressure [Pa] as one.
// Data that arrive interleaved (d0x, d0y, d0z, d1x, ...) are viewed without a copy as
//   Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>>(ptr, n, 6).
#include <memory>
#include <string>

#include "coupler_node/core/mapping/identity_mapping.hpp"
#include "coupler_node/core/mapping/interface_points.hpp"
#include "coupler_node/core/mapping/partition_of_unity.hpp"
#include "coupler_node/core/mapping/planar_frame.hpp"
#include "coupler_node/core/mapping/thin_plate_spline.hpp"

namespace aero::coupler {

enum class MappingMethod {
  kAutomatic,        ///< identity when coincident; else the dense TPS when small (MappingOptions), else the partition of unity
  kIdentity,         ///< require coincident meshes; throw with the coincidence report otherwise
  kThinPlateSpline,  ///< always the dense thin-plate spline (also for matching meshes)
  kPartitionOfUnity  ///< always the partition-of-unity thin-plate spline (also for matching meshes)
};

/// How the thin-plate spline is applied at every map call.
enum class TpsApplication {
  kPrecomputedMatrix,  ///< form H once (2 n^2 m flops, n m doubles); a call is one product
  kOnTheFly            ///< keep only the factorization; a call costs O(n m) kernel evaluations
};

struct MappingOptions {
  MappingMethod method = MappingMethod::kAutomatic;
  double coincidence_tolerance_m = 1.0e-8;                          ///< points closer than this coincide [m]
  TpsApplication application = TpsApplication::kPrecomputedMatrix;  ///< dense TPS only
  PartitionOfUnityOptions partition_of_unity;                       ///< partition of unity only
  /// kAutomatic takes the dense TPS for non-coincident meshes when the source mesh has at most
  /// this many points and the dense matrix H (source x target doubles) at most
  /// dense_max_matrix_entries entries (4e6: 32 MB; the factorization holds source^2 doubles
  /// besides), the partition of unity otherwise.
  Eigen::Index dense_max_source_points = 2000;
  double dense_max_matrix_entries = 4.0e6;
};

class InterfaceMapping {
 public:
  /// Builds the mapping from source (ns x 3) to target (nt x 3) points [m]. Throws
  /// std::invalid_argument with a message naming the mesh and point for degenerate input:
  /// empty or non-finite coordinates, fewer than 3 non-collinear source points, duplicate
  /// source points, or (kIdentity) meshes that are not coincident; for the partition of unity
  /// also a target point outside every patch (partition_of_unity.hpp).
  InterfaceMapping(const PointMatrix& source, const PointMatrix& target,
                   const MappingOptions& options = {});

  [[nodiscard]] bool is_identity() const { return method_ == MappingMethod::kIdentity; }
  /// The method built: kIdentity, kThinPlateSpline or kPartitionOfUnity (never kAutomatic).
  [[nodiscard]] MappingMethod method() const { return method_; }
  [[nodiscard]] Eigen::Index source_size() const { return ns_; }
  [[nodiscard]] Eigen::Index target_size() const { return nt_; }
  /// The coincidence test, always run (also when the TPS is chosen).
  [[nodiscard]] const CoincidenceReport& coincidence() const { return coincidence_; }
  /// The partition of unity's figures (patches, entries and storage of H); all zero for the
  /// other methods.
  [[nodiscard]] PartitionOfUnityStats partition_of_unity_stats() const { return pu_ ? pu_->stats() : PartitionOfUnityStats{}; }
  /// One line for the coupler's log: the method, sizes and the coincidence or plane-fit figures.
  [[nodiscard]] std::string description() const;

  /// f_target = H f_source: source_values (ns x k) -> (nt x k).
  [[nodiscard]] Eigen::MatrixXd map_consistent(const Eigen::MatrixXd& source_values) const;
  /// F_source = H^T F_target: target_values (nt x k) -> (ns x k).
  [[nodiscard]] Eigen::MatrixXd map_conservative(const Eigen::MatrixXd& target_values) const;

 private:
  Eigen::Index ns_ = 0, nt_ = 0;
  MappingMethod method_ = MappingMethod::kIdentity;
  CoincidenceReport coincidence_;
  PlanarFrame frame_;
  TpsApplication application_ = TpsApplication::kPrecomputedMatrix;
  std::unique_ptr<ThinPlateSpline> tps_;
  Eigen::MatrixX2d target_plane_;  ///< target points in the source's in-plane coordinates
  Eigen::MatrixXd ht_;             ///< H^T (ns x nt) when precomputed
  std::unique_ptr<PartitionOfUnityInterpolation> pu_;
};

}  // namespace aero::coupler
