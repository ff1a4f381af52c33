#!/usr/bin/env bash
# Installs the SDK from the build tree, builds tests/plugins/out_of_tree_geometry against it as an
# external project, selects its 'y6_coaxial' from a vehicle file and checks `mav alloc`:
# diag(k) A n^2 = u_i, with A recomputed here from the layout and k from Eqs. 16-18.
# usage: out_of_tree_plugin_test.sh BUILD_DIR PLUGIN_SOURCE_DIR MAV
set -euo pipefail
build=$1 plugin_src=$2 mav=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --component sdk --prefix "$work/prefix" > "$work/install.log"
cmake -S "$plugin_src" -B "$work/plugin-build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/plugin-build" -j2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }

mkdir -p "$work/vehicles"
cat > "$work/vehicles/y6.yaml" <<'YAML'
name: y6_test
mass: 2.0
inertia: [0.04, 0.05, 0.09]
arm_length: 0.25
rotor:
  force_constant: 8.54858e-06
  moment_constant: 0.016
  speed_min: 100
  speed_max: 838
  time_constant_up: 0.0125
  time_constant_down: 0.025
allocation:
  geometry: y6_coaxial
  library: ../plugin-build/liby6_coaxial.so
YAML

check() {  # $1: JSON from mav alloc, $2: requested u_i as "wx wy wz T", $3: failed rotors
  python3 - "$1" "$2" "$3" <<'PY'
import json, math, sys
out = json.loads(sys.argv[1])
u = [float(x) for x in sys.argv[2].split()]
failed = [int(x) for x in sys.argv[3].split(",") if x]
l, kn, km, m, I = 0.25, 8.54858e-06, 0.016, 2.0, (0.04, 0.05, 0.09)
k = [l * kn / I[0], l * kn / I[1], kn * km / I[2], kn / m]          # Eqs. 16-18
A = []                                                             # Eq. 15, y6_coaxial layout
for arm in (60.0, 180.0, 300.0):
    a = math.radians(arm)
    for spin in (1, -1):
        A.append((math.sin(a), -math.cos(a), -spin, 1.0))
n2 = out["rotor_speeds_squared"]
assert len(n2) == 6 and len(out["rotor_speeds"]) == 6, out
for i, (n, s) in enumerate(zip(out["rotor_speeds"], n2)):
    if i + 1 in failed:
        assert n == 0.0, (i, n)
    else:
        assert 100 - 1e-9 <= n <= 838 + 1e-9 and abs(n * n - s) <= 1e-6 * s, (i, n, s)
achieved = [k[r] * sum(A[i][r] * n2[i] for i in range(6)) for r in range(4)]
for r in range(4):
    assert abs(achieved[r] - out["achieved"][r]) <= 1e-9 * (1 + abs(achieved[r])), (r, achieved, out)
    if not out["saturated"]:
        assert abs(achieved[r] - u[r]) <= 1e-7 * (1 + abs(u[r])), (r, achieved, u)
print("ok:", sys.argv[2], "failed", failed or "none", "saturated", out["saturated"], out["attainable_axes"])
PY
}

request="1.5 -2.0 0.5 9.81"
json=$("$mav" alloc "$work/vehicles/y6.yaml" --accel 1.5 -2.0 0.5 --thrust 9.81 --json)
check "$json" "$request" ""
python3 -c 'import json,sys; o=json.loads(sys.argv[1]); assert not o["saturated"] and o["attainable_axes"]==["roll","pitch","yaw","thrust"], o' "$json"

# One bottom rotor lost: its arm alone cannot carry a third of this 2 kg vehicle's hover thrust
# (765000 > n_max^2 = 702244 rad^2/s^2), so the result is saturated, yet within the limits and
# consistent: diag(k) A n^2 = achieved.
json=$("$mav" alloc "$work/vehicles/y6.yaml" --accel 1.5 -2.0 0.5 --thrust 9.81 --failed 2 --json)
check "$json" "$request" "2"

# A wrong name still lists the plugin's geometry among the known ones.
sed -i 's/geometry: y6_coaxial/geometry: y6_coax/' "$work/vehicles/y6.yaml"
set +e
error=$("$mav" alloc "$work/vehicles/y6.yaml" --accel 0 0 0 --thrust 9.81 --json 2>&1)
status=$?
set -e
[[ $status -eq 2 ]] || { echo "expected exit 2, got $status: $error"; exit 1; }
[[ $error == *"y6.yaml:13:13: allocation.geometry: unknown geometry 'y6_coax' (known: hexa_x, hexa_plus, quad_x, quad_plus, octo_x, generic, y6_coaxial)"* ]] \
  || { echo "unexpected error: $error"; exit 1; }
echo "out-of-tree geometry plugin: ok"
