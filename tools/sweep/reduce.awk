# reduce.awk - one sweep point: host_sim's per-step CSV (--csv) reduced to
# the means, oscillatory loads and N_b/rev (4/rev) hub loads of the last
# complete revolution, as one CSV header line and one value line.
#
#   awk -v spr=60 -f reduce.awk steps.csv      (spr: host_sim's --steps-per-rev)
#   awk -v header_only=1 -f reduce.awk         (the header alone)
#
# The last complete revolution is the last run of spr rows that starts at a
# row with blade-1 azimuth psi = 0 (PITCH forms psi = 2 pi j / N exactly, so
# that row holds 0): the window host_sim's trim averages over and prints as
# "trim: last revolution (steps ...)". Its rows must have consecutive step
# numbers and psi advancing by 2 pi / spr, or the file is refused. Every
# row must have the header's field count, a finite psi and only characters
# of numbers; the window's values are checked one by one.
#
# Columns are found by name, in either form: the bare catalog name (fz,
# m_flap1, psi: host_sim's header today) or the name followed by _unit
# (fz_N, m_flap1_Nm, v0_m_s, psi_deg: the unit-carrying header host_sim is
# being changed to, with psi then in degrees), so this works before and
# after that change. psi and tip_tor may be in rad (bare name or _rad) or
# deg (_deg), told by the name; every other unit suffix must be the SI unit
# the catalog gives (struct/sensors.h), else the file is refused: a column
# in another unit is never read as if it were SI.
#
# Fourier sums over the window (psi_j of the rows, N = spr samples of one
# period: exact but for the aliases of 4/rev, harmonics N - 4, N + 4, ...):
#   x_4c = (2/N) sum x_j cos 4 psi_j,  x_4s = (2/N) sum x_j sin 4 psi_j,
#   amplitude sqrt(x_4c^2 + x_4s^2),   x(psi) ~ x_0 + x_4c cos 4psi + x_4s sin 4psi
# Multiblade tip flap (blade k at psi + (k-1) 90 deg, MODEL.md 3):
#   beta_0 R = mean of w_k, beta_1c R = (1/2) sum_k w_k cos psi_k (1s with sin).
# Oscillatory = half the peak-to-peak over the revolution, blade 1.
# A non-finite value (nan, inf) in any column read, in any row of the
# window, makes every result but the step numbers nan (awks differ in how
# they read "nan": gawk reads 0, so it is not left to arithmetic).
# Exit status 1 with a message on stderr on any malformed input.

function fail(msg) {
    printf "reduce.awk: %s: %s\n", FILENAME, msg > "/dev/stderr"
    failed = 1
    exit 1
}

# A value's text: a decimal number, or nan/inf (host_sim prints those with %g).
function number_ok(s) {
    return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ || s ~ /^[-+]?(nan|inf)$/
}

# mawk compares NaN equal to everything, so test the printed form.
function finite(x) {
    return sprintf("%g", x) !~ /[nN][aA][nN]|[iI][nN][fF]/
}

function is_nonfinite_text(s) {
    return s ~ /^[-+]?(nan|inf)$/
}

function out(x) {
    if (bad || !finite(x))
        return "nan"
    return sprintf("%.8g", x)
}

# Column of catalog name `name` whose unit suffixes may be `units` (a
# space-separated list; "" allows the bare name only). Records the factor
# to SI in scale[name]: 1, or pi/180 for _deg.
function find(name, units, angle,    i, h, suf, n, k, u, hit, ok) {
    hit = 0
    for (i = 1; i <= ncols; i++) {
        h = head[i]
        if (h == name) {
            suf = ""
        } else if (index(h, name "_") == 1) {
            suf = substr(h, length(name) + 2)
        } else {
            continue
        }
        ok = (suf == "")
        n = split(units, u, " ")
        for (k = 1; k <= n; k++)
            if (suf == u[k])
                ok = 1
        if (!ok)
            fail("column '" h "': unit '" suf "' is not " (n ? "one of: " units : "allowed") \
                 " for " name)
        if (hit)
            fail("two columns for " name ": '" head[hit] "' and '" h "'")
        hit = i
        scale[name] = (angle && suf == "deg") ? PI / 180 : 1
    }
    if (!hit)
        fail("no column " name " (or " name "_unit) in the header")
    col[name] = hit
}

function header() {
    h = "rev_first_step,rev_last_step,mu_mean,lambda_mean,v0_m_s,thrust_N,power_W"
    h = h ",fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm"
    h = h ",tip_flap_mean_m,tip_flap_1c_m,tip_flap_1s_m,tip_lag_mean_m,tip_tor_mean_deg"
    h = h ",m_flap1_mean_Nm,m_flap1_osc_Nm,m_lag1_mean_Nm,m_lag1_osc_Nm"
    h = h ",m_tor1_mean_Nm,m_tor1_osc_Nm,f_link1_mean_N,f_link1_osc_N"
    for (q = 1; q <= 6; q++)
        h = h "," HUB[q] "_4rev_amp_" HUBU[q] "," HUB[q] "_4rev_c_" HUBU[q] "," HUB[q] "_4rev_s_" HUBU[q]
    return h
}

