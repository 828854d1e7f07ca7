#!/bin/sh
#SBATCH --job-name=torquesize-study
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
# One shard of a sweep (the tube arm's lengths and diameter, its Cartesian task solved again
# at every point) and of a Monte Carlo study per array task. Submit it from the folder
# that holds data/ and trajectories/; TS is the torquesize binary (default: the one on PATH) and
# OUT the folder the shards go to (default: the current one).
set -eu
TS=${TS:-torquesize}
OUT=${OUT:-.}
K=$SLURM_ARRAY_TASK_ID
N=$SLURM_ARRAY_TASK_COUNT
"$TS" sweep data/planar2r_tube.yaml trajectories/planar2r_tube_task.yaml \
  --vary shoulder.length=0.7:1.1:0.05 --vary elbow.length=0.5:0.9:0.05 \
  --vary shoulder.outer_diameter=0.04:0.08:0.02 --margin 0.1 --threads 1 \
  --shard "$K/$N" -o "$OUT/sweep-$K.csv"
"$TS" montecarlo data/ur5e.yaml trajectories/ur5e_pick_place.csv \
  --vary 'payload.mass=normal(7,2)' --vary 'wrist_3_joint.link.com[2]=normal(0.03,0.01)' \
  --draws 2000 --seed 1 --margin 0.1 --threads 1 --shard "$K/$N" -o "$OUT/mc-$K.csv" >/dev/null
