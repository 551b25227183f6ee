#!/usr/bin/env bash
# The main job on the shipped defaults: install, build, then the quickstart
# optimization (studies/quickstart.yaml: MinAct running from the shipped
# tracking solution, 8 minutes on 2 cores), its figures and an animation, all in out/quickstart/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/app/stride model check models/runner2d.yaml
build/app/stride optimize studies/quickstart.yaml -o out/quickstart --force --threads "$(nproc)"
# The start (the shipped tracking solution) next to the optimized run.
build/app/stride simulate studies/study1/results/tracking_lowact/best.yaml -o out/quickstart/start --force \
  --reference data/reference/running_3.5ms_4subjects_mean_sd.csv
/usr/bin/python3 studies/plot_study.py --reference data/reference/running_3.5ms_4subjects_mean_sd.csv \
  --out out/quickstart/figures tracking=out/quickstart/start minact=out/quickstart
# The optimized stride as an animation, and the start and result side by side.
build/app/stride animate out/quickstart -o out/quickstart/stride.gif
build/app/stride compare out/quickstart/start out/quickstart
echo "quickstart: results, figures and stride.gif in out/quickstart/"
