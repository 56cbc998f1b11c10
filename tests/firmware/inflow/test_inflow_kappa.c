/* test_inflow_kappa.c - the rotor model's induced power and the disc mean of
 * its induced velocity in forward flight through the blend region.
 *
 * Induced-power factor kappa = P_i / (T v_ideal) (MODEL.md 6, 10):
 *   P_i = sum over blades and elements of f_z v_i dr (revolution mean),
 *   T the blade-element thrust (revolution mean), v_ideal from momentum,
 *   v V'(v) = T / (2 rho A), V' = sqrt(V_x^2 + (v - V_z)^2) (bisection).
 * Momentum theory's minimum is kappa = 1 (uniform loading). Operating
 * points: theta_0 = 8 deg, mu = 0.05, 0.1, 0.2, 0.3 with the shaft tilted
 * forward by 1, 2, 4, 6 deg, cyclic trimmed in the test to zero mean hub
 * moments Mx, My (Newton with a finite-difference Jacobian, |M| < 10 N m;
 * a wind-tunnel moment trim), 40 revolutions settled before the measured
 * one (the lag transient left is well below the 1 % that kappa's checks
 * could feel).
 * The split: v_i at each element = its revolution mean (the axisymmetric
 * part: the low-speed shape blended with Mangler-Squire's a_0) plus the
 * harmonics n >= 1 (Mangler-Squire's, X^n cos n psi). Checked: the
 * axisymmetric part alone gives kappa_0 >= 1 (its induced power is at
 * least the momentum minimum). Printed, not checked: the full kappa, which
 * is 0.79 .. 0.92 at these points - below 1 - because the Mangler-Squire
 * harmonics are the induced field of the prescribed Type III (axisymmetric)
 * loading, not of the rotor's actual fore-and-aft loading, and they
 * correlate negatively with it (docs/AERO.md, inflow; docs/VALIDATION.md:
 * an open deviation of the forward-flight model, not of the low-speed
 * shape).
 *
 * Disc mean (the defining property of the low-speed shape, MODEL.md 6),
 * area-weighted over the annuli, (1/A) sum dA_e ...: in hover, of the
 * revolution mean of v_i / v0 at each element as the AERO process used it
 * (v0 after the previous THRUST): exactly 1; at mu = 0.1, of one step's
 * distribution over the whole disc (the rotor's inflow state after 10
 * revolutions, evaluated at 60 azimuths by the AERO's inflow_rotor4; blend
 * weight b from the documented law, 0.5 here) b + (1 - b) m_MS, with m_MS
 * the Type III a_0 = (15/4) nu r^2 sampled at the control points (closed
 * form written here; Mangler-Squire's own mean over the whole disc is 1).
 * Float: 2e-5 (the ROM factors' rounding, 5e-6, and the sums).
 * Also built as test_inflow_kappa_ref.c. */
#include "../rotor/rotor_harness.h"

#ifdef RTROTOR_REFERENCE
#define TOL_MEAN 1e-10
#else
#define TOL_MEAN 2e-5
#endif

#define KAPPA_NH 4 /* harmonics whose induced power is printed */

typedef struct {
    double t, pi, pi0, mx, my, mu, kappa, kappa0;
    double p_n[KAPPA_NH]; /* induced power of the n/rev parts, W */
} ff_t;

static double g_da[ROTOR_N_ELEM], g_area;

static void layout(const rotor_config_t *c)
{
    const double R = D(c->blade->R), r0 = D(c->blade->r_0);
    double rk[ROTOR_N_ELEM + 1];
    for (int k = 0; k <= ROTOR_N_ELEM; k++)
        rk[k] = sqrt(r0 * r0 + (double)k / ROTOR_N_ELEM * (R * R - r0 * r0));
    for (int e = 0; e < ROTOR_N_ELEM; e++)
        g_da[e] = PI_D * (rk[e + 1] * rk[e + 1] - rk[e] * rk[e]);
    g_area = PI_D * R * R;
}

