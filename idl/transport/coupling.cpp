#include "idl/transport/coupling.hpp"

#include <algorithm>

#include "idl/transport/error.hpp"

namespace aero::transport {

NodeLink::NodeLink(Session& session, double timeout_s)
    : session_(session),
      timeout_s_(timeout_s),
      commands_(session.reader<Command>(topics::kCommand, QosKind::bulk, {{kCouplerNode}})),
      status_(session.writer<Status>(topics::kStatus, QosKind::bulk, {{kCouplerNode}})),
      watchdog_(session.participant(), session.options().node, session.options().lease_s) {}

void NodeLink::join() {
  session_.announce(false);
  session_.await_peers({kCouplerNode}, timeout_s_);
  session_.await_endpoints(timeout_s_);
  session_.announce(true);
  watchdog_.arm(session_.peers().at(kCouplerNode).process(), session_.wait_entries(), session_.waiting());
}

Command NodeLink::next_command() {
  const std::string& me = session_.options().node;
  std::optional<Command> got;
  try {
    session_.wait_until(
        [&] {
          while (auto c = commands_.take_next())
            if (c->is_for(me)) {
              got = std::move(c);
              return true;
            }
          return false;
        },
        timeout_s_, "the next command from " + std::string(kCouplerNode));
  } catch (...) {
    watchdog_.disarm();  // the node stops by itself (a lost coupler, a timeout)
    throw;
  }
  if (got->kind == CommandKind::abort) {
    watchdog_.disarm();
    throw RunAborted(me + ": the coupler aborted the run: " + (got->reason.empty() ? "(no reason given)" : got->reason));
  }
  if (got->kind == CommandKind::stop) watchdog_.disarm();  // its peers leave after the STOP
  session_.mark_running();
  last_ = *got;
  return *got;
}

void NodeLink::report(const Command& c, NodeState state, const std::string& message, double residual,
                      std::int32_t iterations) {
  Status s;
  s.header = session_.header(c.header.step, c.header.subiteration, c.header.time_s);
  s.node = session_.options().node;
  s.state = state;
  s.residual = residual;
  s.iterations = iterations;
  s.message = message;
  status_.write(s);
}

void NodeLink::report_failure(const std::string& message) noexcept {
  watchdog_.disarm();              // the node stops with its own message
  if (session_.refused()) return;  // the run's topics belong to another run
  try {
    report(last_, NodeState::failed, message);
    status_.wait_for_acks(1.0);
  } catch (...) {
  }
}

void NodeLink::flush(double timeout_s) { status_.wait_for_acks(timeout_s); }

CouplerLink::CouplerLink(Session& session, std::vector<std::string> nodes, double timeout_s)
    : session_(session),
      nodes_(std::move(nodes)),
      timeout_s_(timeout_s),
      commands_(session.writer<Command>(topics::kCommand, QosKind::bulk, {nodes_})),
      status_(session.reader<Status>(topics::kStatus, QosKind::bulk, {nodes_})) {}

void CouplerLink::join() {
  session_.announce(false);
  session_.await_peers(nodes_, timeout_s_);
  session_.await_endpoints(timeout_s_);
  session_.await_peers(nodes_, timeout_s_, /*need_ready=*/true);
  session_.announce(true);
  session_.mark_running();
}

void CouplerLink::command(CommandKind kind, const std::string& target, std::int32_t step, std::int32_t subiteration,
                          double time_s, double dt_s, const std::string& reason) {
  Command c;
  c.header = session_.header(step, subiteration, time_s);
  c.kind = kind;
  c.target = target;
  c.dt_s = dt_s;
  c.reason = reason;
  commands_.write(c);
}

Status CouplerLink::await_status(const std::string& node, std::int32_t step, std::int32_t subiteration,
                                 NodeState expected) {
  std::optional<Status> got;
  session_.wait_until(
      [&] {
        // A FAILED status of any node ends the wait whatever its step: that node is exiting.
        got = status_.take_first([](const Status& s) { return s.state == NodeState::failed; });
        if (!got) got = status_.take({step, subiteration, node});
        return got.has_value();
      },
      timeout_s_,
      node + "'s " + to_string(expected) + " status for step " + std::to_string(step) + " subiteration " +
          std::to_string(subiteration));
  if (got->state == NodeState::failed)
    throw NodeFailed(got->node, got->node + " failed at step " + std::to_string(got->header.step) + " subiteration " +
                                    std::to_string(got->header.subiteration) + ": " + got->message);
  if (got->state != expected)
    throw TransportError(node + " answered " + to_string(got->state) + " where " + to_string(expected) +
                         " was expected (step " + std::to_string(step) + ", subiteration " +
                         std::to_string(subiteration) + ")");
  return *got;
}

void CouplerLink::stop(std::int32_t step, double time_s, const std::string& reason) {
  command(CommandKind::stop, "", step, 0, time_s, 0.0, reason);
  for (const auto& n : nodes_) {
    await_status(n, step, 0, NodeState::stopped);
    session_.release(n);
  }
}

void CouplerLink::abort(const std::string& reason) noexcept {
  if (session_.refused()) return;  // the nodes on this run id belong to another run
  try {
    // Early in the handshake a node's command reader may still be matching: give it a moment.
    // A node known lost is not waited for: its participant (readers included) is gone.
    const auto alive = static_cast<std::size_t>(
        std::count_if(nodes_.begin(), nodes_.end(), [&](const std::string& n) { return !session_.lost(n); }));
    try {
      commands_.wait_for_readers(alive, 1.0);
    } catch (const TransportError&) {
    }
    command(CommandKind::abort, "", 0, 0, 0.0, 0.0, reason);
    // Short: a dead node's reader stays matched (and never acknowledges) until its participant
    // lease ends; the living ones acknowledge within milliseconds.
    commands_.wait_for_acks(0.25);
  } catch (...) {
  }
}

}  // namespace aero::transport
