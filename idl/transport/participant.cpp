#include "transport/participant.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "transport/error.hpp"

#ifndef AEROELASTIC_SOURCE_DIR
#define AEROELASTIC_SOURCE_DIR "."
#endif

namespace aero::transport {

std::string default_dds_profile() {
  if (const char* env = std::getenv("AEROELASTIC_DDS_PROFILE"); env && *env) return env;
  return std::string(AEROELASTIC_SOURCE_DIR) + "/configs/dds/loopback.xml";
}

Participant::Participant(ParticipantOptions options) : options_(std::move(options)) {
  const std::string given = options_.dds_profile.empty() ? default_dds_profile() : options_.dds_profile;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(given, ec))
    throw TransportError(options_.node + ": DDS profile '" + given +
                         "' not found (give --dds-profile FILE, e.g. configs/dds/loopback.xml)");
  profile_ = std::filesystem::absolute(given).lexically_normal().string();
  if (options_.run_id.empty() || options_.run_id.find_first_of("*?[]\\") != std::string::npos)
    throw TransportError(options_.node + ": run id '" + options_.run_id +
                         "' cannot be a DDS partition (give a non-empty --run-id without * ? [ ] \\)");
  // Cyclone reads CYCLONEDDS_URI when it creates the domain, i.e. with the first participant.
  setenv("CYCLONEDDS_URI", ("file://" + profile_).c_str(), 1);

  // Cyclone: the participant's liveliness QoS is its DDSI participant lease (AUTOMATIC only).
  dds_qos_t* pq = dds_create_qos();
  dds_qset_liveliness(pq, DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(std::llround(options_.lease_s * 1e9)));
  const dds_entity_t p = dds_create_participant(static_cast<dds_domainid_t>(options_.domain), pq, nullptr);
  dds_delete_qos(pq);
  if (p < 0)
    throw TransportError(options_.node + ": cannot create a DDS participant on " + where() + ": " +
                         dds_strretcode(p) + " (Cyclone prints the reason above: check the profile's XML and the domain id)");
  participant_ = Entity(p);

  dds_qos_t* q = dds_create_qos();
  const char* partitions[] = {options_.run_id.c_str()};
  dds_qset_partition(q, 1, partitions);
  const dds_entity_t pub = dds_create_publisher(p, q, nullptr);
  const dds_entity_t sub = dds_create_subscriber(p, q, nullptr);
  dds_delete_qos(q);
  check_dds(pub, options_.node + ": cannot create the DDS publisher on " + where());
  check_dds(sub, options_.node + ": cannot create the DDS subscriber on " + where());
  publisher_ = Entity(pub);
  subscriber_ = Entity(sub);
}

std::string Participant::where() const {
  return "domain " + std::to_string(options_.domain) + ", partition '" + options_.run_id + "', DDS profile " +
         (profile_.empty() ? options_.dds_profile : profile_);
}

dds_entity_t Participant::topic(const std::string& name, const dds_topic_descriptor_t* descriptor) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const dds_entity_t t = dds_create_topic(participant_.get(), descriptor, name.c_str(), nullptr, nullptr);
  check_dds(t, options_.node + ": cannot create topic '" + name + "' on " + where());
  topics_.emplace(name, t);
  return t;
}

}  // namespace aero::transport
