#pragma once
// Cyclone DDS's own error and warning messages, kept so that a node's error can say why DDS
// refused something (a DDS Security plugin rejecting a certificate, an expired permissions
// document, a profile Cyclone cannot parse) instead of "see above".
//
// One process-wide Cyclone log sink: it writes every message to stderr as Cyclone's default sink
// does (the node's log), and keeps the last ones in memory. Installed on first use.
#include <cstdint>
#include <string>
#include <vector>

namespace aero::transport::dds_log {

/// A position in the message sequence (see since()).
using Mark = std::uint64_t;

/// Installs the sink (once) and returns the current position.
Mark mark();

/// The messages (errors and warnings, without Cyclone's header, trimmed) logged since `m`, oldest
/// first; at most the last 64.
std::vector<std::string> since(Mark m);

/// The messages since `m` that mention DDS Security (plugins, certificates, permissions,
/// governance, handshakes), each distinct one once, joined with "; "; empty when none.
std::string security_messages_since(Mark m);

/// All messages since `m`, each distinct one once, joined with "; "; empty when none.
std::string messages_since(Mark m);

}  // namespace aero::transport::dds_log
