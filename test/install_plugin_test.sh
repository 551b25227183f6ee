#!/usr/bin/env bash
# ctest install_plugin (test/CMakeLists.txt): install this build into a
# temporary prefix, build examples/plugin against the installed CMake package
# (Release, so the consumer's -DNDEBUG must be overridden), and run the
# installed `stride` on a model and an experiment that use the plugin's force
# element (AnkleExoSpring) and objective (PeakDorsiflexion).
#
# usage: install_plugin_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER [COMPILER_LAUNCHER]
set -euo pipefail
build=$1 src=$2 cxx=$3 launcher=${4:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/stride_install_plugin_XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix ex=$work/plugin
unset STRIDE_PLUGIN_PATH  # only the plugins this test names

fail() { echo "FAIL: $*" >&2; exit 1; }
# run LOG COMMAND...: run quietly, show the log if it fails.
run() {
  local log=$work/$1; shift
  local status=0
  "$@" > "$log" 2>&1 || status=$?
  [ "$status" = 0 ] || { cat "$log" >&2; fail "$* (exit $status)"; }
}

# 1. Install: library, headers, command, models, CMake package.
run install.log cmake --install "$build" --prefix "$prefix"
for f in bin/stride include/stride/model/build_context.h include/stride/optimize/cost_term.h \
         include/stride/common/plugins.h share/stride/models/runner2d.yaml \
         lib/cmake/stride/strideConfig.cmake share/stride/models/runner2d_running.yaml \
         share/stride/scripts/animate_run.py share/stride/scripts/plot_study.py \
         share/stride/data/reference/running_3.5ms_4subjects_mean_sd.csv; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done

# The #error guard of the Simbody-facing headers fires under NDEBUG.
if "$cxx" -std=c++17 -fsyntax-only -DNDEBUG -I"$prefix/include/stride" -x c++ \
     "$prefix/include/stride/model/simbody_build_check.h" 2> "$work/guard.log"; then
  fail "model/simbody_build_check.h accepts NDEBUG"
fi
grep -q "NDEBUG" "$work/guard.log" || fail "the NDEBUG guard gave no message: $(cat "$work/guard.log")"

# 2. Configure and build the example against the installed package.
args=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx")
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
run configure.log cmake -S "$src/examples/plugin" -B "$ex" "${args[@]}"
# The test means something only if the consumer's Release flags do define NDEBUG.
grep -q '^CMAKE_CXX_FLAGS_RELEASE:[A-Z]*=.*-DNDEBUG' "$ex/CMakeCache.txt" ||
  fail "the example's Release flags lack -DNDEBUG; the -UNDEBUG check is void"
run build.log cmake --build "$ex" -j2
[ -f "$ex/libstride_exo_plugin.so" ] || fail "no plugin library"

stride=$prefix/bin/stride

# The installed command runs its documented commands from the installed files,
# from any folder: animate (its script) on the installed default solution.
(cd "$work" && run animate.log "$stride" animate "$prefix/share/stride/models/runner2d_running.yaml" \
   -o "$work/stride.gif" --fps 5)
[ -s "$work/stride.gif" ] || fail "the installed stride animate wrote no GIF"

# 3. `stride model check` loads the model's plugin; without `plugins:` the type
# is unknown (exit 2) unless STRIDE_PLUGIN_PATH names the plugin's directory.
run check.log "$stride" model check "$ex/runner2d_exo.yaml"
grep -q "^plugin: .*/libstride_exo_plugin.so" "$work/check.log" || fail "model check does not list the plugin"
grep -v '^plugins:' "$ex/runner2d_exo.yaml" > "$ex/no_plugins.yaml"
status=0
env -u STRIDE_PLUGIN_PATH "$stride" model check "$ex/no_plugins.yaml" > "$work/np.log" 2>&1 || status=$?
[ "$status" = 2 ] || fail "a model with an unloaded element type: exit $status, expected 2"
grep -q "AnkleExoSpring" "$work/np.log" || fail "the error does not name the unknown type"
run env.log env STRIDE_PLUGIN_PATH="$ex" "$stride" model check "$ex/no_plugins.yaml"

# 4. `stride simulate`: the spring's moment is in outputs.sto and obeys
# M = -k (theta - theta0) with theta = user_sign * q_ankle_r (states.sto).
run simulate.log "$stride" simulate "$ex/exo_running.yaml" -o "$work/sim"
exo=$(grep 'type: AnkleExoSpring' "$ex/runner2d_exo.yaml")
k=$(sed -n 's/.*stiffness: *\([-0-9.e+]*\).*/\1/p' <<< "$exo")
theta0=$(sed -n 's/.*rest_angle_deg: *\([-0-9.e+]*\).*/\1/p' <<< "$exo")
sign=$(sed -n 's/.*name: ankle,.*user_sign: *\([-0-9]*\).*/\1/p' "$ex/runner2d_exo.yaml")
[ -n "$k" ] && [ -n "$theta0" ] && [ -n "$sign" ] || fail "cannot read k, theta0, user_sign from the model"
awk -F'\t' -v k="$k" -v theta0="$theta0" -v sign="$sign" '
  # Data rows after "endheader" and the column-label line, per file.
  FNR == 1 { body = 0; file++ }
  body == 2 {
    if (file == 1) { q[FNR] = $qcol; next }
    if (!(FNR in q)) { print "outputs.sto has more rows than states.sto"; bad = 1; exit }
    m = $mcol; expected = -k * (sign * q[FNR] - theta0 * 3.141592653589793 / 180)
    d = m - expected; if (d < 0) d = -d
    if (d > 1e-9 * (1 + (m < 0 ? -m : m))) { printf "t=%s: moment %s, -k(theta-theta0) = %.17g\n", $1, m, expected; bad = 1 }
    if ((m < 0 ? -m : m) > peak) peak = (m < 0 ? -m : m)
    rows++; next
  }
  body == 1 {
    for (i = 1; i <= NF; i++) {
      if (file == 1 && $i == "/jointset/ankle_r/ankle_angle_r/value") qcol = i
      if (file == 2 && $i == "ankle_exo_r.moment") mcol = i
      if (file == 2 && $i == "ankle_exo_l.moment") lcol = i
    }
    if (file == 1 && !qcol) { print "states.sto has no ankle_r value"; bad = 1; exit }
    if (file == 2 && (!mcol || !lcol)) { print "outputs.sto has no ankle_exo_{r,l}.moment column"; bad = 1; exit }
    body = 2; next
  }
  /^endheader/ { body = 1 }
  END {
    if (bad) exit 1
    if (rows < 10) { print "only " rows " rows"; exit 1 }
    if (peak < 1) { print "the exo moment is never above 1 N m (peak " peak ")"; exit 1 }
    printf "exo spring: %d samples obey M = -k (theta - theta0), peak |M| %.2f N m\n", rows, peak
  }' "$work/sim/states.sto" "$work/sim/outputs.sto" || fail "exo spring outputs"

# 5. `stride optimize` with the plugin's objective: its part is a column of
# history.csv and, for the best solution, equals the peak of stride.csv's
# right ankle dorsiflexion (weight 1, scale 1).
run optimize.log "$stride" optimize "$ex/exo_experiment.yaml" -o "$work/opt" --budget 5 --threads 2 --quiet
grep -v '^#' "$work/opt/history.csv" | head -1 | tr ',' '\n' | grep -qx 'peak_dorsiflexion_r' ||
  fail "history.csv has no peak_dorsiflexion_r column"
part=$(sed -n 's/^ *peak_dorsiflexion_r: *//p' "$work/opt/summary.yaml")
[ -n "$part" ] || fail "summary.yaml cost_parts has no peak_dorsiflexion_r"
grep -q '^status: ok' "$work/opt/summary.yaml" || fail "the best solution did not complete its step"
awk -F',' -v part="$part" '
  /^#/ { next }
  !header { for (i = 1; i <= NF; i++) if ($i == "ankle_dorsiflexion_r_deg") col = i; header = 1; next }
  { if (!seen || $col > peak) peak = $col; seen = 1 }
  END {
    if (!col) { print "stride.csv has no ankle_dorsiflexion_r_deg"; exit 1 }
    d = part - peak; if (d < 0) d = -d
    if (d > 1e-9 * (1 + (peak < 0 ? -peak : peak))) { printf "part %s, peak of stride.csv %.17g\n", part, peak; exit 1 }
    printf "PeakDorsiflexion: %s deg, the peak of stride.csv\n", part
  }' "$work/opt/stride.csv" || fail "the objective's value"
echo "install_plugin: ok"
