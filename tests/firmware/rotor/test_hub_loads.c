/* test_hub_loads.c - the hub loads against the momentum theorem and the
 * energy balance of the rotor (MODEL.md 10), at scenario b (mu 0.3, shaft
 * 4 deg forward), scenario c (mu 0.15, shaft 5.3 deg aft) and mu = 0.3 at
 * zero shaft tilt trimmed in this test to Fz = 3652 N (the scenario-b
 * thrust), Mx = My = 0.
 *
 * What is independent of the code under test. The test takes from the model
 * its balance (Fx, Fy, Fz, power: THRUST's sums of ROOT's root loads), the
 * per-element section loads and Mach numbers of AERO (aero_out_t), the
 * modal state of the evaluation and the modal ROM table; it forms everything
 * else itself, in double, from the blade kinematics of MODEL.md 3-5:
 *   - the aerodynamic in-plane hub force: the section force f_z n + f_y e_psi
 *     with the blade normal n = e_z - (beta_p + w') e_r (w' from the flap
 *     coordinates and the mode slopes), summed over elements and blades;
 *   - the blades' in-plane linear momentum in the fixed frame, with a mass
 *     element at r e_r + v e_psi moving at (Omega r + v') e_psi - Omega v e_r:
 *     P = sum_k [(Omega int m r + sum_lag q'_i int m phi_i) e_psi
 *                - Omega sum_lag q_i int m phi_i e_r];
 *   - the profile power: per element the section force against the air
 *     velocity seen by the section (both resolved on the chord with the
 *     section pitch theta_root + twist + phi), D |U| = a (N Ma_z - X Ma_x),
 *     and the induced power f_z v_i.
 * Checks, revolution means in the periodic state (60 samples per rev):
 *  1. momentum theorem: the inertial part of the balance, F_in = (Fx, Fy)
 *     minus the aerodynamic in-plane hub force above, averages to
 *     -(P(end) - P(start)) / T_rev, which is zero for a periodic motion.
 *     Tolerance 0.5 % (MODEL.md 10) of the mean lag Coriolis hub force
 *     2 Omega sum q' int m phi e_r, the term a constant S_r left out (about
 *     230 N at mu 0.3) and that the lead-shear term must cancel. Floor,
 *     estimated before the run: the integrator's 1/rev lag motion at 60
 *     steps/rev is consistent between q, q', q'' to O((Omega h)^2 / 12) ~
 *     1e-3, so 0.1 % of the cancelling terms.
 *  2. energy: P_shaft = P_0 + P_i - T V_z - V_x Fx + P_s + W_d, with P_shaft,
 *     T, Fx the balance's power, Fz and Fx; P_s the power the structural
 *     damping of the flap and lag modes dissipates, mean sum 2 zeta nu_i M_i
 *     q_i'^2 (by the modes' energy theorem what the air puts into them, mean
 *     sum (f_z w' + f_y v') dr, in a periodic motion; 30..40 W, printed with
 *     the latter); and W_d the power of the part of U_P that AERO adds beyond
 *     the elastic-axis kinematics (pitch-rate terms at the three-quarter
 *     chord, MODEL.md 5; zero without them), so that the check tests the hub
 *     loads, not the section model. Tolerance 0.5 % (MODEL.md 10) of
 *     P_0 + P_i, the power the rotor gives the air (close to P_shaft in
 *     powered flight; it does not vanish in autorotation, where P_shaft can).
 *     Floor: the integrator's discrete modal power differs from P_s by
 *     O((Omega h)^2) of the oscillating modal power (~1 kW per blade), some
 *     10..30 W, 0.1 % of P_0 + P_i.
 *  The checks can tell (asserted): with S_r's Coriolis and normal-force
 *  terms left out (the balance before issue 11, formed here from the same
 *  sums) check 1 misses by the whole Coriolis mean and check 2 by V_x times
 *  the mean of the two terms (1.3 to 15 kW); both at least 10 times their
 *  tolerance.
 * Periodic state: from the IC (a static equilibrium) the soft lag mode
 * decays by e in about 16 revolutions (MODEL.md 12, test_periodic.c), so
 * 250 revolutions bring the start-up transient to ~1e-7 (the float rounding
 * floor); the test records two more revolutions and requires the change of
 * every mean between them below 0.02 % of its scale and |Delta P| / T_rev
 * below 0.1 of check 1's tolerance, so the state is shown periodic, not
 * assumed.
 * Trim (case 3): Newton on (theta_0, theta_1c, theta_1s) over revolution
 * means of (Fz, Mx, My), Jacobian by forward differences of 0.1 deg, each
 * evaluation after 20 revolutions at the new controls (the flap response
 * settles in a few; the slow lag transient moves Fz, Mx, My little); at
 * most 8 iterations, converged at 1 N / 1 N m. Through the public rotor
 * API only (rotor_ic, rotor_set_inputs, the stages), not the product's trim.
 * Also built as test_hub_loads_ref.c (double reference build). */
