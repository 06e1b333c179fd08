#!/usr/bin/env bash
# The three-node run of scripts/run.sh on two "hosts": two Linux network namespaces joined by a
# veth pair, with unicast DDS between them (configs/dds/two_hosts.xml.template; no multicast).
#   host A (namespace aero-a-PID, 10.201.0.1/24 on the veth):  fluid_node
#   host B (namespace aero-b-PID, 10.201.0.2/24 on the veth):  structure_node, coupler_node
# Each namespace has only its loopback and its end of the veth pair, so DDS traffic can only take
# the veth pair (and loopback); the profiles name the veth addresses only. Needs root (ip netns).
#
#   scripts/run_two_hosts.sh [--secure] [--capture] [the options of scripts/run.sh]
#   --secure             the "secure" profile: DDS Security between the hosts (a throwaway CA,
#                        an identity certificate and permissions per node, signed governance:
#                        participants authenticated, discovery, liveliness and data encrypted,
#                        messages signed), made by scripts/make_security.sh into RUN_DIR/security
#                        for this run's domain and run id; each node gets its host's profile and
#                        its own security fragment (--dds-profile HOST.xml,security/NODE/security.xml)
#   --capture            record the veth traffic of host A (tcpdump, UDP) into
#                        RUN_DIR/veth-host-a.pcap
#   --fluid-ranks N      the fluid node on N MPI ranks spanning both hosts: ceil(N/2) on host A
#                        (rank 0, the DDS participant, among them), the rest on host B; mpirun
#                        runs on host A with a hostfile of the two veth addresses
#                        (RUN_DIR/mpi-hosts), starts Open MPI's daemon on host B through a launch
#                        agent that enters B's namespace (RUN_DIR/mpi-agent.sh, plm_rsh_agent;
#                        on real machines that is ssh), and keeps its runtime and the ranks' TCP
#                        traffic on the veth pair's subnet (oob/btl_tcp_if_include; shared memory
#                        between the ranks of one host): scripts/mpi_lib.sh mpi_hosts_command
#   AERO_TWO_HOSTS_NET   environment: the /24 prefix of the pair (default 10.201.0)
#
# The run folder also gets the two profiles made from the template (dds-host-a.xml,
# dds-host-b.xml). The namespaces are removed on every exit (end, failure, Ctrl-C).
# README, "Two hosts", says how to do the same on two real machines.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
script=run_two_hosts.sh
# shellcheck source=locate.sh
. "$here/scripts/locate.sh"
bin=$aero_bin
# shellcheck source=launch_lib.sh
. "$here/scripts/launch_lib.sh"
# shellcheck source=mpi_lib.sh
. "$here/scripts/mpi_lib.sh"

launch_help() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"
  launch_usage_options
}

secure=0
capture=0
launch_args=()
for a in "$@"; do
  case "$a" in
    --secure) secure=1 ;;
    --capture) capture=1 ;;
    *) launch_args+=("$a") ;;
  esac
done
launch_parse "${launch_args[@]}"
if ((capture)) && ! command -v tcpdump >/dev/null 2>&1; then
  echo "$script: --capture needs tcpdump (scripts/setup.sh installs it)" >&2
  exit 77
fi

if [ "$(id -u)" != 0 ]; then
  echo "$script: needs root to create network namespaces (ip netns); run it as root or use scripts/run.sh" >&2
  exit 77
fi
if ! command -v ip >/dev/null 2>&1; then
  echo "$script: the 'ip' command (iproute2) is missing: apt-get install iproute2" >&2
  exit 77
fi
if ((fluid_ranks > 1)) && ! command -v unshare >/dev/null 2>&1; then
  echo "$script: --fluid-ranks needs unshare (util-linux) to give each namespace its own host name" >&2
  exit 77
fi

net=${AERO_TWO_HOSTS_NET:-10.201.0}
addr_a="$net.1"
addr_b="$net.2"
ns_a="aero-a-$$"
ns_b="aero-b-$$"
veth_a="aeroa$$"
veth_b="aerob$$"
veth_a=${veth_a:0:15}
veth_b=${veth_b:0:15}

# What crossed the veth pair (host A's end), once, before the namespaces go.
veth_reported=0
report_veth() {
  ((veth_reported)) && return 0
  veth_reported=1
  local stats
  stats=$(ip -n "$ns_a" -s -o link show "$veth_a" 2>/dev/null) || return 0
  # -o -s: "... RX: bytes packets ... \    BYTES PACKETS ... TX: ... \    BYTES PACKETS ..."
  echo "$stats" | awk -v s="$script" '{ n = split($0, f, "\\\\"); split(f[n - 2], rx, " "); split(f[n], tx, " ");
    printf "%s: veth pair (host A end): %s bytes / %s packets received, %s bytes / %s packets sent\n", s, rx[1], rx[2], tx[1], tx[2] }'
}

capture_pid=""
stop_capture() {
  [ -n "$capture_pid" ] || return 0
  sleep 0.2  # the last packets
  kill -INT "$capture_pid" 2>/dev/null
  wait "$capture_pid" 2>/dev/null
  capture_pid=""
}

cleanup_extra() {
  stop_capture
  report_veth
  ip netns del "$ns_a" 2>/dev/null
  ip netns del "$ns_b" 2>/dev/null
  ip link del "$veth_a" 2>/dev/null
  return 0
}
trap 'launch_cleanup' EXIT

