/* test_opcfg_limits.c - opcfg's copy of the operator-input limits
 * (tools/opcfg/opcfg.c) against the function that enforces them in the
 * firmware, pitch_validate() (firmware/pitch/pitch.c), which has no header
 * constants to share. Each limit, converted as a client sends it
 * ((float)(value * to_si): deg for an angle) and as the firmware takes it
 * (proto_deg_to_rad(), firmware/proto/proto_units.h), must be accepted, and
 * the next value beyond it refused: the next f32 for a speed, the first f32
 * deg beyond it that the firmware takes as another rad for an angle (f32
 * deg are finer than f32 rad where the mantissa is above 1.79, e.g. 15 deg:
 * the f32 just above 15 deg is 15 deg in rad, and accepted). The two agree
 * to the last bit the protocol can carry. No tolerance to choose: the
 * comparison is exact. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "opcfg/opcfg.h"
#include "proto/proto_units.h"

static pitch_in_t neutral(void)
{
    pitch_in_t in;
    memset(&in, 0, sizeof in);
    return in;
}

static real_t *field(pitch_in_t *in, unsigned k)
{
    real_t *const f[OPCFG_IN_COUNT] = {
        [OPCFG_IN_TUNNEL] = &in->target.v_tunnel,    [OPCFG_IN_SHAFT] = &in->target.alpha_s,
        [OPCFG_IN_COLLECTIVE] = &in->target.theta_0, [OPCFG_IN_CYCLIC_C] = &in->target.theta_1c,
        [OPCFG_IN_CYCLIC_S] = &in->target.theta_1s,
    };
    return f[k];
}

/* the model's value of wire value v: rad from deg for an angle */
static real_t model_value(float v, int angle)
{
    return angle ? proto_deg_to_rad(v) : (real_t)v;
}

static int valid_with(real_t *(*at)(pitch_in_t *, unsigned), unsigned k, float v, int angle)
{
    pitch_in_t in = neutral();
    *at(&in, k) = model_value(v, angle);
    return pitch_validate(&in) == 0;
}

/* the limit accepted, the next wire value outwards with another model value refused */
static void check_limit(real_t *(*at)(pitch_in_t *, unsigned), unsigned k, double limit,
                        double to_si, int angle, float outwards, const char *what)
{
    const float x = (float)(limit * to_si);
    if (!valid_with(at, k, x, angle))
        fail_msg("%s: %g (f32 %.9g) refused by pitch_validate", what, limit, (double)x);
    float beyond = nextafterf(x, outwards);
    while (model_value(beyond, angle) == model_value(x, angle))
        beyond = nextafterf(beyond, outwards);
    if (valid_with(at, k, beyond, angle))
        fail_msg("%s: the f32 beyond %g (%.9g) accepted by pitch_validate", what, limit,
                 (double)beyond);
}

static void test_operator_limits(void **state)
{
    (void)state;
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++) {
        const opcfg_input_info_t *in = &opcfg_inputs[k];
        const int angle = k != OPCFG_IN_TUNNEL; /* m/s, or deg */
        assert_true(in->to_si == 1.0);          /* the file's units are the wire's */
        check_limit(field, k, in->min, in->to_si, angle, -INFINITY, in->key);
        check_limit(field, k, in->max, in->to_si, angle, INFINITY, in->key);
    }
}

static real_t *amp(pitch_in_t *in, unsigned s)
{
    in->harmonic[s].order = 4;
    return &in->harmonic[s].amplitude;
}

static real_t *phase(pitch_in_t *in, unsigned s)
{
    in->harmonic[s].order = 4;
    return &in->harmonic[s].phase;
}

static void test_harmonic_limits(void **state)
{
    (void)state;
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++) {
        check_limit(amp, s, 0.0, 1.0, 1, -INFINITY, "harmonic amplitude");
        check_limit(amp, s, opcfg_harm_amp_max_deg, 1.0, 1, INFINITY, "harmonic amplitude");
        check_limit(phase, s, -opcfg_harm_phase_max_deg, 1.0, 1, -INFINITY, "harmonic phase");
        check_limit(phase, s, opcfg_harm_phase_max_deg, 1.0, 1, INFINITY, "harmonic phase");
        pitch_in_t in = neutral();
        in.harmonic[s].order = PITCH_MAX_ORDER;
        assert_int_equal(pitch_validate(&in), 0);
        in.harmonic[s].order = PITCH_MAX_ORDER + 1;
        assert_int_not_equal(pitch_validate(&in), 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_operator_limits),
        cmocka_unit_test(test_harmonic_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
