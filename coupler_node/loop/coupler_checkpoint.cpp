#include "coupler_node/loop/coupler_checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/io/record_file.hpp"

namespace aero::coupler {

namespace fs = std::filesystem;

namespace {

constexpr const char* kKind = "coupler_checkpoint";
constexpr std::size_t kHashChars = 16;
constexpr const char* kRemedy = "restart from another checkpoint step, or run the case afresh";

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
  const auto n = static_cast<std::size_t>(s.committed.size());
  for (const auto& x : s.predictor_history)
    if (static_cast<std::size_t>(x.size()) != n)
      throw std::invalid_argument("write_coupler_checkpoint: predictor step of another size");
  io::RecordWriter w(path, kKind);
  w.put_text("config_hash", config_hash);
  w.put("step", std::int64_t{s.step});
  w.put("acceleration", static_cast<std::int64_t>(s.acceleration));
  w.put("n", static_cast<std::int64_t>(n));
  w.put("total_subiterations", static_cast<std::int64_t>(s.total_subiterations));
  w.put("steps_done", std::int64_t{s.steps_done});
  w.put("unconverged_steps", std::int64_t{s.unconverged_steps});
  w.put("max_subiterations_used", std::int64_t{s.max_subiterations_used});
  w.put("aitken_omega", s.aitken_omega);
  w.put_array("committed", s.committed.data(), n);
  w.put("predictor_steps", static_cast<std::int64_t>(s.predictor_history.size()));
  for (std::size_t i = 0; i < s.predictor_history.size(); ++i)
    w.put_array("predictor_" + std::to_string(i), s.predictor_history[i].data(), n);
  w.put("iqn_size", static_cast<std::int64_t>(s.iqn.size));
  w.put("iqn_past_steps", static_cast<std::int64_t>(s.iqn.dr.size()));
  std::vector<double> cols;
  for (std::size_t k = 0; k < s.iqn.dr.size(); ++k) {
    const std::string key = std::to_string(k);
    w.put("iqn_columns_" + key, static_cast<std::int64_t>(s.iqn.dr[k].size()));
    for (const auto* set : {&s.iqn.dr[k], &s.iqn.dxt[k]}) {
      cols.clear();
      for (const auto& c : *set) {
        if (static_cast<std::size_t>(c.size()) != n)
          throw std::invalid_argument("write_coupler_checkpoint: IQN-ILS column of another size");
        cols.insert(cols.end(), c.data(), c.data() + n);
      }
      w.put_array((set == &s.iqn.dr[k] ? "iqn_dr_" : "iqn_dxt_") + key, cols);
    }
  }
  w.commit();
}

CouplingLoopState read_coupler_checkpoint(const std::string& path, const std::string& config_hash, int step,
                                          Eigen::Index n, const OtherHashRule& other_hash) {
  if (!fs::exists(path)) {
    const fs::path dir = fs::path(path).parent_path();
    throw Failure(ExitCode::input, "restart from step " + std::to_string(step) + ": the coupler checkpoint " + path +
                                       " does not exist (coupler checkpoints in " + dir.string() + ": " +
                                       present_steps(dir, "coupler_node") +
                                       "). Restart from one of those steps in the run folder that wrote them, e.g. "
                                       "scripts/run.sh --restart RUN_DIR --from-step K; checkpoints are written every "
                                       "[coupler] checkpoint_interval steps");
  }
  const auto f = io::RecordFile::read(path, kKind, kRemedy);
  const std::string hash = f.text("config_hash");
  std::string why;
  if (hash != config_hash && !(other_hash && other_hash(hash, why)))
    throw Failure(ExitCode::input, path + " was written with case configuration hash " + hash + ", this run has " +
                                       config_hash +
                                       ": the case or an override differs from the run that wrote it in a key that enters the restart "
                                       "hash" +
                                       (why.empty() ? "" : ": " + why) +
                                       ". Restart with the run folder's resolved configuration (scripts/run.sh --restart RUN_DIR "
                                       "--from-step K does); only the keys docs/configuration.md marks \"may change\" on a restart "
                                       "(e.g. [coupler] steps, checkpoint_interval) may differ; a key added since the checkpoint was "
                                       "written (a newer version of the tool) is accepted only where its declaration promises that its "
                                       "default does what the code did before and the run leaves it at that default (docs/coupling.md, "
                                       "section 6); otherwise continue with the version that wrote the checkpoints, or start again");
  CouplingLoopState s;
  s.step = static_cast<int>(f.integer("step"));
  if (s.step != step) f.fail("it holds step " + std::to_string(s.step) + ", its name says step " + std::to_string(step));
  const auto kind = f.integer("acceleration");
  if (kind < 0 || kind > static_cast<int>(AccelerationKind::kIqnIls)) f.fail("unknown acceleration kind");
  s.acceleration = static_cast<AccelerationKind>(kind);
  const auto size = f.integer("n");
  if (size != n)
    throw Failure(ExitCode::input, path + ": interface vectors of " + std::to_string(size) + " entries, this run has " +
                                       std::to_string(n) + " (3 per structure node): the structure mesh differs from the run "
                                                           "that wrote the checkpoint");
  const auto vec = [&](const std::string& name) {
    Eigen::VectorXd v(n);
    f.reals_into(name, v.data(), static_cast<std::size_t>(n));
    return v;
  };
  s.total_subiterations = static_cast<long>(f.integer("total_subiterations"));
  s.steps_done = static_cast<int>(f.integer("steps_done"));
  s.unconverged_steps = static_cast<int>(f.integer("unconverged_steps"));
  s.max_subiterations_used = static_cast<int>(f.integer("max_subiterations_used"));
  s.aitken_omega = f.real("aitken_omega");
  s.committed = vec("committed");
  const auto np = f.integer("predictor_steps");
  if (np < 0 || np > 3) f.fail(std::to_string(np) + " predictor steps (at most 3)");
  for (std::int64_t i = 0; i < np; ++i) s.predictor_history.push_back(vec("predictor_" + std::to_string(i)));
  s.iqn.size = static_cast<Eigen::Index>(f.integer("iqn_size"));
  if (s.iqn.size != -1 && s.iqn.size != n) f.fail("IQN-ILS columns of another size");
  const auto past = f.integer("iqn_past_steps");
  if (past < 0 || past > 100) f.fail(std::to_string(past) + " IQN-ILS past steps (at most 100)");
  s.iqn.dr.resize(static_cast<std::size_t>(past));
  s.iqn.dxt.resize(static_cast<std::size_t>(past));
  for (std::int64_t k = 0; k < past; ++k) {
    const std::string key = std::to_string(k);
    const auto cols = f.integer("iqn_columns_" + key);
    if (cols < 0 || cols > 10000) f.fail(std::to_string(cols) + " IQN-ILS columns in one step (at most 10000)");
    for (const char* prefix : {"iqn_dr_", "iqn_dxt_"}) {
      const std::vector<double> all = f.reals(prefix + key, cols * n);
      auto& set = std::string(prefix) == "iqn_dr_" ? s.iqn.dr[static_cast<std::size_t>(k)] : s.iqn.dxt[static_cast<std::size_t>(k)];
      for (std::int64_t c = 0; c < cols; ++c) set.push_back(Eigen::Map<const Eigen::VectorXd>(all.data() + c * n, n));
    }
  }
  return s;
}

std::string coupler_checkpoint_hash(const std::string& path) {
  return io::RecordFile::read(path, kKind, kRemedy).text("config_hash");
}

void check_checkpoint_set(const std::string& run_dir, const std::vector<std::string>& nodes, int step) {
  for (const auto& node : nodes) {
    const std::string path = checkpoint_path(run_dir, node, step);
    if (!fs::exists(path)) {
      const fs::path dir = fs::path(path).parent_path();
      throw Failure(ExitCode::input, "restart from step " + std::to_string(step) + ": the " + node + " checkpoint " + path +
                                         " does not exist (" + node + " checkpoints in " + dir.string() + ": " +
                                         present_steps(dir, node) + "); restart from a step that has all three");
    }
    const auto f = io::RecordFile::read_any(path, kRemedy);
    const std::string& kind = f.kind();
    if (kind.size() < 11 || kind.compare(kind.size() - 11, 11, "_checkpoint") != 0)
      f.fail("a " + kind + " file, not a checkpoint");
    if (f.integer("step") != step)
      f.fail("it holds step " + std::to_string(f.integer("step")) + ", its name says step " + std::to_string(step));
  }
}

}  // namespace aero::coupler
