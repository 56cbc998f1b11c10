/* limits.c - the test stand's safety limits (see limits.h, docs/LIMITS.md). */
#include "control/limits.h"

#include <string.h>

#include "bsp.h"
#include "core/consts.h"
#include "exec/exec.h"
#include "rotor/rotor.h"

/* clang-format off */
const limit_info_t limit_info[LIMIT_COUNT] = {
#define LIMIT_INFO(f, n, u, w, t, lo, hi) { #f, u, ROTOR_SI_##f, n, w, t },
    LIMITS_LIST(LIMIT_INFO)
#undef LIMIT_INFO
};
/* clang-format on */

/* Units the levels and the record may be in: the SI value of one unit, its
 * reciprocal (so that no conversion divides) and its dimension. */
typedef enum { DIM_MOMENT, DIM_FORCE, DIM_LENGTH, DIM_ANGLE, DIM_POWER } dim_t;
static const struct {
    const char *unit;
    real_t si, per_si;
    dim_t dim;
} g_units[] = {
    { "N m", RC(1.0), RC(1.0), DIM_MOMENT }, { "N", RC(1.0), RC(1.0), DIM_FORCE },
    { "m", RC(1.0), RC(1.0), DIM_LENGTH },   { "mm", RC(1e-3), RC(1e3), DIM_LENGTH },
    { "rad", RC(1.0), RC(1.0), DIM_ANGLE },  { "deg", RT_DEG, RT_PER_DEG, DIM_ANGLE },
    { "W", RC(1.0), RC(1.0), DIM_POWER },    { "kW", RC(1e3), RC(1e-3), DIM_POWER },
};
#define N_UNITS (sizeof g_units / sizeof g_units[0])

static int unit_find(const char *u)
{
    for (unsigned i = 0; i < N_UNITS; i++)
        if (strcmp(g_units[i].unit, u) == 0)
            return (int)i;
    return -1;
}

/* Written by the background (levels, reset) with the step interrupt masked,
 * by the step (peaks, crossings, latch) otherwise. */
static struct {
    float warn_op[LIMIT_COUNT], trip_op[LIMIT_COUNT]; /* as set, operator unit */
    real_t to_record[LIMIT_COUNT];                    /* operator unit -> record unit */
    real_t to_operator[LIMIT_COUNT];                  /* record unit -> operator unit */
    real_t warn[LIMIT_COUNT], trip[LIMIT_COUNT];      /* record unit: what the step compares */
    real_t peak[LIMIT_COUNT];
    /* Below its gate a quantity needs no more than one compare per step:
     * the peak while the peak is under the warning level (no warning
     * state to follow), else -1 (the full check every step). */
    real_t gate[LIMIT_COUNT];
    uint8_t peak_at[LIMIT_COUNT]; /* blade index of the peak */
    uint8_t over_warn[LIMIT_COUNT];
    uint8_t over_trip[LIMIT_COUNT]; /* steps in a row over the trip level, < LIMITS_TRIP_STEPS */
    uint32_t trips, warnings;
    uint32_t trip_seq, warn_seq;    /* not cleared: readers see every new event */
    limit_event_t trip_ev, warn_ev; /* value in the record unit, level as set */
    int tripped;
    int ready; /* limits_init has run: before it (a harness driving the stage
                  list without the control layer) the stage checks nothing */
    limits_rt_t rt;
} g;

/* The telemetry view: the trip if latched, else the latest warning (at
 * every event and reset, not every step). */
static void rt_update(void)
{
    const limit_event_t *ev = g.tripped ? &g.trip_ev : &g.warn_ev;
    g.rt.state = g.tripped ? 2u : g.warnings ? 1u : 0u;
    g.rt.channel = (int16_t)ev->channel;
    g.rt.value = (real_t)ev->value * g.to_operator[ev->id];
    g.rt.level = (real_t)ev->level;
    g.rt.warnings = g.warnings;
}

static void gate_update(unsigned id)
{
    g.gate[id] = g.peak[id] > g.warn[id] ? RC(-1.0) : g.peak[id];
}

static void level_apply(unsigned id)
{
    g.warn[id] = (real_t)g.warn_op[id] * g.to_record[id];
    g.trip[id] = (real_t)g.trip_op[id] * g.to_record[id];
    if (!(g.peak[id] > g.warn[id])) {
        /* the peak is under the new warning level, so was the last step */
        g.over_warn[id] = 0;
        g.over_trip[id] = 0;
    }
    gate_update(id);
}

