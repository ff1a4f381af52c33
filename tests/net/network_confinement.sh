#!/usr/bin/env bash
# Network confinement of the DDS traffic, checked on an interface of our own:
#  1. In a namespace whose only external interface is a veth, the demo (default profile) works and sends
#     not one packet through the veth: discovery and data stay on shared memory and 127.0.0.1.
#  2. A recorded lockstep flight (the main job's shape: mav fly + the stack + the Cyclone DDS recorder) in
#     the same namespace sends not one packet through the veth either, and records.
#  3. With the opt-in mavstack_network profile, a source in namespace A and a monitor in namespace B
#     ("two hosts") talk across the veth: the same counter does move, so check 1 can fail.
# Addresses are inside the namespaces this script creates (10.213.7.0/24 on the veth pair) and nowhere else.
set -euo pipefail
mav=$1
domain=${2:-73}
procs=$(cd "$(dirname "$0")/../../deploy/processes" && pwd)
a=mavstack_a_$$ b=mavstack_b_$$
cleanup() { ip netns del "$a" 2>/dev/null || true; ip netns del "$b" 2>/dev/null || true; }
trap cleanup EXIT

ip netns add "$a"
ip netns add "$b"
ip link add veth_a netns "$a" type veth peer name veth_b netns "$b"
for ns in "$a" "$b"; do
  ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
  ip -n "$ns" link set lo up
done
ip -n "$a" addr add 10.213.7.1/24 dev veth_a
ip -n "$b" addr add 10.213.7.2/24 dev veth_b
ip -n "$a" link set veth_a up
ip -n "$b" link set veth_b up
ip -n "$a" route add 224.0.0.0/4 dev veth_a
ip -n "$b" route add 224.0.0.0/4 dev veth_b

tx() { ip netns exec "$a" cat /sys/class/net/veth_a/statistics/tx_packets; }

fail=0
before=$(tx)
out=$(ip netns exec "$a" "$mav" demo --domain "$domain" 2>&1) || { echo "$out"; echo "FAIL: demo failed"; exit 1; }
after=$(tx)
received=$(grep -oE "total imu: [0-9.]+ Hz, [0-9]+ received" <<<"$out" | grep -oE "[0-9]+ received" | cut -d' ' -f1)
echo "localhost profile: ${received:-0} samples received, $((after - before)) packets sent on the external veth"
if [[ -z $received || $received -lt 1000 ]]; then echo "FAIL: the demo did not deliver data"; fail=1; fi
if ((after != before)); then echo "FAIL: DDS traffic left the host's loopback"; fail=1; fi

scenario=$(cd "$(dirname "$0")/../flight" && pwd)/short_lockstep.yaml
composed=$(cd "$procs/../deployments" && pwd)/sim_composed.yaml
rec=$(mktemp --suffix .mcap)
before=$(tx)
out=$(ip netns exec "$a" "$mav" fly "$scenario" --deploy "$composed" --record "$rec" --domain "$domain" 2>&1) \
  || { echo "$out" | tail -20; echo "FAIL: the recorded flight failed"; fail=1; }
after=$(tx)
bytes=$(stat -c %s "$rec")
rm -f "$rec"
echo "recorded flight: $bytes bytes recorded, $((after - before)) packets sent on the external veth"
if ((bytes < 1000000)); then echo "FAIL: the recorder recorded (almost) nothing"; fail=1; fi
if ((after != before)); then echo "FAIL: the flight's or the recorder's DDS traffic left the host's loopback"; fail=1; fi

before=$(tx)
ip netns exec "$b" "$mav" run "$procs/demo_monitor.yaml" --domain "$domain" --profile mavstack_network \
  >"/tmp/mavstack_net_$$.log" 2>&1 &
monitor=$!
ip netns exec "$a" "$mav" run "$procs/demo_source.yaml" --domain "$domain" --profile mavstack_network >/dev/null 2>&1 || true
wait "$monitor" || true
after=$(tx)
received=$(grep -oE "total imu: [0-9.]+ Hz, [0-9]+ received" "/tmp/mavstack_net_$$.log" | grep -oE "[0-9]+ received" | cut -d' ' -f1)
rm -f "/tmp/mavstack_net_$$.log"
echo "network profile across the veth: ${received:-0} samples received, $((after - before)) packets sent"
if [[ -z $received || $received -lt 1000 ]]; then echo "FAIL: no data across the namespaces"; fail=1; fi
if ((after - before < 100)); then echo "FAIL: expected the network profile to use the veth"; fail=1; fi
if ((fail)); then echo "0 passed, 1 failed"; exit 1; fi
echo "network confinement: 3 checks passed"
