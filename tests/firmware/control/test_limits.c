/* test_limits.c - the safety limits (control/limits.h, docs/LIMITS.md) on
 * the host shim, driven through the control layer as the console and the
 * protocol drive them: levels as parameters (any mode, range-checked, all
 * or nothing), warning against trip, the latch and its reset, OPERATE
 * refused while tripped or over a level, the unit conversion against the
 * record, legal inputs stacked in scenario b, and the defaults quiet in the
 * standard scenarios a..d. Steps run through app_tick(), i.e. the
 * application's real stage list (LIMITS after THRUST). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "app/report.h"
#include "bsp_host.h"
#include "control/control.h"
#include "control/limits.h"
#include "control/params.h"
#include "rotor/rotor.h"

#define DEG_D 0.017453292519943295 /* rad per degree */
#define D(x) ((double)(x))

static int setup(void **state)
{
    (void)state;
    const int devnull = open("/dev/null", O_WRONLY);
    bsp_host_uart_fds(-1, devnull);
    assert_int_equal(app_init(0), CONTROL_OK); /* default limits, IC of the scenario */
    report_set(0);
    return 0;
}

static control_status_t status(void)
{
    control_status_t st;
    control_get_status(&st);
    return st;
}

static limits_status_t lstatus(void)
{
    limits_status_t st;
    limits_get_status(&st);
    return st;
}

static unsigned param_id(const char *name)
{
    const int id = param_find(control_params, control_n_params, name);
    assert_true(id >= 0);
    return (unsigned)id;
}

static float param(const char *name)
{
    float v;
    assert_int_equal(control_param_get(param_id(name), &v), CONTROL_OK);
    return v;
}

static int set(const char *name, float v)
{
    return control_param_set(param_id(name), v);
}

static void scenario(const char *name)
{
    if (status().mode != EXEC_MODE_IC)
        assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
    assert_int_equal(control_select_scenario(scenario_find(name)), CONTROL_OK);
}

static void steps(unsigned n)
{
    for (unsigned i = 0; i < n; i++) {
        app_tick();
        app_poll();
    }
}

/* Every level as the parameter table shows it (18 values). */
static void all_levels(float out[2 * LIMIT_COUNT])
{
    for (unsigned i = 0; i < LIMIT_COUNT; i++) {
        out[2 * i] = limits_get_level(i, 0);
        out[2 * i + 1] = limits_get_level(i, 1);
    }
}

/* The documented defaults (docs/LIMITS.md), each a parameter of its own,
 * with its unit; the two rate limits in deg/s with the physical defaults of
 * rotor_config_default (2 deg/s shaft, 50 deg/s pitch). */
static void test_defaults_as_parameters(void **state)
{
    (void)state;
    static const struct {
        const char *name, *unit;
        float warn, trip;
    } want[] = {
        { "m_flap", "N m", 310, 390 },     { "m_lag", "N m", 490, 610 },
        { "m_tor", "N m", 11, 14 },        { "f_link", "N", 310, 390 },
        { "tip_flap", "m", 0.20f, 0.25f }, { "tip_lag", "m", 0.084f, 0.10f },
        { "tip_tor", "deg", 4.2f, 5.3f },  { "pitch", "deg", 15, 19 },
        { "power", "W", 97000, 120000 },
    };
    assert_int_equal(sizeof want / sizeof want[0], LIMIT_COUNT);
    for (unsigned i = 0; i < LIMIT_COUNT; i++) {
        char n[40];
        assert_string_equal(limit_info[i].name, want[i].name);
        snprintf(n, sizeof n, "limit_%s_warn", want[i].name);
        assert_true(param(n) == want[i].warn);
        assert_string_equal(control_params[param_id(n)].unit, want[i].unit);
        assert_int_equal(control_params[param_id(n)].flags & PARAM_IC, 0); /* any mode */
        snprintf(n, sizeof n, "limit_%s_trip", want[i].name);
        assert_true(param(n) == want[i].trip);
        assert_string_equal(control_params[param_id(n)].unit, want[i].unit);
    }
    assert_string_equal(control_params[param_id("rate_pitch")].unit, "deg/s");
    assert_string_equal(control_params[param_id("rate_alpha_s")].unit, "deg/s");
    assert_true(fabs(D(param("rate_pitch")) - 50.0) < 1e-4);
    assert_true(fabs(D(param("rate_alpha_s")) - 2.0) < 1e-5);
}

