#!/usr/bin/env bash
# The whole test suite of luz, as CI runs it (.ci/run calls this and nothing else):
#  1. installs what is missing (as root, with apt-get): a C compiler, Mesa's OSMesa for the
#     differential tests; fails loudly when it cannot;
#  2. builds the drop-in libraries (tools/build-libs.sh);
#  3. runs every Rust test of the workspace;
#  4. runs the differential tests against Mesa (tests/run). Every test is run and reported; the
#     tests named in tests/must-pass.txt must pass (that list only grows);
#  5. runs the GLX checks (tests/glx/run: glxinfo, glxgears, freeglut and PyOpenGL programs under
#     Xvfb) and the piglit tests named in tests/piglit-must-pass.txt on luz's libGL.so.1, through
#     the runner and test list of $LUZ_CONFORMANCE (default ../shared/conformance beside the checkout); each must
#     pass. Needs the Debian packages piglit, xvfb, mesa-utils, freeglut3-dev and PyOpenGL;
#  6. runs the robustness stages of issue 12: the programs under memory limits (tests/robust/run),
#     threads racing and sharing (tests/soak/run, 20 s), the fuzzer's short run and its regression
#     programs (tests/fuzz/run --short) and the coverage-guided targets (fuzz/run --short);
#  7. checks the ABI (tests/abi/run): every name of the system's libGL.so.1, libOpenGL.so.0 and
#     libOSMesa.so.8 is exported, and the GL programs of a set of Debian packages load on luz.
# The last line is `N passed, N failed` over all of it.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"

