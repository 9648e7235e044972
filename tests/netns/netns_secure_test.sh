#!/usr/bin/env bash
# A run secured with DDS Security across hosts (issue 17), on one machine: world,
# channel and learner (with the launcher and the recorder) each in a network namespace
# of its own on a subnet of its own (tests/netns/topology.sh), over UDP only, finding
# each other by unicast initial peers (Fast DDS 2.9.1 cannot secure its discovery
# server: docs/security.md). A fourth host holds a stranger without a certificate and an
# intruder with a valid one that may not write skyroute_action. Checks:
# - the secured run equals the single-host in-process run bit for bit (which the
#   unsecured runs of netns_test.sh and the launch tests equal too);
# - the stranger discovers and receives nothing; the intruder's writer is refused;
# - the traffic between the namespaces (tcpdump at the router) holds neither the run id
#   nor any line of the scenario in clear (netns_test.sh shows the id does cross in
#   clear without security);
# - the recorder recorded the secured run, and its replay into a secured domain on
#   another host reaches a secured live renderer, whose table equals the file's.
# Exits 77 (skipped) where namespaces cannot be created.
#   usage: netns_secure_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
source "$src/tests/netns/topology.sh"
netns_hosts w c l x
netns_udp_qos "$bin/skyroute_qos.xml" "$work/qos.xml" "${ip[w]}" "${ip[c]}" "${ip[l]}" "${ip[x]}"
export SKYROUTE_QOS="$work/qos.xml"
"$bin/skyroute" security init "$work/deployment" > /dev/null
deployment=$work/deployment

ip netns exec "${ns[hub]}" tcpdump -i any -U -w "$work/traffic.pcap" udp > "$work/tcpdump.log" 2>&1 &
capture=$!
background $capture
sleep 1

domain=7
run_id="netns-secure-$$"
ip netns exec "${ns[x]}" "$bin/netns_probe" stranger "$domain" 15 > "$work/stranger.log" 2>&1 &
stranger=$!
ip netns exec "${ns[x]}" "$bin/netns_probe" intruder "$deployment" renderer "$domain" "$run_id" 15 \
  > "$work/intruder.log" 2>&1 &
intruder=$!

scenario="$src/tests/data/small.yaml"
args=(--algo qlearning,sarsa,optimal --seeds 1-2 --parallel-envs 2 --quiet)
ip netns exec "${ns[l]}" "$bin/skyroute" launch "$scenario" "${args[@]}" --out "$work/multi" \
  --run-id "$run_id" --domain "$domain" --security "$deployment" --record "$work/multi/run.db" \
  --via "world=ip netns exec ${ns[w]}" --via "channel=ip netns exec ${ns[c]}"
"$bin/skyroute" train "$scenario" "${args[@]}" --inproc --out "$work/single"
for f in summary.json curves.csv paths.csv; do
  cmp "$work/multi/$f" "$work/single/$f"
done
grep -q "radio map from channel model" "$work/multi/logs/skyroute-world.log"

wait "$stranger" || { cat "$work/stranger.log"; echo "FAIL: the stranger got in"; exit 1; }
grep -q "discovered 0 endpoints, received 0 samples" "$work/stranger.log"
wait "$intruder" || { cat "$work/intruder.log"; echo "FAIL: the intruder got a writer"; exit 1; }
grep -q "refused: the renderer role may not write skyroute_action" "$work/intruder.log"

# Replay of the recorded run into another secured domain, from the world's host to a
# live renderer on the learner's.
ip netns exec "${ns[l]}" "$bin/skyroute" render --live --security "$deployment" --domain 8 \
  --run-id "$run_id" --timeout 60 --quiet --out "$work/live" > "$work/live.log" 2>&1 &
live=$!
sleep 2
ip netns exec "${ns[w]}" "$bin/skyroute" replay "$work/multi/run.db" --fast --security "$deployment" \
  --domain 8 > "$work/replay.log"
wait "$live" || { cat "$work/live.log"; echo "FAIL: the live renderer saw no secured replay"; exit 1; }
"$bin/skyroute" render "$work/multi/run.db" --quiet --out "$work/from_file"
cmp "$work/live/table.csv" "$work/from_file/table.csv"

kill "$capture"
wait "$capture" || true
packets=$(tcpdump -r "$work/traffic.pcap" 2>/dev/null | wc -l)
[ "$packets" -gt 1000 ] || { echo "FAIL: only $packets packets captured"; exit 1; }
if grep -a -q -F "$run_id" "$work/traffic.pcap"; then
  echo "FAIL: the run id crossed the network in clear"
  exit 1
fi
while IFS= read -r line; do
  [ ${#line} -ge 12 ] || continue  # a short line could occur in ciphertext by chance
  if grep -a -q -F -- "$line" "$work/traffic.pcap"; then
    echo "FAIL: scenario text crossed the network in clear: $line"
    exit 1
  fi
done < "$scenario"
echo "PASS: the secured run across four namespaces equals the single-host run; a stranger" \
  "and an unpermitted writer got nothing; $packets packets held nothing in clear"
