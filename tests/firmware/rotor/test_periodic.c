/* test_periodic.c - forward flight at mu = 0.3 (scenario b: V = 66 m/s,
 * shaft 4 deg forward, theta_0 8 deg, theta_1c 1.5 deg, theta_1s -4 deg)
 * reaches a periodic state, and with four identical blades the
 * fixed-frame hub loads then contain only the mean and multiples of 4/rev.
 *
 * Run length: the IC is a static equilibrium at the starting azimuths, not
 * the periodic solution, so the start-up transient has to decay. The
 * slowest part is the soft-in-plane lag mode (0.78/rev; 0.5 % structural
 * damping alone would take 1/(zeta nu) = 2.3 s = 41 revolutions per
 * factor e; the measured rev-to-rev change falls by e about every 16
 * revolutions here - aerodynamic lag damping from the drag rise adds to
 * it). We run 400 revolutions (24000 steps, about 0.5 s on the host with
 * the sanitizers) and measure revolutions 401 and 402; the transient is
 * then ~1e-11 (reference build), far below the float rounding floor,
 * which it reaches at about 200 revolutions.
 *
 * Checks and tolerances (numbers in docs/VALIDATION.md):
 *  1. periodic: for every sensor channel, max over the revolution of
 *     |x(rev 302) - x(rev 301)| <= tol times max |x| over the revolution.
 *     Float: 3e-4 (the floor is rounding, 4e-5..9e-5 on Fx, the channel
 *     with the most cancellation: an in-plane hub force of ~100 N summed
 *     from blade shears of ~2000 N); reference: 1e-9 (what is left of the
 *     transient, 2.6e-8 at 300 revolutions, falls by e every 15). After
 *     100 revolutions the change is still 1.3e-2: the check can tell.
 *  2. identical blades: blade k's channels equal blade 1's a quarter
 *     revolution later, x_k(j) = x_1(j + (k-1) N/4), to the same tolerance.
 *  3. hub-load harmonics from THRUST's running analysis (orders 0, 1, 2, 4,
 *     8 of Fx, Fy, Fz, Mx, My, Mz): the 1/rev and 2/rev amplitudes
 *     <= tol_h max(|mean|, |4/rev|) per signal. Float: 2e-5 (rounding:
 *     the sum of four blade loads cancels the 1, 2, 3/rev content of each,
 *     ~1e3 N, to 1e-7 relative; measured 3e-6 to 1e-5); reference 1e-9.
 *     Before the transient decays (rev 25) they are 0.8: the check can
 *     tell.
 *  4. the running analysis equals a direct DFT of the recorded Fz over the
 *     last revolution (1e-5 of the largest coefficient, float).
 * Also built as test_periodic_ref.c (double reference build). */
#include "rotor_harness.h"
#include "struct/sensors.h"

#define N_SETTLE 400
#define NS ROTOR_SENSOR_COUNT
#define CH_FIRST 2 /* skip step and psi */
#define CH_FX 34   /* fx fy fz mx my mz follow */

#ifdef RTROTOR_REFERENCE
#define TOL_PERIODIC 1e-9
#define TOL_HARM 1e-9
#define TOL_DFT 1e-12
#else
#define TOL_PERIODIC 3e-4
#define TOL_HARM 2e-5
#define TOL_DFT 1e-5
#endif

static double g_rec[2][240][NS];

static void record_rev(int slot, unsigned n)
{
    for (unsigned j = 0; j < n; j++) {
        harness_step();
        real_t v[NS];
        rotor_sensors_to_array(rotor_sensors(), v);
        for (int c = 0; c < NS; c++)
            g_rec[slot][j][c] = D(v[c]);
    }
}

/* largest per-channel rev-to-rev change relative to the channel's range */
static double rev_change(unsigned n, int *worst)
{
    double w = 0.0;
    for (int c = CH_FIRST; c < NS; c++) {
        double d = 0.0, m = 0.0;
        for (unsigned j = 0; j < n; j++) {
            d = fmax(d, fabs(g_rec[1][j][c] - g_rec[0][j][c]));
            m = fmax(m, fabs(g_rec[1][j][c]));
        }
        if (m > 0.0 && d / m > w) {
            w = d / m;
            *worst = c;
        }
    }
    return w;
}

static double harm_ratio(int *worst_sig)
{
    const thrust_out_t *to = rotor_thrust_out();
    assert_true(to->harm_ready);
    double w = 0.0;
    for (int s = 0; s < THRUST_N_HARM_SIGNALS; s++) {
        double c[THRUST_N_HARM_ORDERS];
        for (int o = 0; o < THRUST_N_HARM_ORDERS; o++)
            c[o] = hypot(D(to->harm_a[s][o]), D(to->harm_b[s][o]));
        const double scale = fmax(c[0], c[3]); /* orders {0, 1, 2, 4, 8} */
        const double r = fmax(c[1], c[2]) / scale;
        if (r > w) {
            w = r;
            *worst_sig = s;
        }
    }
    return w;
}

