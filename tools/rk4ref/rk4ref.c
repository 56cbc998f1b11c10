/* rk4ref.c - double-precision RK4 reference of the rotor model (rk4ref.h). */
#include "rk4ref/rk4ref.h"

#include <math.h>
#include <string.h>

#include "math/trig.h"

#ifndef RTROTOR_REFERENCE
#error "rk4ref is built against the reference (double) build: -DRTROTOR_REFERENCE"
#endif

#define PI 3.14159265358979323846
/* Frozen inflow in the firmware: a time constant so long that the exact
 * filter's gain 1 - exp(-h/tau) is ~1e-300, i.e. v0 (and with it V', X and
 * w_n) stays at its IC value to the last bit. */
#define TAU_FROZEN 1e300

int rk4ref_init(rk4ref_model_t *m, const rotor_config_t *cfg, const pitch_in_t *in, int frozen)
{
    memset(m, 0, sizeof *m);
    m->cfg = *cfg;
    m->in = *in;
    m->frozen = frozen;
    const double h = 2.0 * PI / ((double)cfg->steps_per_rev * cfg->omega);
    if (aero_proc_ic(&m->aero_k, cfg) != 0 || root_proc_ic(&m->root_k, cfg, h) != 0)
        return -1;
    /* free stream exactly as pitch.c forms it */
    double sa, ca;
    trig_sincos(in->target.alpha_s, &sa, &ca);
    m->v_x = in->target.v_tunnel * ca;
    m->v_z = in->target.v_tunnel * sa;
    m->k_mom = 1.0 / (2.0 * cfg->rho * PI * cfg->blade->R * cfg->blade->R);
    m->tau = cfg->tau_inflow;
    m->inflow.factors = inflow_ms_factors[cfg->inflow_type == INFLOW_MS_TYPE_I ? 1 : 0];
    return 0;
}

static double clamp01(double v)
{
    if (!(v >= 0.0))
        return 0.0;
    return v > 1.0 ? 1.0 : v;
}

void rk4ref_rhs(const rk4ref_model_t *m, double t, const rk4ref_state_t *y, rk4ref_state_t *dy,
                rk4ref_eval_t *ev)
{
    const double w = m->cfg.omega, w2 = w * w;
    const pitch_in_t *in = &m->in;
    aero_in_t ain;
    root_in_t rin;
    memset(&ain, 0, sizeof ain);
    memset(&rin, 0, sizeof rin);

    /* pitch and azimuths */
    for (int k = 0; k < ROTOR_N_BLADES; k++) {
        const double psi = w * t + 2.0 * PI * k / ROTOR_N_BLADES;
        const double c = cos(psi), s = sin(psi);
        double th = in->target.theta_0 + in->dtheta[k] + in->target.theta_1c * c +
                    in->target.theta_1s * s;
        double th_d = w * (in->target.theta_1s * c - in->target.theta_1c * s);
        double th_dd = -w2 * (in->target.theta_1c * c + in->target.theta_1s * s);
        for (int i = 0; i < PITCH_MAX_HARMONICS; i++) {
            const pitch_harmonic_t *hm = &in->harmonic[i];
            if (hm->order == 0)
                continue;
            const double n = hm->order, cc = cos(n * psi - hm->phase);
            th += hm->amplitude * cc;
            th_d -= hm->amplitude * n * w * sin(n * psi - hm->phase);
            th_dd -= hm->amplitude * n * n * w2 * cc;
        }
        ain.cos_psi[k] = c;
        ain.sin_psi[k] = s;
        ain.theta[k] = rin.theta[k] = th;
        ain.theta_dot[k] = th_d;
        rin.theta_ddot[k] = th_dd;
    }
    ain.v_x = m->v_x;
    ain.v_z = m->v_z;
    memcpy(ain.x, y->x, sizeof ain.x);

    /* inflow: v0 and the exact wake parameter X of that v0 (inflow_update's
     * formulas and clamps, exact sqrt and division) */
    const double v0 = y->v0, vn = v0 - m->v_z;
    double vp2 = m->v_x * m->v_x + vn * vn;
    if (vp2 < INFLOW_VP_MIN * INFLOW_VP_MIN)
        vp2 = INFLOW_VP_MIN * INFLOW_VP_MIN;
    const double vp = sqrt(vp2);
    const double sin_aw = clamp01(vn / vp);
    const double xw = clamp01(fabs(m->v_x) / vp / (1.0 + sin_aw));
    ain.inflow = m->inflow;
    double p = v0;
    for (int n = 0; n <= INFLOW_MS_NH; n++) {
        ain.inflow.w[n] = p;
        p *= xw;
    }

    aero_out_t aout;
    aero_proc_step(&m->aero_k, &ain, &aout);
    memcpy(rin.f_z, aout.f_z, sizeof rin.f_z);
    memcpy(rin.f_y, aout.f_y, sizeof rin.f_y);
    memcpy(rin.m_p, aout.m_p, sizeof rin.m_p);
    double f[ROTOR_N_BLADES][ROTOR_N_MODES];
    root_forcing(&m->root_k, &rin, f);

    const root_k_t *rk = &m->root_k;
    double thrust = 0.0;
    for (int bl = 0; bl < ROTOR_N_BLADES; bl++) {
        for (int md = 0; md < ROTOR_N_MODES; md++) {
            const modal_state_t *x = &y->x[bl][md];
            const double qdd = f[bl][md] - rk->two_zeta_nu[md] * x->qd - rk->nu_sq[md] * x->q;
            dy->x[bl][md].q = x->qd;
            dy->x[bl][md].qd = qdd;
            if (ev != NULL)
                ev->qdd[bl][md] = qdd;
        }
        /* the blade-element thrust, as thrust_proc feeds the inflow (MODEL.md 6) */
        double f_aero = 0.0;
        for (int e = 0; e < ROTOR_N_ELEM; e++)
            f_aero += rin.f_z[bl][e] * rk->dr[e];
        thrust += f_aero;
    }
    const double v_qs = thrust * m->k_mom / vp;
    dy->v0 = m->frozen ? 0.0 : (v_qs - v0) / m->tau;
    if (ev != NULL) {
        ev->thrust = thrust;
        ev->v_qs = v_qs;
    }
}

