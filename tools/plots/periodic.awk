# periodic.awk - how periodic a host_sim run is: for selected CSV columns,
# the largest change from one revolution to the next,
#     max over revolution r of |x(step) - x(step - spr)|,
# over the peak-to-peak value of the last revolution, at a few revolutions r.
#   awk -F, -v spr=60 -v name=b -f periodic.awk run.csv
BEGIN {
    ncols = split("tip_flap1_m tip_lag1_m tip_tor1_deg m_flap1_Nm m_lag1_Nm fz_N mx_Nm my_Nm power_W v0_m_s", want, " ")
    nchk = split("10 20 50 100 150 200 300 500 1000", chk, " ")
}
NR == 1 {
    for (i = 1; i <= NF; i++)
        col[$i] = i
    for (j = 1; j <= ncols; j++)
        if (!(want[j] in col)) {
            print "periodic.awk: no column " want[j] > "/dev/stderr"
            exit 1
        }
    next
}
{
    n++
    for (j = 1; j <= ncols; j++)
        x[j, n] = $(col[want[j]])
}
END {
    if (n < 2 * spr)
        exit 0
    nrev = int(n / spr)
    head = sprintf("%-13s %12s", name " (" nrev " rev)", "p-p last rev")
    for (k = 1; k <= nchk; k++)
        if (chk[k] <= nrev)
            head = head sprintf(" %9s", "rev " chk[k])
    print head
    for (j = 1; j <= ncols; j++) {
        lo = hi = x[j, n]
        for (i = n - spr + 1; i <= n; i++) {
            if (x[j, i] < lo) lo = x[j, i]
            if (x[j, i] > hi) hi = x[j, i]
        }
        pp = hi - lo
        line = sprintf("%-13s %12.5g", want[j], pp)
        for (k = 1; k <= nchk; k++) {
            r = chk[k]
            if (r > nrev) continue
            d = 0
            for (i = (r - 1) * spr + 1; i <= r * spr; i++) {
                e = x[j, i] - x[j, i - spr]
                if (i - spr < 1) e = 0
                if (e < 0) e = -e
                if (e > d) d = e
            }
            line = line sprintf(" %9.1e", pp > 0 ? d / pp : 0)
        }
        print line
    }
}