#include "rotor_harness.h"

#define N_SETTLE 250
#define TOL_MOMENTUM 0.005 /* of the mean Coriolis hub force */
#define TOL_ENERGY 0.005   /* of P_0 + P_i */
#define TOL_PERIODIC 2e-4  /* rev-to-rev change of a mean, of its scale */
#define T_TARGET 3652.0    /* N: the scenario-b thrust (issue 11) */

typedef struct {
    double fx, fy, fz, mx, my, power; /* balance */
    double fxa, fya;                  /* aerodynamic in-plane hub force */
    double fxr, fyr;                  /* of which the radial normal-force part */
    double fxc, fyc;                  /* lag Coriolis part of the balance */
    double p0, pi, wd;                /* profile, induced and U_P-extra powers */
    double wmodal, pdamp;             /* air into the flap and lag modes; their damping */
    double px0, py0;                  /* momentum at the first sample */
} rev_t;

static double g_vx, g_vz; /* free stream, shaft axes */

static void set_stream(const pitch_in_t *in)
{
    g_vx = D(in->target.v_tunnel) * cos(D(in->target.alpha_s));
    g_vz = D(in->target.v_tunnel) * sin(D(in->target.alpha_s));
}

/* One step's contributions (added with weight 1/N) */
static void sample(rev_t *m, double w, int first)
{
    const rotor_config_t *cfg = rotor_config();
    const modal_blade_t *b = cfg->blade;
    const rotor_sensors_t *s = rotor_sensors();
    const aero_out_t *ao = rotor_aero_out();
    const root_out_t *ro = rotor_root_out();
    const double om = D(cfg->omega), beta = D(b->precone);
    const double a = sqrt(1.4 * 287.05 * D(cfg->temperature));
    double px = 0.0, py = 0.0;
    for (int k = 0; k < ROTOR_N_BLADES; k++) {
        const double psi = D(s->psi) * DEG_D + k * PI_D / 2.0, c = cos(psi), sn = sin(psi);
        const modal_state_t *x = ro->x_eval[k];
        double q_in = 0.0, qd_in = 0.0; /* sum_lag q int m phi, q' int m phi */
        for (int i = MODAL_FIRST_LAG; i < MODAL_FIRST_LAG + MODAL_N_LAG; i++) {
            q_in += D(x[i].q) * D(b->modes[i].int_m_phi);
            qd_in += D(x[i].qd) * D(b->modes[i].int_m_phi);
        }
        /* momentum: (Omega int m r + qd_in) e_psi - Omega q_in e_r */
        const double pp = om * D(b->int_m_r) + qd_in, pr = -om * q_in;
        px += pr * c - pp * sn;
        py += pr * sn + pp * c;
        /* structural damping of the flap and lag modes, 2 zeta nu M q'^2 */
        for (int i = MODAL_FIRST_FLAP; i < MODAL_FIRST_LAG + MODAL_N_LAG; i++) {
            const modal_mode_t *md = &b->modes[i];
            const double nu = sqrt(D(md->nu0_sq) + D(md->southwell) * om * om);
            m->pdamp += w * 2.0 * D(cfg->zeta) * nu * D(md->gen_mass) * D(x[i].qd) * D(x[i].qd);
        }
        m->fxc += w * 2.0 * om * qd_in * c;
        m->fyc += w * 2.0 * om * qd_in * sn;
        for (int e = 0; e < ROTOR_N_ELEM; e++) {
            double wp = 0.0, wd = 0.0, vd = 0.0;
            for (int i = MODAL_FIRST_FLAP; i < MODAL_FIRST_FLAP + MODAL_N_FLAP; i++) {
                wp += D(x[i].q) * D(b->modes[i].slope[e]);
                wd += D(x[i].qd) * D(b->modes[i].shape[e]);
            }
            for (int i = MODAL_FIRST_LAG; i < MODAL_FIRST_LAG + MODAL_N_LAG; i++)
                vd += D(x[i].qd) * D(b->modes[i].shape[e]);
            const double dr = D(b->dr_e[e]), r = D(b->r_e[e]);
            const double fz = D(ao->f_z[k][e]), fy = D(ao->f_y[k][e]);
            /* in-plane aerodynamic force: radial -f_z (beta + w'), lead f_y */
            const double fr = -fz * (beta + wp) * dr;
            m->fxr += w * fr * c;
            m->fyr += w * fr * sn;
            m->fxa += w * (fr * c - fy * dr * sn);
            m->fya += w * (fr * sn + fy * dr * c);
            /* section pitch; chord-axis loads N, X; D|U| = a (N Ma_z - X Ma_x) */
            const double th = D(s->pitch[k]) * DEG_D + D(cfg->twist) * (r / D(b->R) - 0.75) +
                              D(x[MODAL_FIRST_TORSION].q) *
                                  D(b->modes[MODAL_FIRST_TORSION].shape[e]);
            const double ct = cos(th), st = sin(th);
            const double n = fz * ct - fy * st, xx = fz * st + fy * ct;
            const double max = D(ao->ma_x[k][e]), maz = D(ao->ma_z[k][e]);
            m->p0 += w * a * (n * maz - xx * max) * dr;
            const double vi = D(ao->v_i[k][e]);
            m->pi += w * fz * vi * dr;
            /* U_P seen by AERO against the elastic-axis kinematics */
            const double up_aero = a * (max * st - maz * ct);
            const double up_kin = vi - g_vz + wd + g_vx * c * (beta + wp);
            m->wd += w * fz * (up_aero - up_kin) * dr;
            m->wmodal += w * (fz * wd + fy * vd) * dr;
        }
    }
    if (first) {
        m->px0 = px;
        m->py0 = py;
    }
    m->fx += w * D(s->fx);
    m->fy += w * D(s->fy);
    m->fz += w * D(s->fz);
    m->mx += w * D(s->mx);
    m->my += w * D(s->my);
    m->power += w * D(s->power);
}

