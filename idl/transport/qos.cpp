#include "idl/transport/qos.hpp"

#include <cmath>

namespace aero::transport {

Qos make_qos(QosKind kind, double lease_s) {
  Qos q;
  // max_blocking_time: how long a write may block for flow control before failing [ns].
  dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  if (kind == QosKind::bulk) {
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  } else {
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  }
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(std::llround(lease_s * 1e9)));
  return q;
}

}  // namespace aero::transport
