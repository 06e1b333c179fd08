#include "idl/transport/waitset.hpp"

#include <cmath>

#include "idl/transport/error.hpp"

namespace aero::transport {

WaitSet::WaitSet(dds_entity_t participant) {
  ws_ = Entity(check_dds(dds_create_waitset(participant), "cannot create a DDS waitset"));
}

void WaitSet::attach(dds_entity_t condition) {
  check_dds(dds_waitset_attach(ws_.get(), condition, condition), "cannot attach a condition to the DDS waitset");
}

void WaitSet::detach(dds_entity_t condition) { dds_waitset_detach(ws_.get(), condition); }

bool WaitSet::wait(double timeout_s) {
  dds_attach_t triggered[16];
  const auto ns = static_cast<dds_duration_t>(std::llround(std::max(0.0, timeout_s) * 1e9));
  const dds_return_t n = dds_waitset_wait(ws_.get(), triggered, 16, ns);
  check_dds(n, "DDS waitset wait failed");
  return n > 0;
}

}  // namespace aero::transport
