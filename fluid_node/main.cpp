// fluid_node: wires the command line and case file to a standalone mode or to the DDS bus.
#include "common/error/failure.hpp"
#include "fluid_node/bus.hpp"
#include "fluid_node/coupled_bus.hpp"
#include "fluid_node/flow_ranks.hpp"
#include "fluid_node/standalone.hpp"

int main(int argc, char** argv) {
  using namespace aero;
  return cli::node_main("fluid_node", argc, argv, fluid::standalone_flags(),
                        [](const cli::NodeArgs& args, const config::CaseConfig& cfg) {
                          // Several MPI ranks (mpirun -np N): the coupled bus mode only.
                          if (fluid::started_on_several_ranks() &&
                              (fluid::wants_standalone(args) || cfg.coupler.mode != fluid::kCoupledMode))
                            throw Failure(ExitCode::usage,
                                          "fluid_node: only the coupled bus mode ([coupler] mode = \"coupled\") runs on "
                                          "several MPI ranks; run the standalone modes and the transport check on one "
                                          "process (without mpirun)");
                          return fluid::wants_standalone(args) ? fluid::run_standalone(args, cfg)
                                                               : fluid::run_bus(args, cfg);
                        });
}
