/* rotor_config.h - the rotor's dimensions and the configuration IC mode
 * builds a model from (MODEL.md sections 2, 6, 9, 12). Bottom layer: every
 * process (pitch, aero, inflow, root, thrust) may include it, and it
 * includes nothing above struct/ and core/. SI units throughout. */
#ifndef RTROTOR_ROTOR_CONFIG_H
#define RTROTOR_ROTOR_CONFIG_H

#include "core/real.h"
#include "struct/modal.h"

#define ROTOR_N_BLADES 4            /* hingeless, counter-clockwise from above */
#define ROTOR_N_ELEM MODAL_N_ELEM   /* 9 blade elements of equal annulus area */
#define ROTOR_N_MODES MODAL_N_MODES /* 6 per blade: 3 flap, 2 lag, 1 torsion */

/* Rotor speed and step: the one definition of what is allowed (IC, console,
 * protocol). Near 1500 rpm even the hovering tip reaches the section
 * tables' Ma_x 0.90, so the range stops at 1400; in forward flight the
 * bound is lower, (Omega r_9 + |V_x|) / a <= 0.90, and the IC and the
 * inputs check it (rotor.c, within_tables). */
#define ROTOR_RPM_MIN 500u
#define ROTOR_RPM_MAX 1400u
static inline int rotor_steps_per_rev_valid(unsigned n)
{
    return n == 60u || n == 120u || n == 240u;
}

/* Mangler-Squire loading of the inflow distribution (MODEL.md 6).
 * INFLOW_MS_UNIFORM: not a Mangler-Squire type - v_i = v0 everywhere
 * (a_0 = 1, all other factors 0); for validation against blade-element
 * momentum theory (tests/firmware/rotor/test_hover_bem.c). */
typedef enum {
    INFLOW_MS_TYPE_III = 0,
    INFLOW_MS_TYPE_I = 1,
    INFLOW_MS_UNIFORM = 2
} inflow_ms_type_t;

/* Rates of the operator inputs, per second (a tunnel cannot jump). */
typedef struct {
    real_t v_tunnel; /* m/s^2 */
    real_t alpha_s;  /* rad/s */
    real_t pitch;    /* rad/s, collective and cyclic */
} pitch_rates_t;

struct aero_table_s; /* aero/aero_tables.h: the section tables */

/* Everything IC mode needs; operator inputs are in pitch_in_t. */
typedef struct {
    const modal_blade_t *blade;         /* modal ROM table (geometry, modes) */
    const struct aero_table_s *airfoil; /* section tables */
    real_t omega;                       /* rotor speed, rad/s (default 109.956 = 1050 rpm) */
    unsigned steps_per_rev;             /* 60, 120 or 240 */
    real_t rho;                         /* air density, kg/m^3 */
    real_t temperature;                 /* K: speed of sound a = sqrt(1.4 * 287.05 * T) */
    real_t chord;                       /* m */
    real_t x_ea;                        /* elastic axis aft of the leading edge, m (0..chord) */
    real_t twist;                       /* rad per R, linear, zero at 0.75 R */
    real_t zeta;                        /* structural damping ratio of every mode */
    real_t tau_inflow;                  /* dynamic-inflow time constant, s */
    inflow_ms_type_t inflow_type;       /* Mangler-Squire loading */
    real_t inflow_mu_lo; /* low-speed inflow shape (annulus momentum) in full up to */
    real_t inflow_mu_hi; /*   this advance ratio, blended into Mangler-Squire up to
                                     this one (inflow.h); inflow_mu_hi <= 0: off */
    real_t pitch_horn;   /* pitch-horn arm, m (pitch-link force = M_t / arm) */
    pitch_rates_t rates; /* operator-input rate limits */
    int aero_on;         /* 0: aerodynamic loads off (structural tests) */
} rotor_config_t;

#endif
