/* fmu_md.h - what the FMU's shared object knows of its modelDescription.xml:
 * the value references (fixed here), and the facts fmu_gen writes, from
 * the firmware's catalog and scenarios, into the generated fmu_md.c beside
 * modelDescription.xml (so the two always agree: one run writes both).
 *
 * Value references, per base type (FMI 2.0 2.2.7: unique within Real, and
 * within Integer/Enumeration):
 *   Integer  0 scenario (Enumeration), 1 rpm, 2 steps_per_rev (parameters)
 *   Real     0..8 the inputs (fmu_ipc.h order)
 *   Integer  FMU_VR_OUT + 0: the step count (catalog channel 0)
 *   Real     FMU_VR_OUT + i: catalog channel i = 1..n_channels-1 */
#ifndef RTROTOR_FMU_MD_H
#define RTROTOR_FMU_MD_H

#include "fmu_ipc.h"

#define FMU_MODEL_IDENTIFIER "rtrotor"
#define FMU_VR_SCENARIO 0u
#define FMU_VR_RPM 1u
#define FMU_VR_STEPS_PER_REV 2u
#define FMU_VR_IN 0u
#define FMU_VR_OUT 100u

typedef struct {
    const char *guid;
    unsigned n_channels; /* outputs: the catalog's channels, step first */
    const char *input_name[FMU_N_INPUTS];
    const char *input_unit[FMU_N_INPUTS];
    double input_start[FMU_N_INPUTS]; /* the default scenario's values */
    unsigned n_scenarios;
    int scenario_start, rpm_start, rpm_min, rpm_max, steps_per_rev_start;
} fmu_md_t;

extern const fmu_md_t fmu_md;

#endif
