#!/usr/bin/env bash
# Distributed runs through a faulty link (issue 30), measured the way the second hostile
# sweep measured them: world, channel and learner in network namespaces of their own
# (tests/netns/topology.sh), the channel's link through tests/netns/fault_relay.cc.
#   loss: the small map (200 episodes, qlearning and the optimum, seed 1) at 0, 1 and
#         5 % loss both ways, REPEAT times each, medians and ratios to the clean run;
#         with BEFORE=1 also once at 1 % with the QoS profile before issue 30 (Fast
#         DDS's 3 s heartbeat: minutes);
#   delay: the small map at 5 episodes with 10, 50 and 100 ms each way, against
#         ticks x round trip;
#   cut: the link cut for 3 s and for 8 s in the middle of a run (--peer-timeout 10),
#        and for 12 s (more than the timeout: the run is lost, the channel named).
# Needs root (network namespaces). Usage: bench/bench_network_faults.sh [BUILD_DIR] [REPEAT]
set -euo pipefail
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
build=$(cd "${1:-build}" && pwd)
repeat=${2:-3}
bin=$build/bin
src=$(cd "$(dirname "$0")/.." && pwd)
source "$src/tests/netns/topology.sh"
netns_hosts ds w c l
netns_udp_qos "$bin/skyroute_qos.xml" "$work/udp_qos.xml"
netns_discovery_server ds
# The profile before issue 30: no <times> (Fast DDS's 3 s heartbeat, 5 ms responses).
python3 - "$work/udp_qos.xml" "$work/old_qos.xml" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
open(sys.argv[2], "w").write(re.sub(r"<times>.*?</times>", "", text, flags=re.S))
EOF

full="$src/tests/data/small.yaml"
short="$work/short.yaml"
sed -e 's/^  episodes: 200$/  episodes: 5/' "$full" > "$short"

# run NAME SCENARIO QOS PEER_TIMEOUT RELAY_ARGS...: prints "seconds ticks status"
run() {
  local name=$1 scenario=$2 qos=$3 peer=$4
  shift 4
  netns_fault_link c "$@"
  local start end status=0
  start=$(date +%s.%N)
  SKYROUTE_QOS="$qos" ROS_DISCOVERY_SERVER="$server:11811" \
    ip netns exec "${ns[l]}" "$bin/skyroute" launch "$scenario" --algo qlearning,optimal \
    --seeds 1 --quiet --out "$work/$name" --peer-timeout "$peer" --answer-every-query \
    --via "world=ip netns exec ${ns[w]}" --via "channel=ip netns exec ${ns[c]}" \
    > "$work/$name.out" 2>&1 || status=$?
  end=$(date +%s.%N)
  kill "${relay[c]}"; wait "${relay[c]}" 2>/dev/null || true
  local ticks
  ticks=$(grep -o "[0-9]* ticks" "$work/$name/logs/skyroute-world.log" 2>/dev/null | head -1 | cut -d' ' -f1)
  awk -v a="$start" -v b="$end" -v t="${ticks:-0}" -v s="$status" 'BEGIN {printf "%.2f %d %d\n", b - a, t, s}'
}
median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

echo "loss (both ways), small map, 200 episodes; medians of $repeat"
declare -A loss_median
for loss in 0 0.01 0.05; do
  : > "$work/times"
  for k in $(seq "$repeat"); do
    set -- $(run "loss-$loss-$k" "$full" "$work/udp_qos.xml" 10 --loss "$loss" --seed "$k")
    echo "  loss $loss run $k: $1 s, $2 ticks, exit $3"
    echo "$1" >> "$work/times"
  done
  loss_median[$loss]=$(median < "$work/times")
done
for loss in 0 0.01 0.05; do
  awk -v l="$loss" -v m="${loss_median[$loss]}" -v c="${loss_median[0]}" \
    'BEGIN {printf "  loss %4.1f %%: %7.2f s, %5.2f x the clean run\n", 100 * l, m, m / c}'
done
if [ "${BEFORE:-0}" = 1 ]; then
  set -- $(run old-1 "$full" "$work/old_qos.xml" 10 --loss 0.01 --seed 1)
  awk -v m="$1" -v c="${loss_median[0]}" \
    'BEGIN {printf "  loss  1.0 %% with the profile before issue 30: %7.2f s, %5.2f x\n", m, m / c}'
fi

echo "delay (each way), small map, 5 episodes"
for delay in 0 10 50 100; do
  set -- $(run "delay-$delay" "$short" "$work/udp_qos.xml" 10 --delay-ms "$delay")
  awk -v d="$delay" -v s="$1" -v t="$2" \
    'BEGIN {rt = 2 * d / 1000; printf "  %3d ms: %7.2f s for %d ticks; ticks x round trip %7.2f s\n", d, s, t, t * rt}'
done

echo "cut in the middle of a run (--peer-timeout 10), small map, 200 episodes"
for cut in 3 8 12; do
  netns_fault_link c --seed 1
  start=$(date +%s.%N)
  SKYROUTE_QOS="$work/udp_qos.xml" ROS_DISCOVERY_SERVER="$server:11811" \
    ip netns exec "${ns[l]}" "$bin/skyroute" launch "$full" --algo qlearning,optimal --seeds 1 \
    --quiet --out "$work/cut-$cut" --peer-timeout 10 --answer-every-query \
    --via "world=ip netns exec ${ns[w]}" --via "channel=ip netns exec ${ns[c]}" \
    > "$work/cut-$cut.out" 2>&1 &
  launch=$!
  netns_await_run "$work/cut-$cut"
  sleep 0.5
  kill -USR1 "${relay[c]}"
  sleep "$cut"
  kill -USR2 "${relay[c]}"
  status=0
  wait "$launch" || status=$?
  end=$(date +%s.%N)
  kill "${relay[c]}"; wait "${relay[c]}" 2>/dev/null || true
  same=no
  cmp -s "$work/cut-$cut/summary.json" "$work/loss-0-1/summary.json" && same=yes
  awk -v c="$cut" -v a="$start" -v b="$end" -v s="$status" -v same="$same" \
    'BEGIN {printf "  %2d s cut: %7.2f s, exit %d, same bits as the clean run: %s\n", c, b - a, s, same}'
  grep -E "waiting for|answers again|stopped answering" "$work/cut-$cut.out" | sed 's/^/    /' | cut -c1-160
done