/* n_rev revolutions from the IC, then one measured revolution */
static ff_t run_point(const rotor_config_t *cfg, double v, double alpha_deg, double t1c, double t1s,
                      unsigned n_rev)
{
    const pitch_in_t in = harness_inputs(v, alpha_deg, 8.0, t1c, t1s);
    assert_int_equal(rotor_ic(cfg, &in), 0);
    const unsigned n = cfg->steps_per_rev;
    harness_run(n_rev * n);
    static double fz[240][ROTOR_N_BLADES][ROTOR_N_ELEM], vi[240][ROTOR_N_BLADES][ROTOR_N_ELEM];
    double vbar[ROTOR_N_ELEM] = { 0 };
    ff_t o;
    memset(&o, 0, sizeof o);
    for (unsigned j = 0; j < n; j++) {
        harness_step();
        const aero_out_t *ao = rotor_aero_out();
        const rotor_sensors_t *s = rotor_sensors();
        for (int b = 0; b < ROTOR_N_BLADES; b++)
            for (int e = 0; e < ROTOR_N_ELEM; e++) {
                fz[j][b][e] = D(ao->f_z[b][e]);
                vi[j][b][e] = D(ao->v_i[b][e]);
                vbar[e] += vi[j][b][e] / (ROTOR_N_BLADES * n);
            }
        o.t += D(s->thrust) / n;
        o.mx += D(s->mx) / n;
        o.my += D(s->my) / n;
        o.mu = D(s->mu);
    }
    for (unsigned j = 0; j < n; j++)
        for (int b = 0; b < ROTOR_N_BLADES; b++)
            for (int e = 0; e < ROTOR_N_ELEM; e++) {
                const double dr = D(cfg->blade->dr_e[e]);
                o.pi += fz[j][b][e] * vi[j][b][e] * dr / n;
                o.pi0 += fz[j][b][e] * vbar[e] * dr / n;
            }
    /* Where the harmonics' (negative) induced power comes from: per blade
     * and element, the mean of f_z v_i over the revolution split by the
     * blade's own harmonics n of azimuth, a_0 a_0 + sum_n (a_n a_n + b_n
     * b_n) / 2 (Parseval; independent of where azimuth zero is). */
    for (int b = 0; b < ROTOR_N_BLADES; b++)
        for (int e = 0; e < ROTOR_N_ELEM; e++) {
            const double dr = D(cfg->blade->dr_e[e]);
            for (int h = 1; h <= KAPPA_NH; h++) {
                double af = 0, bf = 0, av = 0, bv = 0;
                for (unsigned j = 0; j < n; j++) {
                    const double ps = 2.0 * PI_D * j / n;
                    af += fz[j][b][e] * cos(h * ps) / n;
                    bf += fz[j][b][e] * sin(h * ps) / n;
                    av += vi[j][b][e] * cos(h * ps) / n;
                    bv += vi[j][b][e] * sin(h * ps) / n;
                }
                o.p_n[h - 1] += 2.0 * (af * av + bf * bv) * dr;
            }
        }
    const double a = alpha_deg * DEG_D, vx = v * cos(a), vz = v * sin(a);
    const double target = o.t / (2.0 * D(cfg->rho) * g_area);
    double lo = -50.0, hi = 50.0;
    for (int i = 0; i < 200; i++) {
        const double m = 0.5 * (lo + hi);
        if (m * sqrt(vx * vx + (m - vz) * (m - vz)) > target)
            hi = m;
        else
            lo = m;
    }
    o.kappa = o.pi / (o.t * lo);
    o.kappa0 = o.pi0 / (o.t * lo);
    return o;
}

static void test_kappa_forward_flight(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    layout(&cfg);
    const double vt = D(cfg.omega) * D(cfg.blade->R);
    static const double mus[] = { 0.05, 0.1, 0.2, 0.3 }, tilt[] = { -1.0, -2.0, -4.0, -6.0 };
    for (size_t k = 0; k < sizeof mus / sizeof mus[0]; k++) {
        const double v = mus[k] * vt / cos(tilt[k] * DEG_D), d = 0.2;
        double c = 0.0, s = 0.0;
        ff_t o = run_point(&cfg, v, tilt[k], c, s, 15);
        for (int it = 0; it < 8 && !(fabs(o.mx) < 10.0 && fabs(o.my) < 10.0); it++) {
            const ff_t oc = run_point(&cfg, v, tilt[k], c + d, s, 15);
            const ff_t os = run_point(&cfg, v, tilt[k], c, s + d, 15);
            const double j11 = (oc.mx - o.mx) / d, j12 = (os.mx - o.mx) / d;
            const double j21 = (oc.my - o.my) / d, j22 = (os.my - o.my) / d;
            const double det = j11 * j22 - j12 * j21;
            c -= (j22 * o.mx - j12 * o.my) / det;
            s -= (-j21 * o.mx + j11 * o.my) / det;
            o = run_point(&cfg, v, tilt[k], c, s, 15);
        }
        o = run_point(&cfg, v, tilt[k], c, s, 40);
        print_message("kappa, %s build, mu %.3f shaft %+.0f deg, theta_1c %+.3f theta_1s %+.3f "
                      "deg: Mx %+.1f My %+.1f N m, T %.1f N, P_i %.1f W (axisymmetric part %.1f "
                      "W): kappa %.4f, kappa_0 %.4f\n",
                      BUILD_NAME, o.mu, tilt[k], c, s, o.mx, o.my, o.t, o.pi, o.pi0, o.kappa,
                      o.kappa0);
        print_message("  induced power of the n/rev parts of f_z v_i, n = 1..4: %.0f %.0f %.0f "
                      "%.0f W\n",
                      o.p_n[0], o.p_n[1], o.p_n[2], o.p_n[3]);
        assert_true(fabs(o.mx) < 20.0 && fabs(o.my) < 20.0);
        assert_true(o.kappa0 >= 1.0);
    }
}

