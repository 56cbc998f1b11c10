/* limits.h - the test stand's safety limits (docs/LIMITS.md): for each
 * limited quantity of the step's sensor record a warning level and a trip
 * level on |value|, over the four blades where the quantity is per blade.
 *
 *   warning  counted (once per crossing of the warning level by the
 *            quantity's largest blade value) with its channel; the model
 *            runs on.
 *   trip     a quantity over its trip level in LIMITS_TRIP_STEPS steps in
 *            a row: the LIMITS stage asks the executive for HOLD
 *            (EXEC_STAGE_HOLD: the rest of the step runs, HOLD at its end,
 *            inside the step interrupt) and latches the channel, value,
 *            level and step of the first trip. The latch holds until limits_reset() (console
 *            `limits reset`) or an IC; the control layer refuses OPERATE
 *            while it is latched, and while the held record is still over a
 *            trip level.
 *
 * Units. The levels are set and reported in the operator's unit of each
 * quantity (LIMITS_LIST: N m, N, mm, deg, kW). The step compares against
 * the record in the record's own catalog unit (rotor_sensor_info[].unit):
 * limits_init() reads that unit for each quantity and a level is converted
 * once, when it is set, by the ratio of the two units (no divide, no unit
 * assumption in the step). A catalog unit the module does not know, or of
 * another dimension, fails limits_init() (and so control_init()): a unit
 * change of the record cannot silently shift a limit by a factor 57.3.
 *
 * The step's part (limits_stage) is constant work: 33 absolute values and
 * compares, no divide. Everything else is background. */
#ifndef RTROTOR_LIMITS_H
#define RTROTOR_LIMITS_H

#include <stdint.h>

#include "core/real.h"

/* A trip needs this many consecutive steps over the trip level (2.9 ms at
 * 1050 Hz). A step command of the collective or the external pitch makes a
 * one-step pitch-acceleration doublet (pitch.h) that shows in the root
 * torsion moment and the pitch-link force as isolated one-step spikes (a
 * 1 deg external step: 13 N m for one step against 8 N m steady): a load
 * monitor that tripped on one sample would trip on every such command.
 * Real monitors filter or debounce their strain-gauge channels for the
 * same reason. Warnings count from the first step over. */
#define LIMITS_TRIP_STEPS 3u

/* X(field of rotor_sensors_t, values (4 per blade, 1), operator unit,
 *   default warn, default trip, smallest and largest settable level).
 * Defaults: 1.2 and 1.5 times the largest |value| met over the documented
 * operating envelope, two significant digits (docs/LIMITS.md). */
/* clang-format off */
#define LIMITS_LIST(X)                                                        \
    X(m_flap,   4, "N m", 310.0f, 390.0f, 1.0f,  5000.0f)  /* root flap moment */    \
    X(m_lag,    4, "N m", 490.0f, 610.0f, 1.0f,  5000.0f)  /* root lag moment */     \
    X(m_tor,    4, "N m", 11.0f,  14.0f,  0.1f,  500.0f)   /* root torsion moment */ \
    X(f_link,   4, "N",   310.0f, 390.0f, 1.0f,  20000.0f) /* pitch-link force */    \
    X(tip_flap, 4, "m",   0.20f,  0.25f,  0.001f, 2.0f)    /* tip deflections */     \
    X(tip_lag,  4, "m",   0.084f, 0.10f,  0.001f, 2.0f)                              \
    X(tip_tor,  4, "deg", 4.2f,   5.3f,   0.1f,  90.0f)                              \
    X(pitch,    4, "deg", 15.0f,  19.0f,  0.5f,  90.0f)    /* root pitch */          \
    X(power,    1, "W",   97000.0f, 120000.0f, 1000.0f, 5.0e6f) /* rotor power */
/* clang-format on */

typedef enum {
#define LIMIT_ID(f, n, u, w, t, lo, hi) LIMIT_##f,
    LIMITS_LIST(LIMIT_ID)
#undef LIMIT_ID
        LIMIT_COUNT
} limit_id_t;

typedef struct {
    const char *name; /* the record's field: m_flap ... power */
    const char *unit; /* the operator's unit of the levels */
    uint8_t channel;  /* catalog id of the first value (blade 1) */
    uint8_t n;        /* values: 4 (one per blade) or 1 */
    float warn, trip; /* defaults, operator unit */
} limit_info_t;
extern const limit_info_t limit_info[LIMIT_COUNT];

/* Defaults; each quantity's record unit from the catalog; nothing latched.
 * 0, or -1 if a record unit is unknown or of another dimension (that
 * quantity's levels are then 0, so it would trip at once: the caller must
 * not start). Background. */
int limits_init(void);

/* Level of quantity id, warning (trip 0) or trip (trip 1), operator unit.
 * set: a warning level above its trip level, or a trip level below its
 * warning level, is refused (-1, nothing changed); the range is the
 * parameter table's (control/params.c). Any mode. 0 or -1. */
int limits_set_level(unsigned id, int trip, float v);
float limits_get_level(unsigned id, int trip);

/* The LIMITS stage (after THRUST): 0, or EXEC_STAGE_HOLD when a quantity
 * trips. Before limits_init() it checks nothing (a harness that drives the
 * stage list without the control layer). */
int limits_stage(void);

/* 1 while a trip is latched. */
int limits_tripped(void);

/* Clear the latched trip, the counters and the peaks (console `limits
 * reset`, every IC). Any mode. */
void limits_reset(void);

/* One crossing: the channel (catalog id), its |value| and the level it
 * crossed, operator unit of quantity `id`, at record step `step`. */
typedef struct {
    int channel; /* -1: none */
    unsigned id; /* limit_id_t */
    float value, level;
    uint32_t step;
} limit_event_t;

typedef struct {
    int tripped;             /* a trip is latched */
    limit_event_t trip;      /* the first trip since the reset */
    uint32_t trips;          /* steps that were over a trip level */
    uint32_t warnings;       /* warning-level crossings */
    limit_event_t warning;   /* the latest */
    float peak[LIMIT_COUNT]; /* largest |value| since the reset, operator unit */
    int peak_channel[LIMIT_COUNT];
    uint32_t trip_seq, warn_seq; /* trips latched, warnings: since start, never reset */
} limits_status_t;
void limits_get_status(limits_status_t *st);
/* The two sequence numbers alone (no masking: for a reader that polls). */
void limits_get_seq(uint32_t *trip_seq, uint32_t *warn_seq);

/* Is the current sensor record over a trip level? 1 and the first such
 * quantity in LIMITS_LIST order, or 0. Background (the held record in HOLD). */
int limits_over(limit_event_t *ev);

/* The step's view for telemetry (step interrupt, after the LIMITS stage):
 * state 0 nothing since the reset, 1 a warning, 2 tripped; the channel of
 * the latched trip or else of the latest warning (-1 none); its |value| and
 * the level it crossed in the operator unit of its quantity (that of the
 * limit_<quantity>_* parameters: N m, N, mm, deg, kW). */
typedef struct {
    uint8_t state;
    int16_t channel;
    real_t value, level;
    uint32_t warnings;
} limits_rt_t;
const limits_rt_t *limits_rt(void);

#endif
