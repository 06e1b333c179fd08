#include "node_checkpoint.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace aero::structure {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'A', 'E', 'R', 'O', 'S', 'N', 'C', '1'};
constexpr std::size_t kHashBytes = 16, kModelBytes = 16;
constexpr std::size_t kTrailerBytes = 8 + kHashBytes + kModelBytes + 8 + 8;
static_assert(kTrailerBytes == 56);

struct Trailer {
  std::string hash, model;
  std::int64_t step = 0;
  std::uint64_t state_bytes = 0;
};

std::array<char, kTrailerBytes> encode(const CheckpointTag& tag, std::uint64_t state_bytes) {
  if (tag.config_hash.size() > kHashBytes || tag.model.size() > kModelBytes)
    throw std::invalid_argument("checkpoint tag: hash or model name too long");
  std::array<char, kTrailerBytes> b{};
  char* p = b.data();
  std::memcpy(p, kMagic, 8);
  p += 8;
  std::memcpy(p, tag.config_hash.data(), tag.config_hash.size());
  p += kHashBytes;
  std::memcpy(p, tag.model.data(), tag.model.size());
  p += kModelBytes;
  const std::int64_t step = tag.step;
  std::memcpy(p, &step, 8);
  p += 8;
  std::memcpy(p, &state_bytes, 8);
  return b;
}

std::string padded(const char* p, std::size_t n) { return std::string(p, strnlen(p, n)); }

}  // namespace

std::string checkpoint_path(const std::string& run_dir, long step) {
  char name[64];
  std::snprintf(name, sizeof name, "structure_node_step_%06ld.bin", step);
  return (fs::path(run_dir) / "checkpoints" / name).string();
}

void write_node_checkpoint(const std::string& path, const StructuralStepper& stepper, const CheckpointTag& tag) {
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const std::string part = path + ".part";
  try {
    stepper.checkpoint(part);
    const std::uint64_t state_bytes = fs::file_size(part);
    const auto trailer = encode(tag, state_bytes);
    {
      std::ofstream f(part, std::ios::binary | std::ios::app);
      f.write(trailer.data(), static_cast<std::streamsize>(trailer.size()));
      f.flush();
      if (!f) throw std::runtime_error("error writing the checkpoint " + part);
    }
    fs::rename(part, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(part, ec);
    throw;
  }
}

void restore_node_checkpoint(const std::string& path, StructuralStepper& stepper, const CheckpointTag& expected) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw std::runtime_error("no checkpoint " + path + " (step " + std::to_string(expected.step) +
                             "): restart from a step that was checkpointed ([coupler] checkpoint_interval) in this "
                             "run folder");
  const std::uint64_t size = fs::file_size(path);
  if (size < kTrailerBytes) throw std::runtime_error("the checkpoint " + path + " is truncated");
  std::array<char, kTrailerBytes> b{};
  {
    std::ifstream f(path, std::ios::binary);
    f.seekg(static_cast<std::streamoff>(size - kTrailerBytes));
    f.read(b.data(), static_cast<std::streamsize>(b.size()));
    if (!f) throw std::runtime_error("cannot read the checkpoint " + path);
  }
  if (std::memcmp(b.data(), kMagic, 8) != 0)
    throw std::runtime_error("the checkpoint " + path + " is truncated or not a structure_node checkpoint (no case trailer at its end)");
  Trailer t;
  const char* p = b.data() + 8;
  t.hash = padded(p, kHashBytes);
  p += kHashBytes;
  t.model = padded(p, kModelBytes);
  p += kModelBytes;
  std::memcpy(&t.step, p, 8);
  p += 8;
  std::memcpy(&t.state_bytes, p, 8);
  if (t.state_bytes + kTrailerBytes != size) throw std::runtime_error("the checkpoint " + path + " is truncated");
  if (t.hash != expected.config_hash)
    throw std::runtime_error("the checkpoint " + path + " was written with case configuration hash " + t.hash +
                             ", this run has " + expected.config_hash +
                             ": restart with the same case file and --set overrides");
  if (t.model != expected.model)
    throw std::runtime_error("the checkpoint " + path + " is of the " + t.model + " model, this run uses " +
                             expected.model);
  if (t.step != expected.step)
    throw std::runtime_error("the checkpoint " + path + " holds step " + std::to_string(t.step) + ", not " +
                             std::to_string(expected.step));
  stepper.restart(path);  // the state record (the core reader stops before the trailer)
  if (stepper.committed().step != expected.step)
    throw std::runtime_error("the checkpoint " + path + ": state record of step " +
                             std::to_string(stepper.committed().step) + ", trailer step " + std::to_string(t.step));
}

}  // namespace aero::structure
