#!/usr/bin/env bash
# Distributed runs through a faulty link, on one machine: world, channel and learner
# (with the launcher) each in a network namespace (tests/netns/topology.sh), the
# channel's link to the others through tests/netns/fault_relay.cc. With 5 % loss both
# ways and reordering, with 10 ms of delay each way, and with the link cut for 5 s in
# the middle of the run (--peer-timeout 20), the results equal the single-host
# in-process run bit for bit; the cut is reported as a wait naming the channel, and its
# end as a resume. The small map at 60 episodes (about 2,000 ticks) keeps it short.
# The times go to docs/benchmarks.md through bench/bench_network_faults.sh, not here.
# Exits 77 (skipped) where namespaces cannot be created.
#   usage: netns_fault_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
source "$src/tests/netns/topology.sh"
netns_hosts ds w c l
netns_udp_qos "$bin/skyroute_qos.xml" "$work/udp_qos.xml"
netns_discovery_server ds

scenario="$work/small.yaml"
sed -e 's/^  episodes: 200$/  episodes: 60/' "$src/tests/data/small.yaml" > "$scenario"
grep -q "episodes: 60" "$scenario"
args=(--algo qlearning,optimal --seeds 1 --quiet)
# The channel asked every step, so the lockstep's link queries cross the faulty link
# (by default the world answers them from the radio map and the channel's link carries
# only its radio map and heartbeats).
launch_args=(--answer-every-query)
"$bin/skyroute" train "$scenario" "${args[@]}" --inproc --out "$work/single"

# launch_through NAME RELAY_ARGS...: a distributed run with the channel behind the relay.
launch_through() {
  local name=$1
  shift
  netns_fault_link c "$@"
  SKYROUTE_QOS="$work/udp_qos.xml" ROS_DISCOVERY_SERVER="$server:11811" \
    timeout 300 ip netns exec "${ns[l]}" "$bin/skyroute" launch "$scenario" "${args[@]}" \
    "${launch_args[@]}" --out "$work/$name" --peer-timeout 20 \
    --via "world=ip netns exec ${ns[w]}" --via "channel=ip netns exec ${ns[c]}" \
    > "$work/$name.out" 2>&1 &
}
same_bits() {
  local name=$1
  for f in summary.json curves.csv paths.csv; do
    cmp "$work/$name/$f" "$work/single/$f" || { echo "FAIL: $name: $f differs"; cat "$work/$name.out"; exit 1; }
  done
}
mend_link() {
  kill "${relay[c]}"
  wait "${relay[c]}" 2>/dev/null || true
  cat "$work/relay_c.log"
}

launch_through lossy --loss 0.05 --reorder 0.02 --seed 7
wait $! || { echo "FAIL: the lossy run failed"; cat "$work/lossy.out"; exit 1; }
same_bits lossy
mend_link

launch_through delayed --delay-ms 10 --seed 8
wait $! || { echo "FAIL: the delayed run failed"; cat "$work/delayed.out"; exit 1; }
same_bits delayed
mend_link

launch_through cut --seed 9
run=$!
netns_await_run "$work/cut" || { echo "FAIL: the run did not start"; cat "$work/cut.out"; exit 1; }
sleep 0.5
kill -USR1 "${relay[c]}"
sleep 5
kill -USR2 "${relay[c]}"
wait $run || { echo "FAIL: the run did not survive a 5 s cut"; cat "$work/cut.out"; exit 1; }
same_bits cut
grep -q "waiting for skyroute-channel" "$work/cut.out" || { echo "FAIL: no waiting line"; cat "$work/cut.out"; exit 1; }
grep -q "skyroute-channel answers again" "$work/cut.out" || { echo "FAIL: no resume line"; cat "$work/cut.out"; exit 1; }
mend_link
echo "PASS: lossy, delayed and cut links give the in-process bits"
