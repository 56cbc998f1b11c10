#!/usr/bin/env bash
# The FMU against host_sim (docs/FMU.md): the reference runs of host_sim,
# then test_fmu_import (tests/fmu/test_fmu_import.c) co-simulates the same
# cases through build/rtrotor.fmu and compares every row. Also: the shared
# object exports the FMI functions only and its own objects hold no
# writable data (no state outside the instances).
set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=${RTROTOR_BUILD:-$ROOT/build}
case "$B" in /*) ;; *) B=$ROOT/$B ;; esac
T=$(mktemp -d /tmp/rtrotor-fmutest.XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0

sim() { # NAME ARGS...: host_sim --csv T/NAME.csv ARGS
  local name=$1; shift
  "$B/host_sim" --quiet --csv "$T/$name.csv" "$@" < /dev/null > "$T/$name.log" 2>&1 \
    || { echo "FAIL: host_sim $* (see below)"; cat "$T/$name.log"; exit 1; }
}
printf 'rtrotor-config 1\nrpm 1000\nsteps_per_rev 120\n' > "$T/rpm.cfg"
sim b --scenario b --revs 3
sim a --scenario a --revs 12
sim c --scenario c --revs 3
sim b_coll9 --scenario b --collective 9 --revs 3
sim b_rpm --scenario b --config "$T/rpm.cfg" --revs 1

# exported: fmi2* only; writable data: none in the FMU's own objects
exported=$(nm -D --defined-only "$B/fmu/stage/binaries/linux64/rtrotor.so" | awk '$2 ~ /[TDBR]/ {print $3}')
other=$(echo "$exported" | grep -v '^fmi2' | tr '\n' ' ')
if [ -n "$other" ] || ! echo "$exported" | grep -q '^fmi2DoStep$'; then
  echo "FAIL: rtrotor.so exports more or less than the FMI functions: ${other:-no fmi2DoStep}"; fail=1
fi
# writable sections (a table of pointers is .data.rel.ro: read-only once
# relocated, GNU_RELRO)
for o in "$B"/fmu/so/*.o; do
  w=$(size -A "$o" | awk '$2 > 0 && $1 ~ /^\.(data|bss|tdata|tbss)/ && $1 !~ /^\.data\.rel\.ro/ {printf "%s %s ", $1, $2}')
  if [ -n "$w" ]; then echo "FAIL: $(basename "$o") has writable static data: $w"; fail=1; fi
done
[ $fail -eq 0 ] && echo "rtrotor.so: exports $(echo "$exported" | wc -l) fmi2 functions, no writable static data"

RTROTOR_FMU="$B/rtrotor.fmu" RTROTOR_FMU_REF="$T" "$B/tests/fmu/test_fmu_import" || fail=1
exit $fail
