/* test_collective_step.c - hover, +1 deg collective step (scenario a: 8 to
 * 9 deg at revolution 10, rate-limited at 50 deg/s, so a 20 ms ramp):
 * the dynamic-inflow response and the thrust overshoot.
 *
 * Theory (quasi-static blades, dynamic inflow). The filter
 *     v0(n+1) = v0(n) + k (v_qs(n) - v0(n)),  k = 1 - exp(-h/tau),
 *     v_qs = T k_mom / (K V'),  k_mom = 1/(2 rho A),  V' = v0 in hover,
 * (K: the non-uniformity of the hover inflow shape s_e, firmware/inflow/
 * inflow.h; the shape and K are the model's IC values, which
 * test_hover_bem.c checks against an independent blade element momentum
 * solution, and enter this theory as its inputs),
 * with the thrust T(theta, v0) of the blades depending on v0 (more inflow,
 * less angle of attack), linearised about the new equilibrium:
 *     d v_qs / d v0 = k_mom T_v / v0 - 1,   T_v = dT/dv0 < 0,
 * so the error decays per step by 1 - k (2 + G), G = -k_mom T_v / v0, i.e.
 *     tau_eff = -h / ln(1 - k (2 + G))  ~  tau / (2 + G).
 * With constant thrust (G = 0) this is the tau/2 of momentum theory alone
 * (the inflow filter test, tests/firmware/inflow/test_inflow.c); coupled to
 * the blades, G = (sigma a/2) int(a_0(r) r dr) / (2 lambda) in BEMT terms,
 * about 1.2 here, so the loop is three times faster than tau, not two.
 * T_v is evaluated two ways: (i) BEMT with small angles, lift slope
 * a(M) = 6/sqrt(1 - M^2) at the element Mach numbers (the tables' section
 * model) and the hover inflow shape s_e; (ii) the derivative
 * of the model's own section look-up at the operating point of every
 * element (finite difference of aero_section_loads in U_P). They agree to
 * 1 %: G = 1.17, quasi-static tau_eff = 0.0312 s (with the Type III hover
 * shape, before the low-speed annulus-momentum shape: 1.24, 0.0305 s).
 *
 * The blades are not quasi-static, though: the first flap mode's
 * aerodynamic damping (zeta_a = 0.40, 2 zeta_a / nu_1 = 6.5 ms) lags the
 * thrust behind the inflow, and in the two-pole loop (inflow filter +
 * coning) that makes the slow pole faster by ~12 %; and the ramp's
 * acceleration doublet drives the torsion mode. The prediction tested is
 * therefore a small linear simulation in the test (RK4, 10 sub-steps per
 * model step, inputs held over the step), about the hover state, of:
 *   - the model's discrete inflow filter, driven by the theory's
 *     aerodynamic thrust;
 *   - quasi-static section loads, linearised: df_z = d_e dU_P + e_e dtheta_s
 *     with the derivatives (ii) at the final operating point;
 *   - dU_P = a_0(r_e) dv0 + sum_i q_i' phi_i(r_e) - (c/2) theta_dot_s: the
 *     flap velocity of the three flap modes and the three-quarter-chord
 *     pitch rate, theta_dot_s = theta_dot + q_T' phi_T (x_ea = c/4),
 *     dtheta_s = dtheta + q_T phi_T;
 *   - flap modes 1-3 (generalised forces sum df_z phi_i dr / M_i; the
 *     aerodynamic damping couples them), and the torsion mode forced by
 *     the propeller moment -(theta'' + Omega^2 theta) int I_theta phi_T and
 *     damped by the thin-aerofoil pitch damping -(pi/8) rho c^3 Omega r
 *     theta_dot_s (docs/AERO.md; no lift moment with the axis at c/4);
 *   - aerodynamic thrust T_a = T_0 + N_b sum df_z dr, hub thrust
 *     T_a - N_b sum_i q_i'' int m phi_i;
 * driven by the recorded root pitch, with its rate and acceleration by
 * backward differences as PITCH forms them. Its pitch gain is calibrated on
 * the final state (a factor 0.998: the linearisation is good).
 *
 * Measured: after the ramp the residual v0_final - v0(t) decays like
 * exp(-t/tau_eff); tau_eff is fitted (least squares on the log) from 5 ms
 * after the ramp to 3 tau_eff, the same way for the model and the theory.
 * v0_final is the mean over revolution 70; it must be the momentum value
 * sqrt(T/(2 rho A K)) of the final thrust (1e-4). The fraction of the step left
 * at t = tau_eff, 2 tau_eff, 3 tau_eff after the ramp is compared too.
 * Tolerances (set before the theory included the torsion mode and the
 * higher flap modes, kept): tau_eff within 5 % of the theory (measured
 * -1.8 % then; against the quasi-static 0.0305 s it is -14 %, against tau/2
 * -47 %: the test also requires tau_eff < 0.75 tau/2), the fractions within
 * 0.03 (measured <= 0.017).
 *
 * Thrust overshoot: with the inflow lagging, the thrust first rises to
 * nearly the frozen-inflow value T_theta dtheta and then falls as the
 * inflow builds up, to the final value smaller by the factor
 * 1/(1 + G/2) (momentum: dv0/dT = v0/(2T)). Carpenter & Fridovich
 * (NACA TN 3044, 1953, "Effect of a rapid blade-pitch increase on the
 * thrust and induced-velocity response of a full-scale helicopter rotor")
 * measured such overshoots on the Langley helicopter test tower (their
 * calculated overshoots, with a simple inflow theory like this one, were
 * about 10 % above the measured). Bounds from the theory above, stated
 * before measuring, on both the aerodynamic thrust (the `thrust` sensor,
 * the blade-element sum that drives the wake) and the hub thrust (the
 * balance `fz`, which carries the flap inertia as a test stand does): the
 * peak's overshoot over the final value, as a fraction of the increment,
 * within 0.05 of the theory's for each. What the theory leaves out: the 1 deg
 * nonlinearity of the section loads and of the inflow shape beyond the
 * pitch-gain calibration (~2 % of the increment), the lag mode and its
 * induced-drag coupling (no thrust), the time discretisation (the flap mode
 * 1 at nu h = 0.12 and torsion at 0.40: ~2 % of their damping), the
 * tables' c_M change with U_P (the torsion moment changes by 1e-3), the
 * derivatives taken at the final rather than the current state. Also: the
 * peak at least 0.25 of the increment above the final value and within
 * 2 tau_eff after the ramp.
 *
 * Torsion ringing: with the pitch damping (test_torsion_damping.c) the
 * ringing the ramp leaves must decay at the closed-form rate
 * sigma_T = zeta_s nu_T + C_a/(2 M_T) (C_a = (pi/8) rho c^3 Omega
 * sum_e r_e phi_T^2 dr_e: zeta 0.21, a factor e^-4.1 = 0.016 in three
 * torsion periods), where before (0.5 % structural damping alone) it kept
 * 0.91. Measured on the tip twist: its part at the torsion frequency, the
 * residual of a least-squares quadratic over one torsion period centred on
 * each step (the inflow and coning response, 27 ms, is nearly quadratic over
 * 16 ms; the 66 Hz ringing is not); the largest residual three to four
 * periods after the ramp over the largest in the first period after it must
 * be below 3 x the closed-form decay (the margin: the filter's leakage of
 * the slow response and the window edges), and the theory's ratio, from
 * the same filter, is printed beside it.
 *
 * Also checked (model bug fixed with this test): the inflow is driven by
 * the aerodynamic thrust (blade element sums, MODEL.md 6) and not by the
 * hub shear Fz, which carries the blades' inertia in a transient:
 * v_qs = (k_mom / K) T_aero / V' at every step of the transient (float: 1e-5).
 * Also built as test_collective_step_ref.c (double reference build). */
