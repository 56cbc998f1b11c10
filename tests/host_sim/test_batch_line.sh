#!/usr/bin/env bash
# host_sim --batch looks at its line (stdin) only every BSP_HOST_LINE_EVERY
# = 64 background passes, and at the first and the last (issue 16, item 6;
# bsp/host/bsp_host.h), and the console still works:
#   1. system calls: on an open, empty pipe (a terminal nobody types into)
#      a 6400-step run makes at most 6400 / 64 + 2 poll()s on stdin, counted
#      by strace (before: one per step, 6400); the summary's count of looks
#      is the rule's exactly: passes 0, 64, ..., 6336 and the last, 101;
#   2. a command already on stdin (a file) takes effect after the first step,
#      as before: `hold` leaves 1 model step of 500 ticks;
#   3. commands that arrive through a pipe while a long batch run is under
#      way are read and answered (`hold`, `status` says HOLD), and the run
#      then does no more model steps (fewer steps than ticks at the end);
#   4. once the binary protocol owns the line (console `binary`) the line is
#      looked at before every pass (the lock-step link reads each command at
#      once): 500 looks in 500 ticks.
# None of it depends on timing: a count of system calls, the summary's
# counts, and replies waited for with a generous timeout.
set -u
B=${RTROTOR_BUILD:-build}
SIM=$B/host_sim
tmp=$(mktemp -d /tmp/rtrotor-batch-line.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM # the EXIT trap then ends the pipe holder too
fail() { echo "FAIL: $*"; exit 1; }
command -v strace > /dev/null || fail "strace is not installed (make setup)"
looks() { sed -n 's/^host_sim: batch: .* looked at before \([0-9]*\) passes$/\1/p' "$1"; }

# 1. poll()s on an open, empty pipe
mkfifo "$tmp/in"
sleep 120 > "$tmp/in" &
pids+=($!)
strace -qq -o "$tmp/trace" -e trace=poll,ppoll,select,pselect6 \
  "$SIM" --batch --steps 6400 --quiet < "$tmp/in" > "$tmp/out1" 2> "$tmp/err1" \
  || fail "strace host_sim: $(tail -n 3 "$tmp/err1")"
polls=$(grep -c 'fd=0' "$tmp/trace")
[ "$polls" -ge 1 ] && [ "$polls" -le $((6400 / 64 + 2)) ] \
  || fail "$polls poll()s of stdin in 6400 batch steps (at most $((6400 / 64 + 2)) allowed)"
[ "$(looks "$tmp/out1")" = 101 ] || fail "looks: '$(looks "$tmp/out1")', not 101: $(cat "$tmp/out1")"

# 2. a command already there is read after the first step
printf 'hold\n' > "$tmp/hold"
"$SIM" --batch --steps 500 --quiet < "$tmp/hold" > "$tmp/out2" 2>&1 || fail "hold run failed"
grep -q "^ok" "$tmp/out2" || fail "no 'ok' for hold: $(cat "$tmp/out2")"
grep -q "^host_sim: 1 steps at 1050 Hz" "$tmp/out2" || fail "hold did not stop the model after step 1: $(grep steps "$tmp/out2")"
grep -q "^host_sim: batch: 500 ticks" "$tmp/out2" || fail "not 500 ticks: $(cat "$tmp/out2")"

# 3. commands arriving during a long run (10^6 revolutions: far longer
# than this test; it is stopped by SIGTERM)
mkfifo "$tmp/in3"
"$SIM" --batch --revs 1000000 --quiet < "$tmp/in3" > "$tmp/out3" 2> "$tmp/err3" &
sim=$!
pids+=($sim)
exec 3> "$tmp/in3"
for _ in $(seq 100); do grep -q "steps/rev" "$tmp/err3" && break; sleep 0.1; done
printf 'hold\nstatus\n' >&3
for _ in $(seq 300); do grep -q "^status board=host mode=HOLD" "$tmp/out3" && break; sleep 0.1; done
grep -q "^status board=host mode=HOLD" "$tmp/out3" || fail "no HOLD status from a running batch: $(head -c 600 "$tmp/out3")"
kill -TERM "$sim"
wait "$sim" || fail "host_sim exit status $? after SIGTERM"
exec 3>&-
steps=$(sed -n 's/^host_sim: \([0-9]*\) steps at 1050 Hz.*/\1/p' "$tmp/out3")
ticks=$(sed -n 's/^host_sim: batch: \([0-9]*\) ticks.*/\1/p' "$tmp/out3")
[ -n "$steps" ] && [ -n "$ticks" ] && [ "$steps" -lt "$ticks" ] \
  || fail "after hold: $steps model steps of $ticks ticks"

# 4. binary protocol: every pass
printf 'binary\n' > "$tmp/binary"
"$SIM" --batch --steps 500 --quiet < "$tmp/binary" > "$tmp/out4" 2>&1 || fail "binary run failed"
[ "$(looks "$tmp/out4")" = 500 ] || fail "binary protocol: '$(looks "$tmp/out4")' looks in 500 passes"

echo "test_batch_line: ok ($polls poll()s of stdin in 6400 steps; commands read during a batch run)"
