# plotdata.awk - the data of the sweep's plots from its table (sweep.csv):
# one block per series (the points sharing the values of the columns in
# `keys`), two blank lines between blocks, rows in table order (mu rising
# within a series, as the sweep writes them); the series titles, one per
# line, on stdout. Points whose trim did not converge are left out.
#
#   awk -F, -v keys="thrust_target_N shaft_deg" -v out=plot.dat -f plotdata.awk sweep.csv
#
# Columns of `out`, as in the table (text copied, so nan stays nan): mu,
# power (W), theta_0, theta_1c, theta_1s, alpha_s
# (deg), 4/rev amplitudes of Fz (N), Mx, My (N m).

function label(k, v) {
    if (k == "thrust_target_N") return "T " v " N"
    if (k == "shaft_deg") return "shaft " v "°"
    if (k == "collective_start_deg") return "θ_0 " v "°"
    if (k == "cyclic_c_start_deg") return "θ_{1c} " v "°"
    if (k == "cyclic_s_start_deg") return "θ_{1s} " v "°"
    return k " " v
}

NR == 1 {
    for (i = 1; i <= NF; i++)
        c[$i] = i
    nk = split(keys, key, " ")
    split("mu power_W theta_0_deg theta_1c_deg theta_1s_deg alpha_s_deg fz_4rev_amp_N " \
          "mx_4rev_amp_Nm my_4rev_amp_Nm trim_state", need, " ")
    for (i in need)
        if (!(need[i] in c)) {
            printf "plotdata.awk: no column %s in %s\n", need[i], FILENAME > "/dev/stderr"
            exit 1
        }
    for (i = 1; i <= nk; i++)
        if (!(key[i] in c)) {
            printf "plotdata.awk: no column %s in %s\n", key[i], FILENAME > "/dev/stderr"
            exit 1
        }
    next
}

{
    st = $(c["trim_state"])
    if (st != "converged" && st != "none")
        next
    t = ""
    for (i = 1; i <= nk; i++)
        t = t (i > 1 ? ", " : "") label(key[i], $(c[key[i]]))
    if (t == "")
        t = "all points"
    if (!(t in sid)) {
        sid[t] = ++ns
        title[ns] = t
    }
    s = sid[t]
    rows[s] = rows[s] sprintf("%s %s %s %s %s %s %s %s %s\n", $(c["mu"]), $(c["power_W"]),
                              $(c["theta_0_deg"]), $(c["theta_1c_deg"]), $(c["theta_1s_deg"]),
                              $(c["alpha_s_deg"]), $(c["fz_4rev_amp_N"]), $(c["mx_4rev_amp_Nm"]),
                              $(c["my_4rev_amp_Nm"]))
}

END {
    printf "" > out
    for (s = 1; s <= ns; s++) {
        printf "# %s\n%s", title[s], rows[s] > out
        if (s < ns)
            printf "\n\n" > out
        print title[s]
    }
}