/* rate_pitch in deg/s reaches the model in rad/s: 100 deg/s is 1.745 rad/s
 * (independent: the factor pi/180 written here); out of range refused. */
static void test_rates_in_deg_per_s(void **state)
{
    (void)state;
    scenario("b");
    assert_int_equal(set("rate_pitch", 100.0f), CONTROL_OK);
    assert_true(fabs((double)status().cfg.rates.pitch - 100.0 * DEG_D) < 1e-6);
    assert_true(fabs(D(param("rate_pitch")) - 100.0) < 1e-4);
    const rotor_config_t before = status().cfg;
    assert_int_equal(set("rate_pitch", 600.0f), CONTROL_E_RANGE); /* > 570 deg/s */
    assert_int_equal(set("rate_alpha_s", 0.01f), CONTROL_E_RANGE);
    const rotor_config_t after = status().cfg;
    assert_memory_equal(&before, &after, sizeof before);
    assert_int_equal(set("rate_pitch", 50.0f), CONTROL_OK);
    assert_true(fabs((double)status().cfg.rates.pitch - 50.0 * DEG_D) < 1e-6);
}

/* A level out of its range, not a number, a warning above its trip or a
 * trip below its warning: refused, and nothing changed - no level, no
 * configuration, no mode. Levels are set in any mode, OPERATE included. */
