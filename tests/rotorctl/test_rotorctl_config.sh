#!/usr/bin/env bash
# rotorctl `save` and `load` (docs/CONFIG.md) against host_sim:
#  - a configuration loaded in IC is what `save` writes back, and
#    save -> load -> save gives the same file byte for byte;
#  - in OPERATE a file whose IC-time parameters equal the firmware's loads
#    (the inputs are applied), one that would change an IC-time parameter
#    is refused with its line, nothing applied;
#  - a bad file of each kind is refused with its line and reason, and
#    nothing is applied (save before = save after); in script mode a bad
#    load ends the script with status 1.
set -u
B=${RTROTOR_BUILD:-build}
RC="$B/tools/rotorctl"
SIM=("$B/host_sim" --batch --revs 100000 --quiet)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "test_rotorctl_config: $*"; exit 1; }

cat > "$T/op.cfg" <<EOS
rtrotor-config 1
# an operating point: scenario c's descent with other air and inputs
scenario c
rho 1.1            # kg/m^3
zeta 0.01
tunnel 30          # m/s
shaft 5.3
collective 7.5
cyclic_s -1.25
harmonic 1 4 0.5 30
harmonic 2 3 0.25 -90
EOS
cat > "$T/rho.cfg" <<EOS
rtrotor-config 1
rho 1.2
EOS
cat > "$T/a.rc" <<EOS
mode ic
load $T/op.cfg
save $T/s1.cfg
load $T/s1.cfg
save $T/s2.cfg
mode operate
load $T/s1.cfg
save $T/s3.cfg
load $T/rho.cfg
save $T/s4.cfg
EOS
out=$("$RC" -i --spawn "${SIM[@]}" -- "$T/a.rc" 2>/dev/null)
echo "$out"
cat "$T/s1.cfg"
for l in "scenario c" "rho 1.1 " "zeta 0.01" "tunnel 30 " "shaft 5.3 " "collective 7.5 " "cyclic_s -1.25 " \
         "harmonic 1 4 0.5 30 " "harmonic 2 3 0.25 -90 " "harmonic 0 0 0 0 "; do
  grep -q "^$l" "$T/s1.cfg" || fail "saved file without '$l'"
done
head -1 "$T/s1.cfg" | grep -qx "rtrotor-config 1" || fail "no format line"
cmp "$T/s1.cfg" "$T/s2.cfg" || { diff "$T/s1.cfg" "$T/s2.cfg"; fail "save -> load -> save differs"; }
echo "$out" | grep -q "load $T/op.cfg: ok, 3 parameters changed (IC re-run), 4 inputs and 2 harmonic slots set" || fail "op.cfg not loaded"
echo "$out" | grep -q "load $T/s1.cfg: ok, 0 parameters changed, 5 inputs and 4 harmonic slots set" || fail "s1.cfg not loaded in OPERATE"
cmp "$T/s1.cfg" "$T/s3.cfg" || fail "load in OPERATE changed something"
echo "$out" | grep -q "load: $T/rho.cfg:2: rho 1.2 differs from the firmware's 1.1 and is set in IC mode only: \`mode ic\` first (nothing applied)" || fail "IC-time change in OPERATE not refused"
cmp "$T/s1.cfg" "$T/s4.cfg" || fail "a refused load changed something"

# bad files: one of each kind, each refused with line and reason
bad() { # NAME LINE REASON CONTENT
  printf '%b' "$4" > "$T/$1.cfg"
  echo "load $T/$1.cfg|$1|$2|$3" >> "$T/expect"
}
: > "$T/expect"
bad magic 1 "not an rtrotor configuration" 'collective 9\n'
bad version 1 "format version '2' not supported" 'rtrotor-config 2\n'
bad unknown 3 "unknown key 'colective'" 'rtrotor-config 1\ntunnel 10\ncolective 9\n'
bad dup 4 "duplicate key 'tunnel' (first on line 2)" 'rtrotor-config 1\ntunnel 10\n# again\ntunnel 20\n'
bad number 3 "collective: 'nine' is not a decimal number" 'rtrotor-config 1\ntunnel 10\ncollective nine\n'
bad comma 2 "collective: '9,5' is not a decimal number" 'rtrotor-config 1\ncollective 9,5\n'
bad hex 2 "collective: '0x10' is not a decimal number" 'rtrotor-config 1\ncollective 0x10\n'
bad range 3 "collective: 30 deg is out of range -10..20 deg" 'rtrotor-config 1\ntunnel 10\ncollective 30\n'
bad prange 2 "rho: 2 kg/m^3 is out of range 0.5..1.5 kg/m^3" 'rtrotor-config 1\nrho 2\n'
bad whole 2 "rpm: '1050.5' is not a whole number" 'rtrotor-config 1\nrpm 1050.5\n'
bad steps 2 "steps_per_rev: 100 is not one of 60, 120, 240" 'rtrotor-config 1\nsteps_per_rev 100\n'
bad letter 2 "scenario: 'e' is not one of a..d" 'rtrotor-config 1\nscenario e\n'
bad slot 2 "harmonic: slot 'one' is not a whole number 0..3" 'rtrotor-config 1\nharmonic one 4 1 0\n'
bad count 2 "collective takes 1 value (deg), not 2" 'rtrotor-config 1\ncollective 9 5\n'
bad ctrl 2 "control character 0x07" 'rtrotor-config 1\ntunnel 1\a\n'
# the last line of a bad file is fine, the first bad one counts: nothing before it applied
bad late 4 "unknown key 'nonsense'" 'rtrotor-config 1\ncollective 12\ntunnel 40\nnonsense 1\nharmonic 0 4 1 0\n'
{
  echo "save $T/before.cfg"
  cut -d'|' -f1 "$T/expect"
  echo "save $T/after.cfg"
} > "$T/b.rc"
out=$("$RC" -i --spawn "${SIM[@]}" -- "$T/b.rc" 2>/dev/null) && fail "exit status 0 after bad loads"
echo "$out"
while IFS='|' read -r cmd name line why; do
  echo "$out" | grep -F "load: $T/$name.cfg:$line: $why" | grep -q "(nothing applied)$" || fail "$name.cfg: not refused at line $line with '$why'"
done < "$T/expect"
cmp "$T/before.cfg" "$T/after.cfg" || { diff "$T/before.cfg" "$T/after.cfg"; fail "a refused load applied something"; }
printf 'load %s\n' "$T/missing.cfg" > "$T/m.rc"
out=$("$RC" --spawn "${SIM[@]}" -- "$T/m.rc" 2>/dev/null) && fail "a missing file loaded"
echo "$out" | grep -qF "load: $T/missing.cfg: No such file or directory (nothing applied)" || fail "missing file: $out"
printf 'load %s\nsave %s\n' "$T/range.cfg" "$T/never.cfg" > "$T/s.rc"
"$RC" --spawn "${SIM[@]}" -- "$T/s.rc" > /dev/null 2>&1 && fail "script went on after a bad load"
[ ! -e "$T/never.cfg" ] || fail "script went on after a bad load"
printf 'save %s\n' "$T/no/such/dir.cfg" > "$T/w.rc"
out=$("$RC" --spawn "${SIM[@]}" -- "$T/w.rc" 2>/dev/null) && fail "save into a missing directory succeeded"
echo "$out" | grep -q "save: .*dir.cfg.tmp: No such file or directory (nothing written)" || fail "save error: $out"
echo "test_rotorctl_config: ok"
