#include "idl/transport/participant.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "idl/transport/dds_log.hpp"
#include "idl/transport/error.hpp"

#ifndef AEROELASTIC_SOURCE_DIR
#define AEROELASTIC_SOURCE_DIR "."
#endif

namespace aero::transport {

std::string default_dds_profile() {
  if (const char* env = std::getenv("AEROELASTIC_DDS_PROFILE"); env && *env) return env;
  return std::string(AEROELASTIC_SOURCE_DIR) + "/configs/dds/loopback.xml";
}

namespace {
std::vector<std::string> split_profiles(const std::string& list) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = list.find(',', from);
    out.push_back(list.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}
}  // namespace

Participant::Participant(ParticipantOptions options) : options_(std::move(options)) {
  const std::string given = options_.dds_profile.empty() ? default_dds_profile() : options_.dds_profile;
  std::string uri;
  for (const std::string& file : split_profiles(given)) {
    std::error_code ec;
    if (file.empty() || !std::filesystem::is_regular_file(file, ec))
      throw TransportError(options_.node + ": DDS profile '" + file + "'" + (file == given ? "" : " (of '" + given + "')") +
                           " not found (give --dds-profile FILE[,FILE...], e.g. configs/dds/loopback.xml)");
    const std::string abs = std::filesystem::absolute(file).lexically_normal().string();
    profile_ += (profile_.empty() ? "" : ",") + abs;
    uri += (uri.empty() ? "file://" : ",file://") + abs;
  }
  if (options_.run_id.empty() || options_.run_id.find_first_of("*?[]\\") != std::string::npos)
    throw TransportError(options_.node + ": run id '" + options_.run_id +
                         "' cannot be a DDS partition (give a non-empty --run-id without * ? [ ] \\)");
  // Cyclone reads CYCLONEDDS_URI when it creates the domain, i.e. with the first participant;
  // several files are merged in order.
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);

  // Cyclone: the participant's liveliness QoS is its DDSI participant lease (AUTOMATIC only).
  dds_qos_t* pq = dds_create_qos();
  dds_qset_liveliness(pq, DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(std::llround(options_.lease_s * 1e9)));
  const dds_log::Mark before = dds_log::mark();
  const dds_entity_t p = dds_create_participant(static_cast<dds_domainid_t>(options_.domain), pq, nullptr);
  dds_delete_qos(pq);
  if (p < 0) {
    // With DDS Security, the plugins validate this node's identity certificate against the
    // identity CA, its private key, and its permissions (signature, subject, validity, domain)
    // here; their messages say which and why.
    const std::string security = dds_log::security_messages_since(before);
    if (!security.empty())
      throw TransportError(options_.node + ": DDS Security refused " + options_.node + " on " + where() + ": " +
                           security +
                           " (its certificate, private key or permissions are invalid, expired or not signed by "
                           "the run's CA: make them with scripts/make_security.sh; docs/protocol.md, \"DDS Security\")");
    const std::string said = dds_log::messages_since(before);
    throw TransportError(options_.node + ": cannot create a DDS participant on " + where() + ": " + dds_strretcode(p) +
                         (said.empty() ? "" : ": " + said) + " (check the profile's XML and the domain id)");
  }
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

dds_entity_t Participant::checked_endpoint(dds_entity_t rc, bool writer, const std::string& topic,
                                           dds_log::Mark before) const {
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY)
    throw TransportError(options_.node + ": DDS Security does not allow " + options_.node + " to " +
                         (writer ? "publish" : "subscribe to") + " topic '" + topic + "' on " + where() +
                         ": its permissions document grants no such rule (scripts/make_security.sh lists what each "
                         "node may publish and subscribe)");
  if (rc < 0) {
    const std::string said = dds_log::messages_since(before);
    throw TransportError(options_.node + ": cannot create a " + (writer ? "writer" : "reader") + " of topic '" + topic +
                         "' on " + where() + ": " + dds_strretcode(rc) + (said.empty() ? "" : ": " + said));
  }
  return rc;
}

dds_entity_t Participant::topic(const std::string& name, const dds_topic_descriptor_t* descriptor) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const dds_entity_t t = dds_create_topic(participant_.get(), descriptor, name.c_str(), nullptr, nullptr);
  if (t == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY)
    throw TransportError(options_.node + ": DDS Security does not allow " + options_.node + " to use topic '" + name +
                         "' on " + where() +
                         ": its permissions document grants neither publishing nor subscribing it "
                         "(scripts/make_security.sh lists what each node may publish and subscribe)");
  check_dds(t, options_.node + ": cannot create topic '" + name + "' on " + where());
  topics_.emplace(name, t);
  return t;
}

}  // namespace aero::transport
