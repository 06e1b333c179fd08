#pragma once
// PLOT3D grid files, single block, whole format (not planes), 3D, in either form:
//   formatted (ASCII):  ni nj nk, then all x (i fastest), all y, all z
//   unformatted (Fortran sequential, 4-byte record markers, double precision): record 1 = ni nj nk
//   as int32, record 2 = x, y, z as float64.
// Coordinates in the file are taken as they are (the fluid node expects root chords).
#include <string>
#include <vector>

#include <array>

namespace aero::fluid::io {

struct Plot3dGrid {
  std::array<int, 3> n{0, 0, 0};
  std::vector<double> xyz;  ///< 3 per node, node index i + ni (j + nj k)
};

enum class Plot3dForm { formatted,
                        unformatted };

/// Reads a grid; the form is detected (a binary file starts with the record marker 12).
/// Throws std::runtime_error naming the file and what is wrong (missing, truncated, bad sizes).
Plot3dGrid read_plot3d(const std::string& path);
/// Writes atomically (temporary file, then rename). Throws std::runtime_error.
void write_plot3d(const std::string& path, const Plot3dGrid& g, Plot3dForm form);

}  // namespace aero::fluid::io
