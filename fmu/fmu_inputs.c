/* fmu_inputs.c - the FMU's inputs in the model (see fmu_inputs.h). */
#include "fmu_inputs.h"

#include <math.h>
#include <stddef.h>

_Static_assert(FMU_N_INPUTS == 5 + PITCH_N_BLADES, "five operator inputs and one per blade");

/* host_sim's conversion of its degree options (host_sim/main.c) */
#define DEG_PER_RAD 57.29577951308232

const fmu_input_info_t fmu_input_info[FMU_N_INPUTS] = {
    { "v_tunnel", "m/s", "tunnel (free-stream) speed, rate-limited (host_sim --v-tunnel)" },
    { "shaft", "deg", "shaft tilt, > 0 aft (stream from below), rate-limited (--shaft)" },
    { "collective", "deg", "collective pitch at 0.75 R, rate-limited (--collective)" },
    { "cyclic_c", "deg", "lateral cyclic theta_1c (cos psi), rate-limited (--cyclic-c)" },
    { "cyclic_s", "deg", "longitudinal cyclic theta_1s (sin psi), rate-limited (--cyclic-s)" },
    { "dtheta1", "deg", "external pitch of blade 1, added to the swashplate's at once" },
    { "dtheta2", "deg", "external pitch of blade 2, added to the swashplate's at once" },
    { "dtheta3", "deg", "external pitch of blade 3, added to the swashplate's at once" },
    { "dtheta4", "deg", "external pitch of blade 4, added to the swashplate's at once" },
};

real_t *fmu_input_field(pitch_in_t *in, unsigned i)
{
    switch (i) {
    case 0: return &in->target.v_tunnel;
    case 1: return &in->target.alpha_s;
    case 2: return &in->target.theta_0;
    case 3: return &in->target.theta_1c;
    case 4: return &in->target.theta_1s;
    default: return &in->dtheta[(i - 5u) % PITCH_N_BLADES];
    }
}

real_t fmu_input_to_model(unsigned i, double v)
{
    return i == 0 ? (real_t)v : (real_t)(v / DEG_PER_RAD);
}

double fmu_input_from_model(unsigned i, real_t x)
{
    return i == 0 ? (double)x : (double)x * DEG_PER_RAD;
}

pitch_in_t fmu_input_with(const pitch_in_t *in, unsigned i, double v)
{
    pitch_in_t out = *in;
    *fmu_input_field(&out, i) = fmu_input_to_model(i, v);
    return out;
}

int fmu_input_ok(const pitch_in_t *base, unsigned i, double v)
{
    const pitch_in_t c = fmu_input_with(base, i, v);
    return pitch_validate(&c) == 0;
}

/* The last accepted value from x0 (accepted) in the direction dir. */
static double edge(const pitch_in_t *base, unsigned i, double x0, double dir)
{
    double in = x0, span = 1.0, out = x0 + dir;
    while (fmu_input_ok(base, i, out)) {
        in = out;
        span *= 2.0;
        if (span > 1e9)
            return dir * HUGE_VAL;
        out = x0 + dir * span;
    }
    /* bisection until in and out are neighbouring doubles */
    for (int k = 0; k < 2100 && nextafter(in, out) != out; k++) {
        const double m = in + 0.5 * (out - in);
        if (m == in || m == out)
            break;
        if (fmu_input_ok(base, i, m))
            in = m;
        else
            out = m;
    }
    return in;
}

int fmu_input_range(const pitch_in_t *base, unsigned i, double *lo, double *hi)
{
    if (pitch_validate(base) != 0)
        return -1;
    pitch_in_t b = *base;
    const double x0 = fmu_input_from_model(i, *fmu_input_field(&b, i));
    *lo = edge(base, i, x0, -1.0);
    *hi = edge(base, i, x0, 1.0);
    return 0;
}
