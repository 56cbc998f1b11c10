#!/usr/bin/env bash
# tools/qemu_run.sh into a pipe (issue 14, defect 5: `make run | tee log`
# hung for 2 minutes after the run, a `sleep` of the console feeder holding
# the script's stderr). With stdout and stderr both on a pipe, the pipe must
# close with the run, in every mode: real time (make run), real time with
# the firmware ending early (`exit 0` after boot, 60 s asked for),
# deterministic (stop-after) and --until. Bound: the pipeline ends within
# 20 s of host time for runs of 1-2 s (the old script held it 120 s, the
# default --timeout; 20 s leaves a loaded 2-core host ample room).
source "$(dirname "$0")/lib.sh"
RUN="$ROOT/tools/qemu_run.sh"
BOUND=20

piped() {  # label, expected-output regex, qemu_run.sh arguments...
  local label=$1 re=$2 t0 t1 secs
  shift 2
  t0=${EPOCHREALTIME//[.,]/}
  # the whole pipeline: the time until cat sees end of file on both streams
  "$RUN" --board "$BOARD" --elf "$ELF" "$@" 2>&1 | cat > "$OUT/pipe.log"
  t1=${EPOCHREALTIME//[.,]/}
  secs=$(( (10#$t1 - 10#$t0) / 1000000 ))
  grep -qE "$re" "$OUT/pipe.log" || { tail -5 "$OUT/pipe.log"; fail "$label: no '$re' in the output"; }
  [ "$secs" -lt "$BOUND" ] || fail "$label: the pipe stayed open ${secs} s (bound $BOUND s)"
  echo "$label: the pipe closed after ${secs} s"
}

piped "real time 2 s" '^ok: exiting' --realtime --icount "$SHIFT" --seconds 2
printf 'exit 0\n' > "$OUT/exit.in"
piped "real time, firmware exits at once (60 s asked)" '^ok: exiting' --realtime --icount "$SHIFT" --seconds 60 --input "$OUT/exit.in"
piped "icount, stop-after 1" '^stop: run complete' --icount "$SHIFT" --seconds 1
piped "icount, --until the first report" '^second n=1 ' --icount "$SHIFT" --no-input --until 1 '^second n=1 '
pass "qemu_run.sh closes its output with the run in every mode"
