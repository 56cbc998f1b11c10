/* section.c - NACA 23012-class section model (see section.h). */
#include <math.h>
#include "section.h"
#include "c81.h"

#define DEG (M_PI / 180.0)

void section_params_default(section_params_t *p)
{
    p->a0 = 6.0;
    p->alpha0 = -1.2 * DEG;
    p->beta_min = 0.55;
    p->clmax_lo = 1.6;
    p->clmax_hi = 0.9;
    p->m_clmax_lo = 0.3;
    p->m_clmax_hi = 0.7;
    p->clmin_ratio = 0.75;
    p->lim_factor = 1.09;
    p->stall_margin = 3.0 * DEG;
    p->stall_width = 1.0 * DEG;
    p->cd0 = 0.008;
    p->k2 = 0.2;
    p->cd0_rev = 0.025;
    p->cd_max = 2.0;
    p->m_dd = 0.74;
    p->cm0 = -0.01;
    p->linear_a = 0.0;
    p->c81 = NULL;
}

/* Prandtl-Glauert factor beta = sqrt(1 - M^2) with beta^2 floored smoothly
 * (a smooth maximum of width 0.02) at beta_min^2. */
static double section_beta(const section_params_t *p, double m)
{
    double b2 = 1.0 - m * m, bm2 = p->beta_min * p->beta_min, eps = 0.02;
    double d = b2 - bm2;
    return sqrt(0.5 * (b2 + bm2 + sqrt(d * d + eps * eps)));
}

double section_lift_slope(const section_params_t *p, double m)
{
    return p->a0 / section_beta(p, m);
}

double section_clmax(const section_params_t *p, double m)
{
    if (m <= p->m_clmax_lo)
        return p->clmax_lo;
    if (m >= p->m_clmax_hi)
        return p->clmax_hi;
    double s = (m - p->m_clmax_lo) / (p->m_clmax_hi - p->m_clmax_lo);
    return p->clmax_lo + (p->clmax_hi - p->clmax_lo) * 0.5 * (1.0 - cos(M_PI * s));
}

/* x / (1 + (x/lim)^12)^(1/12): linear for |x| << lim, tends to lim. */
static double section_soft_limit(double x, double lim)
{
    double r = x / lim, r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    return x / pow(1.0 + r8 * r4, 1.0 / 12.0);
}

static double section_logistic(double u)
{
    return 1.0 / (1.0 + exp(-u));
}

void section_eval(const section_params_t *p, double alpha, double m, section_coeffs_t *out)
{
    if (p->c81) { /* imported tables; alpha in degrees there */
        c81_eval(p->c81, alpha * (180.0 / M_PI), m, &out->cl, &out->cd, &out->cm);
        out->w = 1.0;
        return;
    }
    if (p->linear_a > 0.0) { /* linear-lift validation section */
        (void)m;
        out->cl = p->linear_a * remainder(alpha, 2.0 * M_PI);
        out->cd = 0.0;
        out->cm = 0.0;
        out->w = 1.0;
        return;
    }
    double ae = remainder(alpha - p->alpha0, 2.0 * M_PI); /* (-pi, pi] */
    double a = section_lift_slope(p, m);
    /* the soft limit and the blend take some lift off the peak: limit the
     * attached curve at lim_factor times c_lmax so the peak is c_lmax */
    double clmax = p->lim_factor * section_clmax(p, m), clmin = -p->clmin_ratio * clmax;

    /* attached flow */
    double x = a * ae;
    double cl_att = section_soft_limit(x, x >= 0.0 ? clmax : -clmin);
    double cd_att = p->cd0 + p->k2 * ae * ae;
    double cm_att = p->cm0;

    /* attached weight: 1 between the stall angles, 0 beyond (logistic edges) */
    double as_pos = clmax / a + p->stall_margin, as_neg = clmin / a - p->stall_margin;
    double w = section_logistic((as_pos - ae) / p->stall_width) *
               section_logistic((ae - as_neg) / p->stall_width);

    /* flat plate, any angle (periodic in alpha) */
    double sa = sin(alpha), ca = cos(alpha);
    double cl_fp = p->cd_max * sa * ca;
    double cd_fp = p->cd0 + (p->cd0_rev - p->cd0) * 0.5 * (1.0 - ca) + p->cd_max * sa * sa;
    double cm_fp = -0.25 * p->cd_max * sa * (1.0 - ca);

    /* compressibility drag rise (Lock's fourth-power law) */
    double m_cr = p->m_dd - cbrt(0.1 / 80.0);
    double dm = m > m_cr ? m - m_cr : 0.0;
    double cd_rise = 20.0 * dm * dm * dm * dm;

    out->cl = w * cl_att + (1.0 - w) * cl_fp;
    out->cd = w * cd_att + (1.0 - w) * cd_fp + cd_rise;
    out->cm = w * cm_att + (1.0 - w) * cm_fp;
    out->w = w;
}

void section_table_values(const section_params_t *p, double ma_x, double ma_z, double *cz,
                          double *cx, double *cm, double *w)
{
    double m2 = ma_x * ma_x + ma_z * ma_z;
    if (m2 < 1e-300) { /* M -> 0: all three vanish like M^2 */
        *cz = *cx = *cm = 0.0;
        if (w)
            *w = 1.0;
        return;
    }
    double m = sqrt(m2), alpha = atan2(ma_z, ma_x);
    section_coeffs_t c;
    section_eval(p, alpha, m, &c);
    double sa = ma_z / m, ca = ma_x / m;
    *cz = m2 * (c.cl * ca + c.cd * sa);
    *cx = m2 * (c.cl * sa - c.cd * ca);
    *cm = m2 * c.cm;
    if (w)
        *w = c.w;
}
