#include "plot3d.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace aero::fluid::io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("PLOT3D grid '" + path + "': " + what);
}

void check_sizes(const std::string& path, const std::array<int, 3>& n) {
  for (int d = 0; d < 3; ++d)
    if (n[static_cast<std::size_t>(d)] < 2 || n[static_cast<std::size_t>(d)] > 100000)
      fail(path, "implausible size " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) +
                     " (single block, whole format, 3D expected; multi-block files are not supported)");
}

}  // namespace

Plot3dGrid read_plot3d(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file: check [fluid] grid_file");
  std::int32_t marker = 0;
  in.read(reinterpret_cast<char*>(&marker), 4);
  Plot3dGrid g;
  if (in && marker == 12) {  // unformatted, sequential
    std::int32_t n[3];
    in.read(reinterpret_cast<char*>(n), 12);
    std::int32_t end = 0, start = 0;
    in.read(reinterpret_cast<char*>(&end), 4);
    g.n = {n[0], n[1], n[2]};
    check_sizes(path, g.n);
    const std::size_t np = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]);
    in.read(reinterpret_cast<char*>(&start), 4);
    if (!in || end != 12) fail(path, "corrupt first record");
    if (static_cast<std::size_t>(start) != 3 * np * 8)
      fail(path, "the coordinate record has " + std::to_string(start) + " bytes, expected " + std::to_string(3 * np * 8) +
                     " (double precision, no iblank)");
    std::vector<double> buf(3 * np);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * 8));
    if (!in) fail(path, "truncated coordinate record");
    g.xyz.resize(3 * np);
    for (std::size_t p = 0; p < np; ++p)
      for (int c = 0; c < 3; ++c) g.xyz[3 * p + static_cast<std::size_t>(c)] = buf[static_cast<std::size_t>(c) * np + p];
    return g;
  }
  in.close();
  std::ifstream txt(path);
  if (!(txt >> g.n[0] >> g.n[1] >> g.n[2])) fail(path, "cannot read the three sizes ni nj nk");
  check_sizes(path, g.n);
  const std::size_t np = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]);
  g.xyz.resize(3 * np);
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < np; ++p)
      if (!(txt >> g.xyz[3 * p + static_cast<std::size_t>(c)]))
        fail(path, "truncated: expected " + std::to_string(3 * np) + " coordinates");
  return g;
}

void write_plot3d(const std::string& path, const Plot3dGrid& g, Plot3dForm form) {
  const std::size_t np = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]);
  if (g.xyz.size() != 3 * np) throw std::invalid_argument("write_plot3d: coordinate count does not match the sizes");
  if (form == Plot3dForm::formatted) {
    write_atomically(path, [&](std::ostream& o) {
      o << g.n[0] << ' ' << g.n[1] << ' ' << g.n[2] << '\n' << std::setprecision(17);
      for (int c = 0; c < 3; ++c)
        for (std::size_t p = 0; p < np; ++p) o << g.xyz[3 * p + static_cast<std::size_t>(c)] << (p % 4 == 3 ? '\n' : ' ');
      o << '\n';
    });
    return;
  }
  write_atomically(path, [&](std::ostream& o) {
    auto i32 = [&](std::int32_t v) { o.write(reinterpret_cast<const char*>(&v), 4); };
    i32(12);
    i32(g.n[0]); i32(g.n[1]); i32(g.n[2]);
    i32(12);
    const auto bytes = static_cast<std::int32_t>(3 * np * 8);
    i32(bytes);
    for (int c = 0; c < 3; ++c)
      for (std::size_t p = 0; p < np; ++p) o.write(reinterpret_cast<const char*>(&g.xyz[3 * p + static_cast<std::size_t>(c)]), 8);
    i32(bytes);
  }, true);
}

}  // namespace aero::fluid::io