#include "rotor_harness.h"

#define N_STEPS (70 * 60) /* 70 revolutions */
#define N_FLAP MODAL_N_FLAP
#define TOL_OVERSHOOT 0.05 /* of the increment, aerodynamic and hub thrust */

static double g_v0[N_STEPS], g_t[N_STEPS], g_taero[N_STEPS], g_th[N_STEPS], g_tor[N_STEPS];
static double v_sim[N_STEPS], t_sim[N_STEPS], ta_sim[N_STEPS], tor_sim[N_STEPS];

#ifdef RTROTOR_REFERENCE
#define TOL_VQS 1e-10
#else
#define TOL_VQS 1e-5
#endif

/* the theory's linear model (see the header), per M_i: generalised forces
 * of the flap modes per unit of each input, and the thrust per unit */
typedef struct {
    double nu[N_FLAP + 1], zeta; /* flap 1..3, torsion */
    double f_qd[N_FLAP][N_FLAP], f_v[N_FLAP], f_th[N_FLAP], f_rate[N_FLAP];
    double f_qt[N_FLAP], f_qtd[N_FLAP];                  /* flap forces per torsion q_T, q_T' */
    double t_qd[N_FLAP], t_v, t_th, t_rate, t_qt, t_qtd; /* thrust per ... */
    double m_flap[N_FLAP];                               /* N_b int m phi_i: hub thrust per q_i'' */
    double g_rate, g_qtd, g_acc;                         /* torsion, per theta_dot, per q_T' and per
                                                  (theta'' + Omega^2 theta) */
} lin_t;

