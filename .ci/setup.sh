#!/bin/sh
# torquesize set-up on Debian 12: installs the Debian packages that are missing (as root), builds,
# then either runs the bundled example (demo) or builds and runs the tests (test).
#   sh .ci/setup.sh demo   Release build; torques, check and report of the PUMA 560 cycle, and
#                          the UR5e's check with its drive trains
#   sh .ci/setup.sh test   Release build + tests, an ASan+UBSan build + tests, every command under
#                          valgrind, every fuzz harness for 20 s
set -eu
cd "$(dirname "$0")/.."

PKGS="build-essential cmake pkg-config libfyaml-dev libfmt-dev libfast-float-dev libmujoco-dev libplplot-dev plplot-driver-cairo libcmocka-dev libnlopt-dev libxml2-dev liblapacke-dev"
# the tests also run every command under valgrind and the fuzz harnesses (clang's libFuzzer)
# and print a report to PDF with headless Chromium, reading its text back with pdftotext; a
# one-node Slurm (slurm-wlm, munge) runs the sharded sweep and study as a job array
[ "${1:-demo}" = test ] && PKGS="$PKGS valgrind clang-14 libclang-rt-14-dev chromium poppler-utils slurm-wlm munge"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing missing Debian packages:$missing"
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: installing packages needs root (run as root, or install:$missing)" >&2
    exit 2
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi
jobs=$(nproc 2>/dev/null || echo 2)

case "${1:-demo}" in
  demo)
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTS_BUILD_TESTS=OFF >/dev/null
    cmake --build build -j "$jobs" >/dev/null
    out=build/demo
    mkdir -p "$out"
    model=data/puma560.yaml
    traj=trajectories/puma560_pick_place.csv
    echo "== PUMA 560 pick-and-place cycle: torques, every term, and the check against its limits"
    ./build/torquesize torque "$model" "$traj" --terms -o "$out/puma560_torque.csv"
    ./build/torquesize check "$model" "$traj" --margin 0.1 --find-speed --json "$out/check.json" || true
    echo "== actuator selection report from data/actuators/cobot_joints.csv"
    ./build/torquesize report "$model" "$traj" --catalog data/actuators/cobot_joints.csv \
      --margin 0.1 -o "$out/report"
    echo "== UR5e pick-and-place with the drive trains of data/ur5e_drives.yaml: every gear, bearing, motor and drive"
    ./build/torquesize check data/ur5e.yaml trajectories/ur5e_pick_place.csv \
      --actuators data/ur5e_drives.yaml --margin 0.1 --json "$out/ur5e_check.json" || true
    echo "== emergency stops (category 0) from every sample of the UR5e cycle: stopping time, distance, gear torque"
    ./build/torquesize stop data/ur5e.yaml trajectories/ur5e_pick_place.csv \
      --actuators data/ur5e_drives.yaml --json "$out/ur5e_stop.json" || true
    echo "== a gear and a motor per UR5e joint from data/gears and data/motors, and the selection report"
    ./build/torquesize report data/ur5e.urdf trajectories/ur5e_pick_place.csv \
      --actuators data/ur5e_drives.yaml --gears data/gears --motors data/motors --margin 0.1 \
      -o "$out/ur5e_report" || true
    echo "torques: $out/puma560_torque.csv; checks: $out/check.json, $out/ur5e_check.json, stops: $out/ur5e_stop.json; open $out/report/report.html and $out/ur5e_report/report.html"
    ;;
  test)
    # TS_BUILD_TESTS given: a demo run before leaves it OFF in build/'s cache
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTS_BUILD_TESTS=ON >/dev/null
    cmake --build build -j "$jobs"
    (cd build && ctest --output-on-failure --no-tests=error -j "$jobs")
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DTS_SANITIZE=ON -DTS_BUILD_TESTS=ON >/dev/null
    cmake --build build-asan -j "$jobs"
    (cd build-asan && ctest --output-on-failure --no-tests=error -j "$jobs")
    sh tests/valgrind.sh build
    # every fuzz harness for a short, bounded time on its corpus (tests/fuzz/README in run.sh)
    FUZZ_JOBS="$jobs" sh tests/fuzz/run.sh 20 build-fuzz
    ;;
  *)
    echo "usage: sh .ci/setup.sh [demo|test]" >&2
    exit 2
    ;;
esac