static void axpy(rk4ref_state_t *out, const rk4ref_state_t *y, double a, const rk4ref_state_t *d)
{
    for (int bl = 0; bl < ROTOR_N_BLADES; bl++)
        for (int md = 0; md < ROTOR_N_MODES; md++) {
            out->x[bl][md].q = y->x[bl][md].q + a * d->x[bl][md].q;
            out->x[bl][md].qd = y->x[bl][md].qd + a * d->x[bl][md].qd;
        }
    out->v0 = y->v0 + a * d->v0;
}

void rk4ref_step(const rk4ref_model_t *m, double t, double h, rk4ref_state_t *y)
{
    rk4ref_state_t k1, k2, k3, k4, tmp;
    rk4ref_rhs(m, t, y, &k1, NULL);
    axpy(&tmp, y, 0.5 * h, &k1);
    rk4ref_rhs(m, t + 0.5 * h, &tmp, &k2, NULL);
    axpy(&tmp, y, 0.5 * h, &k2);
    rk4ref_rhs(m, t + 0.5 * h, &tmp, &k3, NULL);
    axpy(&tmp, y, h, &k3);
    rk4ref_rhs(m, t + h, &tmp, &k4, NULL);
    for (int bl = 0; bl < ROTOR_N_BLADES; bl++)
        for (int md = 0; md < ROTOR_N_MODES; md++) {
            modal_state_t *x = &y->x[bl][md];
            x->q += h / 6.0 *
                    (k1.x[bl][md].q + 2.0 * (k2.x[bl][md].q + k3.x[bl][md].q) + k4.x[bl][md].q);
            x->qd += h / 6.0 *
                     (k1.x[bl][md].qd + 2.0 * (k2.x[bl][md].qd + k3.x[bl][md].qd) +
                      k4.x[bl][md].qd);
        }
    y->v0 += h / 6.0 * (k1.v0 + 2.0 * (k2.v0 + k3.v0) + k4.v0);
}

void rk4ref_tips(const modal_state_t x[ROTOR_N_BLADES][ROTOR_N_MODES], double tip[RK4REF_N_SIG])
{
    double wf = 0.0, vl = 0.0;
    for (int md = MODAL_FIRST_FLAP; md < MODAL_FIRST_FLAP + MODAL_N_FLAP; md++)
        wf += x[0][md].q;
    for (int md = MODAL_FIRST_LAG; md < MODAL_FIRST_LAG + MODAL_N_LAG; md++)
        vl += x[0][md].q;
    tip[0] = wf;
    tip[1] = vl;
    tip[2] = x[0][MODAL_FIRST_TORSION].q;
}

