/* c81.h - C81 airfoil tables (host tool library, double, heap).
 *
 * The classic fixed-width format that CAMRAD, RCAS, FLIGHTLAB and MBDyn read
 * (Fortran formats in brackets; docs/AERO.md, "C81 airfoil tables"):
 *   line 1            title (A30), then NML NAL NMD NAD NMM NAM (6I2): the
 *                     numbers of Mach numbers and angles of the c_l, c_d and
 *                     c_m tables, each right-justified in 2 columns;
 *   per table         the Mach line(s) (7X, 9F7.0: columns 1-7 blank, then 9
 *                     fields of 7 columns; more Mach numbers on continuation
 *                     lines of the same layout), then one row per angle of
 *                     attack (F7.0, 9F7.0 / (7X, 9F7.0)): the angle [deg] in
 *                     columns 1-7, the coefficients at each Mach number in
 *                     the following fields, continued like the Mach line.
 * Fields are read by column, never split on blanks: values may touch.
 * This reader is strict: the first error stops it with the line, the column
 * (both 1-based) and the reason, and nothing is kept. */
#ifndef RTROTOR_TOOLS_C81_H
#define RTROTOR_TOOLS_C81_H

#include <stddef.h>
#include <stdio.h>

#define C81_TITLE_LEN 30       /* columns of the title */
#define C81_FIELD 7            /* columns of a numeric field */
#define C81_PER_LINE 9         /* fields after the first 7 columns */
#define C81_MAX_COUNT 99       /* largest value of a 2-column count */
#define C81_MAX_LINE 512       /* longer lines are refused (a full line is 70) */
#define C81_MAX_BYTES 4194304L /* larger files are refused (99-count tables: ~0.3 MB) */

enum { C81_CL = 0, C81_CD = 1, C81_CM = 2 };

typedef struct {
    int nm, na;    /* Mach numbers (>= 1), angles (>= 2) */
    double *mach;  /* [nm], >= 0, strictly increasing */
    double *alpha; /* [na] deg, strictly increasing from -180 to 180 */
    double *v;     /* coefficient at alpha[ia], mach[im]: v[ia * nm + im] */
} c81_table_t;

typedef struct c81_airfoil {
    char title[C81_TITLE_LEN + 1]; /* trailing blanks removed */
    c81_table_t t[3];              /* C81_CL, C81_CD, C81_CM */
} c81_t;

typedef struct {
    int line, col; /* 1-based; 0 when the error has no place (I/O, size) */
    char msg[240];
} c81_error_t;

/* Parses len bytes of C81 text. 0 on success; -1 with *e filled and *c
 * empty (nothing allocated) on the first error. */
int c81_parse(const char *text, size_t len, c81_t *c, c81_error_t *e);
/* Reads and parses a file (at most C81_MAX_BYTES). */
int c81_read_file(const char *path, c81_t *c, c81_error_t *e);
void c81_free(c81_t *c);

/* Linear interpolation in alpha and in Mach (bilinear on the table's
 * breakpoints, exact at them); outside the Mach range the end column is held.
 * alpha [deg] outside -180..180 is first brought into it (period 360). */
double c81_table_eval(const c81_table_t *t, double alpha_deg, double mach);
void c81_eval(const c81_t *c, double alpha_deg, double mach, double *cl, double *cd, double *cm);

/* The 7-column text of v, right-justified, with as many decimals as fit
 * (fields may touch: ".123456", "-.12345", "-1.2345", "-180."), the shortest
 * of equally close ones (".25"); the exponent form ("1.2E7") only where fixed
 * point cannot fit. The error is at most half a unit of the last decimal,
 * 5e-5 for |v| < 10. out must hold 8 bytes; -1 if v is not finite. */
int c81_format_field(double v, char out[8]);
/* v as it reads back from its 7-column text (NAN if it cannot be written). */
double c81_field_value(double v);
/* Writes c in the layout above (fields from c81_format_field); 0 on success. */
int c81_write(FILE *f, const c81_t *c);

#endif
