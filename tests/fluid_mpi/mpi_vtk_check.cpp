// The flow output on several MPI ranks (docs/fluid.md, "Parallel (MPI)", VTK output): every rank
// writes its piece (write_flow_vts_piece: owned nodes and the face shared with the next block),
// rank 0 the .pvts (write_flow_pvts), the files the fluid node writes at a VTK step; against the
// one-process file of the same flow (write_flow_vts of the whole grid).
//
//   mpirun -np N fluid_mpi_vtk_check CASE.toml DIR [PxQxR|auto]
//
// The flow: the case's grid (whole-grid coordinates, each rank takes its extended box as the node
// does after the grid motion) with a smooth non-uniform state and grid velocity (analytic in the
// coordinates, so the velocity's curl and every field vary from node to node). Rank 0 writes
// DIR/whole.vts with one process's writer; every rank its piece of DIR/flow_step_000001.pvts
// from its block solver. Rank 0 then parses what was written and checks:
//  - the .pvts: WholeExtent = the grid, the field names and components of whole.vts, one piece a
//    rank, each piece's Extent and Source;
//  - coverage: every cell of the grid lies in exactly one piece (adjacent pieces share one face
//    of nodes and no cell) and every node in at least one;
//  - every piece file: its WholeExtent and Piece Extent those of the .pvts, and at every node of
//    the piece every field value and the coordinates the same text as whole.vts at that node
//    (the same doubles written the same way: equal, not close).
// Prints the pieces and the counts; exit 0 when all hold, 1 otherwise.
#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/config/case_config.hpp"
#include "fluid_node/case_setup.hpp"
#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/conserved.hpp"

namespace aero::fluid {
namespace {

namespace fs = std::filesystem;

/// What the check reads of a VTK XML file it wrote: attributes and the ASCII values of each
/// DataArray / PDataArray ("Points" for the coordinates), as their text.
struct VtkText {
  std::string text;
  [[nodiscard]] std::string attribute(const std::string& tag, const std::string& name, std::size_t from = 0) const {
    const std::size_t t = text.find("<" + tag, from);
    if (t == std::string::npos) return {};
    const std::size_t end = text.find('>', t);
    const std::size_t a = text.find(" " + name + "=\"", t);
    if (a == std::string::npos || a > end) return {};
    const std::size_t v = a + name.size() + 3;
    return text.substr(v, text.find('"', v) - v);
  }
};

VtkText read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return {s.str()};
}

struct Array {
  int ncomp = 1;
  std::vector<std::string> values;
};

/// The DataArrays of a .vts: name -> values ("Points": the coordinates).
std::map<std::string, Array> data_arrays(const VtkText& v) {
  std::map<std::string, Array> out;
  bool in_points = false;
  for (std::size_t at = v.text.find('<'); at != std::string::npos; at = v.text.find('<', at + 1)) {
    if (v.text.compare(at, 8, "<Points>") == 0) in_points = true;
    if (v.text.compare(at, 10, "<DataArray") != 0) continue;
    const std::size_t head_end = v.text.find('>', at);
    const std::string head = v.text.substr(at, head_end - at);
    const auto attr = [&](const std::string& n) {
      const std::size_t a = head.find(" " + n + "=\"");
      return a == std::string::npos ? std::string() : head.substr(a + n.size() + 3, head.find('"', a + n.size() + 3) - a - n.size() - 3);
    };
    Array arr;
    arr.ncomp = std::stoi(attr("NumberOfComponents"));
    const std::size_t body_end = v.text.find("</DataArray>", head_end);
    std::istringstream body(v.text.substr(head_end + 1, body_end - head_end - 1));
    for (std::string tok; body >> tok;) arr.values.push_back(tok);
    out[in_points ? std::string("Points") : attr("Name")] = std::move(arr);
    at = body_end;
  }
  return out;
}

std::array<int, 6> parse_extent(const std::string& s) {
  std::array<int, 6> e{0, -1, 0, -1, 0, -1};
  std::istringstream in(s);
  for (int& x : e) in >> x;
  return e;
}

/// A smooth non-uniform flow on the whole grid (non-dimensional): density, velocity and pressure
/// varying with the coordinates, and a grid velocity.
void analytic_flow(const StructuredGrid& g, double gamma, double mach, std::vector<double>& u, std::vector<double>& gv) {
  const std::size_t np = g.points();
  u.resize(kNumCons * np);
  gv.resize(3 * np);
  for (std::size_t q = 0; q < np; ++q) {
    const double x = g.xyz[3 * q], y = g.xyz[3 * q + 1], z = g.xyz[3 * q + 2];
    const Primitive w{1.0 + 0.1 * std::sin(3.0 * x) * std::cos(2.0 * y), 1.0 + 0.05 * std::sin(2.0 * z + y),
                      0.05 * std::cos(3.0 * x + z), 0.05 * std::sin(x * y + 0.5 * z),
                      (1.0 + 0.1 * std::cos(z + 0.3 * x)) / (gamma * mach * mach)};
    to_conserved(w, gamma, u.data() + kNumCons * q);
    gv[3 * q] = 0.01 * std::sin(x);
    gv[3 * q + 1] = 0.02 * std::cos(y + z);
    gv[3 * q + 2] = 0.03 * z * x;
  }
}

int check(const std::string& case_file, const fs::path& dir, const std::string& choice) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const config::CaseConfig cfg = config::load_case_config(case_file);
  const StructuredGrid g = make_case_grid(cfg);
  const BlockDecomposition dec = decompose(g, size, parse_decomposition(choice));
  std::vector<double> u, gv;
  analytic_flow(g, cfg.case_.gamma, cfg.case_.mach, u, gv);
  const std::string stem = "flow_step_000001";
  if (rank == 0) {
    fs::create_directories(dir);
    EulerSolver whole(g, make_scheme_parameters(cfg), case_free_stream(cfg));
    whole.state() = u;
    write_flow_vts((dir / "whole.vts").string(), whole, cfg, &gv);
    std::printf("decomposition %s\n", dec.describe().c_str());
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // This rank's block, as the node holds it: the extended box of the whole grid and state.
  const IndexBox ext = dec.extended(rank);
  EulerSolver block(block_grid(g, ext), make_scheme_parameters(cfg), case_free_stream(cfg));
  copy_box_to_block(g.n, u.data(), ext, kNumCons, block.state().data());
  std::vector<double> block_gv(3 * ext.points());
  copy_box_to_block(g.n, gv.data(), ext, 3, block_gv.data());
  write_flow_vts_piece((dir / flow_piece_file(stem, rank)).string(), block, cfg, &block_gv, dec, rank);
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank != 0) return 0;
  write_flow_pvts((dir / (stem + ".pvts")).string(), dec, stem);

