#include "coupler_node/core/mapping/interface_mapping.hpp"

#include <sstream>
#include <stdexcept>

namespace aero::coupler {

InterfaceMapping::InterfaceMapping(const PointMatrix& source, const PointMatrix& target,
                                   const MappingOptions& options)
    : ns_(source.rows()), nt_(target.rows()), application_(options.application) {
  check_points_finite(source, "source interface mesh");
  check_points_finite(target, "target interface mesh");
  coincidence_ = match_coincident_points(source, target, options.coincidence_tolerance_m);
  if (options.method == MappingMethod::kIdentity && !coincidence_.coincident) {
    throw std::invalid_argument("identity mapping requested but the interface meshes are " +
                                coincidence_.summary() +
                                "; use the thin-plate-spline mapping or a larger tolerance");
  }
  switch (options.method) {
    case MappingMethod::kIdentity:
      method_ = MappingMethod::kIdentity;
      return;
    case MappingMethod::kThinPlateSpline:
    case MappingMethod::kPartitionOfUnity:
      method_ = options.method;
      break;
    case MappingMethod::kAutomatic: {
      const bool dense_fits = ns_ <= options.dense_max_source_points &&
                              static_cast<double>(ns_) * static_cast<double>(nt_) <= options.dense_max_matrix_entries;
      method_ = coincidence_.coincident ? MappingMethod::kIdentity
                : dense_fits            ? MappingMethod::kThinPlateSpline
                                        : MappingMethod::kPartitionOfUnity;
      if (method_ == MappingMethod::kIdentity) return;
      break;
    }
  }

  frame_ = fit_planar_frame(source, "source interface mesh");
  target_plane_ = frame_.to_plane(target);
  if (method_ == MappingMethod::kPartitionOfUnity) {
    pu_ = std::make_unique<PartitionOfUnityInterpolation>(frame_.to_plane(source), target_plane_,
                                                          options.partition_of_unity);
    target_plane_.resize(0, 2);  // held in H
    return;
  }
  tps_ = std::make_unique<ThinPlateSpline>(frame_.to_plane(source));
  if (application_ == TpsApplication::kPrecomputedMatrix) {
    ht_ = tps_->interpolation_matrix_transpose(target_plane_);
  }
}

std::string InterfaceMapping::description() const {
  std::ostringstream s;
  if (method_ == MappingMethod::kIdentity) {
    s << "identity mapping, " << coincidence_.summary();
  } else if (method_ == MappingMethod::kPartitionOfUnity) {
    const PartitionOfUnityStats& st = pu_->stats();
    s << "partition-of-unity thin-plate-spline mapping " << ns_ << " -> " << nt_ << " points ("
      << st.patches << " patches of " << st.mean_points_per_patch << " points on average, at most "
      << st.max_points_per_patch << ", " << st.enlarged_patches << " enlarged; " << st.mean_patches_per_target
      << " patches a target point; sparse H of " << st.nonzeros << " entries, " << st.bytes / 1048576.0
      << " MB), fitted plane: out-of-plane RMS " << frame_.out_of_plane_rms_m << " m, radius " << frame_.scale_m
      << " m; meshes " << coincidence_.summary();
  } else {
    s << "thin-plate-spline mapping " << ns_ << " -> " << nt_ << " points ("
      << (application_ == TpsApplication::kPrecomputedMatrix ? "precomputed matrix"
                                                             : "applied on the fly")
      << "), fitted plane: out-of-plane RMS " << frame_.out_of_plane_rms_m << " m, radius "
      << frame_.scale_m << " m; meshes " << coincidence_.summary();
  }
  return s.str();
}

Eigen::MatrixXd InterfaceMapping::map_consistent(const Eigen::MatrixXd& source_values) const {
  if (source_values.rows() != ns_) {
    throw std::invalid_argument("map_consistent: " + std::to_string(source_values.rows()) +
                                " rows of values for " + std::to_string(ns_) + " source points");
  }
  if (method_ == MappingMethod::kIdentity) {
    Eigen::MatrixXd out(nt_, source_values.cols());
    for (Eigen::Index i = 0; i < nt_; ++i) {
      out.row(i) = source_values.row(coincidence_.source_of_target[static_cast<std::size_t>(i)]);
    }
    return out;
  }
  if (method_ == MappingMethod::kPartitionOfUnity) return pu_->apply(source_values);
  if (application_ == TpsApplication::kPrecomputedMatrix) {
    // (f^T H^T)^T rather than (H^T)^T f: Eigen's product with the large operand untransposed on
    // the right is about 8 times faster here (3600 x 15369, 6 columns: 91 vs 732 ms, 1 core).
    const Eigen::MatrixXd out_t = source_values.transpose() * ht_;
    return out_t.transpose();
  }
  return tps_->evaluate(tps_->fit(source_values), target_plane_);
}

Eigen::MatrixXd InterfaceMapping::map_conservative(const Eigen::MatrixXd& target_values) const {
  if (target_values.rows() != nt_) {
    throw std::invalid_argument("map_conservative: " + std::to_string(target_values.rows()) +
                                " rows of values for " + std::to_string(nt_) + " target points");
  }
  if (method_ == MappingMethod::kIdentity) {
    Eigen::MatrixXd out(ns_, target_values.cols());
    for (Eigen::Index i = 0; i < nt_; ++i) {
      out.row(coincidence_.source_of_target[static_cast<std::size_t>(i)]) = target_values.row(i);
    }
    return out;
  }
  if (method_ == MappingMethod::kPartitionOfUnity) return pu_->apply_transpose(target_values);
  if (application_ == TpsApplication::kPrecomputedMatrix) {
    return ht_ * target_values;
  }
  return tps_->apply_transpose(target_plane_, target_values);
}

}  // namespace aero::coupler
