# outcome.awk - one sweep point: what host_sim said about its run (its
# stdout and stderr together) as one CSV header line and one value line,
# and the trim's message as a third line ("message: ...").
#
#   awk -v trimmed=1|0 -f outcome.awk host_sim.log
#   awk -v header_only=1 -f outcome.awk
#
# Read from host_sim/main.c's fixed lines:
#   host_sim: operator inputs V 65.974 m/s (mu 0.3000), shaft 0.000 deg,
#             collective 8.000 deg, cyclic 1c 1.500 1s -4.000 deg   (stderr)
#   trim: converged (moments trim): converged: 4 iterations, ...   (stdout)
#   trim: iterations 4, Jacobians 1, averages 9, revolutions 46
#   trim: controls theta_0 4.8594 deg, theta_1c 0.4457 deg, theta_1s -2.1498 deg, alpha_s 0.0000 deg
# The operator inputs are where the run started (the IC): the given ones or
# the scenario's. Untrimmed, they are the controls; trimmed, the controls
# are the trim's final commanded ones. Fields that do not apply are empty.
# Exit status 1 if a line it needs is missing.

function fail(msg) {
    printf "outcome.awk: %s\n", msg > "/dev/stderr"
    failed = 1
    exit 1
}

function header() {
    return "trim_state,trim_iterations,trim_jacobians,trim_revs,v_tunnel_m_s,shaft_deg," \
           "collective_start_deg,cyclic_c_start_deg,cyclic_s_start_deg," \
           "theta_0_deg,theta_1c_deg,theta_1s_deg,alpha_s_deg"
}

# the word after `key` in the current line
function after(key,    i) {
    for (i = 1; i < NF; i++)
        if ($i == key)
            return $(i + 1)
    fail("no '" key "' in: " $0)
}

BEGIN {
    if (header_only) {
        print header()
        exit 0
    }
}

/^host_sim: operator inputs V / {
    gsub(/,/, " ")
    v = after("V")
    shaft = after("shaft")
    coll = after("collective")
    c1c = after("1c")
    c1s = after("1s")
    have_op = 1
}

/^trim: (off|running|converged|failed) \(/ {
    state = $2
    msg = $0
    sub(/^trim: [a-z]+ \([a-z]+ trim\): /, "", msg)
}

/^trim: iterations / {
    gsub(/,/, " ")
    it = after("iterations")
    jac = after("Jacobians")
    revs = after("revolutions")
}

/^trim: controls / {
    gsub(/,/, " ")
    t0 = after("theta_0")
    t1c = after("theta_1c")
    t1s = after("theta_1s")
    as = after("alpha_s")
    have_ctl = 1
}

END {
    if (failed || header_only)
        exit failed
    if (!have_op)
        fail("host_sim printed no operator inputs line")
    if (trimmed && (state == "" || revs == "" || !have_ctl))
        fail("host_sim printed no trim status")
    print header()
    if (trimmed)
        printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", state, it, jac, revs, v, shaft,
               coll, c1c, c1s, t0, t1c, t1s, as
    else
        printf "none,,,,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", v, shaft, coll, c1c, c1s, coll, c1c, c1s,
               shaft
    print "message: " msg
}