need_pkgs=()
command -v cc >/dev/null 2>&1 || need_pkgs+=(build-essential)
command -v c++ >/dev/null 2>&1 || need_pkgs+=(g++)
[ -e /usr/include/GL/osmesa.h ] && ls /usr/lib/*/libOSMesa.so >/dev/null 2>&1 || need_pkgs+=(libosmesa6-dev)
ls /usr/lib/*/piglit/bin/two-sided-lighting >/dev/null 2>&1 || need_pkgs+=(piglit)
command -v Xvfb >/dev/null 2>&1 || need_pkgs+=(xvfb)
command -v glxinfo >/dev/null 2>&1 && command -v glxgears >/dev/null 2>&1 || need_pkgs+=(mesa-utils)
[ -e /usr/include/GL/freeglut.h ] || need_pkgs+=(freeglut3-dev)
command -v python3 >/dev/null 2>&1 || need_pkgs+=(python3)
command -v cargo >/dev/null 2>&1 || { echo "test: cargo is missing: install Rust (rustup) first" >&2; exit 2; }
if [ ${#need_pkgs[@]} -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    echo "test: missing Debian packages ${need_pkgs[*]} and not root: run 'apt-get install ${need_pkgs[*]}'" >&2
    exit 2
  fi
  echo "test: installing ${need_pkgs[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_pkgs[@]}" >/dev/null \
    || { echo "test: apt-get install ${need_pkgs[*]} failed" >&2; exit 2; }
fi

# PyOpenGL for tests/glx/run: with pip when python3 has it (it may not be the system python),
# else Debian's python3-opengl.
if ! python3 -c "import OpenGL" 2>/dev/null; then
  echo "test: installing PyOpenGL"
  python3 -m pip install -q PyOpenGL >/dev/null 2>&1 ||
    { [ "$(id -u)" = 0 ] && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-opengl >/dev/null; }
  python3 -c "import OpenGL" 2>/dev/null ||
    { echo "test: PyOpenGL is missing: run 'pip install PyOpenGL' or 'apt-get install python3-opengl'" >&2; exit 2; }
fi

passed=0
failed=0

echo "== build"
if ! ./tools/build-libs.sh; then
  echo "test: the build failed" >&2
  echo "0 passed, 1 failed"
  exit 1
fi

echo "== cargo test"
log=$(mktemp)
cargo test --workspace --release 2>&1 | tee "$log"
cargo_status=${PIPESTATUS[0]}
p=$(awk '/^test result:/ { for (i = 1; i <= NF; i++) if ($i ~ /^passed;?$/) s += $(i-1) } END { print s + 0 }' "$log")
f=$(awk '/^test result:/ { for (i = 1; i <= NF; i++) if ($i ~ /^failed;?$/) s += $(i-1) } END { print s + 0 }' "$log")
passed=$((passed + ${p:-0}))
failed=$((failed + ${f:-0}))
if [ "$cargo_status" != 0 ] && [ "${f:-0}" = 0 ]; then
  failed=$((failed + 1))
fi

echo "== differential tests against Mesa"
tests/run 2>&1 | tee "$log"
names=$(tests/run --list 2>/dev/null)
failing=$(grep -E '^failed:' "$log" | sed 's/^failed://')
must=$(grep -vE '^\s*(#|$)' tests/must-pass.txt 2>/dev/null)
dp=0; df=0; known=0
for t in $names; do
  if echo " $failing " | grep -q " $t "; then
    if echo "$must" | grep -qx "$t"; then
      echo "REGRESSION $t (listed in tests/must-pass.txt)"
      df=$((df + 1))
    else
      known=$((known + 1))
    fi
  else
    dp=$((dp + 1))
  fi
done
if [ -z "$names" ]; then
  echo "test: the differential runner listed no tests" >&2
  df=$((df + 1))
fi
for t in $must; do
  echo "$names" | grep -qx "$t" || { echo "MISSING $t (in tests/must-pass.txt, no such test)"; df=$((df + 1)); }
done
echo "differential: $dp passed, $df regressions, $known not yet passing (not in tests/must-pass.txt)"
passed=$((passed + dp))
failed=$((failed + df))

echo "== GLX checks under Xvfb"
tests/glx/run --no-build --no-piglit 2>&1 | tee "$log"
glx_status=${PIPESTATUS[0]}
gp=$(grep -c '^PASS ' "$log")
gf=$(grep -c '^FAIL ' "$log")
if [ "$glx_status" != 0 ] && [ "$gf" = 0 ]; then
  gf=1
fi
echo "glx: $gp passed, $gf failed"
passed=$((passed + gp))
failed=$((failed + gf))

echo "== piglit (tests/piglit-must-pass.txt)"
# shared/ stands beside the checkout (in CI a copy beside the clone); LUZ_CONFORMANCE overrides.
conf=${LUZ_CONFORMANCE:-$top/../shared/conformance}
pmust=$(grep -vE '^\s*(#|$)' tests/piglit-must-pass.txt 2>/dev/null)
plist=$(mktemp)
if [ ! -x "$conf/run-piglit" ] || [ ! -f "$conf/piglit-tests.txt" ]; then
  echo "test: no piglit runner and test list in $conf (set LUZ_CONFORMANCE)" >&2
  failed=$((failed + 1))
elif [ -z "$pmust" ]; then
  echo "test: tests/piglit-must-pass.txt lists no test" >&2
  failed=$((failed + 1))
else
  # The runner's list format (TIER<TAB>NAME<TAB>ARGS) for the listed names, in its order.
  # Names come from the fixed-function list and the GLX list (glx-tests.txt, tier GLX).
  glxlist=$conf/glx-tests.txt
  [ -f "$glxlist" ] || glxlist=/dev/null
  echo "$pmust" | awk -F'\t' 'NR == FNR { want[$1] = 1; next } ($2 in want) { print }' - "$conf/piglit-tests.txt" "$glxlist" > "$plist"
  listed=$(cut -f2 "$plist")
  for t in $pmust; do
    grep -qxF -- "$t" <<<"$listed" || { echo "MISSING $t (in tests/piglit-must-pass.txt, not in $conf/piglit-tests.txt or glx-tests.txt)"; failed=$((failed + 1)); }
  done
  start=$(date +%s)
  "$conf/run-piglit" --gl-dir build/lib --list "$plist" --timeout 120 --verbose 2>&1 | tee "$log"
  pp=$(grep -c '^pass ' "$log")
  pf=$(grep -cE '^(fail|crash|timeout|skip) ' "$log")
  if [ $((pp + pf)) = 0 ]; then
    pf=1
  fi
  grep -E '^(fail|crash|timeout|skip) ' "$log" | sed 's/^/REGRESSION /; s/$/ (listed in tests\/piglit-must-pass.txt)/'
  tiers=$(awk -F'\t' 'NR == FNR { if ($1 == "pass") ok[$2] = 1; next }
    { n[$1]++; if ($2 in ok) p[$1]++ }
    END { split("T1 T2 T3 GLX", ts, " "); for (i = 1; i <= 4; i++) if (ts[i] in n) printf " %s %d/%d", ts[i], p[ts[i]], n[ts[i]] }' \
    FS=' ' "$log" FS='\t' "$plist")
  echo "piglit: $pp passed, $pf failed in $(( $(date +%s) - start )) s; by tier (passed/listed):$tiers"
  passed=$((passed + pp))
  failed=$((failed + pf))
fi

# A stage whose runner ends with `N passed, N failed`: its counts join the total; a runner that
# failed without saying so, or said nothing, is one failure.
stage() {
  local name=$1
  shift
  echo "== $name: $*"
  "$@" 2>&1 | tee "$log"
  local status=${PIPESTATUS[0]}
  local line sp sf
  line=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$log" | tail -1)
  sp=$(echo "$line" | awk '{ print $1 + 0 }')
  sf=$(echo "$line" | awk '{ print $3 + 0 }')
  if [ -z "$line" ] || { [ "$status" != 0 ] && [ "$sf" = 0 ]; }; then
    sf=$((sf + 1))
  fi
  echo "$name: $sp passed, $sf failed"
  passed=$((passed + sp))
  failed=$((failed + sf))
}

# Memory limits: 10 M vertices, huge lists and buffers under RLIMIT_AS (issue 12).
stage robust tests/robust/run --no-build
# Threads: make-current races and 8 contexts on 8 threads for 20 s, frames checked byte for byte.
stage soak tests/soak/run --no-build --seconds 20
# Random GL call sequences on luz, OSMesa and GLX (under an Xvfb the runner starts), one process
# per seed; every seed that aborts, crashes, panics, hangs or reaches 1 GiB is a failure, and so is
# every regression program that does not exit cleanly.
stage fuzz tests/fuzz/run --short
# The coverage-guided targets (pixel unpacking, display-list replay, texture images), 2 minutes.
stage fuzz-targets fuzz/run --short
# The whole ABI and the Debian programs that must load on it.
stage abi tests/abi/run

rm -f "$log" "$plist"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
