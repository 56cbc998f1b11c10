/* section.h - NACA 23012-class section model over the full circle of angle
 * of attack and 0 <= M < 1 (host library, double precision, libm).
 *
 * Used by aerotab to build the Mach-number tables c_z, c_x, c_M
 * (MODEL.md 5) and by the tests to check the firmware look-up against the
 * direct model. The model and its sources are documented in docs/AERO.md;
 * in short:
 *   lift slope    a(M) = a0 / beta(M), a0 = 6.0 /rad, Prandtl-Glauert with
 *                 beta^2 = 1 - M^2 floored smoothly at beta_min^2 (0.55^2,
 *                 about M = 0.84) so the slope stays finite to M = 1;
 *   zero lift     alpha_0 = -1.2 deg;
 *   stall         c_lmax(M) = 1.6 for M <= 0.3, 0.9 for M >= 0.7, cosine
 *                 blend between; negative stall at -0.75 c_lmax;
 *                 attached lift a (alpha - alpha_0) soft-limited,
 *                 x / (1 + (x/L)^12)^(1/12) with L = 1.09 c_lmax (so that
 *                 the peak of the blended curve is c_lmax), blended
 *                 (logistic weight in angle, centred 3 deg beyond L/a,
 *                 1 deg wide) into
 *   flat plate    c_l = (c_Dmax/2) sin 2 alpha, c_d = c_d0r(alpha) +
 *                 c_Dmax sin^2 alpha, c_m = -(c_Dmax/4) sin alpha (1 - cos alpha)
 *                 (centre of pressure moving from 1/4 chord at 0 deg to 1/2 at
 *                 90 and 3/4 at 180 deg), c_Dmax = 2.0; covers reversed flow;
 *   drag          attached c_d0 + k2 (alpha - alpha_0)^2, c_d0 = 0.008,
 *                 k2 = 0.2 /rad^2; reversed-flow minimum drag 0.025;
 *                 drag rise 20 (M - M_cr)^4 for M > M_cr, M_cr = M_dd -
 *                 (0.1/80)^(1/3) so that dc_d/dM = 0.1 at M_dd = 0.74;
 *   moment        c_m = -0.01 attached (about the quarter chord = elastic axis).
 * All terms are 2 pi periodic in alpha, so the tables are continuous across
 * alpha = +-180 deg (Ma_z = 0, Ma_x < 0).
 * With linear_a > 0 the section is instead the linear-lift one of blade-
 * element momentum theory: c_l = linear_a alpha (alpha in (-pi, pi]),
 * c_d = 0, c_m = 0 at every Mach number (validation tables only).
 * With c81 set the coefficients are instead those of imported C81 tables
 * (c81.h: linear in alpha and Mach, end Mach columns held; aerotab --c81). */
#ifndef RTROTOR_TOOLS_SECTION_H
#define RTROTOR_TOOLS_SECTION_H

struct c81_airfoil;

typedef struct {
    double a0;       /* low-Mach lift slope [1/rad] */
    double alpha0;   /* zero-lift angle [rad] */
    double beta_min; /* floor of the compressibility factor sqrt(1 - M^2) */
    double clmax_lo, clmax_hi, m_clmax_lo, m_clmax_hi; /* c_lmax(M) end values and Mach numbers */
    double clmin_ratio;                                /* c_lmin = -clmin_ratio c_lmax */
    double lim_factor;                /* asymptote of the soft-limited attached lift / c_lmax */
    double stall_margin, stall_width; /* blend centre beyond stall, width [rad] */
    double cd0, k2, cd0_rev, cd_max;
    double m_dd; /* drag-divergence Mach number */
    double cm0;
    double linear_a; /* > 0: linear-lift validation section instead (aerotab --linear A):
                           c_l = linear_a alpha, c_d = c_m = 0, no compressibility, no stall */
    const struct c81_airfoil *c81; /* non-NULL: C81 tables instead (aerotab --c81 FILE) */
} section_params_t;

typedef struct {
    double cl, cd, cm; /* section coefficients */
    double w;          /* attached-flow weight (1 attached, 0 separated/flat plate; 1 for C81) */
} section_coeffs_t;

/* The default NACA 23012-class parameter set. */
void section_params_default(section_params_t *p);
/* c_l, c_d, c_m at angle of attack alpha [rad, any] and Mach number m (0 <= m < 1.2). */
void section_eval(const section_params_t *p, double alpha, double m, section_coeffs_t *out);
/* Table functions of MODEL.md 5: c_z = M^2 (c_l cos a + c_d sin a),
 * c_x = M^2 (c_l sin a - c_d cos a), c_M = M^2 c_m, with M, a from (ma_x, ma_z).
 * All three are 0 at ma_x = ma_z = 0. w (may be NULL) receives the attached weight. */
void section_table_values(const section_params_t *p, double ma_x, double ma_z, double *cz,
                          double *cx, double *cm, double *w);
/* c_lmax(M) and the compressible lift slope a(M) [1/rad], for reports. */
double section_clmax(const section_params_t *p, double m);
double section_lift_slope(const section_params_t *p, double m);

#endif
