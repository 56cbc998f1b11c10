/* c81_model.c - the section model sampled into C81 tables (c81_model.h).
 *
 * What the Mach-number tables see of a C81 table is M^2 times its
 * coefficients (c_z = M^2 (c_l cos a + c_d sin a), ...), and only up to the
 * largest M the table range (grid.h) reaches at each angle: 0.914 near
 * alpha = 0, 0.22 in reversed flow, 0.16 at 90 deg. Linear interpolation over
 * an angle cell of width h misses a curve by at most h^2/8 max|c''|, so the
 * angle set is built by splitting, until it has C81M_ANGLES angles, the
 * cell with the largest
 *     h^2/8 max over the cell and the Mach set below that M (+ one step) of
 *           M^2 (|c_l''| + |c_d''| + |c_m''|),
 * starting from -180, -90, 0, 90, 180 deg. The cells come out finest (about
 * 0.3 deg) at the stall angles of the high Mach numbers and coarsest (tens of
 * degrees) at large angles, where M is small. */
#include "c81_model.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "grid.h"

#define DEG (M_PI / 180.0)

/* Largest M on the ray at angle a [rad] inside the table range. */
static double ray_mmax(double a)
{
    double ca = cos(a), sa = sin(a), m = INFINITY;
    if (ca > 1e-12)
        m = fmin(m, GRID_MAX_HI / ca);
    if (ca < -1e-12)
        m = fmin(m, GRID_MAX_LO / ca);
    if (sa > 1e-12)
        m = fmin(m, GRID_MAZ_HI / sa);
    if (sa < -1e-12)
        m = fmin(m, GRID_MAZ_LO / sa);
    return m;
}

/* M^2 (|c_l''| + |c_d''| + |c_m''|) at angle a [rad], the largest over the
 * Mach set up to the table range's M at a (+ one step): second differences
 * with a 0.01 deg step. */
static double curvature(const section_params_t *p, double a, const double *mach, int nm)
{
    double d = 0.01 * DEG, mtop = fmin(ray_mmax(a), C81M_MACH_TOP), worst = 0.0;
    for (int j = 0; j <= nm; j++) {
        /* the Mach set up to the ray's end, and the end itself */
        double m = j < nm ? mach[j] : mtop;
        if (j < nm && m >= mtop)
            continue;
        section_coeffs_t lo, mid, hi;
        section_eval(p, a - d, m, &lo);
        section_eval(p, a, m, &mid);
        section_eval(p, a + d, m, &hi);
        double c2 = (fabs(lo.cl - 2.0 * mid.cl + hi.cl) + fabs(lo.cd - 2.0 * mid.cd + hi.cd) +
                     fabs(lo.cm - 2.0 * mid.cm + hi.cm)) /
                    (d * d);
        worst = fmax(worst, m * m * c2);
    }
    return worst;
}

/* The running integral r[] of the density sqrt(w) over n + 1 equally spaced
 * samples, w taken as its largest within +-win samples (so that a peak
 * between two samples is not missed), floored at DENSITY_FLOOR times its
 * mean (so that no cell grows without bound where the curvature vanishes:
 * the file stays usable beyond the table range) and capped at DENSITY_CAP
 * times it (so that a jump, like the linear section's c_l at +-180 deg,
 * cannot take nearly all the points; the built-in section stays below the
 * cap, its densest angle cells being 15 times the mean density). */
#define DENSITY_FLOOR 0.25
#define DENSITY_CAP 20.0
static void density(const double *w, double *r, int n, int win)
{
    double sum = 0.0;
    for (int i = 0; i <= n; i++)
        sum += sqrt(w[i]);
    /* no curvature at all: uniform */
    double mean = sum > 0.0 ? sum / (n + 1) : 1.0, prev = 0.0;
    r[0] = 0.0;
    for (int i = 0; i <= n; i++) {
        double m = 0.0;
        for (int k = i - win; k <= i + win; k++)
            if (k >= 0 && k <= n && w[k] > m)
                m = w[k];
        double rho = fmin(fmax(sqrt(m), DENSITY_FLOOR * mean), DENSITY_CAP * mean);
        if (i > 0)
            r[i] = r[i - 1] + 0.5 * (prev + rho);
        prev = rho;
    }
}

#define NS 7200 /* curvature samples over 360 deg: 0.05 deg apart */

/* The angle set into al[] (C81M_ANGLES angles): equal shares of the
 * integral of sqrt(curvature), the density that equalises h^2/8 curvature
 * over the cells; each angle as its 7-column field reads back. */
