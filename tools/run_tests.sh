#!/usr/bin/env bash
# Run every test program and test script; print each one's output and a
# closing line "N passed, N failed". Unit-test binaries are cmocka programs:
# their own "[  PASSED  ] N test(s)." / "[  FAILED  ] N test(s)" lines are
# counted. A script is one test, judged by its exit status.
# Scripts after "--board NAME ELF" run with RTROTOR_BOARD=NAME and
# RTROTOR_ELF=ELF (per-board tests); their results are labelled [NAME].
# Usage: run_tests.sh BIN... -- SCRIPT... [--board NAME ELF SCRIPT...]...
# Each test has a time bound (TEST_TIMEOUT seconds, default 900): a hung test
# fails instead of stopping the run. A program's output goes through a file,
# so that a child it left running cannot hold the runner on an open pipe.
set -u
tmo=${TEST_TIMEOUT:-900}
outf=$(mktemp); trap 'rm -f "$outf"' EXIT
passed=0; failed=0; failures=(); times=()
mode=bin; label=""
while [ $# -gt 0 ]; do
  t=$1; shift
  if [ "$t" = "--" ]; then mode=script; continue; fi
  if [ "$mode" = script ] && [ "$t" = "--board" ] && [ $# -ge 2 ]; then
    export RTROTOR_BOARD=$1 RTROTOR_ELF=$2; label=" [$1]"; shift 2; continue
  fi
  echo "=== $t$label"
  t0=$SECONDS
  if [ "$mode" = bin ]; then
    timeout -k 10 "$tmo" "$t" > "$outf" 2>&1; rc=$?
    out=$(cat "$outf")
    [ "$rc" -eq 124 ] && out="$out
TIMEOUT: $t ran longer than $tmo s"
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' | awk '{s+=$1} END {print s+0}')
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' | awk '{s+=$1} END {print s+0}')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi   # crashed or sanitizer abort
    passed=$((passed + p)); failed=$((failed + f))
    [ "$f" -eq 0 ] || failures+=("$t")
  else
    if timeout -k 10 "$tmo" bash "$t"; then passed=$((passed + 1)); else failed=$((failed + 1)); failures+=("$t$label"); fi
  fi
  times+=("$((SECONDS - t0)) $t$label")
done
echo
echo "slowest (s):"
printf '%s\n' "${times[@]+"${times[@]}"}" | sort -rn | head -8 | sed 's/^/  /'
for f in "${failures[@]+"${failures[@]}"}"; do echo "FAILED: $f"; done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
