/* stages.h - the fixed list of stages the executive runs every step: the
 * lock-step link, the rotor's processes in the order of MODEL.md 12, the
 * safety limits, then what hands the step's outputs to the background. */
#ifndef RTROTOR_STAGES_H
#define RTROTOR_STAGES_H

#include "exec/exec.h"

extern const exec_stage_t app_stages[];
extern const unsigned app_n_stages;

#endif