setup_net() {
  ip netns add "$ns_a" && ip netns add "$ns_b" &&
    ip link add "$veth_a" type veth peer name "$veth_b" &&
    ip link set "$veth_a" netns "$ns_a" && ip link set "$veth_b" netns "$ns_b" &&
    ip -n "$ns_a" addr add "$addr_a/24" dev "$veth_a" && ip -n "$ns_b" addr add "$addr_b/24" dev "$veth_b" &&
    ip -n "$ns_a" link set lo up && ip -n "$ns_b" link set lo up &&
    ip -n "$ns_a" link set "$veth_a" up && ip -n "$ns_b" link set "$veth_b" up
}
if ! err=$(setup_net 2>&1); then
  echo "$script: cannot build the two namespaces (ip netns / veth): $err" >&2
  echo "$script: (in a container this needs CAP_SYS_ADMIN and CAP_NET_ADMIN)" >&2
  exit 77
fi

launch_prepare

template="$here/configs/dds/two_hosts.xml.template"
profile_a="$out/dds-host-a.xml"
profile_b="$out/dds-host-b.xml"
sed -e "s/@LOCAL_ADDRESS@/$addr_a/g" -e "s/@PEER_ADDRESS@/$addr_b/g" "$template" >"$profile_a" &&
  sed -e "s/@LOCAL_ADDRESS@/$addr_b/g" -e "s/@PEER_ADDRESS@/$addr_a/g" "$template" >"$profile_b" ||
  { echo "$script: cannot write the DDS profiles into $out" >&2; exit 1; }
echo "$script: host A = namespace $ns_a ($addr_a): fluid_node; host B = namespace $ns_b ($addr_b): structure_node, coupler_node"
if ((fluid_ranks > 1)); then
  # The hostfile (rank 0 on host A, filled first: --map-by slot) and the launch agent: Open MPI
  # runs "AGENT HOST COMMAND..." for a host that is not the one mpirun runs on, as it would run ssh.
  ranks_a=$(((fluid_ranks + 1) / 2))
  printf '%s slots=%d\n%s slots=%d\n' "$addr_a" "$ranks_a" "$addr_b" $((fluid_ranks - ranks_a)) >"$out/mpi-hosts"
  cat >"$out/mpi-agent.sh" <<AGENT
#!/bin/sh
# Open MPI's launch agent of this run (plm_rsh_agent): runs its daemon's command in the namespace
# of the host it names, as ssh would run it on that host. Written by scripts/run_two_hosts.sh.
host=\$1
shift
case "\$host" in
  $addr_a) ns=$ns_a ;;
  $addr_b) ns=$ns_b ;;
  *) echo "mpi-agent.sh: unknown host '\$host' (this run's hosts: $addr_a, $addr_b)" >&2; exit 1 ;;
esac
echo "mpi-agent.sh: Open MPI daemon for host \$host in namespace \$ns" >>"$out/mpi-agent.log"
# Each host its own host name (a UTS namespace), as two machines have: Open MPI takes ranks with
# the same host name for ranks of one machine and would join them by shared memory.
exec ip netns exec "\$ns" unshare --uts /bin/sh -c "hostname \$ns && \$*"
AGENT
  chmod +x "$out/mpi-agent.sh"
  mpi_hosts_command "$fluid_ranks" "$out/mpi-hosts" "$net.0/24" "$out/mpi-agent.sh" || exit 2
  echo "$script: fluid_node on $fluid_ranks MPI ranks: $ranks_a on host A, $((fluid_ranks - ranks_a)) on host B" \
       "(Open MPI over $net.0/24: hostfile $out/mpi-hosts, launch agent $out/mpi-agent.sh)"
fi

if ((secure)); then
  "$here/scripts/make_security.sh" "$out" --domain "$domain" --run-id "$run_id" --days 1 >"$out/make_security.log" 2>&1
  rc=$?
  if ((rc != 0)); then
    echo "$script: --secure: cannot make the DDS Security material: $(tail -n 1 "$out/make_security.log")" >&2
    exit "$rc"
  fi
  echo "$script: secure profile: DDS Security (run CA, identity and permissions per node) in $out/security"
fi
if ((capture)); then
  ip netns exec "$ns_a" tcpdump -i "$veth_a" -B 65536 -U -n -w "$out/veth-host-a.pcap" udp >"$out/tcpdump.log" 2>&1 &
  capture_pid=$!
  for _ in $(seq 50); do grep -q "listening on" "$out/tcpdump.log" 2>/dev/null && break; sleep 0.1; done
  echo "$script: capturing host A's veth traffic into $out/veth-host-a.pcap"
fi

# fluid_node on host A (its ranks on both with --fluid-ranks), the others on host B, each with
# its host's profile.
start_node() {
  local n=$1 log=$2 ns=$ns_b profile=$profile_b
  shift 2
  if [ "$n" = fluid_node ]; then ns=$ns_a; profile=$profile_a; fi
  if ((secure)); then profile="$profile,$out/security/$n/security.xml"; fi
  if [ "$n" = fluid_node ] && ((fluid_ranks > 1)); then
    # mpirun on host A under A's own host name (mpi-agent.sh does the same for B).
    setsid ip netns exec "$ns" unshare --uts /bin/sh -c 'hostname "$0" && exec "$@"' "$ns" \
      "${mpi_cmd[@]}" "$bin/$n" "$@" --dds-profile "$profile" >"$log" 2>&1 &
  else
    setsid ip netns exec "$ns" "$bin/$n" "$@" --dds-profile "$profile" >"$log" 2>&1 &
  fi
}

launch_start
launch_wait
launch_finish
