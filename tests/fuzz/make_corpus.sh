#!/bin/sh
# Rebuild the seed corpora tests/fuzz/corpus/<harness>/ from the bundled files (run from
# anywhere; overwrites corpus/, leaves regress/ alone). Big CSVs are cut to their first 50
# lines; full-line comments of big YAML files are dropped (one commented copy stays).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
c="$here/corpus"
rm -rf "$c"
mkdir -p "$c/model_yaml" "$c/urdf" "$c/overlay" "$c/traj" "$c/budget" "$c/catalog" "$c/parts" "$c/design" \
  "$c/waypoints" "$c/profile"
nocomment() { grep -v '^[[:space:]]*#' "$1" > "$2" || true; }

# models (YAML): every bundled model, the test models, the reference models
for f in "$root"/data/*.yaml "$root"/tests/models/*.yaml "$root"/tests/reference/*.yaml; do
  case "$f" in *_design.yaml | *_drives.yaml | *_press.yaml) continue ;; esac
  b=$(basename "$f" .yaml)
  d=$(basename "$(dirname "$f")")
  nocomment "$f" "$c/model_yaml/${d}_$b.yaml"
done
cp "$root/data/planar2r_point.yaml" "$c/model_yaml/commented_planar2r_point.yaml"

# URDF
for f in "$root"/data/*.urdf "$root"/tests/urdf/*.urdf; do
  cp "$f" "$c/urdf/$(basename "$(dirname "$f")")_$(basename "$f")"
done

# actuator overlays (the drive trains' too)
for f in "$root"/tests/urdf/*overlay*.yaml; do cp "$f" "$c/overlay/"; done
for f in "$root"/data/*_drives.yaml "$root"/data/*_press.yaml; do nocomment "$f" "$c/overlay/$(basename "$f")"; done
printf 'joints:\n  shoulder: {actuator: {gear_ratio: 101, rotor_inertia: 1.1e-5, continuous: 54}}\n  elbow: {friction: {viscous: 0.1, coulomb: 0.5}}\npayload: {mass: 3.0, com: [0, 0, 0.05]}\ngravity: [0, 0, -9.81]\n' \
  > "$c/overlay/planar2r.yaml"
printf 'joints:\n  j2: {actuator: {gear_ratio: 107.8, rotor_inertia: 2e-4, peak: 150}}\n  j6: {actuator: {efficiency: 0.8}}\npayload: {mass: 1.5}\n' \
  > "$c/overlay/puma560.yaml"

# trajectories (CSV): the test files and the head of every bundled CSV, plus positions only
for f in "$root"/tests/traj/*.csv; do cp "$f" "$c/traj/"; done
for f in "$root"/trajectories/*.csv "$root"/tests/reference/*_samples.csv; do
  head -n 50 "$f" > "$c/traj/head_$(basename "$f")"
done
grep -v '^#' "$root/trajectories/planar2r_pick_place_200hz.csv" | head -n 40 | cut -d, -f1-3 \
  > "$c/traj/qonly_planar2r.csv"
grep -v '^#' "$root/trajectories/puma560_pick_place.csv" | head -n 40 | cut -d, -f1-13 \
  > "$c/traj/qqd_puma560.csv"
printf 't,q1,q2\n0,0,0\n0.1,0.1,0.2\n0.2,0.3,0.1\n0.3,0.2,0.0\n' > "$c/traj/qonly_index.csv"
printf 't,q1,q2,fx,fy,fz,mx,my,mz\n0,0,0,0,-50,0,0,0,1\n0.1,0.1,0.2,0,-50,0,0,0,1\n0.2,0.3,0.1,5,-50,0,0,0,0\n' \
  > "$c/traj/wrench_index.csv"
printf '%s\n' "$(grep -v '^[[:space:]]*#' "$root/data/planar2r_point.yaml")" \
  'external: {force: [0, -50, 0], moment: [0, 0, 1], frame: tool}' > "$c/model_yaml/external_planar2r.yaml"
printf 'joints:\n  - name: a\n    type: revolute\n    dh: {a: 0.5}\n    link:\n      tube: {outer_diameter: 0.05, wall: 0.002, material: {density: 1550, youngs_modulus: 1.2e11}}\n      add: [{mass: 0.7, com: [-0.1, 0, 0.02], inertia: [1e-3, 2e-3, 3e-3, 0, 0, 0]}]\n' \
  > "$c/model_yaml/tube_add.yaml"

# budgets (YAML), for the planar 2R and the PUMA 560 models
printf 'margin: 0.1\njoints:\n  shoulder: {peak: 40, continuous: 15, max_speed: 3.0}\n' > "$c/budget/spec.yaml"
printf 'margin: 0.2\njoints:\n  elbow: {peak: 20, continuous: 5}\n' > "$c/budget/elbow.yaml"
printf 'joints:\n  j1: {peak: 97.6}\n  j2: {peak: 186.4, continuous: 80}\n  j6: {max_speed: 20}\n' > "$c/budget/puma560.yaml"
printf 'margin: 0\n' > "$c/budget/margin.yaml"
printf 'joints:\n  swing: {torque: 3}\n' > "$c/budget/bad_key.yaml"

# catalogues (CSV)
cp "$root/data/actuators/cobot_joints.csv" "$c/catalog/"
for f in "$root"/tests/catalog/*.csv; do cp "$f" "$c/catalog/"; done
# gear and motor catalogues: the first byte picks the loader (1 gears, 0 motors), then the head
for f in "$root"/data/gears/*.csv; do
  { printf '\001'; head -12 "$f"; } > "$c/parts/gears_$(basename "$f")"
done
for f in "$root"/data/motors/*.csv; do
  { printf '\000'; head -12 "$f"; } > "$c/parts/motors_$(basename "$f")"
done

# design searches (YAML)
for f in "$root"/data/*_design.yaml; do nocomment "$f" "$c/design/$(basename "$f")"; done
printf 'variables:\n  - {path: shoulder.length, min: 0.3, max: 1.2}\n  - {path: shoulder.mass, min: 0.5, max: 5.0}\n  - {path: elbow.length, min: 0.2, max: 1.0}\nobjective: min_peak_utilization\nconstraints:\n  margin: 0.1\n  reach_min: 1.2\n  mass_max: 10\n  frequency_min: 5\nalgorithm: slsqp\nstarts: 8\nmax_evaluations: 2000\n' \
  > "$c/design/spec.yaml"
printf 'variables:\n  - {path: j2.mass, min: 10, max: 20}\n  - {path: "j2.link.com[0]", min: -0.4, max: -0.25}\nobjective: min_mass\nalgorithm: isres\n' \
  > "$c/design/puma_mass.yaml"

# waypoint specs (YAML)
for f in "$root"/trajectories/*.yaml; do nocomment "$f" "$c/waypoints/$(basename "$f")"; done
# torque profiles (simulate): the release example, and what `torque --state` writes, by hand
cp "$root/trajectories/pendulum_release.csv" "$c/profile/"
printf 't,tau.shoulder,tau.elbow\n0,19.6,5.9\n0.1,19.5,5.8\n0.2,19.1,5.6\n0.3,18.2,5.1\n' \
  > "$c/profile/planar2r.csv"
printf 't,q.shoulder,q.elbow,qd.shoulder,qd.elbow,qdd.shoulder,qdd.elbow,tau.shoulder,tau.elbow,motor.shoulder\n0,0.1,0.2,0,0,0,0,19.6,5.9,0.2\n0.001,0.1,0.2,0,0,0,0,19.6,5.9,0.2\n' \
  > "$c/profile/planar2r_state.csv"
printf '# a comment\n\nt,tau.j1,tau.j2,tau.j3,tau.j4,tau.j5,tau.j6,inertial.j1,fx.j2\n0,1,2,3,4,5,6,1,0\n1e-3,1,2,3,4,5,6,1,0\n2e-3,1,2,3,4,5,6,1,0\n' \
  > "$c/profile/puma560.csv"

echo "corpora in $c:"
for d in "$c"/*; do echo "  $(basename "$d"): $(ls "$d" | wc -l) files, $(du -sk "$d" | cut -f1) KiB"; done

