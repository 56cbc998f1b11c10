#!/usr/bin/env bash
# Test: aerotab's C81 command line. A malformed file is refused with its line
# and column and exit status 2, and none of the outputs is written; --c81
# carries the file's values into the emitted tables (three breakpoints checked
# against the bilinear interpolation of data/airfoils/thin_plate.c81 worked out
# here in awk); --emit-c81 then --c81 gives tables of the committed layout;
# make aero-plot AIRFOIL= writes its plots into the build tree only.
set -eu
cd "$(dirname "$0")/../../.."
root=${RTROTOR_BUILD_ROOT:-build}
tool=$root/tools/aerotab
[ -x "$tool" ] || make --no-print-directory -s BUILD="$root" "$tool"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "test_c81_cli: $*"; exit 1; }
sample=data/airfoils/thin_plate.c81

# value number K (0-based) of array NAME in an emitted table file
value() { awk -v name="$2" -v k="$3" '
  $0 ~ "real_t " name "\\[" { on = 1; n = 0; next }
  on && /^};/ { exit }
  on { while (match($0, /RC\([^)]*\)/)) { v = substr($0, RSTART + 3, RLENGTH - 4)
         if (n++ == k) { print v; exit } ; $0 = substr($0, RSTART + RLENGTH) } }' "$1"; }

# 1. a malformed file: line 5 (the continuation of the first c_l row) deleted
sed 5d "$sample" > "$tmp/bad.c81"
mkdir "$tmp/out"
set +e
"$tool" --emit-c "$tmp/out/a.c" --emit-q "$tmp/out/q.c" --emit-c81 "$tmp/out/n.c81" \
    --polar "$tmp/out/p.dat" --plot-data "$tmp/out/d.dat" --c81 "$tmp/bad.c81" 2> "$tmp/err"
rc=$?
"$tool" --c81 "$sample" --linear 6 --emit-c "$tmp/out/l.c" 2> /dev/null; rc_both=$?
"$tool" --c81 "$tmp/none.c81" --emit-c "$tmp/out/l.c" 2> /dev/null; rc_none=$?
set -e
[ "$rc" -eq 2 ] || fail "malformed file: exit $rc, want 2"
grep -q "bad.c81: line 5, column 3: missing continuation line" "$tmp/err" || fail "message: $(cat "$tmp/err")"
[ -z "$(ls -A "$tmp/out")" ] || fail "written despite the error: $(ls "$tmp/out")"
[ "$rc_both" -eq 2 ] || fail "--c81 with --linear: exit $rc_both, want 2"
[ "$rc_none" -eq 2 ] || fail "missing file: exit $rc_none, want 2"

# 2. the sample's values in the emitted tables, index ix * 105 + iz,
# Ma_x = -0.15 + 0.01 ix, Ma_z = -0.10 + 0.0025 iz. Expected values from the
# file's breakpoints by hand: linear in alpha and M between them, then
# c_z = M^2 (c_l cos a + c_d sin a), c_x = M^2 (c_l sin a - c_d cos a), c_M = M^2 c_m.
"$tool" --c81 "$sample" --emit-c "$tmp/tp.c"
grep -q 'C81 airfoil tables "THIN PLATE 2 PI (rtrotor test)"' "$tmp/tp.c" || fail "header"
check() { # ix iz array expected
  local got; got=$(value "$tmp/tp.c" "aero_naca23012_$3" $(($1 * 105 + $2)))
  awk -v g="$got" -v w="$4" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= 1e-9 + 1e-9 * (w < 0 ? -w : w)) }' ||
    fail "$3 at ix $1, iz $2: $got, want $4"
}
# Ma_x 0.5, Ma_z 0: alpha 0, M 0.5, c_l 0, c_d 0.013 (a breakpoint), c_m -0.01
check 65 40 cz 0
check 65 40 cx -0.00325
check 65 40 cm -0.0025
# Ma_x 0.3, Ma_z 0: c_d halfway... 0.6 of the way from M 0 (0.008) to 0.5 (0.013)
check 45 40 cx -0.00099
# Ma_x 0.6, Ma_z 0.05: alpha 4.76 deg, M 0.602, inside the cells
# c_l (0..5 deg, M 0.6..0.7) and c_d (0..30 deg, M 0.5..0.9)
want=$(awk 'BEGIN { pi = atan2(0, -1); x = 0.6; z = 0.05; m = sqrt(x*x + z*z); a = atan2(z, x) * 180 / pi
  fm = (m - 0.6) / 0.1; cl = a / 5 * ((1 - fm) * 0.6854 + fm * 0.7678)
  fd = (m - 0.5) / 0.4; fa = a / 30; cd = (1 - fa) * ((1 - fd) * 0.013 + fd * 0.0242) + fa * 0.5
  s = z / m; c = x / m; printf "%.12g %.12g\n", m*m*(cl*c + cd*s), m*m*(cl*s - cd*c) }')
check 75 60 cz "${want% *}"
check 75 60 cx "${want#* }"

# 3. the built-in section through a C81 file: the committed layout, values
# moved (the C81 path is used) but inside test_c81's per-point round-trip
# bounds (at most 4.8e-3, on c_z); a broken path (a swapped table or Mach
# column) is off by 0.1 or more
"$tool" --emit-c81 "$tmp/n.c81"
head -1 "$tmp/n.c81" | grep -q '^NACA 23012 class (rtrotor)    999999999999$' || fail "emit-c81 header: $(head -1 "$tmp/n.c81")"
"$tool" --c81 "$tmp/n.c81" --emit-c "$tmp/n.c"
ref=firmware/tables/aero_naca23012.c
[ "$(wc -l < "$tmp/n.c")" -eq "$(wc -l < "$ref")" ] || fail "emitted table layout differs"
paste <(grep -o 'RC([^)]*)' "$tmp/n.c") <(grep -o 'RC([^)]*)' "$ref") | tr -d 'RC()' |
  awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d; n++ }
       END { printf "test_c81_cli: %d values, largest |C81 round trip - committed| %.3e\n", n, m
             exit !(n > 40000 && m > 0 && m < 4.8e-3) }' || fail "round trip through the command line"

# 4. make aero-plot AIRFOIL=: into the build tree, docs/img untouched
if command -v gnuplot > /dev/null; then
  rm -f "$root/aero-plot/c81_polars.png" "$root/aero-plot/c81_cz_tables.png"
  before=$(git status --porcelain docs/img)
  make --no-print-directory -s BUILD="$root" aero-plot AIRFOIL="$sample" > /dev/null
  [ -s "$root/aero-plot/c81_polars.png" ] && [ -s "$root/aero-plot/c81_cz_tables.png" ] || fail "aero-plot: no plots"
  [ "$(git status --porcelain docs/img)" = "$before" ] || fail "aero-plot AIRFOIL= touched docs/img"
fi
echo "test_c81_cli: ok"