void rk4ref_dft(const double *x, unsigned n, double re[RK4REF_NH + 1], double im[RK4REF_NH + 1])
{
    for (unsigned k = 0; k <= RK4REF_NH; k++) {
        double a = 0.0, b = 0.0;
        for (unsigned j = 0; j < n; j++) {
            const double psi = 2.0 * PI * (double)((k * j) % n) / n;
            a += x[j] * cos(psi);
            b += x[j] * sin(psi);
        }
        re[k] = (k == 0 ? 1.0 : 2.0) * a / n;
        im[k] = k == 0 ? 0.0 : 2.0 * b / n;
    }
}

void rk4ref_harm_error(double m_re, double m_im, double r_re, double r_im, unsigned n,
                       double *amp_pct, double *phase_deg, double *rel)
{
    const double am = hypot(m_re, m_im), ar = hypot(r_re, r_im);
    *rel = hypot(m_re - r_re, m_im - r_im) / ar;
    if (n == 0) {
        *amp_pct = 100.0 * (m_re - r_re) / fabs(r_re);
        *phase_deg = 0.0;
        return;
    }
    *amp_pct = 100.0 * (am - ar) / ar;
    double d = (atan2(m_im, m_re) - atan2(r_im, r_re)) * 180.0 / PI;
    while (d > 180.0)
        d -= 360.0;
    while (d < -180.0)
        d += 360.0;
    *phase_deg = d;
}

/* Samples of the last revolution: j-th sample at t = ((revs-1) + j/N) T. */
#define MAX_SAMPLES PITCH_MAX_STEPS

static void run_rk4(const rk4ref_model_t *m, const rk4ref_state_t *y0, unsigned n_rk4,
                    unsigned n_sample, unsigned revs, double tips[RK4REF_N_SIG][MAX_SAMPLES],
                    double v0s[MAX_SAMPLES])
{
    const double h = 2.0 * PI / ((double)n_rk4 * m->cfg.omega);
    const unsigned every = n_rk4 / n_sample, first = (revs - 1) * n_rk4, end = revs * n_rk4;
    rk4ref_state_t y = *y0;
    for (unsigned i = 0; i < end; i++) {
        if (i >= first && (i - first) % every == 0) {
            double tip[RK4REF_N_SIG];
            rk4ref_tips((const modal_state_t(*)[ROTOR_N_MODES])y.x, tip);
            for (int s = 0; s < RK4REF_N_SIG; s++)
                tips[s][(i - first) / every] = tip[s];
            v0s[(i - first) / every] = y.v0;
        }
        rk4ref_step(m, (double)i * h, h, &y);
    }
}

static void model_config(const scenario_t *sc, unsigned n_model, int frozen, rotor_config_t *cfg)
{
    (void)sc;
    rotor_config_default(cfg);
    cfg->steps_per_rev = n_model;
    if (frozen)
        cfg->tau_inflow = TAU_FROZEN;
}

static int valid(const scenario_t *sc, unsigned n_model, unsigned n_rk4, unsigned revs)
{
    return sc != NULL && sc->n_events == 0 && n_model >= 4 && n_model <= MAX_SAMPLES &&
           n_rk4 >= n_model && n_rk4 % n_model == 0 && revs >= 2;
}

int rk4ref_reference(const scenario_t *sc, unsigned n_rk4, unsigned n_sample, unsigned revs,
                     int frozen, rk4ref_result_t *res)
{
    if (!valid(sc, n_sample, n_rk4, revs))
        return -1;
    rotor_config_t cfg;
    model_config(sc, n_sample, frozen, &cfg);
    if (rotor_ic_scenario(&cfg, sc) != 0)
        return -1;
    rk4ref_state_t y0;
    rotor_state(y0.x, &y0.v0);
    rk4ref_model_t m;
    if (rk4ref_init(&m, &cfg, &sc->initial, frozen) != 0)
        return -1;
    static double tips[RK4REF_N_SIG][MAX_SAMPLES], v0s[MAX_SAMPLES];
    run_rk4(&m, &y0, n_rk4, n_sample, revs, tips, v0s);
    for (int s = 0; s < RK4REF_N_SIG; s++)
        rk4ref_dft(tips[s], n_sample, res->ref_re[s], res->ref_im[s]);
    return 0;
}

