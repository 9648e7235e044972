#!/usr/bin/env bash
# Federated training across hosts (issue 34), on one machine: three learner processes,
# the aggregator and the launcher with the channel each in a network namespace of their
# own (tests/netns/topology.sh), over UDP only, finding each other by unicast initial
# peers, secured with DDS Security (the aggregator joins as a role of its own, whose
# permissions grant exactly its topics: tests/security/). The federation's results must
# equal the single-host in-process federation bit for bit, the learners' models must
# have crossed the network (each learner's log counts its updates; the aggregator's its
# rounds), the secured recorder must have recorded the exchange with the results, and
# the traffic must hold no run id in clear. Exits 77 (skipped) where
# namespaces cannot be created.
#   usage: netns_federation_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
source "$src/tests/netns/topology.sh"
netns_hosts a1 a2 a3 g l
netns_udp_qos "$bin/skyroute_qos.xml" "$work/qos.xml" "${ip[a1]}" "${ip[a2]}" "${ip[a3]}" \
  "${ip[g]}" "${ip[l]}"
export SKYROUTE_QOS="$work/qos.xml"
"$bin/skyroute" security init "$work/deployment" > /dev/null

ip netns exec "${ns[hub]}" tcpdump -i any -U -w "$work/traffic.pcap" udp > "$work/tcpdump.log" 2>&1 &
capture=$!
background $capture
sleep 1

run_id="netns-federation-$$"
scenario="$src/tests/data/small.yaml"
args=(--algo qlearning,optimal --seeds 1-2 --learners 3 --quiet)
ip netns exec "${ns[l]}" "$bin/skyroute" launch "$scenario" "${args[@]}" --out "$work/multi" \
  --run-id "$run_id" --security "$work/deployment" --record "$work/multi/run.db" \
  --via "learner-1=ip netns exec ${ns[a1]}" --via "learner-2=ip netns exec ${ns[a2]}" \
  --via "learner-3=ip netns exec ${ns[a3]}" --via "aggregator=ip netns exec ${ns[g]}"
"$bin/skyroute" train "$scenario" "${args[@]}" --inproc --out "$work/single"
for f in summary.json curves.csv paths.csv; do
  cmp "$work/multi/$f" "$work/single/$f"
done
# Each learner flew on the channel's map and exchanged its models over the network.
for k in 1 2 3; do
  log="$work/multi/logs/skyroute-learner-$k.log"
  grep -q "radio map from channel model" "$log"
  grep -q -E "sent: skyroute_model_update=[1-9][0-9]* " "$log" || { cat "$log"; exit 1; }
done
grep -q -E "[1-9][0-9]* rounds of 3 learners; .* 0 updates dropped" \
  "$work/multi/logs/skyroute-aggregator.log" || { cat "$work/multi/logs/skyroute-aggregator.log"; exit 1; }
# The secured recorder may read the exchange, and kept it with the results.
"$bin/skyroute" info "$work/multi/run.db" > "$work/info.txt"
grep -q -E "skyroute_model_update +skyroute::msg::FederatedUpdate +[1-9]" "$work/info.txt" || {
  cat "$work/info.txt"; exit 1; }
# 2 seeds x 3 learners, and the optimum.
grep -q -E "skyroute_policy +skyroute::msg::Policy +7 " "$work/info.txt" || { cat "$work/info.txt"; exit 1; }

kill "$capture"
wait "$capture" || true
packets=$(tcpdump -r "$work/traffic.pcap" 2>/dev/null | wc -l)
[ "$packets" -gt 500 ] || { echo "FAIL: only $packets packets captured"; exit 1; }
if grep -a -q -F "$run_id" "$work/traffic.pcap"; then
  echo "FAIL: the run id crossed the network in clear"
  exit 1
fi
echo "PASS: three learner hosts and an aggregator host, secured, equal the in-process federation"
