#!/usr/bin/env bash
# `rotorctl plot` (docs/ROTORCTL.md, "Plot"):
#  - file and column names are never gnuplot commands: hostile names (quotes,
#    backquotes, system(), newlines, semicolons, macros) run nothing (no
#    PWNED file appears) and the plot is made;
#  - labels are not "enhanced" text (an underscore is an underscore);
#  - a column that is not in the file, or a cell that is not a number, is
#    refused and no file (not even an empty one) is left behind;
#  - one y axis per unit: columns grouped by the unit of the NAME_UNIT
#    header, or of rotorctl's catalog for a header without units.
set -u
B=${RTROTOR_BUILD:-build}
RC=$(cd "$(dirname "$B/tools/rotorctl")" && pwd)/rotorctl
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "test_rotorctl_plot: $*"; exit 1; }
command -v gnuplot > /dev/null || { echo "test_rotorctl_plot: no gnuplot (make setup): skipped"; exit 0; }

# a real log and a snapshot from host_sim
cat > "$T/log.rc" <<EOS
channels step,thrust,fz,pitch1,m_flap1,mu
log $T/log.csv 120
snapshot 1 15 $T/snap.csv
EOS
"$RC" --spawn "$B/host_sim" --batch --revs 100000 --quiet -- "$T/log.rc" > /dev/null 2>&1 || fail "no log"
png() { [ -s "$1" ] && [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e47" ]; }

"$RC" plot "$T/log.csv" "$T/p.png" step thrust fz pitch1 m_flap1 mu 2> "$T/err" || { cat "$T/err"; fail "plot failed"; }
png "$T/p.png" || fail "no PNG"
"$RC" plot "$T/snap.csv" "$T/s.png" r_e f_z f_y && png "$T/s.png" || fail "snapshot plot failed"

# the gnuplot input: not enhanced; one panel per unit, in the order named
d=$("$RC" plot --dry-run "$T/log.csv" "$T/p.png" step thrust pitch1 fz m_flap1 mu) || fail "dry run failed"
echo "$d" | grep -q "^set terminal pngcairo noenhanced" || fail "labels are enhanced text"
echo "$d" | grep -q "^set multiplot layout 4,1" || fail "not one panel per unit (N, angle, N m, 1)"
echo "$d" | grep -q "^plot \$data using 1:2 with lines title 'thrust \[N\]', \$data using 1:4 with lines title 'fz \[N\]'$" || fail "thrust and fz not on one N axis"
echo "$d" | grep -q "^set ylabel 'N m'$" || fail "no N m axis"
echo "$d" | grep -q "^plot \$data using 1:5 with lines title 'm_flap1 \[N m\]'$" || fail "m_flap1 not alone on its axis"
echo "$d" | grep -q "^set ylabel 'dimensionless'$" || fail "no axis for mu"
d=$("$RC" plot --dry-run "$T/log.csv" "$T/p.png" step thrust_N fz) || fail "dry run failed"
echo "$d" | grep -q "multiplot" && fail "one unit, yet several panels"
# a header without units: the units of rotorctl's catalog
printf 'step,thrust,fz,mx\n1,10,11,2\n2,12,13,3\n' > "$T/old.csv"
d=$("$RC" plot --dry-run "$T/old.csv" "$T/o.png" step thrust fz mx) || fail "dry run of a header without units failed"
echo "$d" | grep -q "^set multiplot layout 2,1" || fail "old header: not grouped by the catalog's units"
echo "$d" | grep -q "title 'mx \[N m\]'" || fail "old header: no catalog unit for mx"

# refused: a missing column, a bad cell; nothing left behind
"$RC" plot "$T/log.csv" "$T/m.png" step thrust nosuch 2> "$T/err" && fail "missing column plotted"
grep -q "has no column 'nosuch'" "$T/err" || fail "missing column: $(cat "$T/err")"
printf 'step,thrust_N\n1,5\n2,five\n' > "$T/cell.csv"
"$RC" plot "$T/cell.csv" "$T/c.png" step thrust 2> "$T/err" && fail "a bad cell plotted"
grep -q "cell.csv:3: column thrust_N: 'five' is not a number" "$T/err" || fail "bad cell: $(cat "$T/err")"
"$RC" plot "$T/log.csv" "$T/x.png" step 2> /dev/null && fail "no y column accepted"
ls "$T" | grep -q '^[mcx]\.png' && fail "a refused plot left a file: $(ls "$T")"

# hostile names, for the log and the image, run from a directory of their own
mkdir "$T/w" && cd "$T/w" || exit 1
names=("a'b" 'x`touch PWNED`' 'q";system("touch PWNED");"' $'nl\nsystem("touch PWNED")\n' \
       "s;system('touch PWNED');" "') ; system('touch PWNED') ; ('" '@x' '$(touch PWNED)' 'x\' \
       "' . system('touch PWNED') . '" "x'; system('touch PWNED'); '")
for n in "${names[@]}"; do
  cp "$T/log.csv" "$n.csv"
  "$RC" plot "$n.csv" "$n.png" step thrust pitch1 2> "$T/err" || { cat "$T/err"; fail "plot of a hostile name refused: $n"; }
  png "$n.png" || fail "no PNG for a hostile name: $n"
done
# a hostile column name in the header
printf "step,a';system('touch PWNED');'_N\n1,2\n2,3\n" > h.csv
"$RC" plot h.csv h.png step "a';system('touch PWNED');'_N" 2> "$T/err" && png h.png || { cat "$T/err"; fail "hostile column"; }
[ ! -e PWNED ] && [ ! -e "$T/PWNED" ] || fail "a file name ran a command"
echo "test_rotorctl_plot: ok"
