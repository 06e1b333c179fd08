#include "coupler_node/loop/coupler_checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

namespace aero::coupler {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[9] = "AEROCPL1";
constexpr char kEnd[9] = "END.CPL1";
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHashChars = 16;

class Out {
 public:
  template <class T>
  void put(T v) {
    buf_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void bytes(const char* p, std::size_t n) { buf_.append(p, n); }
  void vec(const Eigen::VectorXd& v) {
    buf_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<std::size_t>(v.size()));
  }
  [[nodiscard]] const std::string& data() const { return buf_; }

 private:
  std::string buf_;
};

class In {
 public:
  In(std::string data, std::string path) : buf_(std::move(data)), path_(std::move(path)) {}
  template <class T>
  T get(const char* what) {
    T v;
    std::memcpy(&v, take(sizeof v, what), sizeof v);
    return v;
  }
  std::string bytes(std::size_t n, const char* what) { return {take(n, what), n}; }
  Eigen::VectorXd vec(Eigen::Index n, const char* what) {
    Eigen::VectorXd v(n);
    std::memcpy(v.data(), take(sizeof(double) * static_cast<std::size_t>(n), what),
                sizeof(double) * static_cast<std::size_t>(n));
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what +
                             " (the file is not a complete coupler checkpoint of this version; restart from "
                             "another checkpoint step, or run the case afresh)");
  }
  [[nodiscard]] std::size_t left() const { return buf_.size() - at_; }

 private:
  const char* take(std::size_t n, const char* what) {
    if (left() < n) fail(std::string("cut off while reading ") + what);
    const char* p = buf_.data() + at_;
    at_ += n;
    return p;
  }
  std::string buf_;
  std::string path_;
  std::size_t at_ = 0;
};

/// The checkpoint steps of `node` present in `dir`, e.g. "10, 20" or "none".
std::string present_steps(const fs::path& dir, const std::string& node) {
  std::vector<int> steps;
  std::error_code ec;
  const std::string prefix = node + "_step_";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name.size() == prefix.size() + 10 && name.substr(prefix.size() + 6) == ".bin")
      steps.push_back(std::atoi(name.substr(prefix.size(), 6).c_str()));
  }
  if (steps.empty()) return ec ? "none (no folder " + dir.string() + ")" : "none";
  std::sort(steps.begin(), steps.end());
  std::string s;
  for (int k : steps) s += (s.empty() ? "" : ", ") + std::to_string(k);
  return s;
}

}  // namespace

std::string checkpoint_path(const std::string& run_dir, const std::string& node, int step) {
  char name[32];
  std::snprintf(name, sizeof name, "_step_%06d.bin", step);
  return (fs::path(run_dir) / "checkpoints" / (node + name)).string();
}

void write_coupler_checkpoint(const std::string& path, const std::string& config_hash, const CouplingLoopState& s) {
  if (config_hash.size() != kHashChars)
    throw std::invalid_argument("write_coupler_checkpoint: config hash '" + config_hash + "' is not 16 hex digits");
  const auto n = static_cast<std::int64_t>(s.committed.size());
  Out o;
  o.bytes(kMagic, 8);
  o.put<std::uint32_t>(kVersion);
  o.bytes(config_hash.data(), kHashChars);
  o.put<std::int32_t>(s.step);
  o.put<std::int32_t>(static_cast<std::int32_t>(s.acceleration));
  o.put<std::int64_t>(n);
  o.put<std::int64_t>(s.total_subiterations);
  o.put<std::int32_t>(s.steps_done);
  o.put<std::int32_t>(s.unconverged_steps);
  o.put<std::int32_t>(s.max_subiterations_used);
  o.put<double>(s.aitken_omega);
  o.vec(s.committed);
  o.put<std::uint32_t>(static_cast<std::uint32_t>(s.predictor_history.size()));
  for (const auto& x : s.predictor_history) {
    if (x.size() != n) throw std::invalid_argument("write_coupler_checkpoint: predictor step of another size");
    o.vec(x);
  }
  o.put<std::int64_t>(static_cast<std::int64_t>(s.iqn.size));
  o.put<std::uint32_t>(static_cast<std::uint32_t>(s.iqn.dr.size()));
  for (std::size_t k = 0; k < s.iqn.dr.size(); ++k) {
    o.put<std::uint32_t>(static_cast<std::uint32_t>(s.iqn.dr[k].size()));
    for (std::size_t i = 0; i < s.iqn.dr[k].size(); ++i) {
      o.vec(s.iqn.dr[k][i]);
      o.vec(s.iqn.dxt[k][i]);
    }
  }
  o.bytes(kEnd, 8);

  const fs::path target(path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create the checkpoint folder " + target.parent_path().string() + ": " +
                             ec.message());
  const std::string part = path + ".part";
  std::FILE* f = std::fopen(part.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create " + part + " (is the run folder writable?)");
  const bool ok = std::fwrite(o.data().data(), 1, o.data().size(), f) == o.data().size() && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    fs::remove(part, ec);
    throw std::runtime_error("cannot write " + part + " (disk full?); no checkpoint of step " +
                             std::to_string(s.step) + " was written");
  }
  fs::rename(part, target, ec);
  if (ec) {
    fs::remove(part, ec);
    throw std::runtime_error("cannot rename " + part + " to " + path);
  }
}

