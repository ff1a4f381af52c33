#!/usr/bin/env bash
# The installed stack on its own: `cmake --install` into a temporary prefix (then moved, so no install path
# can have been compiled in), both out-of-tree examples built against the installed package alone, and a
# short lockstep hover with the installed mav, twice, run from a folder outside any source tree with nothing
# in the environment pointing at one. Both fly the installed share/mavstack files (controller configs, sim,
# takeoff trajectory, the FireFly turned into a Y6 whose layout, y6_coaxial, comes from the geometry plugin
# and is used by allocator and plant):
#   - baseline: the installed deployment sim_truth_composed.yaml (perfect state, truth_state);
#   - offset: the same process but with the component plugin 'offset_state' for the state: ground truth
#     plus offset_W. The controller holds the reported position on the reference, so on ground truth the
#     vehicle holds -offset_W from where the baseline holds it: the hover RMS per axis is |offset_W| per
#     axis, up to the baseline's own error.
# usage: install_test.sh BUILD_DIR PLUGINS_SOURCE_DIR DOMAIN
set -euo pipefail
build=$1 plugins=$2 domain=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/stage" > "$work/install.log" || { cat "$work/install.log"; fail "install"; }
mv "$work/stage" "$work/mavstack"
prefix=$work/mavstack share=$work/mavstack/share/mavstack mav=$work/mavstack/bin/mav
[[ -x $mav && -f $share/qos/mavstack_profiles.xml && -f $share/processes/sim_truth_composed.yaml ]] \
  || fail "the prefix lacks bin/mav or share/mavstack"
# The installed mav loads the installed SDK libraries, not the build tree's, and none of them has a path of
# the source or build tree compiled in (debug information aside: it is not read at run time).
if ldd "$mav" | grep libmavstack_ | grep -v " => $prefix/"; then fail "mav links libraries outside $prefix"; fi
source_dir=$(cd "$plugins/../.." && pwd)
# A sanitizer build (MAVSTACK_SANITIZE, set by CMake) keeps file:line and lambda type names of its checks in
# read-only data by design: it is never installed as a product, so only the other checks hold for it.
if [[ -n ${MAVSTACK_SANITIZE:-} ]]; then
  echo "sanitizer build ($MAVSTACK_SANITIZE): read-only data check skipped"
else
  for f in "$mav" "$prefix"/lib/libmavstack_*.so.*.*.*; do
    if readelf -p .rodata "$f" | grep -F -e "$source_dir" -e "$(cd "$build" && pwd)"; then
      fail "$f has a path of the source or build tree in its read-only data"
    fi
  done
fi

for example in geometry component; do
  cmake -S "$plugins/out_of_tree_$example" -B "$work/$example-build" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release > "$work/$example-configure.log" 2>&1 \
    || { cat "$work/$example-configure.log"; fail "configure out_of_tree_$example"; }
  cmake --build "$work/$example-build" -j2 > "$work/$example-build.log" 2>&1 \
    || { cat "$work/$example-build.log"; fail "build out_of_tree_$example"; }
done

# The flights' own files: a Y6 made from the installed FireFly (its geometry found via MAVSTACK_PLUGIN_PATH);
# the composed lockstep process of share/mavstack/processes/sim_truth_composed.yaml with offset_state in
# place of truth_state (its library named relative to the process file), and its deployment; two scenarios
# that take off and hover, one with the installed sim_truth_composed deployment flying the Y6 (the baseline),
# one with offset_state.
flight=$work/flight
mkdir -p "$flight/plugins"
cp "$work/component-build/liboffset_state.so" "$flight/plugins/"
sed -e 's/^name: firefly .*/name: y6_firefly/' \
    -e 's/^  geometry: hexa_x .*/  geometry: y6_coaxial\n  library: liby6_coaxial.so/' \
    "$share/vehicles/firefly.yaml" > "$flight/y6.yaml"
grep -q "library: liby6_coaxial.so" "$flight/y6.yaml" || fail "could not make the Y6 from firefly.yaml"
cat > "$flight/offset_hover.yaml" <<YAML
process:
  name: offset_hover
  clock: lockstep
  plugins: [plugins/liboffset_state.so]
