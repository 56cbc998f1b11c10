/* fmu_inputs.h - the FMU's nine real inputs in the model: which member of
 * pitch_in_t each one is, its name and unit, and the conversion between
 * the FMU's value (m/s, deg: modelDescription.xml) and the model's (m/s,
 * rad), the same as host_sim's for its --v-tunnel, --shaft, --collective,
 * --cyclic-c, --cyclic-s options, so that an FMU input and a host_sim
 * option give the model the same number. Worker and generator only (they
 * link the firmware). */
#ifndef RTROTOR_FMU_INPUTS_H
#define RTROTOR_FMU_INPUTS_H

#include "fmu_ipc.h"
#include "pitch/pitch.h"

typedef struct {
    const char *name, *unit, *description;
} fmu_input_info_t;

extern const fmu_input_info_t fmu_input_info[FMU_N_INPUTS];

/* The member of *in that input i is. */
real_t *fmu_input_field(pitch_in_t *in, unsigned i);

/* FMU value -> model value and back (deg <-> rad for the angles). */
real_t fmu_input_to_model(unsigned i, double v);
double fmu_input_from_model(unsigned i, real_t x);

/* in with input i set to the FMU value v. */
pitch_in_t fmu_input_with(const pitch_in_t *in, unsigned i, double v);

/* 1 if pitch_validate() accepts *base with input i set to the FMU value v. */
int fmu_input_ok(const pitch_in_t *base, unsigned i, double v);

/* The closed range lo..hi of FMU values of input i that pitch_validate()
 * accepts, the other inputs as in *base (each bound to the last bit, found
 * by bisection on the function itself, so it is the firmware's bound as
 * converted from the FMU's unit; +-inf if there is none within 1e9).
 * 0, or -1 if *base itself is refused. */
int fmu_input_range(const pitch_in_t *base, unsigned i, double *lo, double *hi);

#endif