BEGIN {
    PI = 3.14159265358979324
    split("fx fy fz mx my mz", HUB, " ")
    split("N N N Nm Nm Nm", HUBU, " ")
    if (header_only) {
        print header()
        exit 0
    }
    if (spr !~ /^[1-9][0-9]*$/) {
        print "reduce.awk: -v spr=N (steps per revolution) is required" > "/dev/stderr"
        failed = 1
        exit 1
    }
    spr += 0
    FS = ","
    start = prev = 0
    split("mu lambda v0 thrust power m_flap1 m_lag1 m_tor1 f_link1", names, " ")
}

NR == 1 {
    ncols = split($0, head, ",")
    find("step", "")
    find("psi", "rad deg", 1)
    for (b = 1; b <= 4; b++) {
        find("tip_flap" b, "m")
        find("tip_lag" b, "m")
        find("tip_tor" b, "rad deg", 1)
    }
    find("m_flap1", "Nm N_m")
    find("m_lag1", "Nm N_m")
    find("m_tor1", "Nm N_m")
    find("f_link1", "N")
    for (q = 1; q <= 6; q++)
        find(HUB[q], HUBU[q] (HUBU[q] == "Nm" ? " N_m" : ""))
    find("thrust", "N")
    find("power", "W")
    find("v0", "m_s")
    find("mu", "1")
    find("lambda", "1")
    nneed = 0
    for (name in col)
        need[++nneed] = name
    next
}

# Every row: its field count, its characters, psi; the line is kept (split
# only for the window, in END: most rows are never needed).
{
    if (NF != ncols)
        fail("line " NR ": " NF " fields, the header has " ncols)
    if ($0 !~ /^[-+.0-9eEnaif,]*$/)
        fail("line " NR ": characters that are in no number")
    s = $(col["psi"])
    if (!number_ok(s) || is_nonfinite_text(s))
        fail("line " NR ", column " head[col["psi"]] ": '" s "' is not a finite number")
    line[NR] = $0
    last = NR
    if (s + 0 == 0) {
        # a revolution starts here; rows before the previous start are not needed
        for (r = prev; r > 0 && r < start; r++)
            delete line[r]
        prev = start
        start = NR
    }
}

# row r's values of the columns read into v[r, name], checked, in SI
function load(r,    f, j, name, t) {
    split(line[r], f, ",")
    for (j = 1; j <= nneed; j++) {
        name = need[j]
        t = f[col[name]]
        if (!number_ok(t))
            fail("line " r ", column " head[col[name]] ": '" t "' is not a number")
        if (is_nonfinite_text(t)) {
            bad = 1
            t = 1  # a placeholder: the results are reported as nan
        }
        v[r, name] = (t + 0) * scale[name]
    }
}

END {
    if (failed || header_only)
        exit failed
    if (last == 0)
        fail("no data rows")
    first = start
    if (first == 0 || first + spr - 1 > last)
        first = prev
    if (first == 0 || first + spr - 1 > last)
        fail("no complete revolution starting at psi = 0 (" spr " steps per revolution; run more revolutions)")
    n = spr
    dpsi = 2 * PI / n
    for (r = first; r < first + n; r++)
        load(r)
    for (r = first; r < first + n; r++) {
        if (r > first) {
            if (v[r, "step"] != v[r - 1, "step"] + 1)
                fail("line " r ": step " v[r, "step"] " does not follow " v[r - 1, "step"])
            d = v[r, "psi"] - v[r - 1, "psi"] - dpsi
            if (d > 1e-5 || d < -1e-5)
                fail("line " r ": psi does not advance by 2 pi / " n " (steps per revolution wrong?)")
        }
        p = v[r, "psi"]
        c4 = cos(4 * p)
        s4 = sin(4 * p)
        for (q = 1; q <= 6; q++) {
            x = v[r, HUB[q]]
            m[HUB[q]] += x
            hc[q] += x * c4
            hs[q] += x * s4
        }
        for (k = 1; k <= 9; k++)
            m[names[k]] += v[r, names[k]]
        for (b = 1; b <= 4; b++) {
            pk = p + (b - 1) * PI / 2
            w = v[r, "tip_flap" b]
            flap0 += w / 4
            flap1c += w * cos(pk) / 2
            flap1s += w * sin(pk) / 2
            lag0 += v[r, "tip_lag" b] / 4
            tor0 += v[r, "tip_tor" b] / 4
        }
        for (k = 6; k <= 9; k++) {
            x = v[r, names[k]]
            if (r == first || x > hi[names[k]])
                hi[names[k]] = x
            if (r == first || x < lo[names[k]])
                lo[names[k]] = x
        }
    }
    o = sprintf("%d,%d", v[first, "step"], v[first + n - 1, "step"])
    o = o "," out(m["mu"] / n) "," out(m["lambda"] / n) "," out(m["v0"] / n)
    o = o "," out(m["thrust"] / n) "," out(m["power"] / n)
    for (q = 1; q <= 6; q++)
        o = o "," out(m[HUB[q]] / n)
    o = o "," out(flap0 / n) "," out(flap1c / n) "," out(flap1s / n)
    o = o "," out(lag0 / n) "," out(tor0 / n * 180 / PI)
    for (k = 6; k <= 9; k++)
        o = o "," out(m[names[k]] / n) "," out((hi[names[k]] - lo[names[k]]) / 2)
    for (q = 1; q <= 6; q++) {
        c = 2 * hc[q] / n
        s = 2 * hs[q] / n
        o = o "," out(sqrt(c * c + s * s)) "," out(c) "," out(s)
    }
    print header()
    print o
}
