<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for runs on one machine, over the loopback interface only.
  Used by default (scripts/run.sh, every node without dash-dash-dds-profile) and by every test.
  Traffic never leaves 127.0.0.1: no multicast, the only peer is the loopback address.

  - ParticipantIndex auto + Peers: unicast discovery needs well-known ports; each participant of a
    domain takes the first free index (ports 7410 + 250 domain + 2 index and up), and discovery
    probes indices 0..MaxAutoParticipantIndex. 3 nodes a run, several runs side by side in one
    domain (partition = run id keeps them apart): 60 leaves room for 20 runs a domain.
  - Socket buffers: the largest sample is a Displacement of 141 x 109 points
    (2 x 3 x 15369 doubles = 738 kB); up to 4 MiB of socket buffer holds several of them in
    flight. min="default": where the kernel allows less (net.core.rmem_max, wmem_max; Debian's
    default is 208 KiB) Cyclone takes what it gets instead of refusing to start; reliable
    retransmission then covers the overflow, at some cost in round-trip time.
  - MaxMessageSize / FragmentSize: fewer, larger datagrams on loopback (MTU 64 kB).
  - WriterLingerDuration: how long a deleted writer keeps trying to deliver unacknowledged
    data; short, so that a node exits promptly after a peer died (a clean stop waits for the
    acknowledgements explicitly).
  - LeaseDuration: the default participant lease; the nodes set theirs to the run's liveliness
    lease ([coupler] liveliness_lease_s), as the lease of every writer (docs/protocol.md, "Failures").
  - SPDPInterval: how often a participant re-announces itself, which renews its lease at its
    peers (automatic liveliness: Cyclone's own event thread sends it, not the node's computing
    thread). Without it Cyclone renews at 80 % of a lease under 10 s, so a 3 s lease was lost
    after a stall of 0.6 s of either process on a loaded machine; every 500 ms, a stall of up to
    the lease - 0.5 s is survived, and a dead node is still noticed within the lease.
    (Measured: docs/protocol.md, "Failures".)
  - Tracing: off. Cyclone's errors and warnings reach stderr (the node's log) through the nodes'
    own log sink (idl/transport/dds_log.hpp), which also quotes them in the node's error line. To
    trace, raise Verbosity (e.g. config, fine); errors and warnings then appear twice.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65000B</MaxMessageSize>
      <FragmentSize>64000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>5s</LeaseDuration>
      <SPDPInterval>500ms</SPDPInterval>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="4MiB"/>
      <SocketSendBufferSize min="default" max="4MiB"/>
      <WriterLingerDuration>100ms</WriterLingerDuration>
    </Internal>
    <Tracing>
      <Verbosity>none</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