static void test_periodic_mu03(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    assert_int_equal(rotor_ic_scenario(&cfg, scenario_find("b")), 0);
    const unsigned n = cfg.steps_per_rev;
    int worst = 0, ws = 0;
    print_message("periodic state, %s build, scenario b\n", BUILD_NAME);
    double early_harm = 0.0, at100 = 0.0;
    for (int rev = 1; rev <= N_SETTLE; rev++) {
        record_rev(rev & 1, n);
        if (rev == 25)
            early_harm = harm_ratio(&ws);
        if (rev % 50 == 0 || rev == 25) {
            const double ch = rev_change(n, &worst), hr = harm_ratio(&ws);
            if (rev == 100)
                at100 = ch;
            print_message("  rev %3d: rev-to-rev change %.2e (%s), 1-2/rev hub harmonics %.2e of "
                          "mean/4-rev (signal %d)\n",
                          rev, ch, rotor_sensor_info[worst].name, hr, ws);
        }
    }
    record_rev(0, n);
    record_rev(1, n);
    const double ch = rev_change(n, &worst);
    const double hr = harm_ratio(&ws);
    print_message("  revs %d-%d: rev-to-rev change %.2e (%s; tol %.0e), 1-2/rev harmonics %.2e "
                  "(signal %d; tol %.0e)\n",
                  N_SETTLE + 1, N_SETTLE + 2, ch, rotor_sensor_info[worst].name, TOL_PERIODIC, hr,
                  ws, TOL_HARM);
    assert_true(ch <= TOL_PERIODIC);
    assert_true(hr <= TOL_HARM);
    assert_true(at100 > 10.0 * TOL_PERIODIC); /* the run length matters */
    assert_true(early_harm > 10.0 * TOL_HARM);

    /* 2: blade k = blade 1 a quarter revolution later */
    double wsym = 0.0;
    int csym = 0;
    for (int c = CH_FIRST; c + 3 < CH_FX; c += 4) { /* the per-blade channels, 4 each */
        double m = 0.0;
        for (unsigned j = 0; j < n; j++)
            m = fmax(m, fabs(g_rec[1][j][c]));
        for (int k = 1; k < ROTOR_N_BLADES; k++)
            for (unsigned j = 0; j < n; j++) {
                const double d = fabs(g_rec[1][j][c + k] -
                                      g_rec[1][(j + (unsigned)k * n / 4) % n][c]);
                if (m > 0.0 && d / m > wsym) {
                    wsym = d / m;
                    csym = c + k;
                }
            }
    }
    print_message("  blade symmetry x_k(j) = x_1(j + (k-1) N/4): worst %.2e (%s)\n", wsym,
                  rotor_sensor_info[csym].name);
    assert_true(wsym <= TOL_PERIODIC);

    /* 4: the running analysis against a direct DFT of the last revolution */
    const thrust_out_t *to = rotor_thrust_out();
    double big = 0.0, err = 0.0;
    for (int s = 0; s < THRUST_N_HARM_SIGNALS; s++)
        for (int o = 0; o < THRUST_N_HARM_ORDERS; o++) {
            const double ord = (double)thrust_harm_orders[o];
            double a = 0.0, b = 0.0;
            for (unsigned j = 0; j < n; j++) {
                const double x = g_rec[1][j][CH_FX + s], psi = g_rec[1][j][1] * DEG_D; /* deg */
                a += x * cos(ord * psi);
                b += x * sin(ord * psi);
            }
            const double f = (o == 0 ? 1.0 : 2.0) / n;
            a *= f;
            b *= f;
            err = fmax(err, fmax(fabs(a - D(to->harm_a[s][o])), fabs(b - D(to->harm_b[s][o]))));
            big = fmax(big, fmax(fabs(a), fabs(b)));
        }
    print_message("  running harmonic analysis vs direct DFT: %.2e of the largest coefficient\n",
                  err / big);
    assert_true(err <= TOL_DFT * big);
    print_message(
        "  mu %.4f; Fz: mean %.2f N, 4/rev %.3f N, 8/rev %.3f N, 1/rev %.2e N, 2/rev %.2e N\n",
        D(rotor_sensors()->mu), D(to->harm_a[2][0]),
        hypot(D(to->harm_a[2][3]), D(to->harm_b[2][3])),
        hypot(D(to->harm_a[2][4]), D(to->harm_b[2][4])),
        hypot(D(to->harm_a[2][1]), D(to->harm_b[2][1])),
        hypot(D(to->harm_a[2][2]), D(to->harm_b[2][2])));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_periodic_mu03),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
