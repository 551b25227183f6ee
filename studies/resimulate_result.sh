#!/bin/bash
# Re-simulate committed optimization results under today's simulation default:
# rewrites each folder's states.sto, outputs.sto, stride.csv and summary.yaml
# from its best.yaml (which is left alone) and keeps the summary's
# `optimization` block (how the result was found). For results made under an
# earlier integrator default, so that every committed summary is what
# `stride simulate DIR/best.yaml` gives today (test_committed_results checks).
#
# usage (from the repository root): studies/resimulate_result.sh STRIDE REFERENCE.csv DIR...
set -euo pipefail
stride=$1 reference=$2
shift 2
for dir in "$@"; do
    old=$(mktemp)
    cp "$dir/summary.yaml" "$old"
    "$stride" simulate "$dir/best.yaml" -o "$dir" --force --reference "$reference" > /dev/null
    sed -n '/^optimization:/,$p' "$old" >> "$dir/summary.yaml"
    rm -f "$old"
    echo "re-simulated $dir"
done
