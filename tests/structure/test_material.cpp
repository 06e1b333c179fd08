// Material validation: each invalid value is rejected with a message naming it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "structure_node/core/material.hpp"

using aero::structure::ShellMaterial;

namespace {
ShellMaterial steel() { return {2.0684e11, 0.25, 8.89e-4, 7833.4}; }

std::string error_of(const ShellMaterial& m) {
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ShellMaterial, AcceptsSteel) { EXPECT_NO_THROW(steel().validate()); }

TEST(ShellMaterial, RejectsEachInvalidValueByName) {
  auto m = steel();
  m.youngs_modulus_pa = 0.0;
  EXPECT_NE(error_of(m).find("Young's modulus"), std::string::npos) << error_of(m);
  m = steel();
  m.poisson_ratio = 0.5;
  EXPECT_NE(error_of(m).find("Poisson's ratio"), std::string::npos);
  m.poisson_ratio = -1.0;
  EXPECT_NE(error_of(m).find("(-1, 0.5)"), std::string::npos);
  m = steel();
  m.thickness_m = -1e-3;
  EXPECT_NE(error_of(m).find("thickness"), std::string::npos);
  m = steel();
  m.density_kg_m3 = 0.0;
  EXPECT_NE(error_of(m).find("density"), std::string::npos);
}

TEST(ShellMaterial, PlateRigidity) {
  // D = E t^3 / (12 (1 - nu^2)) (Timoshenko & Woinowsky-Krieger, eq. 3).
  ShellMaterial m{12.0, 0.5 - 1e-12, 1.0, 1.0};
  m.poisson_ratio = 0.0;
  EXPECT_DOUBLE_EQ(m.flexural_rigidity_nm(), 1.0);
}
