#!/usr/bin/env bash
# Multi-host without multicast, on one machine: world, channel and learner (with the
# launcher) each in a network namespace of its own, on subnets of their own joined by a
# router that forwards no multicast, finding each other through a Fast DDS Discovery
# Server (`fastdds discovery`) in a fourth namespace, over UDP only. The results must equal the single-host in-process
# run bit for bit. Exits 77 (skipped) where namespaces cannot be created.
#   usage: netns_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
tag="sr$$"
work=$(mktemp -d)
namespaces=()
server_pid=""

cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null || true
  for ns in "${namespaces[@]}"; do ip netns pids "$ns" 2>/dev/null | xargs -r kill 2>/dev/null || true; done
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

if [ "$(id -u)" -ne 0 ] || ! ip netns add "${tag}hub" 2>/dev/null; then
  echo "SKIP: cannot create network namespaces here (needs root and ip netns)"
  exit 77
fi
namespaces+=("${tag}hub")
# Each "host" sits on a subnet of its own behind a router namespace (the hub), which
# forwards unicast but no multicast: discovery can only work through the server.
ip netns exec "${tag}hub" sysctl -q -w net.ipv4.ip_forward=1
ip netns exec "${tag}hub" ip link set lo up
i=1
for role in ds w c l; do
  ns="${tag}${role}"
  ip netns add "$ns"
  namespaces+=("$ns")
  ip link add "v${tag}${role}" type veth peer name "p${tag}${role}"
  ip link set "v${tag}${role}" netns "$ns"
  ip link set "p${tag}${role}" netns "${tag}hub"
  ip netns exec "${tag}hub" ip addr add "10.77.${i}.1/24" dev "p${tag}${role}"
  ip netns exec "${tag}hub" ip link set "p${tag}${role}" up
  ip netns exec "$ns" ip addr add "10.77.${i}.2/24" dev "v${tag}${role}"
  ip netns exec "$ns" ip link set "v${tag}${role}" up
  ip netns exec "$ns" ip link set lo up
  ip netns exec "$ns" ip route add default via "10.77.${i}.1"
  i=$((i + 1))
done
server=10.77.1.2

# UDP only, so nothing can pass through shared memory behind the network's back.
sed -e 's|<name>skyroute</name>|<name>skyroute</name><userTransports><transport_id>udp_only</transport_id></userTransports><useBuiltinTransports>false</useBuiltinTransports>|' \
    -e 's|<profiles>|<profiles><transport_descriptors><transport_descriptor><transport_id>udp_only</transport_id><type>UDPv4</type></transport_descriptor></transport_descriptors>|' \
    "$bin/skyroute_qos.xml" > "$work/udp_qos.xml"
grep -q udp_only "$work/udp_qos.xml"

ip netns exec "${tag}ds" fastdds discovery -i 0 -l "$server" -p 11811 > "$work/discovery.log" 2>&1 &
server_pid=$!
sleep 1

scenario="$src/tests/data/small.yaml"
args=(--algo qlearning,sarsa,optimal --seeds 1-2 --parallel-envs 2 --quiet)
SKYROUTE_QOS="$work/udp_qos.xml" ROS_DISCOVERY_SERVER="$server:11811" \
  ip netns exec "${tag}l" "$bin/skyroute" launch "$scenario" "${args[@]}" --out "$work/multi" \
  --via "world=ip netns exec ${tag}w" --via "channel=ip netns exec ${tag}c"
"$bin/skyroute" train "$scenario" "${args[@]}" --inproc --out "$work/single"

for f in summary.json curves.csv paths.csv; do
  cmp "$work/multi/$f" "$work/single/$f"
done
# The processes really were apart: each saw the others only through the network.
grep -q "radio map from channel model" "$work/multi/logs/skyroute-world.log"
echo "PASS: the three-namespace run over the discovery server equals the single-host run"
