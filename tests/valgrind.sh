#!/bin/sh
# Every command on the bundled examples under valgrind's memcheck: exit 1 on any error or
# definite leak. Usage: sh tests/valgrind.sh BUILD_DIR   (from the source root)
set -eu
bin="$1/torquesize"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
vg="valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite"
p=data/puma560.yaml
c=trajectories/puma560_pick_place.csv
fail=0
run() {  # run NAME ARGS...: the command may exit 0 or 1 (a limit exceeded); 99 is valgrind
  name=$1
  shift
  start=$(date +%s)
  set +e
  $vg "$bin" "$@" >"$out/$name.out" 2>"$out/$name.err"
  rc=$?
  set -e
  if [ "$rc" -gt 1 ]; then
    echo "valgrind: $name: exit $rc" >&2
    cat "$out/$name.err" >&2
    fail=1
  else
    echo "valgrind: $name clean ($(($(date +%s) - start)) s)"
  fi
}
run torque torque "$p" "$c" --terms -o "$out/t.csv"
run torque-urdf torque data/ur5e.urdf trajectories/ur5e_pick_place.csv --method rne -o "$out/u.csv"
run check check "$p" "$c" --margin 0.1 --find-speed --json "$out/c.json" --junit "$out/c.xml"
run select select "$p" "$c" --catalog data/actuators/cobot_joints.csv -o "$out/s.yaml"
run report report "$p" "$c" --catalog data/actuators/cobot_joints.csv -o "$out/rep"
run optimize optimize data/planar2r_point.yaml trajectories/planar2r_pick_place_200hz.csv \
  --design data/planar2r_design.yaml -o "$out/o.yaml"
run traj traj trajectories/planar2r_pick_place.yaml -o "$out/w.csv"
run traj-cartesian traj trajectories/ur5e_cartesian.yaml --model data/ur5e.yaml -o "$out/wc.csv"
# the tube arm on its Cartesian task: a short study (IK per design, modes, deflection), its front,
# a sweep holding the task, the modes with the tubes' bending
printf '%s\n' 'variables:' '  - {path: shoulder.length, min: 0.8, max: 1.2}' \
  '  - {path: elbow.wall, min: 0.0015, max: 0.006}' 'objective: min_mass' \
  'constraints: {margin: 0.1, frequency_min: 9, deflection_max: 0.0025}' 'max_evaluations: 12' \
  > "$out/td.yaml"
tt=trajectories/planar2r_tube_task.yaml
run optimize-task optimize data/planar2r_tube.yaml "$tt" --design "$out/td.yaml" -o "$out/tl.yaml"
run optimize-pareto optimize data/planar2r_tube.yaml "$tt" --design "$out/td.yaml" \
  --pareto mass,utilization --points 3 -o "$out/front.csv" --plot "$out/front.svg"
run sweep-task sweep data/planar2r_tube.yaml "$tt" --vary shoulder.length=0.8:0.9:0.1 --threads 2 \
  -o "$out/swt.csv"
run modes-tube modes data/planar2r_tube.yaml --at 0,0
run sweep sweep "$p" "$c" --vary payload.mass=0:2:0.5 --threads 2 -o "$out/sw.csv" --plot "$out/sw.svg"
run montecarlo montecarlo "$p" "$c" --vary 'payload.mass=normal(2,0.5)' --vary 'j3.link.com[0]=uniform(-0.05,0.05)' --draws 20 --threads 2 -o "$out/mc.csv" --json
run montecarlo-merge montecarlo --merge "$out/mc.csv" -o "$out/mc2.csv"
run convert convert data/ur5e.urdf --effort-as continuous -o "$out/x.yaml"
run convert-urdf convert data/panda.urdf -o "$out/p.yaml"
u=data/ur5e.yaml
uc=trajectories/ur5e_pick_place.csv
ud=data/ur5e_drives.yaml
printf 'life: 20000\nambient: 40\n' > "$out/life.yaml"
run torque-drives torque "$u" "$uc" --actuators "$ud" --terms --wrench -o "$out/ud.csv"
run check-drives check data/ur5e.urdf "$uc" --actuators "$ud" --budget "$out/life.yaml" \
  --find-speed --json "$out/ud.json" --junit "$out/ud.xml" --baseline "$out/c.json"
run report-drives report "$u" "$uc" --actuators "$ud" -o "$out/urep"
run sweep-drives sweep "$u" "$uc" --actuators "$ud" --vary shoulder_lift_joint.gear.ratio=80:120:20 \
  -o "$out/usw.csv"
run convert-drives convert "$u" --actuators "$ud" -o "$out/ux.yaml"
run select-parts select "$u" "$uc" --actuators "$ud" --gears data/gears --motors data/motors \
  --margin 0.1 --only 'wrist_*:gear=HD_*' --json "$out/sp.json" -o "$out/sp.yaml"
run report-parts report "$u" "$uc" --actuators "$ud" --gears data/gears --motors data/motors \
  --margin 0.1 -o "$out/prep"
run modes modes "$u" "$uc" --actuators "$ud" --min-frequency 5
run modes-at modes data/pendulum.yaml --at 0.3
run torque-state torque data/planar2r_rod.yaml trajectories/planar2r_pick_place_200hz.csv --state \
  -o "$out/ps.csv"
run simulate simulate data/planar2r_rod.yaml "$out/ps.csv" -o "$out/pb.csv"
run simulate-release simulate data/pendulum.yaml trajectories/pendulum_release.csv --dt 0.01
run simulate-track simulate "$u" "$uc" --actuators "$ud" --track --saturate
run stop stop "$u" "$uc" --actuators "$ud" --threads 2 --json "$out/st.json"
run stop-1 stop "$u" "$uc" --actuators "$ud" --category 1 --at 2.5
# the cycle's every sample under valgrind once (stop, above); the check and report paths on the
# two-sample pressing pose (its wrench columns too)
run check-stop check "$u" trajectories/ur5e_press.csv --actuators "$ud" --stop 1 --json "$out/cs.json" \
  --junit "$out/cs.xml"
run report-stop report "$u" trajectories/ur5e_press.csv --actuators "$ud" --stop 0 -o "$out/rstop"
run worst worst "$u" --actuators "$ud" --json "$out/wu.json"
run reach reach "$u"
run worst-dynamic worst data/planar2r_rod.yaml --speeds 1 2 --accelerations 3 --json "$out/wd.json"
run check-worst check data/planar2r_point.yaml trajectories/planar2r_pick_place.csv --worst \
  --json "$out/cw.json" --junit "$out/cw.xml"
run bench bench "$p" --samples 50 --repeat 3
exit $fail
