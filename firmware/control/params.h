/* params.h - named, typed parameters: one table entry each (name, unit,
 * range, flags, where the value lives), so a parser needs no switch. The
 * model's IC-time parameters are control_params[]; another owner (the
 * protocol's own settings) keeps a table of the same type. */
#ifndef RTROTOR_PARAMS_H
#define RTROTOR_PARAMS_H

#include <stddef.h>
#include <stdint.h>

enum {
    PARAM_IC = 1u,  /* settable in IC mode only (the IC is re-run); without it: any mode */
    PARAM_INT = 2u, /* a whole number */
};

/* Where the value lives. */
typedef enum {
    PARAM_K_REAL,     /* real_t member of rotor_config_t at `offset` */
    PARAM_K_REAL_DEG, /* the same member in rad (or rad/s), presented in deg (deg/s) */
    PARAM_K_LIMIT,    /* safety limit (control/limits.h): offset = 2 x limit id + 1 for trip */
    PARAM_K_INT,      /* integer or enum member of rotor_config_t at `offset`, `size` bytes */
    PARAM_K_RPM,      /* rotor speed, rpm (control_set_rotor) */
    PARAM_K_STEPS,    /* steps per revolution: 60, 120 or 240 (control_set_rotor) */
    PARAM_K_SCENARIO, /* scenario index into scenario_list (0..3 = a..d) */
    PARAM_K_OWNER,    /* the owner of the table reads and writes it */
} param_kind_t;

typedef struct {
    const char *name, *unit;
    float min, max;
    uint8_t flags;
    uint8_t kind;    /* param_kind_t */
    uint8_t size;    /* PARAM_K_INT: sizeof the member (an enum may be 1 byte on ARM EABI) */
    uint16_t offset; /* PARAM_K_REAL[_DEG], PARAM_K_INT: offsetof(rotor_config_t, ...) */
} param_t;

/* Range, whole-number and allowed-value check of v for p: 0 or -1. */
int param_check(const param_t *p, float v);

/* The model's parameters, in protocol id order (docs/PROTOCOL.md). */
extern const param_t control_params[];
extern const unsigned control_n_params;

/* Index of the parameter called name in table[0..n-1], or -1. */
int param_find(const param_t *table, unsigned n, const char *name);

/* control_params[id]: read the current value; set (checked, IC-only rule,
 * IC re-run with roll-back; a limit: any mode, no IC): CONTROL_OK or a
 * CONTROL_E_ code. */
int control_param_get(unsigned id, float *v);
int control_param_set(unsigned id, float v);

#endif
