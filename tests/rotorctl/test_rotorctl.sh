#!/usr/bin/env bash
# rotorctl against host_sim (spawned, batch unless said otherwise):
#  - a CSV log: the header carries units as NAME_UNIT from the firmware's
#    catalog, one row per frame, consecutive steps; progress on stderr at
#    most once a second (not a terminal), and the first row is a step taken
#    after the command (nothing buffered while idle);
#  - malformed and out-of-range arguments are refused with the reason and
#    nothing is sent (the firmware's receive counter does not move), a
#    failed `channels` keeps the selection, errors never end an interactive
#    session (-i), and a script stops at its first failed command (status 1);
#  - `watch` and `stats` label every value with its unit; snapshots.
set -u
B=${RTROTOR_BUILD:-build}
RC="$B/tools/rotorctl"
SIM=("$B/host_sim" --batch --revs 100000 --quiet)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "test_rotorctl: $*"; exit 1; }

# --- a log with units in the header; the progress lines ------------------
cat > "$T/ok.rc" <<EOS
channels step,thrust,pitch1,fz_4c
collective 9
log $T/log.csv 120
EOS
out=$("$RC" --spawn "${SIM[@]}" -- "$T/ok.rc" 2>/dev/null) || { echo "$out"; fail "rotorctl failed"; }
echo "$out"
# pitch1 in the catalog's angle unit, deg
head -1 "$T/log.csv" | grep -Eqx 'step,thrust_N,pitch1_deg,fz_4c_N' || fail "bad header: $(head -1 "$T/log.csv")"
[ "$(wc -l < "$T/log.csv")" -eq 121 ] || fail "wrong row count"
awk -F, 'NR>2 && $1 != p+1 {bad=1} NR>1 {p=$1} END {exit bad}' "$T/log.csv" || fail "steps not consecutive"
echo "$out" | grep -q "^log $T/log.csv: 120/120 rows, steps [0-9]*\.\.[0-9]*$" || fail "no log summary"

# progress: a 2-second log at 1050 Hz in real time; on a pipe at most one
# line a second, rows counting up to the total
printf 'channels step,thrust\nlog %s 2100\n' "$T/rt.csv" > "$T/rt.rc"
t0=$(date +%s.%N)
"$RC" --spawn "$B/host_sim" --realtime --seconds 60 --quiet -- "$T/rt.rc" > "$T/rt.out" 2> "$T/rt.err" || { cat "$T/rt.out" "$T/rt.err"; fail "real-time log failed"; }
t1=$(date +%s.%N)
cat "$T/rt.err"
n=$(grep -c "^log $T/rt.csv: [0-9]*/2100 rows$" "$T/rt.err")
awk -v n="$n" -v a="$t0" -v b="$t1" 'BEGIN {exit !(n >= 1 && n <= b - a + 1)}' || fail "$n progress lines in $(echo "$t1 - $t0" | bc) s"
sed -n "s|^log $T/rt.csv: \([0-9]*\)/2100 rows$|\1|p" "$T/rt.err" | awk '$1 <= p || $1 > 2100 {bad=1} {p=$1} END {exit bad}' || fail "progress not rising"

# fresh frames: while the session is idle (1 s here) the simulator runs on;
# the first row logged after that is not older than the step count that
# `stats` reported just before the log
{ printf 'channels step\n'; sleep 1; printf 'stats\nlog %s 5\n' "$T/fresh.csv"; } | \
  "$RC" -i --spawn "${SIM[@]}" -- - > "$T/fresh.out" 2>/dev/null || { cat "$T/fresh.out"; fail "fresh-frame session failed"; }
steps=$(sed -n 's/.* steps=\([0-9]*\) steps.*/\1/p' "$T/fresh.out")
first=$(sed -n 2p "$T/fresh.csv")
echo "stats before the log: $steps steps; first row: step $first"
[ -n "$steps" ] && [ -n "$first" ] && [ "$first" -ge "$steps" ] || fail "the log started with an old frame (step $first, stats said $steps)"

