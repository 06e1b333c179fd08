// structure_node: wires the command line and case file to a standalone mode or to the DDS bus.
#include "structure_node/bus.hpp"
#include "structure_node/standalone.hpp"

int main(int argc, char** argv) {
  using namespace aero;
  return cli::node_main("structure_node", argc, argv, structure::standalone_flags(),
                        [](const cli::NodeArgs& args, const config::CaseConfig& cfg) {
                          return structure::wants_standalone(args) ? structure::run_standalone(args, cfg)
                                                                   : structure::run_bus(args, cfg);
                        });
}
