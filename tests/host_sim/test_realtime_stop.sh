#!/usr/bin/env bash
# host_sim --realtime (issue 14, defects 5 and 6):
#  - SIGINT during `--realtime --csv F` ends the run after the step under
#    way: exit status 0, every CSV row whole (the header's column count, a
#    final newline), one row per step the summary counts, the summary
#    printed;
#  - at start one line each says whether SCHED_FIFO and mlockall were
#    granted;
#  - the summary counts model overruns and missed host deadlines apart: a
#    process frozen by SIGSTOP for 0.3 s (the host did not run it; the model
#    is as fast as ever) shows as missed host deadlines, not as overruns.
set -u
B=${RTROTOR_BUILD:-build}
tmp=$(mktemp -d)
pid=
cleanup() {
  [ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in err out; do [ -f "$tmp/$f" ] && sed "s/^/  $f: /" "$tmp/$f"; done
  exit 1
}

# --- SIGINT after about a second (job control on: a background job of a
# script would otherwise start with SIGINT ignored, and host_sim keeps it so)
set -m
"$B/host_sim" --realtime --seconds 60 --quiet --csv "$tmp/r.csv" > "$tmp/out" 2> "$tmp/err" &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"; rc=$?
pid=
[ $rc -eq 0 ] || fail "exit status $rc after SIGINT"
grep -q "^host_sim: stopped by SIGINT" "$tmp/err" || fail "no 'stopped by SIGINT'"
steps=$(sed -n 's/^host_sim: \([0-9]*\) steps at 1050 Hz.*/\1/p' "$tmp/out")
[ -n "$steps" ] || fail "no summary after SIGINT"
[ "$steps" -gt 100 ] && [ "$steps" -lt 60000 ] || fail "$steps steps: not stopped after about 1 s"
[ "$(tail -c 1 "$tmp/r.csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "the CSV does not end with a whole line"
awk -F, 'NR == 1 { n = NF; next } NF != n { bad++ } END { exit bad > 0 }' "$tmp/r.csv" \
  || fail "CSV rows with a column count other than the header's"
rows=$(($(wc -l < "$tmp/r.csv") - 1))
[ "$rows" -eq "$steps" ] || fail "$rows CSV rows for $steps steps"

# --- the start lines: SCHED_FIFO and mlockall, each granted or refused
grep -Eq "^host_sim: real time: SCHED_FIFO .*(granted|refused)" "$tmp/err" || fail "no SCHED_FIFO line"
grep -Eq "^host_sim: real time: mlockall .*(granted|refused)" "$tmp/err" || fail "no mlockall line"

# --- a frozen host: missed host deadlines, not overruns
"$B/host_sim" --realtime --seconds 60 --quiet > "$tmp/out" 2> "$tmp/err" &
pid=$!
sleep 0.5
kill -STOP "$pid"
sleep 0.3
kill -CONT "$pid"
sleep 0.3
kill -TERM "$pid"
wait "$pid"; rc=$?
pid=
[ $rc -eq 0 ] || fail "exit status $rc after SIGTERM"
over=$(sed -n 's/^host_sim: overruns (the model.s step took longer than its period) \([0-9]*\) of .*/\1/p' "$tmp/out")
missed=$(sed -n 's/^host_sim: missed host deadlines (.*) \([0-9]*\) of [0-9]* ticks.*/\1/p' "$tmp/out")
[ -n "$over" ] && [ -n "$missed" ] || fail "the summary does not name overruns and missed host deadlines apart"
# 0.3 s frozen = 315 steps due while the process could not run: each one
# starts after its own deadline and ends after the next one (catching up
# takes a few ms), so at least 250 of them (a loaded host only stretches
# the freeze). Overruns: at most the one step the freeze may have caught
# half-way, plus two for ordinary preemption mid-step on a loaded host.
[ "$missed" -ge 250 ] || fail "a 0.3 s freeze gave $missed missed host deadlines"
[ "$over" -le 3 ] || fail "a 0.3 s freeze counted as $over model overruns"
echo "test_realtime_stop: ok ($steps steps, $rows whole rows after SIGINT; freeze: $missed missed host deadlines, $over overruns)"
