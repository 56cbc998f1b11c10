/* trim_harness.h - the rotor driven as the executive and the background
 * loop drive it (PITCH, AERO, ROOT, THRUST, TRIM per step, then one
 * background pass with trim_poll), and the independent check of a trimmed
 * operating point: means of the sensor record over whole revolutions,
 * computed here in double precision with libm, not by the trim module.
 * Header-only, static. */
#ifndef RTROTOR_TESTS_TRIM_HARNESS_H
#define RTROTOR_TESTS_TRIM_HARNESS_H

#include "../rotor/rotor_harness.h"
#include "trim/trim.h"

#define TIP_SPEED_D 219.912 /* Omega R at 1050 rpm, m/s (scenario.c) */

/* IC at scenario b's open-loop operating point (mu 0.3, shaft 4 deg
 * forward, 8 / 1.5 / -4 deg); the default configuration. */
static inline void ic_scenario_b_conditions(void)
{
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    pitch_in_t in = harness_inputs(0.3 * TIP_SPEED_D, -4.0, 8.0, 1.5, -4.0);
    assert_int_equal(rotor_ic(&cfg, &in), 0);
}

static inline void trim_step(void)
{
    harness_step();
    assert_int_equal(trim_stage(), 0);
    trim_poll();
}

/* Steps until the trim leaves RUNNING or max_revs revolutions pass; the
 * state reached. */
static inline trim_state_t trim_run_until_done(unsigned max_revs)
{
    const unsigned n = rotor_config()->steps_per_rev;
    trim_status_t st;
    for (unsigned i = 0; i < max_revs * n; i++) {
        trim_step();
        trim_get_status(&st);
        if (st.state != TRIM_RUNNING)
            return st.state;
    }
    trim_get_status(&st);
    return st.state;
}

typedef struct {
    double fx, fz, mx, my, power;
    double beta_1c, beta_1s; /* multiblade tip flap / R, rad */
    double b1_1c, b1_1s;     /* blade 1's own 1/rev tip flap / R, rad */
} check_means_t;

/* Runs `revs` whole revolutions and averages the sensor record over them. */
static inline check_means_t check_average(unsigned revs)
{
    const unsigned n = rotor_config()->steps_per_rev;
    const double R = D(rotor_config()->blade->R);
    check_means_t c;
    memset(&c, 0, sizeof c);
    for (unsigned i = 0; i < revs * n; i++) {
        trim_step();
        const rotor_sensors_t *s = rotor_sensors();
        c.fx += D(s->fx);
        c.fz += D(s->fz);
        c.mx += D(s->mx);
        c.my += D(s->my);
        c.power += D(s->power);
        for (int k = 0; k < ROTOR_N_BLADES; k++) {
            const double psi_k = D(s->psi) * DEG_D + 2.0 * PI_D * k / ROTOR_N_BLADES;
            c.beta_1c += 2.0 / ROTOR_N_BLADES * D(s->tip_flap[k]) * cos(psi_k);
            c.beta_1s += 2.0 / ROTOR_N_BLADES * D(s->tip_flap[k]) * sin(psi_k);
        }
        c.b1_1c += 2.0 * D(s->tip_flap[0]) * cos(D(s->psi) * DEG_D); /* psi in deg */
        c.b1_1s += 2.0 * D(s->tip_flap[0]) * sin(D(s->psi) * DEG_D);
    }
    const double k = 1.0 / (revs * n);
    c.fx *= k;
    c.fz *= k;
    c.mx *= k;
    c.my *= k;
    c.power *= k;
    c.beta_1c *= k / R;
    c.beta_1s *= k / R;
    c.b1_1c *= k / R;
    c.b1_1s *= k / R;
    return c;
}

static inline void print_status(const trim_status_t *st)
{
    print_message("  trim %s: %s\n", trim_state_name(st->state), st->message);
    print_message("  controls %.4f %.4f %.4f %.4f deg; residual", D(st->controls[0]) / DEG_D,
                  D(st->controls[1]) / DEG_D, D(st->controls[2]) / DEG_D,
                  D(st->controls[3]) / DEG_D);
    for (unsigned i = 0; i < st->n; i++)
        print_message(" %.4g (tol %.3g)", D(st->residual[i]), D(st->tol[i]));
    print_message("\n");
}

#endif
