#!/usr/bin/env bash
# Install the Debian packages stride needs (Debian 12, as root). Safe to re-run.
set -euo pipefail
pkgs=(build-essential cmake libsimbody-dev libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev
      libgtest-dev libbenchmark-dev python3-matplotlib
      # the YAML reader of the study scripts (studies/stride_plots/readers.py), stride animate's
      # GIF frames (matplotlib's Pillow writer); the export and animate tests read YAML
      python3-pil python3-yaml
      # the Python module `stride` (python/, docs/python.md) and its pytest tests
      pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
      # optimization over MPI ranks (docs/cluster.md)
      libopenmpi-dev openmpi-bin
      # direct collocation with IPOPT and MUMPS (collocation/, docs/collocation.md)
      coinor-libipopt-dev pkg-config
      # scripts/test-sanitizers.sh: clang and libFuzzer's runtime for fuzz/, llvm-symbolizer
      # for readable sanitizer reports (gcc's ASan/UBSan/TSan runtimes come with build-essential)
      clang libclang-rt-14-dev llvm)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