static void test_disc_mean_rotor(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    layout(&cfg);
    const modal_blade_t *bl = cfg.blade;
    const double vt = D(cfg.omega) * D(bl->R);
    double a0[ROTOR_N_ELEM], m_ms = 0.0;
    for (int e = 0; e < ROTOR_N_ELEM; e++) {
        const double r = D(bl->r_e[e]) / D(bl->R), nu = sqrt(1.0 - r * r);
        a0[e] = 3.75 * nu * r * r;
        m_ms += g_da[e] * a0[e] / g_area;
    }
    static const double mus[] = { 0.0, 0.1 };
    for (size_t k = 0; k < sizeof mus / sizeof mus[0]; k++) {
        const pitch_in_t in = harness_inputs(mus[k] * vt, 0.0, 8.0, 0.0, 0.0);
        assert_int_equal(rotor_ic(&cfg, &in), 0);
        harness_run(10 * cfg.steps_per_rev);
        double acc[ROTOR_N_ELEM] = { 0 };
        const unsigned n = cfg.steps_per_rev;
        double mu = 0.0;
        if (mus[k] == 0.0) {
            /* hover: what the AERO process used, over a revolution */
            for (unsigned j = 0; j < n; j++) {
                const double v0 = D(rotor_thrust_out()->inflow.v0); /* this step's AERO's */
                harness_step();
                mu = D(rotor_sensors()->mu);
                for (int b = 0; b < ROTOR_N_BLADES; b++)
                    for (int e = 0; e < ROTOR_N_ELEM; e++)
                        acc[e] += D(rotor_aero_out()->v_i[b][e]) / (v0 * ROTOR_N_BLADES * n);
            }
        } else {
            /* forward flight: the distribution of one step over the whole
             * disc (60 azimuths of the four blades; a time average over the
             * revolution would also average the 4/rev ripple of v0 X^n with
             * cos 4 psi, cos 8 psi, which is not the disc mean) */
            harness_step();
            mu = D(rotor_sensors()->mu);
            const inflow_t *inf = &rotor_thrust_out()->inflow;
            for (unsigned j = 0; j < n; j++) {
                const double psi = 2.0 * PI_D * j / n;
                real_t v[ROTOR_N_BLADES][ROTOR_N_ELEM];
                inflow_rotor4(inf, (real_t)cos(psi), (real_t)sin(psi), v);
                for (int b = 0; b < ROTOR_N_BLADES; b++)
                    for (int e = 0; e < ROTOR_N_ELEM; e++)
                        acc[e] += D(v[b][e]) / (D(inf->v0) * ROTOR_N_BLADES * n);
            }
        }
        double mean = 0.0;
        for (int e = 0; e < ROTOR_N_ELEM; e++)
            mean += g_da[e] * acc[e] / g_area;
        double t = (D(cfg.inflow_mu_hi) - mu) / (D(cfg.inflow_mu_hi) - D(cfg.inflow_mu_lo));
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double b = t * t * (3.0 - 2.0 * t), expect = b + (1.0 - b) * m_ms;
        print_message("disc mean of v_i / v0 in the rotor, %s build, mu %.4f (b %.4f): %.8f, "
                      "closed form %.8f\n",
                      BUILD_NAME, mu, b, mean, expect);
        assert_true(fabs(mean - expect) <= TOL_MEAN);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_disc_mean_rotor),
        cmocka_unit_test(test_kappa_forward_flight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