# Ctrl-C (SIGINT) stops a log and the session goes on; at the prompt it
# leaves cleanly (the simulator stopped)
mkfifo "$T/in"
"$RC" -i --spawn "$B/host_sim" --realtime --seconds 60 --quiet -- - < "$T/in" > "$T/int.out" 2>/dev/null &
pid=$!
exec 3> "$T/in"
printf 'channels step\nlog %s 100000\n' "$T/int.csv" >&3
sleep 1; kill -INT "$pid"; sleep 0.5
printf 'log %s 3\n' "$T/int2.csv" >&3
sleep 0.5; kill -INT "$pid"
wait "$pid"; exec 3>&-
cat "$T/int.out"
grep -q "^rotorctl> log $T/int.csv: [0-9]*/100000 rows, steps [0-9.]*, interrupted$" "$T/int.out" || fail "Ctrl-C did not stop the log"
[ "$(wc -l < "$T/int2.csv")" -eq 4 ] || fail "the session did not go on after Ctrl-C"
grep -q "interrupted: leaving" "$T/int.out" || fail "Ctrl-C at the prompt did not leave"

# --- malformed numbers: refused, nothing sent, the session goes on --------
# rx_good (frames the firmware received) moves by exactly one between the
# two stats: the second stats request itself
cat > "$T/bad.rc" <<EOS
channels step,thrust
stats
collective nine
collective 9,5
collective 0x10
collective 1e
collective inf
collective 30
tunnel -1
harmonic one 4 1 0
harmonic 0 4.5 1 0
harmonic 0 4 9 0
param rho 1,2
param nosuch 1
param steps_per_rev 100
param rpm 1050.5
decimation 0
decimation two
log /nonexistent/x.csv 5
log $T/neg.csv -5
watch 0
skip 1.5
snapshot 5 0 $T/s.csv
snapshot 1 60 $T/s.csv
mode run
trim thrust=1e6
channels step,nosuch
stats
log $T/after.csv 3
EOS
out=$("$RC" -i --spawn "${SIM[@]}" -- "$T/bad.rc" 2>/dev/null) && { echo "$out"; fail "exit status 0 after failed commands"; }
echo "$out"
for c in "collective: 'nine' is not a decimal number (nothing sent)" \
         "collective: '9,5' is not a decimal number (nothing sent)" \
         "collective: '0x10' is not a decimal number (nothing sent)" \
         "collective: '1e' is not a decimal number" "collective: 'inf' is not a decimal number" \
         "collective: 30 deg is out of range -10..20 deg (nothing sent)" \
         "tunnel: -1 m/s is out of range 0..100 m/s" \
         "harmonic: slot 'one' is not a whole number 0..3 (nothing sent)" \
         "harmonic: order '4.5' is not a whole number" "harmonic: amplitude 9 deg is out of range" \
         "rho: '1,2' is not a decimal number" "param: no parameter nosuch" \
         "steps_per_rev: 100 is not one of 60, 120, 240" "rpm: '1050.5' is not a whole number" \
         "decimation: N 0 is out of range 1..10000" "decimation: N 'two' is not a whole number" \
         "log: cannot write /nonexistent/x.csv" "log: FRAMES -5 is out of range" \
         "watch: FRAMES 0 is out of range" "skip: FRAMES '1.5' is not a whole number" \
         "snapshot: BLADE 5 is out of range 1..4" "snapshot: AZ_STEP 60 is out of range 0..59" \
         "mode: 'run' is not one of ic, operate, hold" "trim: thrust 1e+06 N is out of range 10..12000 N" \
         "channels: no channel 'nosuch' in the firmware's catalog; selection unchanged"; do
  echo "$out" | grep -qF "$c" || fail "not refused as expected: $c"
done
[ ! -e "$T/neg.csv" ] || fail "a refused log created its file"
rx=$(echo "$out" | sed -n 's/.* rx_good=\([0-9]*\) frames.*/\1/p')
[ "$(echo "$rx" | wc -l)" -eq 2 ] && [ $(( $(echo "$rx" | tail -1) - $(echo "$rx" | head -1) )) -eq 1 ] || fail "refused commands sent frames (rx_good: $(echo $rx))"
# the session went on after all that, with the previous selection
head -1 "$T/after.csv" | grep -qx 'step,thrust_N' || fail "the selection changed after a failed channels"
[ "$(wc -l < "$T/after.csv")" -eq 4 ] || fail "the session did not go on"

