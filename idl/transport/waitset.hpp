#pragma once
// A DDS waitset: blocks until one of the attached conditions (read conditions, readers with a
// status mask) triggers, or a timeout.
#include "idl/transport/entity.hpp"

namespace aero::transport {

class WaitSet {
 public:
  explicit WaitSet(dds_entity_t participant);
  void attach(dds_entity_t condition);
  void detach(dds_entity_t condition);
  /// Waits at most `timeout_s` [s]; true when something triggered.
  bool wait(double timeout_s);

 private:
  Entity ws_;
};

}  // namespace aero::transport
