#include "fluid_node/io/plot3d.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/error/failure.hpp"
#include "common/io/atomic_file.hpp"

namespace aero::fluid::io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Failure(ExitCode::input, "PLOT3D grid '" + path + "': " + what);
}

/// At most this many nodes [-]: 20 million, ten times the baseline grid and about what the fluid
/// node's 24 GiB machines hold (about 1 KiB a node with the implicit sweeps' work arrays).
constexpr std::size_t kMaxNodes = 20'000'000;

std::size_t check_sizes(const std::string& path, const std::array<int, 3>& n) {
  const std::string sizes = std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]);
  for (int d = 0; d < 3; ++d)
    if (n[static_cast<std::size_t>(d)] < 2 || n[static_cast<std::size_t>(d)] > 100000)
      fail(path, "implausible size " + sizes + " (single block, whole format, 3D expected; multi-block files are not supported)");
  const std::size_t np = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  if (np > kMaxNodes)
    fail(path, "size " + sizes + " is " + std::to_string(np) + " nodes, more than the " + std::to_string(kMaxNodes) +
                   " this solver takes");
  return np;
}

void check_finite(const std::string& path, const std::vector<double>& xyz) {
  for (std::size_t q = 0; q < xyz.size(); ++q)
    if (!std::isfinite(xyz[q]))
      fail(path, "coordinate " + std::to_string(q % 3) + " of node " + std::to_string(q / 3) +
                     " (0-based, i fastest) is not a finite number");
}

}  // namespace

Plot3dGrid read_plot3d(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec || std::filesystem::is_directory(path)) fail(path, "cannot open the file: check [fluid] grid_file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file: check [fluid] grid_file");
  std::int32_t marker = 0;
  in.read(reinterpret_cast<char*>(&marker), 4);
  Plot3dGrid g;
  if (in && marker == 12) {  // unformatted, sequential
    std::int32_t n[3] = {0, 0, 0};
    in.read(reinterpret_cast<char*>(n), 12);
    std::int32_t end = 0, start = 0;
    in.read(reinterpret_cast<char*>(&end), 4);
    if (!in || end != 12) fail(path, "corrupt first record (ni nj nk as int32 between two record markers 12)");
    g.n = {n[0], n[1], n[2]};
    const std::size_t np = check_sizes(path, g.n);
    in.read(reinterpret_cast<char*>(&start), 4);
    const std::uint64_t want = 3 * static_cast<std::uint64_t>(np) * 8;
    if (!in) fail(path, "truncated after the first record");
    if (start < 0 || static_cast<std::uint64_t>(start) != want)
      fail(path, "the coordinate record has " + std::to_string(start) + " bytes, expected " + std::to_string(want) +
                     " (double precision, no iblank)");
    if (file_bytes != 20 + want + 8)
      fail(path, "the file has " + std::to_string(file_bytes) + " bytes, expected " + std::to_string(20 + want + 8) +
                     " for " + std::to_string(np) + " nodes: truncated, or more than one block");
    std::vector<double> buf(3 * np);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * 8));
    std::int32_t tail = 0;
    in.read(reinterpret_cast<char*>(&tail), 4);
    if (!in) fail(path, "truncated coordinate record");
    if (tail != start) fail(path, "the coordinate record's closing marker is " + std::to_string(tail) + ", expected " + std::to_string(start));
    g.xyz.resize(3 * np);
    for (std::size_t p = 0; p < np; ++p)
      for (int c = 0; c < 3; ++c) g.xyz[3 * p + static_cast<std::size_t>(c)] = buf[static_cast<std::size_t>(c) * np + p];
    check_finite(path, g.xyz);
    return g;
  }
  in.close();
  std::ifstream txt(path);
  if (!(txt >> g.n[0] >> g.n[1] >> g.n[2])) fail(path, "cannot read the three sizes ni nj nk");
  const std::size_t np = check_sizes(path, g.n);
  // Each coordinate takes at least two characters ("0 "): a short file is refused before the
  // coordinates' memory is taken.
  if (file_bytes < 2 * 3 * np)
    fail(path, "truncated: " + std::to_string(file_bytes) + " bytes cannot hold the " + std::to_string(3 * np) +
                   " coordinates of " + std::to_string(np) + " nodes");
  g.xyz.resize(3 * np);
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < np; ++p)
      if (!(txt >> g.xyz[3 * p + static_cast<std::size_t>(c)]))
        fail(path, "truncated or not a number: expected " + std::to_string(3 * np) + " coordinates, coordinate " +
                       std::to_string(c * np + p + 1) + " is missing or unreadable");
  std::string extra;
  if (txt >> extra) fail(path, "text after the " + std::to_string(3 * np) + " coordinates ('" + extra.substr(0, 20) + "'): more than one block?");
  check_finite(path, g.xyz);
  return g;
}

void write_plot3d(const std::string& path, const Plot3dGrid& g, Plot3dForm form) {
  const std::size_t np = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]);
  if (g.xyz.size() != 3 * np) throw std::invalid_argument("write_plot3d: coordinate count does not match the sizes");
  if (form == Plot3dForm::formatted) {
    ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
      o << g.n[0] << ' ' << g.n[1] << ' ' << g.n[2] << '\n'
        << std::setprecision(17);
      for (int c = 0; c < 3; ++c)
        for (std::size_t p = 0; p < np; ++p) o << g.xyz[3 * p + static_cast<std::size_t>(c)] << (p % 4 == 3 ? '\n' : ' ');
      o << '\n';
    });
    return;
  }
  ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
    auto i32 = [&](std::int32_t v) { o.write(reinterpret_cast<const char*>(&v), 4); };
    i32(12);
    i32(g.n[0]);
    i32(g.n[1]);
    i32(g.n[2]);
    i32(12);
    const auto bytes = static_cast<std::int32_t>(3 * np * 8);
    i32(bytes);
    for (int c = 0; c < 3; ++c)
      for (std::size_t p = 0; p < np; ++p) o.write(reinterpret_cast<const char*>(&g.xyz[3 * p + static_cast<std::size_t>(c)]), 8);
    i32(bytes);
  });
}

}  // namespace aero::fluid::io
