#pragma once
// Element quality measures of four-node shells (for the log; thresholds are the user's call).
#include "structure_node/core/element_types.hpp"
#include "structure_node/core/shell_mesh.hpp"

namespace aero::structure {

struct ElementQuality {
  double aspect_ratio = 1.0;    ///< longest / shortest edge [-] (1 for a square)
  double skew_deg = 0.0;        ///< |90 deg - angle between the two lines joining opposite edge midpoints| [deg]
  double warping = 0.0;         ///< max node distance from the mean plane / sqrt(area) [-] (0 when flat)
  double jacobian_ratio = 1.0;  ///< min / max det J over the corners [-] (1 for a parallelogram)
};

ElementQuality element_quality(const QuadXYZ& X);

struct QualityStat {
  double min = 0.0, mean = 0.0, max = 0.0;
  int worst = -1;  ///< element index of the worst value
};

struct MeshQuality {
  QualityStat aspect_ratio, skew_deg, warping, jacobian_ratio;
};

/// Statistics of every element's quality (worst: max for the first three, min for the Jacobian ratio).
MeshQuality mesh_quality(const ShellMesh& mesh);

}  // namespace aero::structure
