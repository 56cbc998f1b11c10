/* params.c - the model's parameter table and its access (see params.h). */
#include "control/params.h"

#include <string.h>

#include "control/control.h"
#include "control/limits.h"
#include "core/consts.h"
#include "core/real.h"

/* clang-format off */
#define CFG(field) ((uint16_t)offsetof(rotor_config_t, field))
#define SIZE(field) ((uint8_t)sizeof(((rotor_config_t *)0)->field))
#define REAL(n, u, lo, hi, field) { n, u, lo, hi, PARAM_IC, PARAM_K_REAL, 0, CFG(field) }
#define INT(n, u, lo, hi, field) \
    { n, u, lo, hi, PARAM_IC | PARAM_INT, PARAM_K_INT, SIZE(field), CFG(field) }
/* stored in rad/s (rotor_config_t), presented in deg/s like every operator angle */
#define DEG(n, u, lo, hi, field) { n, u, lo, hi, PARAM_IC, PARAM_K_REAL_DEG, 0, CFG(field) }
/* two per limited quantity, settable in any mode (docs/LIMITS.md) */
#define LIMIT_PARAMS(f, nv, u, w, t, lo, hi) \
    { "limit_" #f "_warn", u, lo, hi, 0, PARAM_K_LIMIT, 0, 2 * LIMIT_##f }, \
    { "limit_" #f "_trip", u, lo, hi, 0, PARAM_K_LIMIT, 0, 2 * LIMIT_##f + 1 },

const param_t control_params[] = {
    { "rpm", "rpm", (float)ROTOR_RPM_MIN, (float)ROTOR_RPM_MAX, PARAM_IC | PARAM_INT, PARAM_K_RPM, 0, 0 },
    { "steps_per_rev", "1", 60.0f, 240.0f, PARAM_IC | PARAM_INT, PARAM_K_STEPS, 0, 0 },
    { "scenario", "1", 0.0f, 3.0f, PARAM_IC | PARAM_INT, PARAM_K_SCENARIO, 0, 0 },   /* 0..3 = a..d */
    REAL("zeta", "1", 0.0f, 0.2f, zeta),
    REAL("tau_inflow", "s", 0.01f, 5.0f, tau_inflow),
    REAL("rho", "kg/m^3", 0.5f, 1.5f, rho),
    REAL("temperature", "K", 200.0f, 330.0f, temperature),
    REAL("rate_v_tunnel", "m/s^2", 0.1f, 100.0f, rates.v_tunnel),
    DEG("rate_alpha_s", "deg/s", 0.05f, 57.0f, rates.alpha_s),
    DEG("rate_pitch", "deg/s", 0.05f, 570.0f, rates.pitch),
    REAL("pitch_horn", "m", 0.01f, 0.5f, pitch_horn),
    INT("inflow_type", "1", 0.0f, 1.0f, inflow_type),   /* 0 Type III, 1 Type I */
    INT("aero_on", "1", 0.0f, 1.0f, aero_on),
    LIMITS_LIST(LIMIT_PARAMS)
};
/* clang-format on */
const unsigned control_n_params = sizeof control_params / sizeof control_params[0];

int param_check(const param_t *p, float v)
{
    if (!(v >= p->min && v <= p->max)) /* also NaN */
        return -1;
    if ((p->flags & PARAM_INT) && v != (float)(int32_t)v)
        return -1;
    if (p->kind == PARAM_K_STEPS && !rotor_steps_per_rev_valid((unsigned)v))
        return -1;
    return 0;
}

int param_find(const param_t *table, unsigned n, const char *name)
{
    for (unsigned i = 0; i < n; i++)
        if (strcmp(table[i].name, name) == 0)
            return (int)i;
    return -1;
}

/* Little-endian integer members of 1, 2 or 4 bytes (target and host). */
static int32_t int_read(const unsigned char *at, unsigned size)
{
    if (size == 1) {
        int8_t v;
        memcpy(&v, at, 1);
        return v;
    }
    if (size == 2) {
        int16_t v;
        memcpy(&v, at, 2);
        return v;
    }
    int32_t v;
    memcpy(&v, at, 4);
    return v;
}

static void int_write(unsigned char *at, unsigned size, int32_t v)
{
    if (size == 1) {
        const int8_t x = (int8_t)v;
        memcpy(at, &x, 1);
    } else if (size == 2) {
        const int16_t x = (int16_t)v;
        memcpy(at, &x, 2);
    } else {
        memcpy(at, &v, 4);
    }
}

/* By name: host_sim configures a copy of a scenario with the operator's
 * inputs in place of the initial ones (control_configure), still that
 * scenario for its events and its name. */
static unsigned scenario_index(const scenario_t *sc)
{
    for (unsigned i = 0; sc != NULL && i < scenario_count; i++)
        if (&scenario_list[i] == sc || strcmp(scenario_list[i].name, sc->name) == 0)
            return i;
    return 0;
}

int control_param_get(unsigned id, float *v)
{
    if (id >= control_n_params)
        return CONTROL_E_UNKNOWN;
    const param_t *p = &control_params[id];
    control_status_t st;
    control_get_status(&st);
    const unsigned char *cfg = (const unsigned char *)&st.cfg;
    switch ((param_kind_t)p->kind) {
    case PARAM_K_REAL:
    case PARAM_K_REAL_DEG: {
        real_t x;
        memcpy(&x, cfg + p->offset, sizeof x);
        *v = (float)(p->kind == PARAM_K_REAL_DEG ? x * RT_PER_DEG : x);
        return CONTROL_OK;
    }
    case PARAM_K_LIMIT:
        *v = limits_get_level(p->offset / 2u, (p->offset & 1u) != 0);
        return CONTROL_OK;
    case PARAM_K_INT: *v = (float)int_read(cfg + p->offset, p->size); return CONTROL_OK;
    case PARAM_K_RPM: *v = (float)st.rpm; return CONTROL_OK;
    case PARAM_K_STEPS: *v = (float)st.steps_per_rev; return CONTROL_OK;
    case PARAM_K_SCENARIO: *v = (float)scenario_index(st.scenario); return CONTROL_OK;
    case PARAM_K_OWNER: break;
    }
    return CONTROL_E_UNKNOWN;
}

int control_param_set(unsigned id, float v)
{
    if (id >= control_n_params)
        return CONTROL_E_UNKNOWN;
    const param_t *p = &control_params[id];
    if (param_check(p, v) != 0)
        return CONTROL_E_RANGE;
    control_status_t st;
    control_get_status(&st);
    if ((p->flags & PARAM_IC) && st.mode != EXEC_MODE_IC)
        return CONTROL_E_IC_ONLY;
    unsigned char *cfg = (unsigned char *)&st.cfg;
    switch ((param_kind_t)p->kind) {
    case PARAM_K_REAL:
    case PARAM_K_REAL_DEG: {
        const real_t x = p->kind == PARAM_K_REAL_DEG ? (real_t)v * RT_DEG : (real_t)v;
        memcpy(cfg + p->offset, &x, sizeof x);
        return control_reconfigure(&st.cfg);
    }
    case PARAM_K_LIMIT:
        return limits_set_level(p->offset / 2u, (p->offset & 1u) != 0, v) == 0 ? CONTROL_OK
                                                                               : CONTROL_E_RANGE;
    case PARAM_K_INT:
        int_write(cfg + p->offset, p->size, (int32_t)v);
        return control_reconfigure(&st.cfg);
    case PARAM_K_RPM: return control_set_rotor((uint32_t)v, st.steps_per_rev);
    case PARAM_K_STEPS: return control_set_rotor(st.rpm, (uint32_t)v);
    case PARAM_K_SCENARIO: return control_select_scenario(&scenario_list[(unsigned)v]);
    case PARAM_K_OWNER: break;
    }
    return CONTROL_E_UNKNOWN;
}
