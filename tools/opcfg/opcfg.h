/* opcfg.h - operating-point configurations: the plain-text format of
 * docs/CONFIG.md (an operating point and the operator inputs), parsed with
 * the line and the reason of the first error, and written back.
 *
 * Used by rotorctl (`save`, `load`) and meant for host_sim (--config). Host
 * C only; no dependency on tools/link or on the firmware's code, only on
 * two firmware headers for constants (pitch/pitch.h: harmonic slots and
 * orders; struct/rotor_config.h: the allowed steps per revolution). The
 * caller hands in the parameter table: from the protocol's PARAM_INFO
 * (rotorctl), or from control_params[] in a program linked with the
 * firmware (host_sim):
 *
 *     opcfg_table_t t = { .n = 0 };
 *     for (unsigned i = 0; i < control_n_params; i++)
 *         opcfg_table_add(&t, control_params[i].name, control_params[i].unit,
 *                         control_params[i].min, control_params[i].max,
 *                         control_params[i].flags & PARAM_INT ? OPCFG_P_INT : 0);
 *     opcfg_t cfg;
 *     char err[OPCFG_ERR_LEN];
 *     if (opcfg_parse_file(path, &t, &cfg, err, sizeof err) != 0)
 *         fprintf(stderr, "%s\n", err);   // "PATH:LINE: reason"; cfg untouched
 *
 * then, for each table entry with cfg.param[i].set, control_param_set(i,
 * (float)cfg.param[i].v) in table order (every IC-time write re-runs the IC
 * from the scenario's initial inputs), and after that the inputs:
 * cfg.input[k].v * opcfg_inputs[k].to_si is the protocol's value (m/s, deg:
 * SET_OPERATOR); the model's pitch_operator_t field of the same order takes
 * the angles in rad (* OPCFG_DEG), as harmonic slot s takes cfg.harmonic[s]
 * (degrees in the file and on the wire).
 *
 * The operator-input limits below are pitch_validate()'s
 * (firmware/pitch/pitch.c), which has no header constants for them: this is
 * a copy, and tests/opcfg/test_opcfg_limits.c checks it against
 * pitch_validate() itself. */
#ifndef RTROTOR_OPCFG_H
#define RTROTOR_OPCFG_H

#include <stddef.h>
#include <stdio.h>

#include "pitch/pitch.h"

#define OPCFG_MAGIC "rtrotor-config" /* first line: "rtrotor-config 1" */
#define OPCFG_VERSION 1
#define OPCFG_MAX_PARAMS 32
#define OPCFG_NAME_LEN 32
#define OPCFG_UNIT_LEN 16
#define OPCFG_ERR_LEN 256
#define OPCFG_MAX_LINE 256    /* characters per line, without the newline */
#define OPCFG_MAX_BYTES 65536 /* a file larger than this is refused */
#define OPCFG_N_HARMONICS PITCH_MAX_HARMONICS

/* --- the parameter table --------------------------------------------- */
enum { OPCFG_P_INT = 2u }; /* a whole number (PARAM_INFO flag bit 1) */

typedef struct {
    char name[OPCFG_NAME_LEN];
    char unit[OPCFG_UNIT_LEN];
    double min, max; /* compared in single precision, as param_check() does */
    unsigned flags;
} opcfg_param_t;

typedef struct {
    opcfg_param_t p[OPCFG_MAX_PARAMS];
    unsigned n;
} opcfg_table_t;

/* Append a parameter: 0, or -1 (table full, name or unit too long, empty
 * name, min > max, or a name that is also an input key or "harmonic"). Two
 * names have a meaning of their own: "scenario" is written as a letter
 * (a for min, b for min + 1, ...), "steps_per_rev" must also pass
 * rotor_steps_per_rev_valid(). */
int opcfg_table_add(opcfg_table_t *t, const char *name, const char *unit, double min, double max,
                    unsigned flags);
/* Index of the parameter called name, or -1. */
int opcfg_table_find(const opcfg_table_t *t, const char *name);

