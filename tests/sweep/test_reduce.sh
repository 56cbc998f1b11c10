#!/usr/bin/env bash
# tools/sweep/reduce.awk, the sweep's per-point reduction, checked against
# things it does not compute itself (issue 16, item 5):
#
# 1. A synthetic per-step CSV written here with known signals: the last
#    complete revolution holds Fz = 3000 + 150 cos(4 psi - 0.7) plus 1, 3,
#    5 and 8/rev terms, Mx = -5 + 80 sin 4psi + 30 cos 2psi, My = 60 cos 4psi
#    + 20 sin 4psi, multiblade tip flap w_k = 10 + 20 cos psi_k + 5 sin psi_k
#    mm, m_flap1 = 100 + 50 sin psi; the revolutions before it and the
#    partial one after it hold other values (Fz 4/rev of 999 N), so a wrong
#    window shows. Expected: the closed-form coefficients. Over N = 60
#    uniform samples of one period, cos/sin of n psi for n = 1, 2, 3, 5, 8 are
#    exactly orthogonal to those of 4 psi (n +- 4 is no multiple of 60), so
#    the only error is the printing: 9 significant digits in (relative 5e-10
#    per value, the offset of 3000 N included) and 8 out (5e-9). Tolerance
#    1e-6 (|expected| + 1): 200 times that, and far below any real mistake
#    (a factor 2, a sign, a wrong window are errors of order 1).
# 2. The same data with the unit-carrying header host_sim is getting
#    (fz_N, m_flap1_Nm, v0_m_s, psi_deg with psi in degrees): the same
#    results, to the same tolerance.
# 3. Real data: host_sim's own revolution means (firmware/trim/trim_avg.c,
#    single-precision sums over the same window, printed as "trim: last
#    revolution (steps A..B)") against the reducer's means of its CSV.
#    Tolerance per quantity: half the printed unit (0.005 N, 0.0005 N m,
#    0.05 W) plus the bound of a 60-term float sum, 60 * 2^-24 * max|x|
#    (max|x| over the window, read from the CSV here).
# 4. Malformed input refused: a column in another unit, psi not advancing
#    by 2 pi / N, a missing column, a non-number in the window, a letter
#    anywhere, no complete revolution; a nan in the window gives nan results.
set -u
B=${RTROTOR_BUILD:-build}
R=tools/sweep/reduce.awk
T=$(mktemp -d "${TMPDIR:-/tmp}/test_reduce.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# --- 1, 2: synthetic data ------------------------------------------------
# gen FORM: steps 1..197 at 60 steps/rev (revolutions start at steps 60,
# 120, 180; the last complete one is 120..179), header FORM old or new.
gen() {
    awk -v form="$1" 'BEGIN {
        pi = atan2(0, -1); N = 60
        old = "step,psi"; new = "step,psi_deg"
        split("tip_flap tip_lag tip_tor pitch m_flap m_lag m_tor f_link", bn, " ")
        split("_m _m _deg _rad _Nm _Nm _Nm _N", bu, " ")
        for (q = 1; q <= 8; q++)
            for (b = 1; b <= 4; b++) { old = old "," bn[q] b; new = new "," bn[q] b bu[q] }
        old = old ",fx,fy,fz,mx,my,mz,thrust,power,v0,mu,lambda"
        new = new ",fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm,thrust_N,power_W,v0_m_s,mu,lambda"
        print (form == "new" ? new : old)
        for (s = 1; s <= 197; s++) {
            j = s % N; p = 2 * pi * j / N
            win = (s >= 120 && s <= 179)
            k4 = win ? 150 : 999
            fz = 3000 + k4 * cos(4 * p - 0.7) + 40 * cos(8 * p) + 25 * sin(p) + 12 * cos(3 * p) + 9 * sin(5 * p)
            mx = -5 + (win ? 80 : 300) * sin(4 * p) + 30 * cos(2 * p)
            my = 60 * cos(4 * p) + 20 * sin(4 * p)
            line = sprintf("%d,%.9g", s, form == "new" ? j * 360 / N : p)
            for (b = 1; b <= 4; b++) {  # tip flap (m)
                pk = p + (b - 1) * pi / 2
                line = line sprintf(",%.9g", (win ? 0.010 : 0.5) + 0.020 * cos(pk) + 0.005 * sin(pk))
            }
            for (b = 1; b <= 4; b++) line = line ",-0.002"                    # tip lag (m)
            for (b = 1; b <= 4; b++) line = line (form == "new" ? ",-1.5" : sprintf(",%.9g", -1.5 * pi / 180))
            for (b = 1; b <= 4; b++) line = line ",0.1"                       # pitch (rad)
            line = line sprintf(",%.9g,1,1,1", 100 + 50 * sin(p))               # m_flap
            line = line ",-40,1,1,1,-4.5,1,1,1,7,1,1,1"                          # m_lag, m_tor, f_link
            line = line sprintf(",45,-10,%.9g,%.9g,%.9g,-210", fz, mx, my)
            line = line sprintf(",3001,%.9g,1.8,0.3,0.008", 20000 + 500 * cos(4 * p))
            print line
        }
    }'
}
gen old >"$T/old.csv"
gen new >"$T/new.csv"