static void clear(void)
{
    for (unsigned i = 0; i < LIMIT_COUNT; i++) {
        g.peak[i] = RC(0.0);
        g.peak_at[i] = 0;
        g.over_warn[i] = 0;
        g.over_trip[i] = 0;
        gate_update(i);
    }
    g.trips = g.warnings = 0;
    g.tripped = 0;
    g.trip_ev.channel = g.warn_ev.channel = -1;
    g.trip_ev.id = g.warn_ev.id = 0;
    g.trip_ev.value = g.warn_ev.value = g.trip_ev.level = g.warn_ev.level = 0.0f;
    g.trip_ev.step = g.warn_ev.step = 0;
    rt_update();
}

int limits_init(void)
{
    const uint32_t irq = bsp_irq_save();
    int rc = 0;
    for (unsigned i = 0; i < LIMIT_COUNT; i++) {
        const int op = unit_find(limit_info[i].unit);
        const int rec = unit_find(rotor_sensor_info[limit_info[i].channel].unit);
        if (op < 0 || rec < 0 || g_units[op].dim != g_units[rec].dim) {
            g.warn[i] = g.trip[i] = g.to_record[i] = g.to_operator[i] = RC(0.0);
            rc = -1; /* trips at once; the caller does not start */
            continue;
        }
        /* the same unit: exactly 1 (deg x per-deg would round) */
        g.to_record[i] = op == rec ? RC(1.0) : g_units[op].si * g_units[rec].per_si;
        g.to_operator[i] = op == rec ? RC(1.0) : g_units[rec].si * g_units[op].per_si;
        g.warn_op[i] = limit_info[i].warn;
        g.trip_op[i] = limit_info[i].trip;
        level_apply(i);
    }
    clear();
    g.ready = 1;
    bsp_irq_restore(irq);
    return rc;
}

int limits_set_level(unsigned id, int trip, float v)
{
    if (id >= LIMIT_COUNT || !(v > 0.0f))
        return -1;
    if (trip ? v < g.warn_op[id] : v > g.trip_op[id])
        return -1; /* the warning comes before the trip */
    const uint32_t irq = bsp_irq_save();
    if (trip)
        g.trip_op[id] = v;
    else
        g.warn_op[id] = v;
    level_apply(id);
    bsp_irq_restore(irq);
    return 0;
}

float limits_get_level(unsigned id, int trip)
{
    if (id >= LIMIT_COUNT)
        return 0.0f;
    return trip ? g.trip_op[id] : g.warn_op[id];
}

/* |x| as one VABS (the builtin of the build's precision, inline, no libm) */
static inline real_t abs_r(real_t x)
{
    return _Generic(x, float : __builtin_fabsf, double : __builtin_fabs)(x);
}

/* The largest |value| of each quantity in the record and its blade. */
static void scan(const rotor_sensors_t *s, real_t m[LIMIT_COUNT], uint8_t at[LIMIT_COUNT])
{
    const real_t *const src[LIMIT_COUNT] = {
#define LIMIT_SRC(f, n, u, w, t, lo, hi) (const real_t *)&s->f,
        LIMITS_LIST(LIMIT_SRC)
#undef LIMIT_SRC
    };
    for (unsigned q = 0; q < LIMIT_COUNT; q++) {
        const real_t *v = src[q];
        real_t mq = abs_r(v[0]);
        uint8_t aq = 0;
        for (unsigned k = 1; k < limit_info[q].n; k++) {
            const real_t a = abs_r(v[k]);
            if (a > mq) {
                mq = a;
                aq = (uint8_t)k;
            }
        }
        m[q] = mq;
        at[q] = aq;
    }
}

/* value in the record unit, level as set (operator unit) */
static void event_set(limit_event_t *ev, unsigned q, uint8_t at, real_t value, float level,
                      uint32_t step)
{
    ev->channel = limit_info[q].channel + at;
    ev->id = q;
    ev->value = (float)value;
    ev->level = level;
    ev->step = step;
}

/* The step's full check of quantity q, whose largest |value| m is above
 * its gate (a new peak, or a warning since the reset): peak and its blade,
 * warning crossing, trip persistence. 1 if it trips now. */