/* one RK4 sub-step's derivative: y = (q_1..3, q_T, q'_1..3, q'_T) */
static void lin_rhs(const lin_t *L, const double *y, double dv, double dth, double rate, double acc,
                    double *dy)
{
    for (int i = 0; i < N_FLAP; i++) {
        double f = L->f_v[i] * dv + L->f_th[i] * dth + L->f_rate[i] * rate +
                   L->f_qt[i] * y[N_FLAP] + L->f_qtd[i] * y[2 * N_FLAP + 1];
        for (int j = 0; j < N_FLAP; j++)
            f += L->f_qd[i][j] * y[N_FLAP + 1 + j];
        dy[i] = y[N_FLAP + 1 + i];
        dy[N_FLAP + 1 + i] = f - 2.0 * L->zeta * L->nu[i] * y[N_FLAP + 1 + i] -
                             L->nu[i] * L->nu[i] * y[i];
    }
    const double qt = y[N_FLAP], qtd = y[2 * N_FLAP + 1], nt = L->nu[N_FLAP];
    dy[N_FLAP] = qtd;
    dy[2 * N_FLAP + 1] = L->g_rate * rate + L->g_qtd * qtd + L->g_acc * acc -
                         2.0 * L->zeta * nt * qtd - nt * nt * qt;
}

/* aerodynamic thrust change of the state y and the inputs */
static double lin_thrust(const lin_t *L, const double *y, double dv, double dth, double rate)
{
    double t = L->t_v * dv + L->t_th * dth + L->t_rate * rate + L->t_qt * y[N_FLAP] +
               L->t_qtd * y[2 * N_FLAP + 1];
    for (int i = 0; i < N_FLAP; i++)
        t += L->t_qd[i] * y[N_FLAP + 1 + i];
    return t;
}

/* the torsion-frequency part of a signal: residual of the least-squares
 * quadratic over 2 w + 1 samples centred on i */
static double ringing(const double *x, int i, int w)
{
    /* normal equations of (1, t, t^2) on the symmetric window: the odd
     * moments vanish, so the value at t = 0 needs the even ones only */
    double s0 = 0.0, s2 = 0.0, s4 = 0.0, b0 = 0.0, b2 = 0.0;
    for (int j = -w; j <= w; j++) {
        const double t2 = (double)j * j;
        s0 += 1.0;
        s2 += t2;
        s4 += t2 * t2;
        b0 += x[i + j];
        b2 += t2 * x[i + j];
    }
    return x[i] - (b0 * s4 - b2 * s2) / (s0 * s4 - s2 * s2);
}

