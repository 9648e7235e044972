# Sourced by the network-namespace tests: hosts on one machine, each a network namespace
# on a subnet of its own behind a router namespace (the hub), which forwards unicast but
# no multicast, so discovery across hosts can only work by unicast. Exits 77 (skipped)
# where namespaces cannot be created.
#   netns_hosts NAME...        host NAME at 10.77.<i>.2 (i = 1, 2, ...): ${ns[NAME]}, ${ip[NAME]}
#   netns_udp_qos IN OUT [PEER...]   the QoS profile IN for UDP only (nothing passes through
#                              shared memory behind the network's back), with the PEER
#                              addresses as initial peers when given
#   netns_fault_link NAME ARG...  host NAME's link to the hub through fault_relay (a TUN
#                              device each side, tests/netns/fault_relay.cc) with its ARGs
#                              (--loss P --delay-ms MS --reorder P --seed N): ${relay[NAME]};
#                              kill -USR1 cuts the link, -USR2 mends it
#   netns_discovery_server HOST   a Fast DDS discovery server on HOST (port 11811):
#                              ${server} is its address
#   netns_await_run DIR        until the run writing DIR is under way (its world has the
#                              channel's radio map); false after 30 s
#   background PID             a process that the cleanup stops
# Work files go to $work, removed at exit with the namespaces.
tag="sr$$"
work=$(mktemp -d)
namespaces=()
background_pids=()
declare -A ns ip index relay

netns_cleanup() {
  for pid in "${background_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for n in "${namespaces[@]}"; do ip netns pids "$n" 2>/dev/null | xargs -r kill 2>/dev/null || true; done
  for n in "${namespaces[@]}"; do ip netns del "$n" 2>/dev/null || true; done
  rm -rf "$work"
}
trap netns_cleanup EXIT

background() { background_pids+=("$1"); }

netns_hosts() {
  if [ "$(id -u)" -ne 0 ] || ! ip netns add "${tag}hub" 2>/dev/null; then
    echo "SKIP: cannot create network namespaces here (needs root and ip netns)"
    exit 77
  fi
  namespaces+=("${tag}hub")
  ns[hub]="${tag}hub"
  ip netns exec "${tag}hub" sysctl -q -w net.ipv4.ip_forward=1
  ip netns exec "${tag}hub" ip link set lo up
  local i=1 host n
  for host in "$@"; do
    n="${tag}${host}"
    ip netns add "$n"
    namespaces+=("$n")
    ip link add "v${n}" type veth peer name "p${n}"
    ip link set "v${n}" netns "$n"
    ip link set "p${n}" netns "${tag}hub"
    ip netns exec "${tag}hub" ip addr add "10.77.${i}.1/24" dev "p${n}"
    ip netns exec "${tag}hub" ip link set "p${n}" up
    ip netns exec "$n" ip addr add "10.77.${i}.2/24" dev "v${n}"
    ip netns exec "$n" ip link set "v${n}" up
    ip netns exec "$n" ip link set lo up
    ip netns exec "$n" ip route add default via "10.77.${i}.1"
    ns[$host]="$n"
    ip[$host]="10.77.${i}.2"
    index[$host]=$i
    i=$((i + 1))
  done
}

netns_udp_qos() {
  local in=$1 out=$2 peers="" address
  shift 2
  for address in "$@"; do peers+="<locator><udpv4><address>${address}</address></udpv4></locator>"; done
  # Initial peers are tried at the ports of participant ids 0..maxInitialPeersRange-1: a
  # host runs up to five participants (launcher, learner, recorder's two, renderer).
  # The shipped profile names its transports (shared memory and UDPv4): the participant's
  # list keeps only udp_only, a UDPv4 descriptor of its own.
  sed -e '/<userTransports>/,/<\/userTransports>/{/skyroute_shm/d;s|skyroute_udp|udp_only|}' \
      -e 's|<transport_descriptors>|<transport_descriptors><transport_descriptor><transport_id>udp_only</transport_id><type>UDPv4</type><maxInitialPeersRange>8</maxInitialPeersRange></transport_descriptor>|' \
      "$in" > "$out"
  if sed -n '/<userTransports>/,/<\/userTransports>/p' "$out" | grep -q skyroute_shm; then
    echo "netns_udp_qos: $out still lists the shared-memory transport" >&2
    return 1
  fi
  if [ -n "$peers" ]; then
    sed -i -e "s|<builtin>|<builtin><initialPeersList>${peers}</initialPeersList>|" "$out"
    grep -q initialPeersList "$out"
  fi
  grep -q udp_only "$out"
}

netns_fault_link() {
  local host=$1 n=${ns[$1]} i=${index[$1]}
  shift
  ip netns exec "$n" ip link del "v${n}" 2>/dev/null || true  # the veth, the first time
  "$bin/fault_relay" --ns-a "/run/netns/$n" --tun-a "t${i}h" --ns-b "/run/netns/${tag}hub" \
    --tun-b "t${i}r" "$@" > "$work/relay_${host}.out" 2> "$work/relay_${host}.log" &
  relay[$host]=$!
  background $!
  local tries=0
  until grep -q ready "$work/relay_${host}.out" 2>/dev/null; do
    tries=$((tries + 1))
    [ $tries -lt 100 ] || { echo "FAIL: fault_relay did not start"; cat "$work/relay_${host}.log"; exit 1; }
    sleep 0.05
  done
  ip netns exec "${tag}hub" ip addr add "10.77.${i}.1/24" dev "t${i}r"
  ip netns exec "${tag}hub" ip link set "t${i}r" up
  ip netns exec "$n" ip addr add "10.77.${i}.2/24" dev "t${i}h"
  ip netns exec "$n" ip link set "t${i}h" up
  ip netns exec "$n" ip route add default via "10.77.${i}.1"
}

netns_await_run() {
  local _
  for _ in $(seq 600); do
    grep -q "radio map from channel model" "$1/logs/skyroute-world.log" 2>/dev/null && return 0
    sleep 0.05
  done
  return 1
}

netns_discovery_server() {
  server=${ip[$1]}
  ip netns exec "${ns[$1]}" fastdds discovery -i 0 -l "$server" -p 11811 > "$work/discovery.log" 2>&1 &
  background $!
}
