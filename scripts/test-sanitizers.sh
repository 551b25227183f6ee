#!/usr/bin/env bash
# The reliability stages of CI, run after scripts/test.sh (each in its own
# build folder, so the Release build/ is untouched):
#   1. AddressSanitizer + UndefinedBehaviorSanitizer (gcc): the whole unit-test
#      suite. Any report fails the test it occurs in (UBSan does not recover,
#      LeakSanitizer runs at exit).
#   2. ThreadSanitizer (gcc): the parallel-evaluation tests (thread pool,
#      one-versus-several-threads determinism, the optimize job on 2 threads).
#   3. libFuzzer (clang, with ASan + UBSan): each harness of fuzz/ for
#      STRIDE_FUZZ_SECONDS (default 20) on its seed corpus fuzz/corpus/<name>/,
#      from the fixed libFuzzer seed STRIDE_FUZZ_SEED (default 1), so that CI
#      replays the same inputs every run (a random seed made a clean commit
#      fail when another seed reached a new finding); explore with other seeds
#      and longer times before a stop, e.g. STRIDE_FUZZ_SEED=0 (random).
#      A crash, a leak, a hang over 10 s or an escaped exception fails it; the
#      input is left in build-fuzz/artifacts/.
# Simbody, yaml-cpp and NLopt are Debian's uninstrumented libraries (see
# cmake/sanitizers.cmake). STRIDE_SANITIZER_STAGES (default "asan tsan fuzz")
# picks stages, e.g. STRIDE_SANITIZER_STAGES=fuzz STRIDE_FUZZ_SECONDS=600.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

stages="${STRIDE_SANITIZER_STAGES:-asan tsan fuzz}"
fuzz_seconds="${STRIDE_FUZZ_SECONDS:-20}"
fuzz_seed="${STRIDE_FUZZ_SEED:-1}"
jobs="$(nproc)"

# configure DIR ARGS...: cmake into DIR, its output in DIR/build.log.
configure() {
  local dir="$1"; shift
  mkdir -p "$dir"
  # No Python module: an instrumented extension needs the sanitizer runtime preloaded into python3.
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DSTRIDE_PYTHON=OFF "$@" > "$dir/build.log" 2>&1 || { cat "$dir/build.log"; exit 1; }
}
# build DIR TARGETS...
build() {
  local dir="$1"; shift
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$dir" -j"$jobs" "${targets[@]}" >> "$dir/build.log" 2>&1 || { tail -60 "$dir/build.log"; exit 1; }
}
stage() { echo "== $1 ($(date +%H:%M:%S))"; }

# Reports name source lines; print_stacktrace gives UBSan reports a stack too.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

for s in $stages; do
  case "$s" in
    asan)
      stage "AddressSanitizer + UndefinedBehaviorSanitizer: unit tests"
      configure build-asan -DSTRIDE_SANITIZE=address,undefined
      build build-asan
      (cd build-asan && ctest --output-on-failure -j"$jobs" --timeout 900)
      ;;
    tsan)
      stage "ThreadSanitizer: parallel-evaluation tests"
      configure build-tsan -DSTRIDE_SANITIZE=thread
      build build-tsan test_optimizers test_optimize_job
      (cd build-tsan && ctest --output-on-failure -j"$jobs" --timeout 900 \
         -R 'ThreadPool|OneAndFourThreads|OptimizeJob')
      ;;
    fuzz)
      stage "libFuzzer: ${fuzz_seconds} s per harness"
      configure build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DSTRIDE_BUILD_TESTS=OFF \
        -DSTRIDE_FUZZ=ON -DSTRIDE_SANITIZE=address,undefined
      harnesses=(model solution experiment csv sto)
      build build-fuzz "${harnesses[@]/#/fuzz_}"
      mkdir -p build-fuzz/artifacts
      for h in "${harnesses[@]}"; do
        found="$(mktemp -d)"  # new inputs go here, not into the committed corpus
        if ! build-fuzz/fuzz/fuzz_"$h" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -seed="$fuzz_seed" \
             -max_len=12000 -dict=fuzz/stride.dict -print_final_stats=1 \
             -artifact_prefix=build-fuzz/artifacts/"$h"- "$found" fuzz/corpus/"$h" \
             > build-fuzz/fuzz_"$h".log 2>&1; then
          tail -80 build-fuzz/fuzz_"$h".log
          echo "fuzz_$h: FAILED (input in build-fuzz/artifacts/)"
          exit 1
        fi
        echo "fuzz_$h: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' build-fuzz/fuzz_"$h".log \
                          | grep -o '[0-9]*$') inputs, no findings"
        rm -rf "$found"
      done
      ;;
    *) echo "unknown stage '$s' (asan, tsan, fuzz)"; exit 2 ;;
  esac
done
echo "sanitizer stages passed: $stages"