  int failures = 0;
  const auto fail = [&](const std::string& what) {
    if (++failures <= 20) std::printf("FAIL: %s\n", what.c_str());
  };
  const VtkText wtext = read_text(dir / "whole.vts");
  const auto whole = data_arrays(wtext);
  const VtkText p = read_text(dir / (stem + ".pvts"));
  const std::string whole_ext = "0 " + std::to_string(g.n[0] - 1) + " 0 " + std::to_string(g.n[1] - 1) + " 0 " + std::to_string(g.n[2] - 1);
  if (p.attribute("VTKFile", "type") != "PStructuredGrid") fail(".pvts: VTKFile type is not PStructuredGrid");
  if (p.attribute("PStructuredGrid", "WholeExtent") != whole_ext) fail(".pvts: WholeExtent " + p.attribute("PStructuredGrid", "WholeExtent"));
  // The fields the .pvts announces: those of whole.vts, with their components.
  std::size_t announced = 0;
  for (std::size_t at = p.text.find("<PDataArray"); at != std::string::npos; at = p.text.find("<PDataArray", at + 1)) {
    const std::string name = p.attribute("PDataArray", "Name", at);
    const int nc = std::stoi(p.attribute("PDataArray", "NumberOfComponents", at));
    const std::string key = name.empty() ? "Points" : name;
    ++announced;
    if (!whole.count(key) || whole.at(key).ncomp != nc) fail(".pvts announces " + key + " (" + std::to_string(nc) + ") not in whole.vts");
  }
  if (announced != whole.size()) fail(".pvts announces " + std::to_string(announced) + " arrays, whole.vts has " + std::to_string(whole.size()));
  // The pieces.
  const std::size_t nc0 = static_cast<std::size_t>(g.n[0] - 1), nc1 = static_cast<std::size_t>(g.n[1] - 1),
                    nc2 = static_cast<std::size_t>(g.n[2] - 1);
  std::vector<int> cell_count(nc0 * nc1 * nc2, 0), node_count(g.points(), 0);
  int pieces = 0;
  std::size_t values_compared = 0, values_differing = 0;
  for (std::size_t at = p.text.find("<Piece"); at != std::string::npos; at = p.text.find("<Piece", at + 1), ++pieces) {
    const std::array<int, 6> e = parse_extent(p.attribute("Piece", "Extent", at));
    const std::string source = p.attribute("Piece", "Source", at);
    std::printf("piece %d: extent %d-%d x %d-%d x %d-%d, %s\n", pieces, e[0], e[1], e[2], e[3], e[4], e[5], source.c_str());
    if (source != flow_piece_file(stem, pieces)) fail("piece " + std::to_string(pieces) + ": Source " + source);
    for (int k = e[4]; k <= e[5]; ++k)
      for (int j = e[2]; j <= e[3]; ++j)
        for (int i = e[0]; i <= e[1]; ++i) {
          ++node_count[static_cast<std::size_t>(i) + static_cast<std::size_t>(g.n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(k))];
          if (i < e[1] && j < e[3] && k < e[5])
            ++cell_count[static_cast<std::size_t>(i) + nc0 * (static_cast<std::size_t>(j) + nc1 * static_cast<std::size_t>(k))];
        }
    const VtkText v = read_text(dir / source);
    if (v.attribute("StructuredGrid", "WholeExtent") != whole_ext) fail(source + ": WholeExtent " + v.attribute("StructuredGrid", "WholeExtent"));
    if (parse_extent(v.attribute("Piece", "Extent")) != e) fail(source + ": Piece Extent " + v.attribute("Piece", "Extent"));
    const auto arrays = data_arrays(v);
    if (arrays.size() != whole.size()) fail(source + ": " + std::to_string(arrays.size()) + " arrays");
    const int ni = e[1] - e[0] + 1, nj = e[3] - e[2] + 1, nk = e[5] - e[4] + 1;
    for (const auto& [name, a] : arrays) {
      if (!whole.count(name)) {
        fail(source + ": array " + name + " not in whole.vts");
        continue;
      }
      const Array& w = whole.at(name);
      const std::size_t c = static_cast<std::size_t>(a.ncomp);
      if (a.ncomp != w.ncomp || a.values.size() != c * static_cast<std::size_t>(ni) * nj * nk) {
        fail(source + ": array " + name + " has " + std::to_string(a.values.size()) + " values");
        continue;
      }
      for (int k = 0; k < nk; ++k)
        for (int j = 0; j < nj; ++j)
          for (int i = 0; i < ni; ++i) {
            const std::size_t lq = static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(nj) * static_cast<std::size_t>(k));
            const std::size_t gq = static_cast<std::size_t>(i + e[0]) + static_cast<std::size_t>(g.n[0]) * (static_cast<std::size_t>(j + e[2]) + static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(k + e[4]));
            for (std::size_t cc = 0; cc < c; ++cc) {
              ++values_compared;
              if (a.values[c * lq + cc] != w.values[c * gq + cc]) {
                ++values_differing;
                fail(source + ": " + name + " at node (" + std::to_string(i + e[0]) + ", " + std::to_string(j + e[2]) + ", " +
                     std::to_string(k + e[4]) + "): " + a.values[c * lq + cc] + " against " + w.values[c * gq + cc]);
              }
            }
          }
    }
  }
  if (pieces != size) fail(std::to_string(pieces) + " pieces for " + std::to_string(size) + " ranks");
  std::size_t cells_not_once = 0, nodes_missing = 0;
  for (int n : cell_count) cells_not_once += n != 1;
  for (int n : node_count) nodes_missing += n == 0;
  if (cells_not_once) fail(std::to_string(cells_not_once) + " cells not in exactly one piece");
  if (nodes_missing) fail(std::to_string(nodes_missing) + " nodes in no piece");
  std::printf("%d pieces: %zu cells each in one piece (%zu not), %zu nodes missing; %zu values compared with whole.vts, %zu differ\n",
              pieces, cell_count.size() - cells_not_once, cells_not_once, nodes_missing, values_compared, values_differing);
  std::printf("%s\n", failures ? "FAILED" : "ok: the pieces join into the whole grid's file");
  return failures ? 1 : 0;
}

}  // namespace
}  // namespace aero::fluid

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: mpirun -np N fluid_mpi_vtk_check CASE.toml DIR [PxQxR|auto]\n");
    MPI_Finalize();
    return 2;
  }
  int rc = 1;
  try {
    rc = aero::fluid::check(argv[1], argv[2], argc > 3 ? argv[3] : "auto");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fluid_mpi_vtk_check: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return rc;
}
