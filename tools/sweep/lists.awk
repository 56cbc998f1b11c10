# lists.awk - one grid axis of tools/sweep/sweep: the text of a list checked
# and written out, one normalised value per line, sorted, or a reason on
# stderr and exit status 1.
#
#   awk -v name=--mu -v lo=0 -v hi=0.45 -v spec='0, 0.1, 0.2:0.05:0.35' -f lists.awk
#
# A list is items separated by commas (blanks around them allowed); an item
# is a decimal number (1, -0.5, .25, 3e3) or a range START:STEP:STOP with
# STEP > 0 and STOP = START + k STEP (to 1e-9 of STEP). Every value must be
# in lo..hi; a value given twice is refused; at most 10000 values.
# Values are printed with %.10g (so 0.10 and 0.1 are the same point).

function fail(msg) {
    printf "sweep: %s: %s\n", name, msg > "/dev/stderr"
    failed = 1
    exit 1
}

function num(s, what) {
    if (s !~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/)
        fail("'" s "' is not a number" what)
    return s + 0
}

function add(x,    t) {
    if (x < lo - 0 || x > hi - 0)
        fail(sprintf("%.10g is outside %g..%g", x, lo, hi))
    x = x + 0  # -0 -> 0
    t = sprintf("%.10g", x)
    if (t in seen)
        fail(t " is given twice")
    seen[t] = 1
    if (++n > 10000)
        fail("more than 10000 values")
    val[n] = x
    txt[n] = t
}

BEGIN {
    s = spec
    gsub(/[ \t]+/, "", s)
    if (s == "")
        fail("an empty list")
    m = split(s, item, ",")
    for (i = 1; i <= m; i++) {
        if (item[i] == "")
            fail("an empty item in '" spec "'")
        k = split(item[i], r, ":")
        if (k == 1) {
            add(num(item[i], ""))
        } else if (k == 3) {
            a = num(r[1], " (range start)")
            d = num(r[2], " (range step)")
            b = num(r[3], " (range stop)")
            if (d <= 0)
                fail("range '" item[i] "': the step must be > 0")
            if (b < a)
                fail("range '" item[i] "': the stop is below the start")
            c = (b - a) / d
            kk = int(c + 0.5)
            if (c - kk > 1e-9 || kk - c > 1e-9)
                fail("range '" item[i] "': the stop is not the start plus a whole number of steps")
            if (kk >= 10000)
                fail("range '" item[i] "': more than 10000 values")
            for (j = 0; j <= kk; j++)
                add(j == kk ? b : a + j * d)
        } else {
            fail("'" item[i] "' is neither a number nor START:STEP:STOP")
        }
    }
    # insertion sort (lists are short)
    for (i = 2; i <= n; i++)
        for (j = i; j > 1 && val[j - 1] > val[j]; j--) {
            tv = val[j]; val[j] = val[j - 1]; val[j - 1] = tv
            tt = txt[j]; txt[j] = txt[j - 1]; txt[j - 1] = tt
        }
    for (i = 1; i <= n; i++)
        print txt[i]
    exit 0
}
