#!/bin/bash
# A real one-node Slurm on this machine (tests/slurm/job.sh as an sbatch array of 4 shards, merged
# by tests/slurm/merge.sh) against the same sweep and study run in one piece: byte for byte.
# Usage: bash tests/slurm_array.sh BUILD_DIR   (from the source root; ctest runs it).
# It installs nothing: without slurm-wlm and munge (Debian: apt-get install slurm-wlm munge) or
# without root it exits 77, which CTest reports as skipped. Its daemons (a munged on a socket of
# its own, slurmctld, slurmd, on ports of their own) run in a scratch folder under BUILD_DIR and
# are stopped by their PIDs on exit.
set -u
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
ts="$build/torquesize"
skip() {
  echo "SKIP: $*"
  exit 77
}

# the README shows the job and merge scripts as they are in tests/slurm/: check first, so that a
# machine without Slurm still fails when they drift apart
for f in job.sh merge.sh; do
  if ! python3 - "$src/README.md" "$src/tests/slurm/$f" <<'PY'
import sys
readme, script = open(sys.argv[1]).read(), open(sys.argv[2]).read()
sys.exit(0 if "```sh\n" + script + "```\n" in readme else 1)
PY
  then
    echo "FAIL: README.md does not show tests/slurm/$f verbatim in a \`\`\`sh block" >&2
    exit 1
  fi
done

for b in munged munge unmunge slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] ||
    skip "$b is not installed (apt-get install --no-install-recommends slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root"
[ -f /etc/munge/munge.key ] || skip "no /etc/munge/munge.key (mungekey --create makes one)"
id munge >/dev/null 2>&1 || skip "no munge user"
PATH=$PATH:/usr/sbin

scratch="$build/slurm_test.$$"
rm -rf "$scratch"
mkdir -p "$scratch/munge" "$scratch/state" "$scratch/spool" "$scratch/out" "$scratch/one"
chown munge:munge "$scratch/munge"
chmod 0755 "$scratch/munge"
pids=()
cleanup() {
  # stop what this script started, by PID (never by name)
  for f in "$scratch/slurmd.pid" "$scratch/slurmctld.pid" "$scratch/munge/munged.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
  done
  sleep 1
  for f in "$scratch/slurmd.pid" "$scratch/slurmctld.pid" "$scratch/munge/munged.pid"; do
    [ -s "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
  done
  rm -rf "$scratch"
}
trap cleanup EXIT

sock="$scratch/munge/munge.socket"
su -s /bin/sh munge -c "munged --socket='$sock' --pid-file='$scratch/munge/munged.pid' \
  --log-file='$scratch/munge/munged.log' --seed-file='$scratch/munge/munged.seed'" ||
  skip "munged does not start: $(cat "$scratch/munge/munged.log" 2>/dev/null | tail -3)"
munge -S "$sock" -n | unmunge -S "$sock" | grep -q Success || skip "munge does not work"

# ports of this run's own (another run on the machine may hold the default 6817/6818)
base=$((20000 + ($$ % 2000) * 2))
host=$(hostname -s)
conf="$scratch/slurm.conf"
cat > "$conf" <<CONF
ClusterName=tstest
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -f "$conf" || skip "slurmctld does not start: $(tail -3 "$scratch/slurmctld.log")"
slurmd -f "$conf" || skip "slurmd does not start: $(tail -3 "$scratch/slurmd.log")"
for _ in $(seq 1 30); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t 2>/dev/null | grep -q idle ||
  skip "the node is not idle after 30 s: $(sinfo 2>&1 | tail -2; tail -3 "$scratch/slurmd.log")"

# the array: 4 shards of each, then the merge
cd "$src"
t0=$(date +%s)
TS="$ts" OUT="$scratch/out" sbatch --parsable --wait --array=0-3 \
  --output="$scratch/out/slurm-%A_%a.out" tests/slurm/job.sh >"$scratch/sbatch.out" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
  echo "FAIL: sbatch exit $rc" >&2
  cat "$scratch/sbatch.out" "$scratch"/out/slurm-*.out >&2
  exit 1
fi
bash tests/slurm/merge.sh "$scratch/out" "$ts" || exit 1
echo "array of 4 done and merged in $(($(date +%s) - t0)) s (job $(cat "$scratch/sbatch.out"))"

# the same runs in one piece: the job script with one shard, outside Slurm
SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=1 TS="$ts" OUT="$scratch/one" sh tests/slurm/job.sh
"$ts" montecarlo --merge "$scratch/one/mc-0.csv" > "$scratch/one/mc.txt" || exit 1
"$ts" montecarlo data/ur5e.yaml trajectories/ur5e_pick_place.csv \
  --vary 'payload.mass=normal(7,2)' --vary 'wrist_3_joint.link.com[2]=normal(0.03,0.01)' \
  --draws 2000 --seed 1 --margin 0.1 > "$scratch/one/direct.txt" || exit 1
fail=0
cmp "$scratch/one/sweep-0.csv" "$scratch/out/sweep.csv" || fail=1
cmp "$scratch/one/mc-0.csv" "$scratch/out/mc.csv" || fail=1
cmp "$scratch/one/mc.txt" "$scratch/out/mc.txt" || fail=1
cmp "$scratch/one/direct.txt" "$scratch/out/mc.txt" || fail=1
[ "$(wc -l < "$scratch/out/sweep.csv")" -eq 244 ] || { echo "FAIL: the sweep has not 243 rows" >&2; fail=1; }
[ $fail -eq 0 ] && echo "the sharded sweep and study equal the unsharded ones byte for byte"
exit $fail
