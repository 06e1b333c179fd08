#pragma once
// A DDS domain participant of one node, with the publisher and subscriber of its run.
//
// Run isolation: the participant joins DDS domain `domain`, and its publisher and subscriber use
// the partition `run_id`, so that runs side by side (tests under ctest -j) never see each other's
// samples, whether they share a domain or not.
//
// Lease: the participant's DDSI lease is the run's liveliness lease (not the profile's
// Discovery/LeaseDuration), so that a peer that stops (killed, stopped, cut off) is removed whole
// -- its writers lose liveliness and its readers are unmatched -- after one lease. With a longer
// participant lease its readers stayed matched until then: a reliable write to a killed peer
// (flow control waits for its acknowledgement) blocked the writing node past the liveliness
// lease, up to the participant lease (docs/protocol.md, "Failures").
//
// The Cyclone DDS configuration comes from an XML profile (configs/dds/loopback.xml by default):
// the constructor sets CYCLONEDDS_URI to it before creating the participant, replacing any value
// inherited from the environment, so that a node never talks to a network it was not told to.
#include <map>
#include <string>

#include "idl/transport/dds_log.hpp"
#include "idl/transport/entity.hpp"

namespace aero::transport {

struct ParticipantOptions {
  std::string node;         ///< this node's name (for messages)
  int domain = 0;           ///< DDS domain id [0, 230]
  std::string run_id;       ///< the run; also the DDS partition (no '*' or '?')
  std::string dds_profile;  ///< Cyclone XML profile(s): FILE or FILE,FILE,... merged in order (e.g. a
                            ///< network profile, then a node's DDS Security fragment); empty:
                            ///< default_dds_profile()
  double lease_s = 3.0;     ///< participant lease = the writers' liveliness lease [s]
};

/// The default profile: $AEROELASTIC_DDS_PROFILE if set, else <source dir>/configs/dds/loopback.xml
/// (the source dir compiled in as AEROELASTIC_SOURCE_DIR), so that it is found from any cwd.
std::string default_dds_profile();

class Participant {
 public:
  /// Throws TransportError when the profile is missing or Cyclone refuses it or the domain.
  explicit Participant(ParticipantOptions options);

  [[nodiscard]] dds_entity_t get() const { return participant_.get(); }
  [[nodiscard]] dds_entity_t publisher() const { return publisher_.get(); }
  [[nodiscard]] dds_entity_t subscriber() const { return subscriber_.get(); }
  [[nodiscard]] const ParticipantOptions& options() const { return options_; }
  /// Absolute path(s) of the DDS profile(s) in use, comma-separated.
  [[nodiscard]] const std::string& profile() const { return profile_; }
  /// "domain 7, partition 'run-12', DDS profile /path/loopback.xml", for messages.
  [[nodiscard]] std::string where() const;

  /// The topic `name` of type `descriptor`, created on first use.
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t* descriptor);

  /// `rc` of dds_create_writer (`writer`) or dds_create_reader on `topic`, checked: throws
  /// TransportError naming the node, the topic and why (DDS Security's refusal, or Cyclone's
  /// messages since `before`).
  dds_entity_t checked_endpoint(dds_entity_t rc, bool writer, const std::string& topic, dds_log::Mark before) const;

 private:
  ParticipantOptions options_;
  std::string profile_;
  Entity participant_;  // declared first: deleted last (dds_delete also deletes its children)
  Entity publisher_;
  Entity subscriber_;
  std::map<std::string, dds_entity_t> topics_;  // owned by the participant
};

}  // namespace aero::transport
