#!/bin/bash
# After the array: the shards back into the tables and summary of one unsharded run.
# Usage: bash merge.sh OUT [TS]   (OUT holds sweep-K.csv and mc-K.csv of K = 0 .. 3)
set -eu
cd "$1"
TS=${2:-torquesize}
# the sweep: its header, then one row from each shard in turn = the grid in order
{ head -1 sweep-0.csv; paste -d '\n' <(tail -n +2 sweep-0.csv) sweep-1.csv sweep-2.csv sweep-3.csv | grep -v '^$'; } > sweep.csv
# the study: its rows in draw order and its summary, computed from the rows alone
"$TS" montecarlo --merge mc-0.csv mc-1.csv mc-2.csv mc-3.csv -o mc.csv > mc.txt
