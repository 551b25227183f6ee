#!/usr/bin/env bash
# Evaluations per second of one optimization on 1 MPI rank and on 2 ranks (one
# thread each), alternating, REPS times; also the leader's communication
# statistics of each run (docs/cluster.md). Run it on an idle machine; on a
# busy one the "at whole cores" rate corrects for the share of the cores the
# evaluations got.
# usage: scripts/bench-mpi.sh [EXPERIMENT] [EVALUATIONS] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
experiment=${1:-studies/study1/minact_short.yaml}
budget=${2:-76}
reps=${3:-3}
# As root, on this machine only (docs/cluster.md).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "experiment $experiment, $budget evaluations, $(nproc) cores"
for rep in $(seq "$reps"); do
  for np in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    # --bind-to none: on a machine shared with other work, a rank pinned to a
    # busy core would measure that core, not stride.
    mpirun --bind-to none -np "$np" build/app/stride optimize "$experiment" -o "$out/np$np-$rep" --budget "$budget" \
      --threads 1 2> "$out/log"
    stats=$(grep '^mpi: .* batches' "$out/log" | sed 's/^mpi: //')
    # Evaluations per second inside the batches (without the start-up and the
    # final simulation of the best): candidates / (batches x ms per batch).
    rate=$(echo "$stats" | awk '{for (i = 1; i <= NF; i++) { if ($(i+1) == "batches,") b = $i;
      if ($(i+1) == "candidates") r = $i; if ($(i+1) == "here;" && $(i-1) == "and") l = $i;
      if ($i == "per" && $(i+1) == "batch" && ms == "") ms = $(i+2) } printf "%.3f", (r + l) / (b * ms / 1000)}')
    # On a shared machine the evaluations get only part of a core; what they
    # would do with whole cores (an estimate): rate / that share.
    share=$(echo "$stats" | sed -n 's/.*got \([0-9.]*\) % of a core.*/\1/p')
    whole=$(awk -v r="$rate" -v s="$share" 'BEGIN { printf "%.3f", (s > 0 ? r * 100 / s : 0) }')
    echo "rep $rep | $np rank(s) | $rate eval/s, $whole at whole cores | load before $load | $stats"
  done
  cmp -s "$out/np1-$rep/best.yaml" "$out/np2-$rep/best.yaml" || echo "rep $rep: best.yaml differs!"
done
