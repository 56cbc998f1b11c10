#!/usr/bin/env bash
# tools/sweep/sweep refuses a bad grid before anything runs (issue 16,
# item 5): each case below exits with status 2, names the reason on stderr,
# runs no host_sim (counted by a wrapper given as --host-sim) and creates no
# output directory. The ranges are host_sim's (host_sim/main.c).
set -u
B=${RTROTOR_BUILD:-build}
S=tools/sweep/sweep
T=$(mktemp -d "${TMPDIR:-/tmp}/test_sweep_refused.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
real=$(cd "$B" && pwd)/host_sim
[ -x "$real" ] || fail "no $real"
printf '#!/bin/sh\necho run >>"%s/count"\nexec "%s" "$@"\n' "$T" "$real" >"$T/host_sim"
chmod +x "$T/host_sim"

printf 'mu 0.1, 0.2\nmu 0.3\n' >"$T/twice.grid"
printf 'mu 0.1\nspeed 40\n' >"$T/unknown.grid"
printf 'mu 0.1\nthrust 3000\nrevs 1\n' >"$T/revs.grid"
printf 'mu 0.1\nthrust 3000\nreference maybe\n' >"$T/ref.grid"

n=0
# refuse 'EXPECTED TEXT' ARG...: the arguments after --out and --host-sim
refuse() {
    local want=$1
    shift
    n=$((n + 1))
    err=$("$S" --out "$T/out" --host-sim "$T/host_sim" "$@" 2>&1 >/dev/null)
    rc=$?
    [ $rc -eq 2 ] || fail "'$*': exit status $rc (expected 2)"
    echo "$err" | grep -qF -- "$want" || fail "'$*': message '$err' lacks '$want'"
    [ ! -e "$T/count" ] || fail "'$*': host_sim ran"
    [ ! -e "$T/out" ] || fail "'$*': created the output directory"
}
refuse "0.5 is outside 0..0.45" --mu 0.5 --thrust 3000
refuse "'abc' is not a number" --mu 0.1,abc --thrust 3000
refuse "'0x1' is not a number" --mu 0x1
refuse "'nan' is not a number" --mu 0.1 --collective nan
refuse "0.1 is given twice" --mu 0.1,0.10
refuse "an empty item" --mu 0.1,,0.2
refuse "whole number of steps" --mu 0:0.03:0.1
refuse "the step must be > 0" --mu 0:0:0.1
refuse "20000 is outside 10..12000" --mu 0.1 --thrust 20000
refuse "31 is outside -30..30" --mu 0.1 --shaft 31
refuse "-16 is outside -15..15" --mu 0.1 --cyclic-s -16
refuse "needs --trim moments, flap or fx=F" --mu 0.1 --thrust 3000 --trim none
refuse "needs --thrust" --mu 0.1 --trim flap
refuse "takes moments, flap, fx=F" --mu 0.1 --thrust 3000 --trim hover
refuse "2500 is outside -2000..2000" --mu 0.1 --thrust 3000 --trim fx=2500
refuse "fx= takes one force" --mu 0.1 --thrust 3000 --trim fx=1,2
refuse "whole number in 2..1000000, not '1'" --mu 0.1 --revs 1
refuse "whole number in 2..1000000, not '1.5'" --mu 0.1 --revs 1.5
refuse "takes 60, 120 or 240, not '100'" --mu 0.1 --steps-per-rev 100
refuse "takes a, b, c or d, not 'e'" --mu 0.1 --scenario e
refuse "whole number in 1..1024, not '0'" --mu 0.1 --jobs 0
refuse "characters other than" --mu 0.1 --sshlogin 'host;rm -rf x'
refuse "--mu is required" --thrust 3000
refuse "--mu given twice" --mu 0.1 --mu 0.2
refuse "unknown option '--speed'" --mu 0.1 --speed 3
refuse "'mu' given twice (also line 1)" --grid "$T/twice.grid"
refuse "unknown key 'speed'" --grid "$T/unknown.grid"
refuse "revs.grid:3 (revs): needs a whole number" --grid "$T/revs.grid"
refuse "reference takes yes or no" --grid "$T/ref.grid"
refuse "no such readable file" --grid "$T/none.grid"
err=$("$S" --mu 0.1 --host-sim "$T/host_sim" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$err" | grep -q "out DIR is required" || fail "no --out: status $rc, '$err'"
err=$("$S" --mu 0.1 --out "$T/out" --host-sim "$T/nothing" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$err" | grep -q "no host_sim at" || fail "no host_sim: status $rc, '$err'"
echo "test_sweep_refused: $((n + 2)) bad grids refused, nothing run: ok"