CouplingLoopState read_coupler_checkpoint(const std::string& path, const std::string& config_hash, int step,
                                          Eigen::Index n) {
  if (!fs::exists(path)) {
    const fs::path dir = fs::path(path).parent_path();
    throw std::runtime_error("restart from step " + std::to_string(step) + ": the coupler checkpoint " + path +
                             " does not exist (coupler checkpoints in " + dir.string() + ": " +
                             present_steps(dir, "coupler_node") +
                             "). Restart from one of those steps in the run folder that wrote them, e.g. "
                             "scripts/run.sh --restart RUN_DIR --from-step K; checkpoints are written every "
                             "[coupler] checkpoint_interval steps");
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot be read");
  In in(std::string(std::istreambuf_iterator<char>(f), {}), path);
  if (in.bytes(8, "the magic") != std::string(kMagic, 8)) in.fail("not a coupler checkpoint (wrong magic)");
  if (const auto v = in.get<std::uint32_t>("the version"); v != kVersion)
    in.fail("version " + std::to_string(v) + ", this coupler reads version " + std::to_string(kVersion));
  const std::string hash = in.bytes(kHashChars, "the config hash");
  if (hash != config_hash)
    throw std::runtime_error(path + " was written with case configuration hash " + hash + ", this run has " +
                             config_hash +
                             ": the case or an override differs from the run that wrote it. Restart with the run "
                             "folder's resolved configuration (scripts/run.sh --restart RUN_DIR --from-step K does; "
                             "[coupler] restart_step itself is not part of the hash)");
  CouplingLoopState s;
  s.step = in.get<std::int32_t>("the step");
  if (s.step != step)
    in.fail("it holds step " + std::to_string(s.step) + ", its name says step " + std::to_string(step));
  const auto kind = in.get<std::int32_t>("the acceleration kind");
  if (kind < 0 || kind > static_cast<int>(AccelerationKind::kIqnIls)) in.fail("unknown acceleration kind");
  s.acceleration = static_cast<AccelerationKind>(kind);
  const auto size = in.get<std::int64_t>("the vector size");
  if (size != n)
    throw std::runtime_error(path + ": interface vectors of " + std::to_string(size) + " entries, this run has " +
                             std::to_string(n) + " (3 per structure node): the structure mesh differs from the run "
                             "that wrote the checkpoint");
  s.total_subiterations = in.get<std::int64_t>("the subiteration count");
  s.steps_done = in.get<std::int32_t>("the steps done");
  s.unconverged_steps = in.get<std::int32_t>("the unconverged steps");
  s.max_subiterations_used = in.get<std::int32_t>("the max subiterations used");
  s.aitken_omega = in.get<double>("Aitken's omega");
  s.committed = in.vec(n, "the committed translations");
  const auto np = in.get<std::uint32_t>("the predictor step count");
  if (np > 3) in.fail(std::to_string(np) + " predictor steps (at most 3)");
  for (std::uint32_t i = 0; i < np; ++i) s.predictor_history.push_back(in.vec(n, "a predictor step"));
  s.iqn.size = static_cast<Eigen::Index>(in.get<std::int64_t>("the IQN-ILS size"));
  if (s.iqn.size != -1 && s.iqn.size != n) in.fail("IQN-ILS columns of another size");
  const auto past = in.get<std::uint32_t>("the IQN-ILS past step count");
  if (past > 100) in.fail(std::to_string(past) + " IQN-ILS past steps (at most 100)");
  s.iqn.dr.resize(past);
  s.iqn.dxt.resize(past);
  for (std::uint32_t k = 0; k < past; ++k) {
    const auto cols = in.get<std::uint32_t>("an IQN-ILS column count");
    if (cols > 10000) in.fail(std::to_string(cols) + " IQN-ILS columns in one step (at most 10000)");
    for (std::uint32_t i = 0; i < cols; ++i) {
      s.iqn.dr[k].push_back(in.vec(n, "an IQN-ILS V column"));
      s.iqn.dxt[k].push_back(in.vec(n, "an IQN-ILS W column"));
    }
  }
  if (in.bytes(8, "the end mark") != std::string(kEnd, 8)) in.fail("wrong end mark");
  if (in.left() != 0) in.fail(std::to_string(in.left()) + " bytes after the end mark");
  return s;
}

}  // namespace aero::coupler
