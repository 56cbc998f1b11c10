#!/usr/bin/env bash
# host_sim's command line (issue 14, defect 6): --help prints the usage on
# stdout and exits 0; a steps-per-revolution value other than 60, 120, 240
# is refused with the allowed values (exit 2) before anything runs.
set -u
B=${RTROTOR_BUILD:-build}
out=$("$B/host_sim" --help 2>/dev/null); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: --help exit status $rc"; exit 1; }
echo "$out" | grep -q "^usage: host_sim" || { echo "FAIL: --help printed no usage on stdout"; exit 1; }
for bad in 100 59 241 0; do
  err=$("$B/host_sim" --steps-per-rev $bad --steps 1 --quiet 2>&1 >/dev/null); rc=$?
  [ $rc -eq 2 ] || { echo "FAIL: --steps-per-rev $bad: exit status $rc"; exit 1; }
  echo "$err" | grep -q "60, 120 or 240" || { echo "FAIL: --steps-per-rev $bad: no allowed values in: $err"; exit 1; }
done
# numbers by the strict grammar (the whole word, decimal, finite): strtod
# took hex and leading blanks before
for bad in 0x10 " 9" 9,5 nine inf 1e400; do
  "$B/host_sim" --collective "$bad" --steps 1 --quiet > /dev/null 2>&1; rc=$?
  [ $rc -eq 2 ] || { echo "FAIL: --collective '$bad': exit status $rc"; exit 1; }
done
"$B/host_sim" --steps 0x10 --quiet > /dev/null 2>&1 && { echo "FAIL: --steps 0x10 accepted"; exit 1; }
"$B/host_sim" --collective -2.5 --steps 1 --quiet > /dev/null 2>&1 || { echo "FAIL: --collective -2.5 refused"; exit 1; }
"$B/host_sim" --steps-per-rev 120 --steps 10 --quiet > /dev/null 2>&1 || { echo "FAIL: --steps-per-rev 120 refused"; exit 1; }
# the scenario parameter names the scenario host_sim runs, also with
# operator inputs given (host_sim configures a copy of it; rotorctl's save
# wrote "scenario a" for scenario b before)
for sc in a:0 b:1 c:2 d:3; do
  got=$(printf 'get scenario\nexit\n' | "$B/host_sim" --scenario "${sc%%:*}" --collective 7 --quiet --steps 40000000 2>/dev/null \
        | sed -n 's/^param scenario=\([0-9]*\).*/\1/p')
  [ "$got" = "${sc##*:}" ] || { echo "FAIL: --scenario ${sc%%:*}: parameter scenario = '$got'"; exit 1; }
done
echo "test_cli: ok"