static double ring_ratio(const double *x, int i1, int per, int w)
{
    double first = 0.0, later = 0.0;
    for (int i = i1; i < i1 + per; i++)
        first = fmax(first, fabs(ringing(x, i, w)));
    for (int i = i1 + 3 * per; i < i1 + 4 * per; i++)
        later = fmax(later, fabs(ringing(x, i, w)));
    return later / first;
}

static void test_collective_step(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    const scenario_t *sc = scenario_find("a");
    assert_int_equal(rotor_ic_scenario(&cfg, sc), 0);
    const modal_blade_t *b = cfg.blade;
    const double h = D(rotor_step_seconds()), om = D(cfg.omega), R = D(b->R);
    const double rho = D(cfg.rho), area = PI_D * R * R, kmom = 1.0 / (2.0 * rho * area);
    const double a_snd = sqrt(1.4 * 287.05 * D(cfg.temperature)), chord = D(cfg.chord);
    const double th_i = D(sc->initial.target.theta_0),
                 th_f = D(sc->events[0].inputs.target.theta_0);
    assert_true(fabs(D(cfg.x_ea) - 0.25 * chord) < 1e-9); /* the theory's axis */
    /* the hover inflow shape s_e and the momentum factor k_mom / K of the IC */
    double shape[ROTOR_N_ELEM];
    harness_step();
    const inflow_t *inf = &rotor_thrust_out()->inflow;
    const double kmom_k = D(inf->k_mom) + D(inf->blend) * D(inf->ls.dk);
    for (int e = 0; e < ROTOR_N_ELEM; e++)
        shape[e] = D(inf->factors[e][0]) + D(inf->blend) * D(inf->ls.d[e]);
    assert_true(D(inf->blend) == 1.0);
    assert_int_equal(rotor_ic_scenario(&cfg, sc), 0);

    /* the run: the inflow target against the aerodynamic thrust at every step */
    double worst_vqs = 0.0;
    for (int i = 0; i < N_STEPS; i++) {
        harness_step();
        const rotor_sensors_t *s = rotor_sensors();
        const thrust_out_t *to = rotor_thrust_out();
        double ta = 0.0;
        for (int bl = 0; bl < ROTOR_N_BLADES; bl++)
            for (int e = 0; e < ROTOR_N_ELEM; e++)
                ta += D(rotor_aero_out()->f_z[bl][e]) * D(b->dr_e[e]);
        g_v0[i] = D(s->v0);
        g_t[i] = D(s->fz); /* hub thrust: what a test-stand balance measures */
        g_taero[i] = D(s->thrust);
        g_th[i] = D(s->pitch[0]) * DEG_D; /* the record's angles are in deg */
        g_tor[i] = D(s->tip_tor[0]) * DEG_D;
        assert_true(fabs(ta / D(s->thrust) - 1.0) < 1e3 * EPS_REAL); /* the sensor is that sum */
        const double vqs = ta * kmom_k * D(to->inflow.inv_vprime);
        worst_vqs = fmax(worst_vqs, fabs(D(to->inflow.v_qs) - vqs) / fabs(vqs));
    }
    print_message("collective step, %s build: v_qs vs (k_mom / K) T_aero / V': worst %.1e (tol "
                  "%.0e); K = %.4f\n",
                  BUILD_NAME, worst_vqs, TOL_VQS, kmom / kmom_k);
    assert_true(worst_vqs <= TOL_VQS);

    /* ramp: first and last step of the pitch change */
    int i0 = -1, i1 = -1;
    for (int i = 0; i < N_STEPS; i++) {
        if (i0 < 0 && g_th[i] > th_i + 1e-7)
            i0 = i;
        if (i1 < 0 && g_th[i] >= th_f - 1e-7)
            i1 = i;
    }
    assert_true(i0 > 1 && i1 > i0);
    const int n = (int)cfg.steps_per_rev;
    double v_f = 0.0, t_f = 0.0, ta_f = 0.0;
    for (int i = N_STEPS - n; i < N_STEPS; i++) {
        v_f += g_v0[i] / n;
        t_f += g_t[i] / n;
        ta_f += g_taero[i] / n;
    }
    const double v_i = g_v0[i0 - 1], t_i = g_t[i0 - 1], ta_i = g_taero[i0 - 1];

    /* T_v (i): BEMT, small angles, a(M) = 6/sqrt(1 - M^2), the hover shape */
    double tv_bemt = 0.0;
    for (int e = 0; e < ROTOR_N_ELEM; e++) {
        const double r = D(b->r_e[e]), ut = om * r, m = ut / a_snd;
        const double a_l = 6.0 / sqrt(1.0 - m * m), a0 = shape[e];
        tv_bemt -= ROTOR_N_BLADES * 0.5 * rho * chord * a_l * ut * a0 * D(b->dr_e[e]);
    }
    /* derivatives of the section look-up at the final operating point of
     * every element (blade 1; in hover all blades are alike):
     * d_e = df_z/dU_P, e_e = df_z/dtheta (N/m per m/s, per rad) */
    aero_section_k_t sk;
    aero_section_init(&sk, cfg.rho, (real_t)a_snd, cfg.chord);
    const root_out_t *ro = rotor_root_out();
    const modal_mode_t *tor = &b->modes[MODAL_FIRST_TORSION];
    double d_e[ROTOR_N_ELEM], e_e[ROTOR_N_ELEM], tv_sec = 0.0;
    for (int e = 0; e < ROTOR_N_ELEM; e++) {
        const double r = D(b->r_e[e]);
        const double th = D(rotor_sensors()->pitch[0]) * DEG_D + D(cfg.twist) * (r / R - 0.75) +
                          D(ro->x_eval[0][MODAL_FIRST_TORSION].q) * D(tor->shape[e]);
        const double up = v_f * shape[e], du = 0.02, dth = 1e-3;
        aero_section_t s1, s2;
        aero_sat_t sat = { 0, 0, 0 };
        (void)aero_section_loads(cfg.airfoil, &sk, (real_t)(om * r), (real_t)(up + du),
                                 (real_t)sin(th), (real_t)cos(th), &s1, &sat);
        (void)aero_section_loads(cfg.airfoil, &sk, (real_t)(om * r), (real_t)(up - du),
                                 (real_t)sin(th), (real_t)cos(th), &s2, &sat);
        d_e[e] = (D(s1.f_z) - D(s2.f_z)) / (2.0 * du);
        (void)aero_section_loads(cfg.airfoil, &sk, (real_t)(om * r), (real_t)up,
                                 (real_t)sin(th + dth), (real_t)cos(th + dth), &s1, &sat);
        (void)aero_section_loads(cfg.airfoil, &sk, (real_t)(om * r), (real_t)up,
                                 (real_t)sin(th - dth), (real_t)cos(th - dth), &s2, &sat);
        e_e[e] = (D(s1.f_z) - D(s2.f_z)) / (2.0 * dth);
        tv_sec += ROTOR_N_BLADES * d_e[e] * shape[e] * D(b->dr_e[e]);
    }
    const double kf = 1.0 - exp(-h / D(cfg.tau_inflow));
    const double g_sec = -kmom_k * tv_sec / v_f, g_bemt = -kmom_k * tv_bemt / v_f;
    const double tau_th = -h / log(1.0 - kf * (2.0 + g_sec));
    const double tau_bemt = -h / log(1.0 - kf * (2.0 + g_bemt));

    /* the theory's linear model (header) */
    lin_t L;
    memset(&L, 0, sizeof L);
    L.zeta = D(cfg.zeta);
    const double kd = PI_D / 8.0 * rho * chord * chord * chord; /* pitch damping per U */
    const double up_rate = -0.5 * chord;                        /* 3/4-chord U_P per rate */
    const double mt = D(tor->gen_mass);
    for (int i = 0; i <= N_FLAP; i++) {
        const modal_mode_t *m = &b->modes[i < N_FLAP ? MODAL_FIRST_FLAP + i : MODAL_FIRST_TORSION];
        L.nu[i] = sqrt(D(m->nu0_sq) + D(m->southwell) * om * om);
    }
    for (int e = 0; e < ROTOR_N_ELEM; e++) {
        const double dr = D(b->dr_e[e]), a0 = shape[e], pt = D(tor->shape[e]);
        const double ut = om * D(b->r_e[e]);
        for (int i = 0; i < N_FLAP; i++) {
            const modal_mode_t *mi = &b->modes[MODAL_FIRST_FLAP + i];
            const double w = D(mi->shape[e]) * dr / D(mi->gen_mass);
            for (int j = 0; j < N_FLAP; j++)
                L.f_qd[i][j] += d_e[e] * D(b->modes[MODAL_FIRST_FLAP + j].shape[e]) * w;
            L.f_v[i] += d_e[e] * a0 * w;
            L.f_th[i] += e_e[e] * w;
            L.f_rate[i] += d_e[e] * up_rate * w;
            L.f_qt[i] += e_e[e] * pt * w;
            L.f_qtd[i] += d_e[e] * up_rate * pt * w;
            L.t_qd[i] += ROTOR_N_BLADES * d_e[e] * D(mi->shape[e]) * dr;
        }
        L.t_v += ROTOR_N_BLADES * d_e[e] * a0 * dr;
        L.t_th += ROTOR_N_BLADES * e_e[e] * dr;
        L.t_rate += ROTOR_N_BLADES * d_e[e] * up_rate * dr;
        L.t_qt += ROTOR_N_BLADES * e_e[e] * pt * dr;
        L.t_qtd += ROTOR_N_BLADES * d_e[e] * up_rate * pt * dr;
        L.g_rate -= kd * ut * pt * dr / mt;
        L.g_qtd -= kd * ut * pt * pt * dr / mt;
    }
    L.g_acc = -D(tor->int_Itheta_phi) / mt;
    for (int i = 0; i < N_FLAP; i++)
        L.m_flap[i] = ROTOR_N_BLADES * D(b->modes[MODAL_FIRST_FLAP + i].int_m_phi);

    /* the theory's response, driven by the recorded pitch; the pitch gain c
     * is calibrated on the final inflow (scales dtheta and its rates) */
    double c = 1.0;
    for (int pass = 0; pass < 3; pass++) {
        double v = v_i, y[2 * N_FLAP + 2] = { 0 }, rate_prev = 0.0;
        for (int i = 0; i < N_STEPS; i++) {
            const double dth = i >= i0 ? c * (g_th[i] - th_i) : 0.0;
            const double rate = i >= i0 ? c * (g_th[i] - g_th[i - 1]) / h : 0.0;
            const double acc = (rate - rate_prev) / h + om * om * dth;
            rate_prev = rate;
            const double dv = v - v_i;
            const double ta = ta_i + lin_thrust(&L, y, dv, dth, rate);
            double qdd[N_FLAP] = { 0 };
            for (int sub = 0; sub < 10; sub++) { /* RK4, inputs held over the step */
                const double dt = h / 10.0;
                double k1[8], k2[8], k3[8], k4[8], yt[8];
                lin_rhs(&L, y, dv, dth, rate, acc, k1);
                if (sub == 0)
                    for (int j = 0; j < N_FLAP; j++)
                        qdd[j] = k1[N_FLAP + 1 + j];
                for (int j = 0; j < 8; j++)
                    yt[j] = y[j] + 0.5 * dt * k1[j];
                lin_rhs(&L, yt, dv, dth, rate, acc, k2);
                for (int j = 0; j < 8; j++)
                    yt[j] = y[j] + 0.5 * dt * k2[j];
                lin_rhs(&L, yt, dv, dth, rate, acc, k3);
                for (int j = 0; j < 8; j++)
                    yt[j] = y[j] + dt * k3[j];
                lin_rhs(&L, yt, dv, dth, rate, acc, k4);
                for (int j = 0; j < 8; j++)
                    y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            double th_hub = ta;
            for (int j = 0; j < N_FLAP; j++)
                th_hub -= L.m_flap[j] * qdd[j];
            ta_sim[i] = ta;
            t_sim[i] = th_hub + (t_i - ta_i);
            tor_sim[i] = y[N_FLAP];
            v += kf * (ta * kmom_k / v - v);
            v_sim[i] = v;
        }
        c *= (v_f - v_i) / (v_sim[N_STEPS - 1] - v_i);
    }

    /* tau_eff, measured and of the theory's response: least squares of
     * ln(v_final - v0) against t, from 5 ms after the ramp to 3 tau_eff */
    const double t_start = (i1 - i0) * h + 0.005, t_end = (i1 - i0) * h + 3.0 * tau_th;
    double tau_m = 0.0, tau_sim = 0.0;
    for (int which = 0; which < 2; which++) {
        const double *vv = which ? v_sim : g_v0, vend = which ? v_sim[N_STEPS - 1] : v_f;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int cnt = 0;
        for (int i = i0; i < N_STEPS; i++) {
            const double t = (i - i0) * h;
            if (t < t_start || t > t_end)
                continue;
            const double y = log(vend - vv[i]);
            sx += t;
            sy += y;
            sxx += t * t;
            sxy += t * y;
            cnt++;
        }
        const double tau = -(cnt * sxx - sx * sx) / (cnt * sxy - sx * sy);
        *(which ? &tau_sim : &tau_m) = tau;
    }
    print_message(
        "  theta %.1f -> %.1f deg (ramp %d steps, %.1f ms); v0 %.4f -> %.4f m/s, T %.1f -> "
        "%.1f N\n",
        th_i / DEG_D, th_f / DEG_D, i1 - i0, (i1 - i0) * h * 1e3, v_i, v_f, ta_i, ta_f);
    print_message(
        "  dT/dv0: section look-up %.1f N s/m, BEMT a(M) %.1f N s/m; G = %.3f (BEMT %.3f); "
        "pitch gain calibration %.4f\n",
        tv_sec, tv_bemt, g_sec, g_bemt, c);
    const double v_mom = sqrt(ta_f * kmom_k);
    print_message("  final v0 %.5f m/s, momentum value of the final thrust %.5f m/s (%.1e); flap 1 "
                  "aerodynamic damping ratio %.3f (lag 2 zeta_a/nu_1 = %.2f ms)\n",
                  v_f, v_mom, v_f / v_mom - 1.0, -L.f_qd[0][0] / (2.0 * L.nu[0]),
                  -L.f_qd[0][0] / (L.nu[0] * L.nu[0]) * 1e3);
    assert_true(fabs(v_f / v_mom - 1.0) < 1e-4);
    print_message("  tau %.4f s, tau/2 %.4f s; quasi-static tau_eff %.5f s (BEMT %.5f s); with the "
                  "blade modes %.5f s; measured %.5f s (%+.1f %% / %+.1f %%)\n",
                  D(cfg.tau_inflow), 0.5 * D(cfg.tau_inflow), tau_th, tau_bemt, tau_sim, tau_m,
                  100.0 * (tau_m / tau_th - 1.0), 100.0 * (tau_m / tau_sim - 1.0));
    double frac_err = 0.0;
    for (int i = i0; i < N_STEPS; i++) {
        const int j = i - i1;
        for (int m = 1; m <= 3; m++)
            if (j == (int)lround(m * tau_sim / h)) {
                const double f_meas = (v_f - g_v0[i]) / (v_f - v_i);
                const double f_th = (v_sim[N_STEPS - 1] - v_sim[i]) / (v_sim[N_STEPS - 1] - v_i);
                print_message("  %d tau_eff after the ramp: step fraction left %.4f, theory %.4f, "
                              "exp(-%d) %.4f\n",
                              m, f_meas, f_th, m, exp(-m));
                frac_err = fmax(frac_err, fabs(f_meas - f_th));
            }
    }
    /* thrust overshoot, aerodynamic and hub, against the theory's */
    const double *meas[2] = { g_taero, g_t }, *sim[2] = { ta_sim, t_sim };
    const double fin[2] = { ta_f, t_f }, fin_sim[2] = { ta_sim[N_STEPS - 1], t_sim[N_STEPS - 1] };
    static const char *const what[2] = { "aerodynamic thrust (sensor thrust)",
                                         "hub thrust (balance fz)" };
    double ovs[2], ovs_th[2];
    int i_peak[2];
    const double dT = ta_f - ta_i;
    for (int k = 0; k < 2; k++) {
        double pk = -1e30, pk_th = -1e30;
        for (int i = i0; i < N_STEPS; i++) {
            if (meas[k][i] > pk) {
                pk = meas[k][i];
                i_peak[k] = i;
            }
            pk_th = fmax(pk_th, sim[k][i]);
        }
        ovs[k] = (pk - fin[k]) / dT;
        ovs_th[k] = (pk_th - fin_sim[k]) / dT;
        print_message(
            "  %s: peak %.1f N at %.1f ms after the ramp start, overshoot %.3f of the increment "
            "%.1f N; theory %.3f (tol %.2f)\n",
            what[k], pk, (i_peak[k] - i0) * h * 1e3, ovs[k], dT, ovs_th[k], TOL_OVERSHOOT);
    }
    print_message("  frozen inflow, quasi-static blades: overshoot %.3f\n", 0.5 * g_sec);
    /* torsion ringing after the ramp */
    const modal_mode_t *tm = tor;
    double ca = 0.0;
    for (int e = 0; e < ROTOR_N_ELEM; e++)
        ca += kd * om * D(b->r_e[e]) * D(tm->shape[e]) * D(tm->shape[e]) * D(b->dr_e[e]);
    const double sig_t = L.zeta * L.nu[N_FLAP] + ca / (2.0 * mt);
    const double zt = sig_t / L.nu[N_FLAP], t_d = 2.0 * PI_D / (L.nu[N_FLAP] * sqrt(1.0 - zt * zt));
    const int per = (int)lround(t_d / h), w = per / 2;
    const double decay = exp(-sig_t * 3.0 * per * h);
    const double rr = ring_ratio(g_tor, i1, per, w), rr_th = ring_ratio(tor_sim, i1, per, w);
    print_message(
        "  torsion: zeta %.3f (closed form), period %d steps; ringing of the tip twist 3-4 periods "
        "after the ramp / first period: %.4f (theory %.4f, closed-form decay %.4f, bound %.4f; "
        "with 0.5 %% damping alone it would be %.2f)\n",
        zt, per, rr, rr_th, decay, 3.0 * decay, exp(-L.zeta * L.nu[N_FLAP] * 3.0 * per * h));
    assert_true(fabs(tau_m / tau_sim - 1.0) <= 0.05);
    assert_true(tau_m < 0.75 * 0.5 * D(cfg.tau_inflow));
    assert_true(frac_err <= 0.03);
    for (int k = 0; k < 2; k++) {
        assert_true(fabs(ovs[k] - ovs_th[k]) <= TOL_OVERSHOOT);
        assert_true(ovs[k] >= 0.25);
        assert_true((i_peak[k] - i1) * h <= 2.0 * tau_sim);
    }
    assert_true(rr <= 3.0 * decay);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_collective_step),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
