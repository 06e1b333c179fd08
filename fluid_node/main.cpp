// fluid_node: wires the command line and case file to a standalone mode or to the DDS bus.
#include "fluid_node/bus.hpp"
#include "fluid_node/standalone.hpp"

int main(int argc, char** argv) {
  using namespace aero;
  return cli::node_main("fluid_node", argc, argv, fluid::standalone_flags(),
                        [](const cli::NodeArgs& args, const config::CaseConfig& cfg) {
                          return fluid::wants_standalone(args) ? fluid::run_standalone(args, cfg)
                                                               : fluid::run_bus(args, cfg);
                        });
}
