#pragma once
// QoS profiles of the coupling topics (docs/protocol.md, "Topics and QoS"):
//   bulk   : RELIABLE, KEEP_ALL, VOLATILE            (displacement, pressure, loads, command, status)
//   latched: RELIABLE, KEEP_LAST 1, TRANSIENT_LOCAL   (interface meshes, announcements)
// Both with liveliness AUTOMATIC and the run's lease, so that a reader notices a dead writer
// within the lease.
#include <utility>

#include <dds/dds.h>

namespace aero::transport {

enum class QosKind { bulk,
                     latched };

/// Owning dds_qos_t.
class Qos {
 public:
  Qos() : q_(dds_create_qos()) {}
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& o) noexcept : q_(std::exchange(o.q_, nullptr)) {}
  ~Qos() {
    if (q_) dds_delete_qos(q_);
  }
  [[nodiscard]] dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

/// The QoS of a coupling topic of the given kind; `lease_s` the liveliness lease [s].
Qos make_qos(QosKind kind, double lease_s);

}  // namespace aero::transport
