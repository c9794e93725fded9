#!/usr/bin/env bash
# The MPI benchmark of issue 10: one synthetic family on 1..N ranks of `cosk run --mpi`.
#
#   bash bench/mpi_ranks.sh [COUNT=200] [RANKS="1 2 3"] [THREADS=1] [FAMILY=quadruped]
#
# Generates COUNT shapes (`cosk synth`, seed 1), runs the whole pipeline under
# `mpirun -np R --oversubscribe` for every R in RANKS with THREADS worker threads per rank, and
# prints wall time, speed-up over the first R, and whether the outputs equal the first run's byte
# for byte (every file but family.json and report.html, which show timings). A Release build is expected in
# ${BUILD_DIR:-build}. On one small machine, ranks beyond the core count only add overhead: the
# ratio to read is the one at ranks <= cores; on a cluster use srun / a hostfile (README).
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-200}
ranks=${2:-"1 2 3"}
threads=${3:-1}
family=${4:-quadruped}
cosk=${BUILD_DIR:-build}/bin/cosk
work=${WORK:-/tmp/cosk_mpi_bench}
[[ -x $cosk ]] || { echo "mpi_ranks.sh: $cosk not built (bash .ci/build)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "mpi_ranks.sh: mpirun not found (openmpi-bin)" >&2; exit 2; }

mkdir -p "$work"
shapes="$work/$family-$count"
[[ -d $shapes ]] || "$cosk" synth --family "$family" --count "$count" --seed 1 --out "$shapes" >/dev/null
parts=$([[ $family == humanoid ]] && echo 4 || echo 5)

printf "%-6s %-8s %10s %8s  %s\n" ranks threads wall_s speedup "same files as first run"
first="" base=""
for r in $ranks; do
  out="$work/run-$family-$count-np$r"
  rm -rf "$out"
  start=$(date +%s.%N)
  mpirun --oversubscribe --allow-run-as-root -np "$r" "$cosk" run "$shapes" --parts "$parts" --seed 1 \
    --mpi --threads "$threads" --out "$out" >/dev/null
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  if [[ -z $first ]]; then
    first=$out base=$wall same="(reference)"
  else
    same=$(diff -rq -x family.json -x report.html "$first" "$out" >/dev/null && echo yes || echo NO)
  fi
  printf "%-6s %-8s %10.1f %8.2f  %s\n" "$r" "$threads" "$wall" "$(awk -v a="$base" -v b="$wall" 'BEGIN { print a / b }')" "$same"
done