/* --- the operator inputs --------------------------------------------- */
/* In the order of the protocol's SET_OPERATOR ids and of pitch_operator_t. */
typedef enum {
    OPCFG_IN_TUNNEL,     /* m/s */
    OPCFG_IN_SHAFT,      /* deg, > 0 aft */
    OPCFG_IN_COLLECTIVE, /* deg */
    OPCFG_IN_CYCLIC_C,   /* deg */
    OPCFG_IN_CYCLIC_S,   /* deg */
    OPCFG_IN_COUNT
} opcfg_input_t;

typedef struct {
    const char *key, *unit; /* the file's key and unit */
    double min, max;        /* in unit */
    double to_si;           /* unit -> the protocol's (m/s, deg): 1 for every input */
} opcfg_input_info_t;
extern const opcfg_input_info_t opcfg_inputs[OPCFG_IN_COUNT];

/* Harmonic input limits: slot 0..OPCFG_N_HARMONICS-1, order 0..PITCH_MAX_ORDER
 * (0: slot off), amplitude and phase in degrees. */
extern const double opcfg_harm_amp_max_deg, opcfg_harm_phase_max_deg;
#define OPCFG_DEG 0.017453292519943295 /* rad per degree (the model's unit, not the wire's) */

/* --- a configuration -------------------------------------------------- */
typedef struct {
    int set;       /* given in the file (or to be written) */
    unsigned line; /* where (parsed files) */
    double v;      /* in the table's or the input's unit; scenario: min + letter index */
} opcfg_value_t;

typedef struct {
    int set;
    unsigned line;
    unsigned order;
    double amp, phase; /* deg */
} opcfg_harmonic_t;

typedef struct {
    opcfg_value_t param[OPCFG_MAX_PARAMS]; /* by index in the table */
    opcfg_value_t input[OPCFG_IN_COUNT];
    opcfg_harmonic_t harmonic[OPCFG_N_HARMONICS];
} opcfg_t;

/* Nothing set. */
void opcfg_init(opcfg_t *cfg);

/* Parse text[0..len) (name: for the messages). 0, or -1 with
 * "NAME:LINE: reason" in err (err may be NULL) and *cfg untouched. */
int opcfg_parse(const char *text, size_t len, const char *name, const opcfg_table_t *t,
                opcfg_t *cfg, char *err, size_t errsz);
int opcfg_parse_file(const char *path, const opcfg_table_t *t, opcfg_t *cfg, char *err,
                     size_t errsz);

/* Write what is set: the first line, `comment` (NULL: none; may hold
 * several lines, each written as a # comment), the parameters in table
 * order, the inputs, the harmonics. Each number with the fewest digits that
 * give back the same single-precision value in the protocol's unit, so that
 * write -> parse -> write is identical. 0 or -1 (write error). */
int opcfg_write(FILE *f, const opcfg_table_t *t, const opcfg_t *cfg, const char *comment);
/* Through PATH.tmp and rename: no partial file. 0, or -1 with the reason. */
int opcfg_write_file(const char *path, const opcfg_table_t *t, const opcfg_t *cfg,
                     const char *comment, char *err, size_t errsz);

/* --- single values, by the file's rules (for command-line tools) ------ */
/* A decimal number, the whole token: [+-]digits[.digits][(e|E)[+-]digits]
 * (a digit before or after the point), finite; no hex, no comma, no
 * inf/nan. 0, or -1 and *v unchanged. */
int opcfg_number(const char *tok, double *v);
/* A whole number, the whole token: [+-]digits, within long. 0 or -1. */
int opcfg_integer(const char *tok, long *v);
/* Value of parameter i (range, whole number, allowed values, scenario
 * letter), of input k (range), of a harmonic (4 tokens: SLOT ORDER AMP_DEG
 * PHASE_DEG). 0, or -1 with "KEY: reason" in err. */
int opcfg_param_value(const opcfg_table_t *t, unsigned i, const char *tok, double *v, char *err,
                      size_t errsz);
int opcfg_input_value(unsigned k, const char *tok, double *v, char *err, size_t errsz);
int opcfg_harmonic_value(const char *const tok[4], unsigned *slot, opcfg_harmonic_t *h, char *err,
                         size_t errsz);
/* v with the fewest significant digits that give back the same
 * single-precision value of v * to_si (what goes over the wire), as the
 * writer puts it; 0 for -0. */
void opcfg_format_number(char *buf, size_t n, double v, double to_si);

#endif
