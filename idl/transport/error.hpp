#pragma once
// Errors of the transport layer. Every message says what failed, where (domain, partition, DDS
// profile) and what to do about it; node_main prints it as the node's one error line.
#include <string>
#include <stdexcept>

#include <dds/dds.h>

#include "common/error/failure.hpp"

namespace aero::transport {

/// Any failure of the DDS layer (creating entities, writing, waiting); exit code "protocol"
/// unless a subclass says otherwise (error/failure.hpp).
class TransportError : public Failure {
 public:
  explicit TransportError(const std::string& what, ExitCode kind = ExitCode::protocol) : Failure(kind, what) {}
};

/// A node that was part of the run is gone: its liveliness lease expired (killed, hung, or cut
/// off) or it left without being told to stop.
class PeerLost : public TransportError {
 public:
  PeerLost(std::string node, const std::string& message)
      : TransportError(message, ExitCode::peer), node_(std::move(node)) {}
  [[nodiscard]] const std::string& node() const { return node_; }

 private:
  std::string node_;
};

/// A node announced a configuration hash different from ours.
class ConfigMismatch : public TransportError {
 public:
  using TransportError::TransportError;
};

/// The run id is in use on this domain by another run (another process of this node's name, or
/// peers that run with one): this node does not join. Exit code "usage": give another --run-id.
class RunIdInUse : public TransportError {
 public:
  explicit RunIdInUse(const std::string& what) : TransportError(what, ExitCode::usage) {}
};

/// The coupler ordered ABORT (another node failed); the message carries its reason.
class RunAborted : public TransportError {
 public:
  explicit RunAborted(const std::string& what) : TransportError(what, ExitCode::peer) {}
};

/// A node answered FAILED (coupler side): which node, and its message.
class NodeFailed : public TransportError {
 public:
  NodeFailed(std::string node, const std::string& message)
      : TransportError(message, ExitCode::peer), node_(std::move(node)) {}
  [[nodiscard]] const std::string& node() const { return node_; }

 private:
  std::string node_;
};

/// Throws TransportError("<what>: <dds reason>") when `rc` is a DDS error (< 0); returns rc.
inline dds_return_t check_dds(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw TransportError(what + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace aero::transport
