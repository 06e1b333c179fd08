// coupler_node: wires the command line and case file to the coupling loop on the DDS bus.
#include "coupler_node/bus.hpp"

int main(int argc, char** argv) {
  using namespace aero;
  return cli::node_main("coupler_node", argc, argv, {}, [](const cli::NodeArgs& args, const config::CaseConfig& cfg) {
    return coupler::run_bus(args, cfg);
  });
}
