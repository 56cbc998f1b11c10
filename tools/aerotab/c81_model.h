/* c81_model.h - the section model (section.h) sampled into C81 tables, for
 * `aerotab --emit-c81` (docs/AERO.md, "C81 airfoil tables"). */
#ifndef RTROTOR_TOOLS_C81_MODEL_H
#define RTROTOR_TOOLS_C81_MODEL_H

#include "c81.h"
#include "section.h"

/* Mach set: 0 to C81M_MACH_TOP in steps of C81M_MACH_STEP (the top covers
 * the table corner, M = hypot(0.90, 0.16) = 0.914). */
#define C81M_MACH_STEP 0.01
#define C81M_MACH_TOP 0.92
/* The angle set: C81_MAX_COUNT angles from -180 to 180 deg (c81_model.c). */
#define C81M_ANGLES C81_MAX_COUNT

/* Fills *c (allocated; c81_free) with the three tables of the section p at
 * the Mach and angle sets, every breakpoint and value as it reads back from
 * its 7-column field. 0 on success. */
int c81_from_section(c81_t *c, const section_params_t *p, const char *title);

#endif