components:
  - name: plant
    type: plant
    config:
      vehicle: $flight/y6.yaml
      sim_file: $share/sim/default.yaml
      wait_for_readers: 1
  - name: state
    type: offset_state
    config:
      offset_W: [0.05, 0.0, -0.04]
  - name: position_controller
    type: position_controller
    config_file: $share/control/position_control.yaml
  - name: rate_controller
    type: rate_controller
    config:
      controller_file: $share/control/rate_control.yaml
  - name: allocator
    type: allocator
    config:
      vehicle: $flight/y6.yaml
  - name: trajectory_service
    type: trajectory_service
    config:
      max_segments: 200
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}
YAML
cat > "$flight/offset_deployment.yaml" <<'YAML'
deployment:
  name: offset_hover
processes:
  - file: offset_hover.yaml
YAML
scenario() {  # $1: name, $2: deployment, $3: extra scenario keys
  cat > "$flight/$1.yaml" <<YAML
scenario:
  name: $1
  deployment: $2
  timeout_s: 120
$3
phases:
  - {name: takeoff, trajectory: $share/trajectories/takeoff.yaml, settle_s: 2.0}
  - {name: hover, hover_s: 3.0}
YAML
}
scenario baseline "$share/deployments/sim_truth_composed.yaml" "  vehicle: y6.yaml"
scenario offset offset_deployment.yaml ""

cd "$flight"
run() {
  env -u MAVSTACK_DATA_DIR -u MAVSTACK_QOS_FILE -u MAVSTACK_CYCLONE_CONFIG -u MAVSTACK_DOMAIN_ID \
      MAVSTACK_PLUGIN_PATH="$work/geometry-build" timeout 300 "$mav" "$@"
}
run check y6.yaml offset_hover.yaml > "$work/check.log" 2>&1 || { cat "$work/check.log"; fail "mav check"; }
for s in baseline offset; do
  set +e
  run fly "$s.yaml" --json --domain "$domain" > "$work/$s.json" 2> "$work/$s.log"
  status=$?
  set -e
  [[ $status -eq 0 ]] || { tail -40 "$work/$s.log"; fail "mav fly $s.yaml exited with $status"; }
  # The process read its QoS profiles from the installed data folder.
  grep -q "QoS from $share/qos/mavstack_profiles.xml" "$work/$s.log" \
    || { grep "QoS from" "$work/$s.log"; fail "$s: QoS profiles not from $share"; }
done

python3 - "$work/baseline.json" "$work/offset.json" <<'PY'
import json, sys
baseline, offset = ({p["name"]: p for p in json.load(open(f))["phases"]} for f in sys.argv[1:3])
offset_W = (0.05, 0.0, -0.04)   # as in offset_hover.yaml
for name, phases in (("baseline", baseline), ("offset", offset)):
    h = phases["hover"]
    # 3 s of 1 kHz ground truth (the window, less what the runner's best-effort reader may miss).
    assert h["samples"] > 2500 and abs(h["duration_s"] - 3.0) < 0.01, (name, h)
# The Y6 flies as the FireFly on perfect state (fly_truth_paper_phases: hover RMS < 1 cm).
assert baseline["hover"]["rms_m"] < 0.01, baseline["hover"]
# With the offset the vehicle holds -offset_W from where the baseline holds it, so per axis the error is
# e = b - offset_W with b the baseline's error: by Minkowski's inequality | RMS(e) - |offset_W| | <= RMS(b),
# plus 0.5 mm for b not being quite the same signal in the two flights.
for axis, expected in enumerate(offset_W):
    rms, rms_b = offset["hover"]["rms_axis_m"][axis], baseline["hover"]["rms_axis_m"][axis]
    assert abs(rms - abs(expected)) <= rms_b + 0.0005, ("axis", axis, rms, expected, rms_b)
print("ok: hover rms per axis", [round(v, 4) for v in offset["hover"]["rms_axis_m"]], "for offset_W", offset_W,
      "baseline", [round(v, 4) for v in baseline["hover"]["rms_axis_m"]])
PY
echo "installed mav with out-of-tree geometry and component: ok"
