#!/usr/bin/env bash
# Multi-host without multicast, on one machine: world, channel and learner (with the
# launcher) each in a network namespace of its own (tests/netns/topology.sh), finding
# each other through a Fast DDS Discovery Server (`fastdds discovery`) in a fourth
# namespace, over UDP only. The results must equal the single-host in-process run bit
# for bit. The traffic is captured: unsecured, the run id crosses in clear (the control
# for netns_secure_test.sh, which checks that it does not). Exits 77 (skipped) where
# namespaces cannot be created.
#   usage: netns_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
source "$src/tests/netns/topology.sh"
netns_hosts ds w c l
netns_udp_qos "$bin/skyroute_qos.xml" "$work/udp_qos.xml"
netns_discovery_server ds

ip netns exec "${ns[hub]}" tcpdump -i any -U -w "$work/traffic.pcap" udp > "$work/tcpdump.log" 2>&1 &
capture=$!
background $capture
sleep 1

scenario="$src/tests/data/small.yaml"
run_id="netns-clear-$$"
args=(--algo qlearning,sarsa,optimal --seeds 1-2 --parallel-envs 2 --quiet)
SKYROUTE_QOS="$work/udp_qos.xml" ROS_DISCOVERY_SERVER="$server:11811" \
  ip netns exec "${ns[l]}" "$bin/skyroute" launch "$scenario" "${args[@]}" --out "$work/multi" \
  --run-id "$run_id" --via "world=ip netns exec ${ns[w]}" --via "channel=ip netns exec ${ns[c]}"
"$bin/skyroute" train "$scenario" "${args[@]}" --inproc --out "$work/single"

for f in summary.json curves.csv paths.csv; do
  cmp "$work/multi/$f" "$work/single/$f"
done
# The processes really were apart: each saw the others only through the network.
grep -q "radio map from channel model" "$work/multi/logs/skyroute-world.log"
kill "$capture"
wait "$capture" || true
grep -a -q -F "$run_id" "$work/traffic.pcap" || { echo "FAIL: the capture lacks the run id"; exit 1; }
echo "PASS: the three-namespace run over the discovery server equals the single-host run"