__attribute__((noinline)) static int check(unsigned q, real_t m, const real_t *v, uint32_t step,
                                           int first)
{
    uint8_t at = 0;
    for (unsigned k = 1; k < limit_info[q].n; k++)
        if (abs_r(v[k]) > abs_r(v[at]))
            at = (uint8_t)k;
    if (m > g.peak[q]) {
        g.peak[q] = m;
        g.peak_at[q] = at;
    }
    const uint8_t w = m > g.warn[q];
    if (w && !g.over_warn[q]) {
        g.warnings++;
        g.warn_seq++;
        event_set(&g.warn_ev, q, at, m, g.warn_op[q], step);
        rt_update();
    }
    g.over_warn[q] = w;
    gate_update(q);
    if (!(m > g.trip[q])) {
        g.over_trip[q] = 0;
        return 0;
    }
    if (g.over_trip[q] < LIMITS_TRIP_STEPS - 1u) {
        g.over_trip[q]++;
        return 0;
    }
    if (first && !g.tripped) {
        event_set(&g.trip_ev, q, at, m, g.trip_op[q], step);
        g.trip_seq++;
    }
    return 1;
}

static inline real_t max_r(real_t a, real_t b)
{
    return a > b ? a : b;
}

static inline real_t max4(const real_t v[ROTOR_N_BLADES])
{
    return max_r(max_r(abs_r(v[0]), abs_r(v[1])), max_r(abs_r(v[2]), abs_r(v[3])));
}

int limits_stage(void)
{
    if (!g.ready)
        return 0;
    const rotor_sensors_t *s = rotor_sensors();
    int over = 0;
    /* per quantity: its largest |value| (4 absolute values, 3 compares),
     * then one compare against its gate; the full check is rare */
#define LIMIT_MAX_4(v) max4(v)
#define LIMIT_MAX_1(v) abs_r(v)
#define LIMIT_CHECK(f, n, u, w, t, lo, hi) \
    { \
        const real_t m = LIMIT_MAX_##n(s->f); \
        if (m > g.gate[LIMIT_##f]) \
            over |= check(LIMIT_##f, m, (const real_t *)&s->f, s->step, !over); \
    }
    LIMITS_LIST(LIMIT_CHECK)
#undef LIMIT_CHECK
#undef LIMIT_MAX_1
#undef LIMIT_MAX_4
    if (over) {
        g.trips++;
        g.tripped = 1;
        rt_update();
    }
    return over ? EXEC_STAGE_HOLD : 0;
}

int limits_tripped(void)
{
    return g.tripped;
}

const limits_rt_t *limits_rt(void)
{
    return &g.rt;
}

void limits_reset(void)
{
    const uint32_t irq = bsp_irq_save();
    clear();
    bsp_irq_restore(irq);
}

static limit_event_t to_operator(const limit_event_t *ev)
{
    limit_event_t o = *ev;
    o.value = (float)((real_t)o.value * g.to_operator[o.id]);
    return o;
}

void limits_get_status(limits_status_t *st)
{
    const uint32_t irq = bsp_irq_save();
    st->tripped = g.tripped;
    st->trip = to_operator(&g.trip_ev);
    st->trips = g.trips;
    st->warnings = g.warnings;
    st->warning = to_operator(&g.warn_ev);
    st->trip_seq = g.trip_seq;
    st->warn_seq = g.warn_seq;
    for (unsigned q = 0; q < LIMIT_COUNT; q++) {
        st->peak[q] = (float)(g.peak[q] * g.to_operator[q]);
        st->peak_channel[q] = limit_info[q].channel + g.peak_at[q];
    }
    bsp_irq_restore(irq);
}

void limits_get_seq(uint32_t *trip_seq, uint32_t *warn_seq)
{
    *trip_seq = g.trip_seq;
    *warn_seq = g.warn_seq;
}

int limits_over(limit_event_t *ev)
{
    if (!g.ready)
        return 0;
    const rotor_sensors_t *s = rotor_sensors();
    real_t m[LIMIT_COUNT];
    uint8_t at[LIMIT_COUNT];
    scan(s, m, at);
    for (unsigned q = 0; q < LIMIT_COUNT; q++)
        if (m[q] > g.trip[q]) {
            limit_event_t r;
            event_set(&r, q, at[q], m[q], g.trip_op[q], s->step);
            *ev = to_operator(&r);
            return 1;
        }
    return 0;
}