static void run_rev(rev_t *m)
{
    const unsigned n = rotor_config()->steps_per_rev;
    memset(m, 0, sizeof *m);
    for (unsigned j = 0; j < n; j++) {
        harness_step();
        sample(m, 1.0 / n, j == 0);
    }
}

/* The model's revolution means of (Fz - T_TARGET, Mx, My) after `settle`
 * revolutions at the given controls (deg). */
static void trim_eval(pitch_in_t *in, const double u[3], double r[3])
{
    in->target.theta_0 = (real_t)(u[0] * DEG_D);
    in->target.theta_1c = (real_t)(u[1] * DEG_D);
    in->target.theta_1s = (real_t)(u[2] * DEG_D);
    assert_int_equal(rotor_set_inputs(in), 0);
    harness_run(20 * rotor_config()->steps_per_rev);
    rev_t m;
    run_rev(&m);
    r[0] = m.fz - T_TARGET;
    r[1] = m.mx;
    r[2] = m.my;
}

static double det3(const double a[3][3])
{
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

/* Newton with a forward-difference Jacobian; returns the iterations used. */
static int trim_moments(pitch_in_t *in, double u[3])
{
    const double h = 0.1; /* deg */
    double r[3];
    trim_eval(in, u, r);
    for (int it = 1; it <= 8; it++) {
        double J[3][3];
        for (int j = 0; j < 3; j++) {
            double up[3] = { u[0], u[1], u[2] }, rp[3];
            up[j] += h;
            trim_eval(in, up, rp);
            for (int i = 0; i < 3; i++)
                J[i][j] = (rp[i] - r[i]) / h;
        }
        const double d = det3(J);
        assert_true(fabs(d) > 0.0);
        double du[3];
        for (int j = 0; j < 3; j++) { /* Cramer: J du = -r */
            double Jj[3][3];
            memcpy(Jj, J, sizeof J);
            for (int i = 0; i < 3; i++)
                Jj[i][j] = -r[i];
            du[j] = det3(Jj) / d;
        }
        double big = fmax(fabs(du[0]), fmax(fabs(du[1]), fabs(du[2])));
        const double damp = big > 2.0 ? 2.0 / big : 1.0; /* at most 2 deg per step */
        for (int j = 0; j < 3; j++)
            u[j] += damp * du[j];
        trim_eval(in, u, r);
        print_message("  trim it %d: theta_0 %.4f theta_1c %.4f theta_1s %.4f deg: "
                      "Fz - T %.3f N, Mx %.3f, My %.3f N m\n",
                      it, u[0], u[1], u[2], r[0], r[1], r[2]);
        if (fabs(r[0]) < 1.0 && fabs(r[1]) < 1.0 && fabs(r[2]) < 1.0)
            return it;
    }
    return 0;
}

/* Settle, record two revolutions, check periodicity, momentum and energy. */
static void check_periodic_state(const char *label)
{
    const unsigned n = rotor_config()->steps_per_rev;
    const double t_rev = 2.0 * PI_D / D(rotor_config()->omega);
    harness_run(N_SETTLE * n);
    rev_t A, B;
    run_rev(&A);
    run_rev(&B);

    /* periodic? change of the means between the two revolutions */
    const double f_scale = fmax(hypot(A.fx, A.fy), hypot(A.fxc, A.fyc));
    const double p_scale = A.p0 + A.pi;
    const double ch_f = fmax(fabs(B.fx - A.fx), fabs(B.fy - A.fy)) / f_scale;
    const double ch_p = fabs(B.power - A.power) / p_scale;
    const double dpx = (B.px0 - A.px0) / t_rev, dpy = (B.py0 - A.py0) / t_rev;
    const double cor = hypot(A.fxc, A.fyc);
    print_message("%s, %s build, after %d revolutions\n", label, BUILD_NAME, N_SETTLE);
    print_message("  periodic: rev-to-rev change of mean Fx, Fy %.1e, power %.1e (tol %.0e); "
                  "Delta P / T_rev = (%.3f, %.3f) N\n",
                  ch_f, ch_p, TOL_PERIODIC, dpx, dpy);
    assert_true(ch_f <= TOL_PERIODIC && ch_p <= TOL_PERIODIC);
    assert_true(hypot(dpx, dpy) <= 0.1 * TOL_MOMENTUM * cor);

    /* 1: momentum theorem */
    const double fix = A.fx - A.fxa, fiy = A.fy - A.fya; /* inertial part of the balance */
    const double ex = fix + dpx, ey = fiy + dpy;
    print_message("  balance mean Fx %.2f Fy %.2f Fz %.1f N, Mx %.2f My %.2f N m, power %.1f W\n",
                  A.fx, A.fy, A.fz, A.mx, A.my, A.power);
    print_message(
        "  aerodynamic in-plane (%.2f, %.2f) N, of which radial normal force (%.2f, %.2f)\n", A.fxa,
        A.fya, A.fxr, A.fyr);
    print_message("  inertial mean (%.3f, %.3f) N against -dP/dt (%.3f, %.3f): off by %.2e of the "
                  "Coriolis mean %.1f N (tol %.1e)\n",
                  fix, fiy, -dpx, -dpy, hypot(ex, ey) / cor, cor, TOL_MOMENTUM);
    print_message("  with a constant S_r: Fx %.2f, Fy %.2f N; inertial mean (%.2f, %.2f) N\n",
                  A.fx - A.fxc - A.fxr, A.fy - A.fyc - A.fyr, fix - A.fxc, fiy - A.fyc);
    assert_true(hypot(ex, ey) <= TOL_MOMENTUM * cor);

    /* 2: energy */
    const double rhs = A.p0 + A.pi - A.fz * g_vz - g_vx * A.fx + A.pdamp + A.wd;
    const double miss = A.power - rhs;
    print_message(
        "  energy: P_shaft %.1f W; P_0 %.1f + P_i %.1f - T V_z %.1f - V_x Fx %.1f + P_s %.2f"
        " + W_d %.2f = %.1f W: off by %.2e of P_0 + P_i (tol %.1e)\n",
        A.power, A.p0, A.pi, A.fz * g_vz, g_vx * A.fx, A.pdamp, A.wd, rhs, miss / p_scale,
        TOL_ENERGY);
    print_message(
        "  power from the air into the flap and lag modes %.2f W (their damping P_s %.2f W)\n",
        A.wmodal, A.pdamp);
    print_message("  with a constant S_r the energy balance would miss by %.1f W (Coriolis %.1f, "
                  "normal force %.1f)\n",
                  miss - g_vx * (A.fxc + A.fxr), -g_vx * A.fxc, -g_vx * A.fxr);
    assert_true(fabs(miss) <= TOL_ENERGY * p_scale);
    /* the checks can tell: the momentum check fails a constant S_r by far; the
     * energy check fails each of the two S_r terms left out on its own (together
     * they can nearly cancel, as at scenario c: -562 W and +596 W) */
    assert_true(hypot(ex - A.fxc, ey - A.fyc) > 10.0 * TOL_MOMENTUM * cor);
    assert_true(fabs(miss - g_vx * A.fxc) > TOL_ENERGY * p_scale);
    assert_true(fabs(miss - g_vx * A.fxr) > TOL_ENERGY * p_scale);
}

static void test_hub_scenario_b(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    const scenario_t *sc = scenario_find("b");
    assert_int_equal(rotor_ic_scenario(&cfg, sc), 0);
    set_stream(&sc->initial);
    check_periodic_state("scenario b (mu 0.3, shaft 4 deg forward)");
}

static void test_hub_scenario_c(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    const scenario_t *sc = scenario_find("c");
    assert_int_equal(rotor_ic_scenario(&cfg, sc), 0);
    set_stream(&sc->initial);
    check_periodic_state("scenario c (mu 0.15, shaft 5.3 deg aft)");
}

static void test_hub_trimmed_mu03(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    double u[3] = { 7.0, 1.5, -4.0 }; /* deg: start from scenario b's cyclic */
    pitch_in_t in = harness_inputs(0.3 * 219.912, 0.0, u[0], u[1], u[2]);
    assert_int_equal(rotor_ic(&cfg, &in), 0);
    set_stream(&in);
    harness_run(30 * cfg.steps_per_rev);
    print_message("mu 0.3, zero shaft tilt, trim to Fz %.0f N, Mx = My = 0\n", T_TARGET);
    const int it = trim_moments(&in, u);
    assert_true(it > 0);
    check_periodic_state("mu 0.3, zero shaft tilt, trimmed");
    /* the rotor with its thrust along the untilted shaft cannot propel itself:
     * its in-plane force is the drag of the blades (issue 11: about +48 N) */
    assert_true(D(rotor_thrust_out()->harm_a[0][0]) > 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hub_scenario_b),
        cmocka_unit_test(test_hub_scenario_c),
        cmocka_unit_test(test_hub_trimmed_mu03),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
