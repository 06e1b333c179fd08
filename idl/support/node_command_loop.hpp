#pragma once
// The command loop of a physics node in the coupled mode, written once: fluid_node and
// structure_node (their coupled_bus.cpp) only wire their solver to it through CoupledNode.
//
//   make the node (its model: the interface mesh needs it) -> join -> InterfaceMesh (step 0)
//   then, until STOP, each command checked by CommandRules (command_rules.hpp) and answered:
//     INIT -> init() -> READY             RESTART k -> restart(k) -> READY
//     SUBITERATE (n+1, p) -> the input sample (n+1, p) -> subiterate() -> the output sample
//                            (n+1, p), then SUBITERATED (residual, iterations, timing record)
//     COMMIT -> commit() -> COMMITTED     CHECKPOINT -> checkpoint() -> CHECKPOINTED (timing record)
//     STOP -> flush() -> STOPPED with summary() -> returns 0
//   between commands, SIGTERM / SIGINT (error/stop_signal.hpp): flush(), FAILED "stopped by
//   SIGTERM after step n", returns 128 + the signal.
// ABORT (RunAborted) and the coupler's loss (PeerLost) leave after flush() (the coupler knows, or
// nobody is left to tell); any other exception is reported as FAILED with its message (which
// names what failed; the coupler adds the node, step and subiteration), after flush(), and leaves
// for node_main's final line and exit code.
// Timing record (common/timing/timing_record.hpp): wait_s from asking for the command to having
// it and, for SUBITERATE, its input; work_s from then to just before the answer; the node adds
// its stages through the timer it is given.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/error/stop_signal.hpp"
#include "common/log/log.hpp"
#include "idl/support/command_rules.hpp"
#include "common/timing/timing_record.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::bus {

/// What a SUBITERATE answers besides its output sample (Status residual and iterations).
struct SubiterationAnswer {
  double residual = 0.0;
  std::int32_t iterations = 0;
};

/// A physics node under the coupler's commands: In is the sample it receives per subiteration,
/// Out the one it sends. The loop has checked each command (CommandRules) before calling.
template <class In, class Out>
class CoupledNode {
 public:
  virtual ~CoupledNode() = default;
  /// The interface mesh the node publishes at the start (header set by the loop).
  virtual transport::InterfaceMesh mesh() = 0;
  virtual void init() = 0;
  /// The committed state of step `step` from the node's checkpoint.
  virtual void restart(std::int32_t step) = 0;
  /// One subiteration for `in`; fills `out` (header set by the loop); may add stages to `timer`.
  virtual SubiterationAnswer subiterate(const transport::Command& c, SubiterationKind kind, const In& in, Out& out,
                                        timing::NodeTimer& timer) = 0;
  virtual void commit(std::int32_t step) = 0;
  virtual void checkpoint(std::int32_t step) = 0;
  /// The STOPPED message (what the node did).
  virtual std::string summary() = 0;
  /// Makes the node's files whole (at STOP and before leaving on any other path).
  virtual void flush() {}
};

/// The node's endpoints, made before the loop joins (NodeLink::join matches them).
template <class In, class Out>
struct NodeTopics {
  transport::Writer<transport::InterfaceMesh>& mesh;
  transport::Reader<In>& in;
  transport::Writer<Out>& out;
  std::string in_what;  ///< the input in a timeout message, e.g. "the displacement of the fluid points"
};

/// Runs the node: `make` builds it (its errors are reported like the others), then the loop
/// above. `node` is the node's name, `dt_s` its [coupler] dt_s [s] from `case_file`. Returns the
/// exit code (0 after STOP, 128 + N after signal N).
template <class In, class Out>
int run_command_loop(transport::Session& session, transport::NodeLink& link, const NodeTopics<In, Out>& topics,
                     const std::function<std::unique_ptr<CoupledNode<In, Out>>()>& make, const std::string& node,
                     double dt_s, const std::string& case_file) {
  using namespace transport;
  std::unique_ptr<CoupledNode<In, Out>> n;
  const auto flush = [&] {
    if (n) n->flush();
  };
  try {
    n = make();
    link.join();
    InterfaceMesh mesh = n->mesh();
    mesh.header = session.header(0, 0, 0.0);
    topics.mesh.write(mesh);
    log::info("coupled mode: joined the run; interface mesh of ", mesh.n_points(), " points");

    CommandRules rules(node, dt_s, case_file);
    timing::NodeTimer timer;
    Out out;
    for (;;) {
      if (const int sig = stop_requested()) {  // between commands
        flush();
        link.report_failure(node + ": stopped by " + signal_name(sig) + " after step " +
                            std::to_string(rules.committed()));
        log::error("stopped by ", signal_name(sig));
        return 128 + sig;
      }
      timer.begin_wait();
      const Command c = link.next_command();
      timer.work_started();  // SUBITERATE restarts it once its input is in
      const SubiterationKind kind = rules.check(c);
      const std::int32_t step = c.header.step, sub = c.header.subiteration;
      switch (c.kind) {
        case CommandKind::init:
          n->init();
          rules.done(c);
          link.report(c, NodeState::ready);
          break;
        case CommandKind::restart:
          n->restart(step);
          rules.done(c);
          link.report(c, NodeState::ready);
          break;
        case CommandKind::subiterate: {
          const In in = session.await(topics.in, {step, sub, kCouplerNode}, link.timeout_s(), topics.in_what);
          timer.work_started();
          const SubiterationAnswer a = n->subiterate(c, kind, in, out, timer);
          const std::string record = timer.record();
          out.header = session.header(step, sub, c.header.time_s);
          topics.out.write(out);
          rules.done(c);
          link.report(c, NodeState::subiterated, record, a.residual, a.iterations);
          break;
        }
        case CommandKind::commit:
          n->commit(step);
          rules.done(c);
          link.report(c, NodeState::committed, timer.record());
          break;
        case CommandKind::checkpoint:
          n->checkpoint(step);
          rules.done(c);
          link.report(c, NodeState::checkpointed, timer.record());
          break;
        default: {  // STOP (CommandRules refuses every other kind)
          flush();
          const std::string summary = n->summary();
          link.report(c, NodeState::stopped, summary);
          link.flush(link.timeout_s());
          log::info(summary, "; stopping (", c.reason, ")");
          return 0;
        }
      }
    }
  } catch (const RunAborted&) {
    flush();
    throw;  // the coupler knows
  } catch (const PeerLost&) {
    flush();
    throw;  // nobody to tell
  } catch (const std::exception& e) {
    try {
      flush();
    } catch (...) {
    }
    link.report_failure(e.what());
    throw;
  }
}

}  // namespace aero::bus
