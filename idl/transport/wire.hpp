#pragma once
// Conversion between the C++ messages (messages.hpp) and the C types idlc generates from
// ../aero_bus.idl. Wire<M> gives, for each message type M:
//   C            the generated C struct
//   descriptor() its topic descriptor
//   View         a C struct whose sequences and strings point into an M (no copy; M must
//                outlive the view), for dds_write
//   from_c()     an owning copy of a received C sample
#include "aero_bus.h"
#include "idl/transport/messages.hpp"

namespace aero::transport {

template <class M>
struct Wire;

#define AERO_TRANSPORT_WIRE(Msg, CType)                                         \
  template <>                                                                   \
  struct Wire<Msg> {                                                            \
    using C = CType;                                                            \
    static const dds_topic_descriptor_t* descriptor() { return &CType##_desc; } \
    static C view(const Msg& m);                                                \
    static Msg from_c(const C& c);                                              \
  };

AERO_TRANSPORT_WIRE(InterfaceMesh, aero_bus_InterfaceMesh)
AERO_TRANSPORT_WIRE(Displacement, aero_bus_Displacement)
AERO_TRANSPORT_WIRE(SurfacePressure, aero_bus_SurfacePressure)
AERO_TRANSPORT_WIRE(StructuralLoads, aero_bus_StructuralLoads)
AERO_TRANSPORT_WIRE(Command, aero_bus_Command)
AERO_TRANSPORT_WIRE(Status, aero_bus_Status)

#undef AERO_TRANSPORT_WIRE

/// The announcement's view needs storage for its sequence of structs (peers).
template <>
struct Wire<Announcement> {
  using C = aero_bus_Announcement;
  static const dds_topic_descriptor_t* descriptor() { return &aero_bus_Announcement_desc; }
  /// `peers` holds the C peers the view points to; it must outlive the view.
  static C view(const Announcement& m, std::vector<aero_bus_NodeProcess>& peers);
  static Announcement from_c(const C& c);
};

/// The header of a message (for the run/step/subiteration filter); Announcement has none.
inline const SampleHeader* header_of(const Announcement&) { return nullptr; }
template <class M>
const SampleHeader* header_of(const M& m) {
  return &m.header;
}

}  // namespace aero::transport