int rk4ref_compare(const scenario_t *sc, unsigned n_model, unsigned n_rk4, unsigned revs,
                   int frozen, rk4ref_result_t *res)
{
    if (!valid(sc, n_model, n_rk4, revs))
        return -1;
    memset(res, 0, sizeof *res);
    rotor_config_t cfg;
    model_config(sc, n_model, frozen, &cfg);
    if (rotor_ic_scenario(&cfg, sc) != 0)
        return -1;
    rk4ref_state_t y0;
    rotor_state(y0.x, &y0.v0);
    rk4ref_model_t m;
    if (rk4ref_init(&m, &cfg, &sc->initial, frozen) != 0)
        return -1;

    /* the firmware model, its four stages per step */
    static double cor[RK4REF_N_SIG][MAX_SAMPLES], sen[RK4REF_N_SIG][MAX_SAMPLES];
    static double v0m[MAX_SAMPLES];
    const unsigned first = (revs - 1) * n_model, end = revs * n_model;
    const double h = rotor_step_seconds();
    double mis = 0.0, qmax = 0.0, tmis = 0.0, tmax = 0.0;
    for (unsigned n = 1; n < end; n++) {
        if (rotor_stage_pitch() != 0 || rotor_stage_aero() != 0 || rotor_stage_root() != 0 ||
            rotor_stage_thrust() != 0)
            return -1;
        if (frozen && n <= n_model) {
            /* same equations: the RK4 right-hand side at the model's own
             * evaluation (state x_p, time t_n) gives the model's q'' and thrust */
            const root_out_t *ro = rotor_root_out();
            rk4ref_state_t ye, dye;
            rk4ref_eval_t ev;
            memcpy(ye.x, ro->x_eval, sizeof ye.x);
            ye.v0 = y0.v0;
            rk4ref_rhs(&m, (double)n * h, &ye, &dye, &ev);
            for (int bl = 0; bl < ROTOR_N_BLADES; bl++)
                for (int md = 0; md < ROTOR_N_MODES; md++) {
                    mis = fmax(mis, fabs(ev.qdd[bl][md] - ro->qdd[bl][md]));
                    qmax = fmax(qmax, fabs(ro->qdd[bl][md]));
                }
            tmis = fmax(tmis, fabs(ev.thrust - rotor_sensors()->thrust));
            tmax = fmax(tmax, fabs(ev.thrust));
        }
        if (n >= first) {
            modal_state_t x[ROTOR_N_BLADES][ROTOR_N_MODES];
            double v0, tip[RK4REF_N_SIG];
            rotor_state(x, &v0);
            rk4ref_tips((const modal_state_t(*)[ROTOR_N_MODES])x, tip);
            const rotor_sensors_t *so = rotor_sensors();
            for (int s = 0; s < RK4REF_N_SIG; s++)
                cor[s][n - first] = tip[s];
            v0m[n - first] = v0;
            sen[0][n - first] = so->tip_flap[0];
            sen[1][n - first] = so->tip_lag[0];
            sen[2][n - first] = so->tip_tor[0] * (PI / 180.0); /* the record's deg */
        }
    }
    res->max_rhs_mismatch = qmax > 0.0 ? mis / qmax : 0.0;
    res->max_thrust_mismatch = tmax > 0.0 ? tmis / tmax : 0.0;

    static double tips[RK4REF_N_SIG][MAX_SAMPLES], v0r[MAX_SAMPLES];
    run_rk4(&m, &y0, n_rk4, n_model, revs, tips, v0r);
    for (unsigned j = 0; j < n_model; j++) {
        res->v0_ref_mean += v0r[j] / n_model;
        res->v0_model_mean += v0m[j] / n_model;
        res->v0_max_diff = fmax(res->v0_max_diff, fabs(v0m[j] - v0r[j]));
    }
    for (int s = 0; s < RK4REF_N_SIG; s++) {
        rk4ref_dft(tips[s], n_model, res->ref_re[s], res->ref_im[s]);
        rk4ref_dft(cor[s], n_model, res->cor_re[s], res->cor_im[s]);
        rk4ref_dft(sen[s], n_model, res->sen_re[s], res->sen_im[s]);
    }
    return 0;
}
