// coupler_node: wires the command line and case file to the coupling loop on the DDS bus.
//   --check-continuation  no bus: checks that the case can start the continuation it names
//                         ([coupler] continued_from, continued_from_step; loop/continuation.hpp),
//                         reading only; scripts/run.sh --continue-from runs it before it makes the
//                         new run folder.
#include "common/log/log.hpp"
#include "coupler_node/bus.hpp"
#include "coupler_node/loop/continuation.hpp"

int main(int argc, char** argv) {
  using namespace aero;
  return cli::node_main("coupler_node", argc, argv,
                        {{"check-continuation", false,
                          "check, reading only, that the case can start the continuation it names ([coupler] "
                          "continued_from, continued_from_step), then exit (scripts/run.sh --continue-from)"}},
                        [](const cli::NodeArgs& args, const config::CaseConfig& cfg) {
                          if (args.has("check-continuation")) {
                            log::info(coupler::check_continuation(cfg));
                            return 0;
                          }
                          return coupler::run_bus(args, cfg);
                        });
}
