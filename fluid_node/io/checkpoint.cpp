#include "checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "atomic_file.hpp"

namespace aero::fluid::io {
namespace {

constexpr char kMagic1[9] = "AEFLCKP1";
constexpr char kMagic[9] = "AEFLCKP2";
constexpr char kEnd[9] = "AEFLEND1";

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("fluid checkpoint '" + path + "': " + what);
}

template <class T>
void put(std::ostream& o, const T& v) { o.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
/// A hash as exactly 16 characters (padded with spaces).
void put_hash(std::ostream& o, const std::string& h) {
  std::string f = h.substr(0, 16);
  f.resize(16, ' ');
  o.write(f.data(), 16);
}
void put_array(std::ostream& o, const std::vector<double>& v) {
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
}

}  // namespace

void write_checkpoint(const std::string& path, const std::array<int, 3>& n, const CommittedState& s,
                      const CheckpointInfo& info) {
  const std::size_t np = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  if (s.un.size() != 5 * np || s.unm1.size() != 5 * np || s.xn.size() != 3 * np || s.xnm1.size() != 3 * np)
    throw std::invalid_argument("fluid checkpoint: the state does not match the grid size");
  write_atomically(path, [&](std::ostream& o) {
    o.write(kMagic, 8);
    for (int d = 0; d < 3; ++d) put(o, static_cast<std::int32_t>(n[static_cast<std::size_t>(d)]));
    put(o, static_cast<std::int64_t>(s.step));
    put(o, s.time);
    put(o, s.dt);
    put(o, static_cast<std::int32_t>(s.have_previous ? 1 : 0));
    put(o, info.mach);
    put(o, info.alpha_deg);
    put_hash(o, info.config_hash);
    put_hash(o, info.steady_flow_hash);
    put_array(o, s.un);
    put_array(o, s.unm1);
    put_array(o, s.xn);
    put_array(o, s.xnm1);
    o.write(kEnd, 8);
  }, true);
}

CommittedState read_checkpoint(const std::string& path, const std::array<int, 3>& n, CheckpointInfo* info) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file: check the restart path");
  char magic[8];
  in.read(magic, 8);
  const bool v1 = in && std::memcmp(magic, kMagic1, 8) == 0;
  if (!in || (!v1 && std::memcmp(magic, kMagic, 8) != 0)) fail(path, "not a fluid checkpoint (bad magic)");
  std::int32_t m[3];
  in.read(reinterpret_cast<char*>(m), sizeof(m));
  if (!in || m[0] != n[0] || m[1] != n[1] || m[2] != n[2])
    fail(path, "written for a " + std::to_string(m[0]) + " x " + std::to_string(m[1]) + " x " + std::to_string(m[2]) +
                   " grid, the case has " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]));
  CommittedState s;
  std::int64_t step = 0;
  std::int32_t prev = 0;
  in.read(reinterpret_cast<char*>(&step), sizeof(step));
  in.read(reinterpret_cast<char*>(&s.time), sizeof(double));
  in.read(reinterpret_cast<char*>(&s.dt), sizeof(double));
  in.read(reinterpret_cast<char*>(&prev), sizeof(prev));
  s.step = step;
  s.have_previous = prev != 0;
  CheckpointInfo ci;
  if (!v1) {
    char h[2][16];
    in.read(reinterpret_cast<char*>(&ci.mach), sizeof(double));
    in.read(reinterpret_cast<char*>(&ci.alpha_deg), sizeof(double));
    in.read(h[0], 16);
    in.read(h[1], 16);
    auto trim = [](const char* c) {
      std::string t(c, 16);
      t.erase(t.find_last_not_of(' ') + 1);
      return t;
    };
    ci.config_hash = trim(h[0]);
    ci.steady_flow_hash = trim(h[1]);
    ci.present = true;
  }
  const std::size_t np = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  auto get = [&](std::vector<double>& v, std::size_t count) {
    v.resize(count);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(double)));
  };
  get(s.un, 5 * np);
  get(s.unm1, 5 * np);
  get(s.xn, 3 * np);
  get(s.xnm1, 3 * np);
  char end[8];
  in.read(end, 8);
  if (!in || std::memcmp(end, kEnd, 8) != 0) fail(path, "truncated or corrupt (no end marker)");
  if (info) *info = ci;
  return s;
}

}  // namespace aero::fluid::io