# check FILE: the reducer's output for FILE against the closed-form values
check() {
    awk -v spr=60 -f $R "$1" >"$T/out" || fail "reduce.awk refused $1"
    awk -F, -v file="$1" '
        NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
        NR == 2 { for (i = 1; i <= NF; i++) got[h[i]] = $i }
        END {
            w["rev_first_step"] = 120; w["rev_last_step"] = 179
            w["fz_N"] = 3000; w["mx_Nm"] = -5; w["my_Nm"] = 0; w["power_W"] = 20000
            w["fz_4rev_amp_N"] = 150; w["fz_4rev_c_N"] = 150 * cos(0.7); w["fz_4rev_s_N"] = 150 * sin(0.7)
            w["mx_4rev_amp_Nm"] = 80; w["mx_4rev_c_Nm"] = 0; w["mx_4rev_s_Nm"] = 80
            w["my_4rev_amp_Nm"] = sqrt(60 * 60 + 20 * 20); w["my_4rev_c_Nm"] = 60; w["my_4rev_s_Nm"] = 20
            w["fx_4rev_amp_N"] = 0; w["mz_4rev_amp_Nm"] = 0
            w["tip_flap_mean_m"] = 0.010; w["tip_flap_1c_m"] = 0.020; w["tip_flap_1s_m"] = 0.005
            w["tip_lag_mean_m"] = -0.002; w["tip_tor_mean_deg"] = -1.5
            w["m_flap1_mean_Nm"] = 100; w["m_flap1_osc_Nm"] = 50; w["m_lag1_osc_Nm"] = 0
            w["thrust_N"] = 3001; w["v0_m_s"] = 1.8; w["mu_mean"] = 0.3; w["lambda_mean"] = 0.008
            bad = 0
            for (k in w) {
                if (!(k in got)) { printf "FAIL: %s: no column %s\n", file, k; bad = 1; continue }
                d = got[k] - w[k]; if (d < 0) d = -d
                a = w[k] < 0 ? -w[k] : w[k]
                if (d > 1e-6 * (a + 1)) { printf "FAIL: %s: %s = %s, expected %.10g\n", file, k, got[k], w[k]; bad = 1 }
            }
            exit bad
        }' "$T/out" || exit 1
}
check "$T/old.csv"
check "$T/new.csv"
echo "test_reduce: synthetic 4/rev signal, means, multiblade flap: as constructed (both header forms)"

# --- 3: real data against host_sim's own revolution means ----------------
"$B/host_sim" --mu 0.3 --shaft 0 --trim thrust=3652,moments --revs 60 --csv "$T/run.csv" --quiet \
    >"$T/run.log" 2>&1