static int angle_set(const section_params_t *p, const double *mach, int nm, double *al)
{
    static double w[NS + 1], r[NS + 1];
    for (int i = 0; i <= NS; i++)
        w[i] = curvature(p, (-180.0 + 360.0 * i / NS) * DEG, mach, nm);
    /* the density from the largest curvature within +-0.25 deg, so that a
     * peak between two samples is not missed */
    density(w, r, NS, 5);
    int n = C81M_ANGLES;
    al[0] = -180.0;
    al[n - 1] = 180.0;
    for (int k = 1, i = 0; k < n - 1; k++) {
        double target = r[NS] * k / (n - 1);
        while (i < NS && r[i + 1] < target)
            i++;
        double f = r[i + 1] > r[i] ? (target - r[i]) / (r[i + 1] - r[i]) : 0.0;
        al[k] = c81_field_value(-180.0 + 360.0 * (i + f) / NS);
        if (!(al[k] > al[k - 1]))
            return -1; /* cannot happen for a density this smooth; refuse rather than bend */
    }
    return al[n - 2] < 180.0 ? n : -1;
}

#define NMS 460 /* Mach curvature samples from 0 to C81M_MACH_TOP */

/* M^2 (|c_l_MM| + |c_d_MM| + |c_m_MM|) at M, the largest over the angles whose
 * ray reaches M inside the table range: second differences with a 0.001 step
 * (one-sided at M = 0), angles 0.1 deg apart. */
static double mach_curvature(const section_params_t *p, double m)
{
    double d = 0.001, worst = 0.0, m0 = m < d ? d : m;
    for (int i = 0; i <= 3600; i++) {
        double a = (-180.0 + 0.1 * i) * DEG;
        if (ray_mmax(a) + C81M_MACH_STEP < m)
            continue;
        section_coeffs_t lo, mid, hi;
        section_eval(p, a, m0 - d, &lo);
        section_eval(p, a, m0, &mid);
        section_eval(p, a, m0 + d, &hi);
        double c2 = (fabs(lo.cl - 2.0 * mid.cl + hi.cl) + fabs(lo.cd - 2.0 * mid.cd + hi.cd) +
                     fabs(lo.cm - 2.0 * mid.cm + hi.cm)) /
                    (d * d);
        worst = fmax(worst, m * m * c2);
    }
    return worst;
}

/* The Mach set into mach[] (nm numbers from 0 to C81M_MACH_TOP), equal shares of
 * the integral of sqrt(curvature) like the angles. */
static int mach_set(const section_params_t *p, double *mach, int nm)
{
    static double w[NMS + 1], r[NMS + 1];
    for (int i = 0; i <= NMS; i++)
        w[i] = mach_curvature(p, C81M_MACH_TOP * i / NMS);
    density(w, r, NMS, 2);
    mach[0] = 0.0;
    mach[nm - 1] = C81M_MACH_TOP;
    for (int k = 1, i = 0; k < nm - 1; k++) {
        double target = r[NMS] * k / (nm - 1);
        while (i < NMS && r[i + 1] < target)
            i++;
        double f = r[i + 1] > r[i] ? (target - r[i]) / (r[i + 1] - r[i]) : 0.0;
        mach[k] = c81_field_value(C81M_MACH_TOP * (i + f) / NMS);
        if (!(mach[k] > mach[k - 1]))
            return -1;
    }
    return 0;
}

int c81_from_section(c81_t *c, const section_params_t *p, const char *title)
{
    memset(c, 0, sizeof *c);
    snprintf(c->title, sizeof c->title, "%s", title);
    double mach[C81_MAX_COUNT], al[C81M_ANGLES];
    int nm = C81_MAX_COUNT;
    if (mach_set(p, mach, nm))
        return -1;
    int na = angle_set(p, mach, nm, al);
    if (na < 2)
        return -1;
    for (int k = 0; k < 3; k++) {
        c81_table_t *t = &c->t[k];
        t->nm = nm;
        t->na = na;
        t->mach = calloc((size_t)nm, sizeof *t->mach);
        t->alpha = calloc((size_t)na, sizeof *t->alpha);
        t->v = calloc((size_t)nm * (size_t)na, sizeof *t->v);
        if (!t->mach || !t->alpha || !t->v) {
            c81_free(c);
            return -1;
        }
        memcpy(t->mach, mach, (size_t)nm * sizeof *mach);
        memcpy(t->alpha, al, (size_t)na * sizeof *al);
    }
    for (int i = 0; i < na; i++)
        for (int j = 0; j < nm; j++) {
            section_coeffs_t s;
            section_eval(p, al[i] * DEG, mach[j], &s);
            const double v[3] = { s.cl, s.cd, s.cm };
            for (int k = 0; k < 3; k++) {
                double f = c81_field_value(v[k]);
                if (!isfinite(f)) {
                    c81_free(c);
                    return -1;
                }
                c->t[k].v[(size_t)i * (size_t)nm + (size_t)j] = f;
            }
        }
    return 0;
}
