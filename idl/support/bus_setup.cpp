#include "idl/support/bus_setup.hpp"

#include "common/log/log.hpp"
#include "idl/transport/watchdog.hpp"

namespace aero::bus {

BusSetup bus_setup(const cli::NodeArgs& args, const config::CaseConfig& cfg, const std::string& node,
                   const std::string& mode) {
  // A node stopped by its watchdog (transport/watchdog.hpp) ends as node_main's error handler
  // would: its one final line, the log line at level ERROR (docs/exit_codes.md).
  transport::set_last_words([](const std::string&, const std::string& message) { log::error(message); });
  BusSetup s;
  s.run_dir = args.ensure_run_dir(cfg);
  s.timeout_s = cfg.coupler.node_timeout_s;
  s.session.node = node;
  s.session.run_id = args.run_id.empty() ? cfg.case_.name : args.run_id;
  s.session.domain = args.domain_or(cfg);
  s.session.dds_profile = args.dds_profile;
  s.session.config_hash = cfg.hash_hex();
  s.session.mode = mode;
  s.session.lease_s = cfg.coupler.liveliness_lease_s;
  config::write_resolved_config(cfg, s.run_dir + "/" + node + ".resolved.toml");
  log::info("resolved configuration of ", cfg.file, " (hash ", cfg.hash_hex(), "):\n", cfg.resolved_toml);
  log::info("bus mode '", mode, "' on domain ", s.session.domain, ", run id (partition) '", s.session.run_id,
            "', DDS profile ", s.session.dds_profile.empty() ? transport::default_dds_profile() : s.session.dds_profile,
            ", liveliness lease ", s.session.lease_s, " s, node timeout ", s.timeout_s, " s");
  return s;
}

}  // namespace aero::bus