rc=$?
[ $rc -eq 0 ] || [ $rc -eq 3 ] || fail "host_sim exit status $rc"
awk -v spr=60 -f $R "$T/run.csv" >"$T/run.out" || fail "reduce.awk refused host_sim's CSV"
line=$(grep '^trim: last revolution' "$T/run.log") || fail "no 'trim: last revolution' line from host_sim"
awk -F, -v line="$line" -v csv="$T/run.csv" '
    NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
    NR == 2 { for (i = 1; i <= NF; i++) got[h[i]] = $i }
    END {
        # trim: last revolution (steps A..B): fx X fy X fz X N, mx X my X N m, power X W
        s = line; gsub(/[(),:]/, " ", s); gsub(/\.\./, " ", s); n = split(s, t, " ")
        for (i = 1; i < n; i++) if (t[i] ~ /^(steps|fx|fy|fz|mx|my|power)$/) fw[t[i]] = t[i + 1]
        fw["steps_end"] = t[6]
        if (got["rev_first_step"] != fw["steps"] || got["rev_last_step"] != fw["steps_end"]) {
            printf "FAIL: window %s..%s, host_sim averaged %s..%s\n", got["rev_first_step"],
                   got["rev_last_step"], fw["steps"], fw["steps_end"]
            exit 1
        }
        # max |x| over the window, from the CSV
        FS = ","
        while ((getline l < csv) > 0) {
            m = split(l, f, ",")
            if (f[1] == "step") {  # bare names or name_unit (fx_N, power_W)
                for (i = 1; i <= m; i++) { b = f[i]; sub(/_[A-Za-z_]+$/, "", b); c[b] = i }
                continue
            }
            if (f[1] + 0 < fw["steps"] || f[1] + 0 > fw["steps_end"]) continue
            for (q in fw) if (q in c) { x = f[c[q]]; if (x < 0) x = -x; if (x > mx[q]) mx[q] = x }
        }
        split("fx fy fz mx my power", qn, " ")
        split("fx_N fy_N fz_N mx_Nm my_Nm power_W", col, " ")
        split("0.005 0.005 0.005 0.0005 0.0005 0.05", half, " ")
        bad = 0
        for (i = 1; i <= 6; i++) {
            tol = half[i] + 60 * 2 ^ -24 * mx[qn[i]]
            d = got[col[i]] - fw[qn[i]]; if (d < 0) d = -d
            printf "  %-6s reduce.awk %-12s host_sim %-10s |d| %.2g tol %.2g\n", qn[i], got[col[i]], fw[qn[i]], d, tol
            if (d > tol) bad = 1
        }
        if (bad) print "FAIL: the reducer disagrees with host_sim'\''s revolution means"
        exit bad
    }' "$T/run.out" || exit 1
echo "test_reduce: host_sim's last-revolution means reproduced"

# --- 4: refusals ---------------------------------------------------------
refuse() {  # refuse WHAT FILE SPR PATTERN
    err=$(awk -v spr="$3" -f $R "$2" 2>&1 >/dev/null) && fail "$1: accepted"
    echo "$err" | grep -q "$4" || fail "$1: message '$err' lacks '$4'"
}
sed '1s/,fz,/,fz_kN,/' "$T/old.csv" >"$T/bad1.csv"
refuse "fz in kN" "$T/bad1.csv" 60 "unit 'kN'"
refuse "wrong steps per revolution" "$T/old.csv" 120 "psi does not advance\|no complete revolution"
sed '1s/,power,/,pwr,/' "$T/old.csv" >"$T/bad2.csv"
refuse "no power column" "$T/bad2.csv" 60 "no column power"
sed '130s/,45,-10,/,45,1.2.3,/' "$T/old.csv" >"$T/bad3.csv"
refuse "a non-number in the window" "$T/bad3.csv" 60 "'1.2.3' is not a number"
sed '10s/,45,-10,/,45,x,/' "$T/old.csv" >"$T/bad5.csv"
refuse "a letter before the window" "$T/bad5.csv" 60 "line 10: characters that are in no number"
head -100 "$T/old.csv" >"$T/bad4.csv"
refuse "no complete revolution" "$T/bad4.csv" 60 "no complete revolution"
sed '131s/,45,-10,/,45,nan,/' "$T/old.csv" >"$T/nan.csv"
awk -v spr=60 -f $R "$T/nan.csv" | awk -F, 'NR == 2 && $10 != "nan" { exit 1 }' ||
    fail "a nan in the window did not give nan"
echo "test_reduce: malformed input refused, nan propagated"
echo "test_reduce: ok"
