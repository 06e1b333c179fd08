#pragma once
// A physics node's watch on its coupler while the node computes.
//
// A node reads its commands and checks its peers' liveliness only while it waits on the bus
// (Session::wait_until). During a long computation (a fluid step on a fine grid, a Newton solve,
// any step on a loaded machine) the coupler's ABORT, or the coupler's loss, would be noticed only
// when that computation ends: seconds to minutes after the lease. The watchdog is a thread with
// its own command reader and announcement reader: it notices them at once and, when the node has
// not come back to the bus for `grace_s` since (it is still computing), writes the node's final
// line (as the node would: last_words) and ends the process with exit code 5, "another node failed
// or vanished" (docs/exit_codes.md). Nothing the node is computing can be used any more: the
// coupler has stopped the run or is gone.
//
// Disarmed for good when the node stops by itself (STOP, an ABORT or a lost coupler it noticed,
// its own failure): then the node's own exit path runs undisturbed.
#include <atomic>
#include <functional>
#include <string>
#include <thread>

#include "idl/transport/entity.hpp"
#include "idl/transport/messages.hpp"
#include "idl/transport/participant.hpp"

namespace aero::transport {

/// How a process says its last words: by default "[<node>] ERROR <message>" on stderr. The node
/// mains set one that writes the final line through their log (idl/support/bus_setup.cpp).
void set_last_words(std::function<void(const std::string& node, const std::string& message)> f);

class Watchdog {
 public:
  /// Creates the watchdog's command and announcement readers (before the handshake, so that they
  /// match with the node's own).
  Watchdog(Participant& participant, const std::string& node, double lease_s, double grace_s = 0.5);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  /// Starts watching `coupler` (the process the node joined the run with). `entries` counts the
  /// node's waits on the bus (Session::wait_entries); `waiting` says it waits now.
  void arm(const NodeProcess& coupler, const std::atomic<std::uint64_t>& entries, const std::atomic<bool>& waiting);

  /// The node stops by itself: never act.
  void disarm() { disarmed_ = true; }

 private:
  void run();
  /// Why the run is over for this node ("" while it is not): the coupler's ABORT, or its loss.
  std::string reason();

  std::string node_;
  std::string where_;
  double lease_s_, grace_s_;
  NodeProcess coupler_;
  Entity commands_, announcements_, waitset_;
  const std::atomic<std::uint64_t>* entries_ = nullptr;
  const std::atomic<bool>* waiting_ = nullptr;
  std::atomic<bool> disarmed_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace aero::transport
