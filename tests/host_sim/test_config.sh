#!/usr/bin/env bash
# host_sim --config FILE (issue 14, feature 3; docs/CONFIG.md): a file in the
# rtrotor-config 1 format sets the scenario, rotor speed, IC parameters,
# operator inputs and harmonics; the command line wins over it; a bad file
# is refused with its line and reason, exit 2, and nothing runs (no CSV).
set -u
B=${RTROTOR_BUILD:-build}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat > "$T/op.cfg" <<'CFG'
rtrotor-config 1
# HART-II-like descent, lighter air
scenario c
rpm 1000
rho 1.1
tunnel 30         # m/s
collective 7.5    # deg
CFG
# a long batch run that `exit` ends: the commands are read whenever they
# arrive (a batch run of a fixed length does not wait for its input)
ask() { printf '%s\nexit\n' "$2" | "$B/host_sim" --config "$1" --quiet --steps 40000000 "${@:3}" 2>/dev/null; }
out=$(ask "$T/op.cfg" $'status\nget rho\nget scenario')
echo "$out" | grep -q "status scenario=c rpm=1000 steps_per_rev=60" || fail "scenario/rpm not from the file: $out"
echo "$out" | grep -q "param rho=1.100000" || fail "rho not from the file"
echo "$out" | grep -q "param scenario=2" || fail "scenario parameter not c"
echo "$out" | grep -q "v_tunnel_m_s=30.000 .*theta_0_deg=7.500" || fail "inputs not from the file: $out"
# the command line wins
out=$(ask "$T/op.cfg" status --collective 8 --scenario b)
echo "$out" | grep -q "status scenario=b" || fail "--scenario did not override the file"
echo "$out" | grep -q "theta_0_deg=8.000" || fail "--collective did not override the file"
# a harmonic slot reaches the blade pitch: 0.5 deg of 4/rev changes pitch1
printf 'rtrotor-config 1\ncollective 8\n' > "$T/h0.cfg"
printf 'rtrotor-config 1\ncollective 8\nharmonic 0 4 0.5 0\n' > "$T/h1.cfg"
"$B/host_sim" --config "$T/h0.cfg" --steps 120 --csv "$T/h0.csv" --quiet >/dev/null 2>&1 || fail "h0 run"
"$B/host_sim" --config "$T/h1.cfg" --steps 120 --csv "$T/h1.csv" --quiet >/dev/null 2>&1 || fail "h1 run"
d=$(paste -d, "$T/h0.csv" "$T/h1.csv" | awk -F, -v n="$(head -1 "$T/h0.csv" | tr , '\n' | wc -l)" '
    NR == 1 { for (i = 1; i <= n; i++) if ($i == "pitch1_deg") c = i; next }
    { x = $(c + n) - $c; if (x < 0) x = -x; if (x > m) m = x } END { print m + 0 }')
awk -v d="$d" 'BEGIN { exit !(d > 0.4 && d < 0.6) }' || fail "4/rev harmonic 0.5 deg: pitch1 differs by $d deg"
# bad files: line and reason, exit 2, no CSV
check_bad() { # content, expected message part
  printf '%b' "$1" > "$T/bad.cfg"
  err=$("$B/host_sim" --config "$T/bad.cfg" --steps 10 --csv "$T/bad.csv" --quiet 2>&1 >/dev/null); rc=$?
  [ $rc -eq 2 ] || fail "bad file '$1': exit status $rc"
  echo "$err" | grep -qF "$2" || fail "bad file '$1': message '$err' lacks '$2'"
  [ ! -e "$T/bad.csv" ] || fail "bad file '$1': a CSV was written"
}
check_bad 'rtrotor-config 1\ncollective nine\n' 'bad.cfg:2: collective'
check_bad 'rtrotor-config 1\ntunnel 30\ncolective 8\n' 'bad.cfg:3: unknown key'
check_bad 'rtrotor-config 1\nrpm 1500\n' 'bad.cfg:2: rpm'
check_bad 'rtrotor-config 2\n' 'bad.cfg:1'
check_bad 'collective 8\n' 'bad.cfg:1'
check_bad 'rtrotor-config 1\ntunnel 30\ntunnel 40\n' 'duplicate'
err=$("$B/host_sim" --config "$T/nonexistent.cfg" --steps 1 2>&1); rc=$?
[ $rc -eq 2 ] || fail "missing file: exit status $rc ($err)"
echo "test_config: ok"