# --- script mode: the first failed command stops the script (status 1) ----
printf 'channels step\ncollective nine\nlog %s 3\n' "$T/never.csv" > "$T/stop.rc"
if "$RC" --spawn "${SIM[@]}" -- "$T/stop.rc" > "$T/stop.out" 2> "$T/stop.err"; then fail "script with a failed command exited 0"; fi
grep -q "stop.rc:2: command failed; script stopped" "$T/stop.err" || { cat "$T/stop.err"; fail "no stop message"; }
[ ! -e "$T/never.csv" ] || fail "the script went on after a failed command"
# a NAK counts as a failure too: an IC-time parameter outside IC
printf 'param rho 1.2\n' > "$T/nak.rc"
out=$("$RC" --spawn "${SIM[@]}" -- "$T/nak.rc" 2>/dev/null) && fail "IC-only parameter in OPERATE not refused"
echo "$out" | grep -q "param: rho is set in IC mode only" || { echo "$out"; fail "no IC-mode reason"; }

# --- units on watch and stats; the space domain -------------------------
cat > "$T/snap.rc" <<EOS
channels step,thrust,v0,mu
decimation 60
watch 2
stats
snapshot 2 15 $T/snap.csv
EOS
out=$("$RC" --spawn "${SIM[@]}" -- "$T/snap.rc" 2>/dev/null) || { echo "$out"; fail "snapshot script failed"; }
echo "$out"
[ "$(echo "$out" | grep -Ec '^step=[0-9]+, thrust=[-0-9.e+]+ N, v0=[-0-9.e+]+ m/s, mu=[-0-9.e+]+$')" -eq 2 ] || fail "watch lines without units"
for s in "step_rate=1050 Hz" "timebase=[0-9]* Hz" "period=[0-9]* ns" "step_mean=[0-9]* ns" \
         "telem_dropped=[0-9]* records" "rx_bad_crc=[0-9]* frames" "mode=operate"; do
  echo "$out" | grep -q "^stats:.* $s" || fail "stats without '$s'"
done
[ "$(head -1 "$T/snap.csv")" = "r_e_m,v_i_m_s,ma_x,ma_z,f_z_N_m,f_y_N_m,m_p_Nm_m,w_m,v_m,phi_deg" ] || fail "bad snapshot header: $(head -1 "$T/snap.csv")"
[ "$(wc -l < "$T/snap.csv")" -eq 10 ] || fail "snapshot: not 9 control points"
# radii increase root to tip, from the cut-out (0.44 m) to R (2 m)
awk -F, 'NR>1 {if ($1 <= p || $1 < 0.44 || $1 > 2.0) bad=1; p=$1} END {exit bad}' "$T/snap.csv" || fail "snapshot radii wrong"
echo "$out" | grep -q "snapshot .*: blade 2 at azimuth step 15" || fail "snapshot not reported"

# --- the trim over the protocol ----------------------------------------
cat > "$T/trim.rc" <<EOS
channels step
decimation 60
trim thrust=3652 moments
skip 3
trim status
trim off
trim status
EOS
out=$("$RC" --spawn "${SIM[@]}" -- "$T/trim.rc" 2>/dev/null) || { echo "$out"; fail "trim script failed"; }
echo "$out"
echo "$out" | grep -q "^trim: running, moments trim" || fail "trim not running"
echo "$out" | grep -q "^trim: off, moments trim" || fail "trim not stopped"
echo "$out" | grep -q "^trim: residual .* N (tol .* N) .* N m (tol" || fail "trim residuals without units"
# the commanded collective as TRIM_STATUS_R carries it (deg): hover near 3652 N
# needs a few deg (rad would print as a few hundredths)
echo "$out" | awk '/^trim: controls theta_0/ {v = $4 + 0; ok = v > 1 && v < 20} END {exit !ok}' ||
  fail "trim controls not in deg"
printf 'trim thrust=nine\n' > "$T/badtrim.rc"
if out=$("$RC" --spawn "${SIM[@]}" -- "$T/badtrim.rc" 2>/dev/null); then
  echo "$out"; fail "malformed trim not refused"
fi
echo "$out" | grep -q "trim: usage" || { echo "$out"; fail "no usage for a malformed trim"; }
echo "test_rotorctl: ok"
