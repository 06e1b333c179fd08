#pragma once
// The shared entry point of the three node executables: argument parsing, the case file, logging,
// and the rule that every main catches, prints one clear line and exits non-zero.
//
// Common flags (every node):
//   --config FILE        the case file (required)
//   --set SEC.KEY=VALUE  override a case-file key (repeatable), e.g. --set case.dynamic_pressure_psi=4
//   --domain N           DDS domain id (default: [case] dds_domain)
//   --run-id ID          run id carried by every DDS sample (default: the case name)
//   --dds-profile FILE   Cyclone DDS XML profile (default: configs/dds/loopback.xml)
//   --run-dir DIR        where results and logs go (default: runs/<case name>)
//   --log-level L        debug | info | warn | error
//   --help
// Node-specific flags are declared by each main as FlagSpec entries.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/cli/command_line.hpp"
#include "common/config/case_config.hpp"
#include "common/config/config_reader.hpp"

namespace aero::cli {

struct FlagSpec {
  std::string name;  ///< without the leading "--"
  bool takes_value = false;
  std::string help;
};

class NodeArgs {
 public:
  std::string node;  ///< e.g. "fluid_node"
  std::string config_path;
  std::vector<std::string> overrides;  ///< --set values, in order
  std::optional<int> domain;
  std::string run_id;
  std::string dds_profile;
  std::string run_dir;

  [[nodiscard]] bool has(const std::string& flag) const;
  /// The value of a flag that takes one (the last one given); throws UsageError if absent.
  [[nodiscard]] std::string value(const std::string& flag) const;
  /// A comma-separated list of numbers, e.g. --static-pressure 100,200; throws UsageError.
  /// Every item must be a whole finite number ("0.5x", "inf" and "" are refused).
  [[nodiscard]] std::vector<double> doubles(const std::string& flag) const;
  /// Exactly one finite number in `range`, e.g. --mach 0.8 ("0.5,0.9" is refused); UsageError.
  [[nodiscard]] double number(const std::string& flag, const config::Range& range = config::Range::any()) const;
  [[nodiscard]] int integer(const std::string& flag) const;

  /// The DDS domain: --domain, else [case] dds_domain.
  [[nodiscard]] int domain_or(const config::CaseConfig& cfg) const { return domain.value_or(cfg.case_.dds_domain); }
  /// --run-dir, else runs/<case name>; created if missing.
  [[nodiscard]] std::string ensure_run_dir(const config::CaseConfig& cfg) const;

  std::vector<std::pair<std::string, std::string>> flags;  ///< node-specific flags given (value "" for switches)
};

/// The longest run id [characters]: it becomes a DDS partition name and a string in every sample.
inline constexpr std::size_t kMaxRunIdLength = 200;

/// Throws UsageError unless `run_id` is 1..kMaxRunIdLength printable ASCII characters without a
/// space or a DDS partition wildcard (* ? [ ] \).
void check_run_id(const std::string& run_id);

/// Parses the command line (common flags plus `extra`, with CLI11: command_line.hpp), throws UsageError.
NodeArgs parse_node_args(const std::string& node, int argc, const char* const* argv, const std::vector<FlagSpec>& extra);

using NodeBody = std::function<int(const NodeArgs&, const config::CaseConfig&)>;

/// Parses, loads and validates the case file, sets up logging and the SIGTERM/SIGINT handlers
/// (error/stop_signal.hpp), runs `body`, and turns every exception (any type) into one final
/// log line "<time> [node] ERROR <what>" (the node named once) and the exit code of its kind
/// (error/failure.hpp, docs/exit_codes.md). Returns the process exit code.
int node_main(const std::string& node, int argc, const char* const* argv, const std::vector<FlagSpec>& extra,
              const NodeBody& body);

/// The final line and exit code of the exception in flight (call inside a catch block): any
/// main's catch-all. A leading "node: " of the message is dropped (the line names the node once).
int report_exception(const std::string& node);

}  // namespace aero::cli