static void test_bad_levels_change_nothing(void **state)
{
    (void)state;
    scenario("b");
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    float before[2 * LIMIT_COUNT], after[2 * LIMIT_COUNT];
    all_levels(before);
    const rotor_config_t cfg = status().cfg;
    assert_int_equal(set("limit_pitch_trip", 0.1f), CONTROL_E_RANGE);  /* below 0.5 deg */
    assert_int_equal(set("limit_pitch_trip", 91.0f), CONTROL_E_RANGE); /* above 90 deg */
    assert_int_equal(set("limit_power_trip", NAN), CONTROL_E_RANGE);
    assert_int_equal(set("limit_power_trip", INFINITY), CONTROL_E_RANGE);
    assert_int_equal(set("limit_m_flap_warn", 400.0f), CONTROL_E_RANGE); /* above its trip */
    assert_int_equal(set("limit_m_flap_trip", 300.0f), CONTROL_E_RANGE); /* below its warning */
    all_levels(after);
    assert_memory_equal(before, after, sizeof before);
    const rotor_config_t cfg_after = status().cfg;
    assert_memory_equal(&cfg, &cfg_after, sizeof cfg);
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    /* a good one, in OPERATE, takes effect without an IC */
    const uint32_t step = rotor_sensors()->step;
    steps(3);
    assert_int_equal(set("limit_m_flap_trip", 500.0f), CONTROL_OK);
    assert_true(param("limit_m_flap_trip") == 500.0f);
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_true(rotor_sensors()->step == step + 3); /* no IC: the step count runs on */
    assert_int_equal(set("limit_m_flap_trip", 390.0f), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
}

/* The unit assumption. Hover at 8 deg collective and no cyclic (scenario
 * a): every blade's root pitch is exactly the collective (the twist is zero
 * at 0.75 R, docs/ROTOR.md), so the pitch peak, read back in the operator's
 * deg, must be 8 deg to float rounding (1e-4 deg) whether the record
 * carries rad or deg. The other quantities against the documented hover
 * (docs/ROTOR.md, scenario a): power 56.8 kW, tip flap 5.1 mm, elastic tip
 * torsion -1.96 deg, in the levels' units (W, m, deg) - within a factor
 * 1.5, which a slip of a unit factor (1000, 57.3) cannot meet. It fails if the record's unit and the levels'
 * conversion disagree. */
static void test_units_against_the_record(void **state)
{
    (void)state;
    scenario("a");
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(1);
    limits_status_t ls = lstatus();
    assert_true(fabs(D(ls.peak[LIMIT_pitch]) - 8.0) < 1e-4);
    assert_true(D(ls.peak[LIMIT_power]) > 56.8e3 / 1.5 && D(ls.peak[LIMIT_power]) < 56.8e3 * 1.5);
    assert_true(D(ls.peak[LIMIT_tip_flap]) > 5.1e-3 / 1.5 &&
                D(ls.peak[LIMIT_tip_flap]) < 5.1e-3 * 1.5);
    assert_true(D(ls.peak[LIMIT_tip_tor]) > 1.96 / 1.5 && D(ls.peak[LIMIT_tip_tor]) < 1.96 * 1.5);
    /* and the comparison itself: a trip level just under 8 deg trips, one
     * just over does not (levels converted once, the step compares) */
    assert_int_equal(set("limit_pitch_warn", 7.99f), CONTROL_OK);
    assert_int_equal(set("limit_pitch_trip", 8.01f), CONTROL_OK);
    steps(5);
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_int_equal(set("limit_pitch_trip", 7.995f), CONTROL_OK);
    steps(LIMITS_TRIP_STEPS);
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    ls = lstatus();
    assert_true(ls.tripped);
    assert_true(fabs(D(ls.trip.value) - 8.0) < 1e-4);
    assert_true(ls.trip.level == 7.995f);
}

/* Over a warning level: counted once per crossing, the channel kept, the
 * model runs on. */
static void test_warning_counts_and_runs_on(void **state)
{
    (void)state;
    scenario("a"); /* 8 deg on every blade */
    assert_int_equal(set("limit_pitch_warn", 7.5f), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(120);
    limits_status_t ls = lstatus();
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_false(ls.tripped);
    assert_int_equal(ls.warnings, 1); /* crossed once, stayed over */
    assert_int_equal(ls.warning.id, LIMIT_pitch);
    assert_string_equal(rotor_sensor_info[ls.warning.channel].name, "pitch1");
    assert_true(fabs(D(ls.warning.value) - 8.0) < 1e-4);
    assert_true(ls.warning.level == 7.5f);
    assert_int_equal(limits_rt()->state, 1);
    assert_int_equal(limits_rt()->channel, ls.warning.channel);
    /* back under and over again: a second crossing */
    assert_int_equal(set("limit_pitch_warn", 8.5f), CONTROL_OK);
    steps(2);
    assert_int_equal(set("limit_pitch_warn", 7.5f), CONTROL_OK);
    steps(2);
    assert_int_equal(lstatus().warnings, 2);
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_int_equal(status().fault, 0);
}

/* Persistence: a 1 deg step of the external pitch makes one-step spikes of
 * the root torsion moment (the pitch-acceleration doublet, pitch.h) well
 * over 10 N m while its steady value in scenario b is 7..9 N m (measured
 * here: 13 N m in one step). With the trip level at 10 N m that spike is
 * a warning, not a trip; a level under the steady value trips after
 * LIMITS_TRIP_STEPS steps. */
static void test_one_step_spike_warns_without_trip(void **state)
{
    (void)state;
    scenario("b");
    assert_int_equal(set("limit_m_tor_warn", 9.5f), CONTROL_OK);
    assert_int_equal(set("limit_m_tor_trip", 10.0f), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(120);
    assert_int_equal(lstatus().warnings, 0);
    pitch_in_t in;
    control_get_inputs(&in);
    for (int k = 0; k < ROTOR_N_BLADES; k++)
        in.dtheta[k] = (real_t)(-1.0 * DEG_D);
    assert_int_equal(control_set_inputs(&in), CONTROL_OK);
    double m_tor_max = 0.0;
    for (unsigned i = 0; i < 60; i++) {
        steps(1);
        for (int k = 0; k < ROTOR_N_BLADES; k++)
            m_tor_max = fmax(m_tor_max, fabs(D(rotor_sensors()->m_tor[k])));
    }
    const limits_status_t ls = lstatus();
    assert_true(m_tor_max > 10.0); /* the spike was over the trip level */
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_false(ls.tripped);
    assert_true(ls.warnings >= 1); /* m_tor, and f_link = m_tor / horn with it */
    assert_true(ls.warning.id == LIMIT_m_tor || ls.warning.id == LIMIT_f_link);
    /* a level under the steady torsion moment: a trip */
    assert_int_equal(set("limit_m_tor_warn", 1.0f), CONTROL_OK);
    assert_int_equal(set("limit_m_tor_trip", 2.0f), CONTROL_OK);
    steps(LIMITS_TRIP_STEPS);
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    assert_int_equal(lstatus().trip.id, LIMIT_m_tor);
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
}

/* A trip: HOLD at the end of the step, no fault; the channel, value, level
 * and step latched; OPERATE refused while latched (TRIPPED), and after
 * `limits reset` while the held record is still over (OVER_LIMIT), with the
 * mode left in HOLD; a higher level lets it go on. IC clears the latch. */
static void test_trip_latch_reset_and_refusal(void **state)
{
    (void)state;
    scenario("a");
    assert_int_equal(set("limit_pitch_warn", 7.0f), CONTROL_OK);
    assert_int_equal(set("limit_pitch_trip", 7.9f), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(LIMITS_TRIP_STEPS - 1); /* over, but not yet for long enough */
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_false(lstatus().tripped);
    steps(1);
    control_status_t st = status();
    assert_int_equal(st.mode, EXEC_MODE_HOLD);
    assert_int_equal(st.fault, 0); /* a limit is not a fault */
    limits_status_t ls = lstatus();
    assert_true(ls.tripped);
    assert_int_equal(ls.trips, 1);
    assert_int_equal(ls.trip.id, LIMIT_pitch);
    assert_string_equal(rotor_sensor_info[ls.trip.channel].name, "pitch1");
    assert_true(fabs(D(ls.trip.value) - 8.0) < 1e-4);
    assert_true(ls.trip.level == 7.9f);
    assert_int_equal(ls.trip.step, LIMITS_TRIP_STEPS);
    assert_int_equal(limits_rt()->state, 2);
    assert_true(fabs((double)limits_rt()->value - 8.0) < 1e-4);
    /* HOLD: frozen, the latch stays */
    steps(10);
    assert_int_equal(rotor_sensors()->step, LIMITS_TRIP_STEPS);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_E_TRIPPED);
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    /* cleared, but the held record is still over the level */
    limits_reset();
    assert_false(lstatus().tripped);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_E_OVER_LIMIT);
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    limit_event_t ev;
    assert_int_equal(limits_over(&ev), 1);
    assert_string_equal(rotor_sensor_info[ev.channel].name, "pitch1");
    /* raised: OPERATE again, from the held state */
    assert_int_equal(set("limit_pitch_trip", 8.5f), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(5);
    assert_int_equal(status().mode, EXEC_MODE_OPERATE);
    assert_int_equal(rotor_sensors()->step, LIMITS_TRIP_STEPS + 5);
    /* trip again; going to IC clears the latch */
    assert_int_equal(set("limit_pitch_trip", 7.9f), CONTROL_OK);
    steps(LIMITS_TRIP_STEPS);
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    assert_true(lstatus().tripped);
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
    assert_false(lstatus().tripped);
    assert_int_equal(lstatus().trips, 0);
}

/* The case: every input at a legal value, stacked - collective 20
 * deg, cyclic 15 deg both ways, four harmonics of 5 deg phased to add up at
 * psi = 45 deg, external pitch +5 deg on every blade - in scenario b through
 * control_set_inputs, as the console and protocol give them. With the
 * default limits they trip as soon as the persistence allows (over from the
 * first step that carries them), reported with the channel; root pitch stays far from 51 deg and the power far from
 * 1 MW in every published record. With every limit at its largest level
 * the same inputs drive the root pitch past 51 deg within 5 revolutions
 * (the collective and cyclic slew at 50 deg/s):
 * that is what the limits stop. */
static void stack_inputs(void)
{
    pitch_in_t in;
    control_get_inputs(&in);
    in.target.theta_0 = (real_t)(20.0 * DEG_D);
    in.target.theta_1c = (real_t)(15.0 * DEG_D);
    in.target.theta_1s = (real_t)(15.0 * DEG_D);
    for (unsigned i = 0; i < PITCH_MAX_HARMONICS; i++) {
        in.harmonic[i].order = 2 + i;
        in.harmonic[i].amplitude = (real_t)(5.0 * DEG_D);
        in.harmonic[i].phase = (real_t)(fmod(45.0 * (2 + i), 360.0) * DEG_D);
    }
    for (int k = 0; k < ROTOR_N_BLADES; k++)
        in.dtheta[k] = (real_t)(5.0 * DEG_D);
    assert_int_equal(control_set_inputs(&in), CONTROL_OK); /* legal, every one */
}

/* Largest |root pitch| (deg) and |power| (kW) of the record, via the
 * limits' own peaks would be circular: read the record, in its catalog
 * unit, here. */
static double record_pitch_deg(void)
{
    const rotor_sensors_t *s = rotor_sensors();
    const double k = strcmp(rotor_sensor_info[ROTOR_SI_pitch].unit, "deg") == 0 ? 1.0 : 1.0 / DEG_D;
    double m = 0.0;
    for (int b = 0; b < ROTOR_N_BLADES; b++)
        m = fmax(m, fabs((double)s->pitch[b]) * k);
    return m;
}

static double record_power_kw(void)
{
    const double k = strcmp(rotor_sensor_info[ROTOR_SI_power].unit, "kW") == 0 ? 1.0 : 1e-3;
    return fabs((double)rotor_sensors()->power) * k;
}

/* |channel| of the record in the operator unit of its limit: the test's
 * own table of unit factors, read from the catalog's unit string. */
static double record_operator(int channel)
{
    static const struct {
        const char *rec, *op;
        double k;
    } conv[] = { { "N m", "N m", 1.0 }, { "N", "N", 1.0 },           { "m", "m", 1.0 },
                 { "mm", "m", 1e-3 },   { "rad", "deg", 1 / DEG_D }, { "deg", "deg", 1.0 },
                 { "W", "W", 1.0 },     { "kW", "W", 1e3 } };
    real_t v[ROTOR_SENSOR_COUNT];
    rotor_sensors_to_array(rotor_sensors(), v);
    const char *rec = rotor_sensor_info[channel].unit;
    const char *op = NULL;
    for (unsigned i = 0; i < LIMIT_COUNT; i++)
        if (channel >= limit_info[i].channel && channel < limit_info[i].channel + limit_info[i].n)
            op = limit_info[i].unit;
    assert_non_null(op);
    for (unsigned i = 0; i < sizeof conv / sizeof conv[0]; i++)
        if (!strcmp(conv[i].rec, rec) && !strcmp(conv[i].op, op))
            return fabs(D(v[channel])) * conv[i].k;
    fail_msg("no conversion %s -> %s", rec, op);
    return 0.0;
}

static void test_stacked_inputs_trip_in_scenario_b(void **state)
{
    (void)state;
    scenario("b");
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(60);
    assert_int_equal(lstatus().warnings, 0);
    const uint32_t before = rotor_sensors()->step;
    stack_inputs();
    double pitch_max = 0.0, power_max = 0.0;
    unsigned n = 0;
    while (status().mode == EXEC_MODE_OPERATE && n < 120) {
        steps(1);
        n++;
        pitch_max = fmax(pitch_max, record_pitch_deg());
        power_max = fmax(power_max, record_power_kw());
    }
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    assert_int_equal(n, LIMITS_TRIP_STEPS); /* over from the first step that carries them */
    limits_status_t ls = lstatus();
    assert_true(ls.tripped);
    assert_int_equal(ls.trip.step, before + LIMITS_TRIP_STEPS);
    assert_true(ls.trip.value > ls.trip.level);
    print_message("stacked inputs: trip %s = %.3f > %.3f %s at step %u (root pitch %.2f deg, "
                  "power %.1f kW)\n",
                  rotor_sensor_info[ls.trip.channel].name, (double)ls.trip.value,
                  (double)ls.trip.level, limit_info[ls.trip.id].unit, (unsigned)ls.trip.step,
                  pitch_max, power_max);
    /* the channel reported is one of its quantity's and carries that value
     * in the held record */
    const limit_info_t *q = &limit_info[ls.trip.id];
    assert_true(ls.trip.channel >= q->channel && ls.trip.channel < q->channel + q->n);
    assert_true(fabs(D(ls.trip.value) - record_operator(ls.trip.channel)) <
                1e-5 * D(ls.trip.value));
    /* held: nothing moves on towards 51 deg or 1 MW */
    steps(600);
    assert_true(pitch_max < 51.0 && record_pitch_deg() < 51.0);
    assert_true(power_max < 1000.0 && record_power_kw() < 1000.0);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_E_TRIPPED);

    /* the same with every limit at its largest level: it gets there */
    scenario("b");
    for (unsigned i = 0; i < control_n_params; i++)
        if (control_params[i].kind == PARAM_K_LIMIT && strstr(control_params[i].name, "_trip"))
            assert_int_equal(control_param_set(i, control_params[i].max), CONTROL_OK);
    for (unsigned i = 0; i < control_n_params; i++)
        if (control_params[i].kind == PARAM_K_LIMIT && strstr(control_params[i].name, "_warn"))
            assert_int_equal(control_param_set(i, control_params[i].max), CONTROL_OK);
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    steps(60);
    stack_inputs();
    pitch_max = 0.0;
    for (unsigned i = 0; i < 300 && status().mode == EXEC_MODE_OPERATE; i++) {
        steps(1);
        pitch_max = fmax(pitch_max, record_pitch_deg());
    }
    print_message("stacked inputs, limits at their maxima: root pitch reaches %.1f deg\n",
                  pitch_max);
    assert_true(pitch_max > 51.0);
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
}

/* The slow way there: only the rate-limited inputs (collective 20 deg,
 * cyclic 15 deg both ways: legal, slewing at 50 deg/s, no step for the
 * torsion to see). A limit trips on the way, long before 51 deg or 1 MW;
 * the channel is reported, and the record at the trip is over its level. */
static void test_slewed_inputs_trip_on_the_way(void **state)
{
    (void)state;
    scenario("b");
    assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
    pitch_in_t in;
    control_get_inputs(&in);
    in.target.theta_0 = (real_t)(20.0 * DEG_D);
    in.target.theta_1c = (real_t)(15.0 * DEG_D);
    in.target.theta_1s = (real_t)(15.0 * DEG_D);
    assert_int_equal(control_set_inputs(&in), CONTROL_OK);
    double pitch_max = 0.0, power_max = 0.0;
    unsigned n = 0;
    while (status().mode == EXEC_MODE_OPERATE && n < 1050) {
        steps(1);
        n++;
        pitch_max = fmax(pitch_max, record_pitch_deg());
        power_max = fmax(power_max, record_power_kw());
    }
    const limits_status_t ls = lstatus();
    assert_int_equal(status().mode, EXEC_MODE_HOLD);
    assert_true(ls.tripped);
    assert_true(ls.warnings >= 1); /* warned on the way */
    print_message("slewed inputs: trip %s = %.3f > %.3f %s after %u steps (root pitch %.2f deg, "
                  "power %.1f kW)\n",
                  rotor_sensor_info[ls.trip.channel].name, D(ls.trip.value), D(ls.trip.level),
                  limit_info[ls.trip.id].unit, n, pitch_max, power_max);
    assert_true(fabs(D(ls.trip.value) - record_operator(ls.trip.channel)) <
                1e-5 * D(ls.trip.value));
    assert_true(D(ls.trip.value) > D(ls.trip.level));
    assert_true(pitch_max < 51.0 && power_max < 1000.0);
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
}

/* The defaults stay quiet where the model is meant to run: each standard
 * scenario for 40 revolutions from its IC (a: with its collective step at
 * 10 rev) - no trip, no warning. (REGRESSION of the defaults against the
 * model: the margins are docs/LIMITS.md's; golden runs must not trip.) */
static void test_defaults_quiet_in_scenarios(void **state)
{
    (void)state;
    static const char *const names[] = { "a", "b", "c", "d" };
    for (unsigned i = 0; i < 4; i++) {
        scenario(names[i]);
        assert_int_equal(control_set_mode(EXEC_MODE_OPERATE), CONTROL_OK);
        steps(40 * status().steps_per_rev);
        const limits_status_t ls = lstatus();
        assert_int_equal(status().mode, EXEC_MODE_OPERATE);
        assert_false(ls.tripped);
        assert_int_equal(ls.trips, 0);
        assert_int_equal(ls.warnings, 0);
        for (unsigned q = 0; q < LIMIT_COUNT; q++)
            assert_true(ls.peak[q] < limits_get_level(q, 0));
    }
    assert_int_equal(control_set_mode(EXEC_MODE_IC), CONTROL_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_defaults_as_parameters, setup),
        cmocka_unit_test_setup(test_rates_in_deg_per_s, setup),
        cmocka_unit_test_setup(test_bad_levels_change_nothing, setup),
        cmocka_unit_test_setup(test_units_against_the_record, setup),
        cmocka_unit_test_setup(test_warning_counts_and_runs_on, setup),
        cmocka_unit_test_setup(test_one_step_spike_warns_without_trip, setup),
        cmocka_unit_test_setup(test_trip_latch_reset_and_refusal, setup),
        cmocka_unit_test_setup(test_stacked_inputs_trip_in_scenario_b, setup),
        cmocka_unit_test_setup(test_slewed_inputs_trip_on_the_way, setup),
        cmocka_unit_test_setup(test_defaults_quiet_in_scenarios, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
