#include "structure_node/node_checkpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "common/io/record_file.hpp"

namespace aero::structure {

namespace fs = std::filesystem;

namespace {
constexpr const char* kKind = "structure_checkpoint";
constexpr const char* kRemedy =
    "restart from a step that was checkpointed ([coupler] checkpoint_interval) in this run folder, or run the case "
    "afresh";
}  // namespace

std::string checkpoint_path(const std::string& run_dir, long step) {
  char name[64];
  std::snprintf(name, sizeof name, "structure_node_step_%06ld.bin", step);
  return (fs::path(run_dir) / "checkpoints" / name).string();
}

void write_node_checkpoint(const std::string& path, const StructuralStepper& stepper, const CheckpointTag& tag) {
  const DynamicState& d = stepper.committed();
  const auto n = static_cast<std::int64_t>(d.s.R.size());
  std::vector<double> r(static_cast<std::size_t>(9 * n));
  for (std::size_t k = 0; k < d.s.R.size(); ++k) std::copy(d.s.R[k].data(), d.s.R[k].data() + 9, r.data() + 9 * k);
  io::RecordWriter w(path, kKind);
  w.put_text("config_hash", tag.config_hash);
  w.put_text("model", tag.model);
  w.put("step", static_cast<std::int64_t>(d.step));
  w.put("n_nodes", n);
  w.put("n_free", static_cast<std::int64_t>(d.v.size()));
  w.put("time_s", d.time_s);
  w.put_array("q", d.s.q.data(), static_cast<std::size_t>(d.s.q.size()));
  w.put_array("R", r);
  w.put_array("v", d.v.data(), static_cast<std::size_t>(d.v.size()));
  w.put_array("a", d.a.data(), static_cast<std::size_t>(d.a.size()));
  if (d.g.size() > 0) w.put_array("g", d.g.data(), static_cast<std::size_t>(d.g.size()));  // generalized-alpha
  w.commit();
}

void restore_node_checkpoint(const std::string& path, StructuralStepper& stepper, const CheckpointTag& expected,
                             const OtherHashRule& other_hash) {
  const auto f = io::RecordFile::read(path, kKind, kRemedy);
  const std::string hash = f.text("config_hash"), model = f.text("model");
  std::string why;
  if (hash != expected.config_hash && !(other_hash && other_hash(hash, why)))
    f.fail("written with case configuration hash " + hash + ", this run has " + expected.config_hash +
           (why.empty() ? "" : ": " + why) +
           ": restart with the same case file and --set overrides (only the keys docs/configuration.md marks "
           "\"may change\" on a restart may differ)");
  if (model != expected.model) f.fail("of the " + model + " model, this run uses " + expected.model);
  const std::int64_t step = f.integer("step");
  if (step != expected.step) f.fail("holds step " + std::to_string(step) + ", not " + std::to_string(expected.step));
  const DynamicState& now = stepper.committed();
  const std::int64_t n = f.integer("n_nodes"), n_free = f.integer("n_free");
  if (n != static_cast<std::int64_t>(now.s.R.size()) || n_free != now.v.size())
    f.fail("of a model with " + std::to_string(n) + " nodes and " + std::to_string(n_free) + " free DOFs, this one has " +
           std::to_string(now.s.R.size()) + " and " + std::to_string(now.v.size()));
  DynamicState d;
  d.step = static_cast<long>(step);
  d.time_s = f.real("time_s");
  d.s.q.resize(6 * n);
  f.reals_into("q", d.s.q.data(), static_cast<std::size_t>(6 * n));
  const std::vector<double> r = f.reals("R", 9 * n);
  d.s.R.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < d.s.R.size(); ++k) std::copy(r.data() + 9 * k, r.data() + 9 * k + 9, d.s.R[k].data());
  d.v.resize(n_free);
  d.a.resize(n_free);
  f.reals_into("v", d.v.data(), static_cast<std::size_t>(n_free));
  f.reals_into("a", d.a.data(), static_cast<std::size_t>(n_free));
  if (now.g.size() > 0) {  // generalized-alpha: the committed g = C v + f_int - f_ext
    d.g.resize(n_free);
    f.reals_into("g", d.g.data(), static_cast<std::size_t>(n_free));
  }
  stepper.restore(d);
}

}  // namespace aero::structure
