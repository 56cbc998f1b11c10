/* proto_units.h - angles at the protocol boundary (docs/PROTOCOL.md): the
 * wire carries every angle in deg (f32), the model keeps rad (real_t).
 * Background only (request handlers, replies, snapshot rows).
 *
 * deg -> rad is one multiply. rad -> deg gives, when one exists, the f32
 * that this deg -> rad turns back into the same real_t, so that a value
 * read (GET_INPUTS) and written again (SET_OPERATOR...) changes nothing:
 * rotorctl's save -> load -> save stays byte for byte the same. In single
 * precision a plain multiply each way can miss by one f32 unit (the two
 * roundings and RT_DEG * RT_PER_DEG != 1 in f32: at most about 3 units of
 * the last place together), so the f32 within 3 units of r * RT_PER_DEG
 * are tried. Where two of them map to the same r (f32 deg finer than f32
 * rad, mantissas above 1.79), the one with the most trailing zero bits is
 * taken: set 15 deg, read 15. Where none does (r not made from an f32
 * deg), r * RT_PER_DEG. */
#ifndef RTROTOR_PROTO_UNITS_H
#define RTROTOR_PROTO_UNITS_H

#include <stdint.h>
#include <string.h>

#include "core/consts.h"

static inline real_t proto_deg_to_rad(float deg)
{
    return (real_t)deg * RT_DEG;
}

static inline unsigned proto_units_trailing_zeros_(uint32_t u)
{
    unsigned n = 0;
    for (u &= 0x7FFFFFu; n < 23u && (u & 1u) == 0u; u >>= 1)
        n++;
    return n;
}

static inline float proto_rad_to_deg(real_t rad)
{
    const float d0 = (float)(rad * RT_PER_DEG);
    if (!(d0 - d0 == 0.0f)) /* NaN or infinite: nothing to match */
        return d0;
    uint32_t u0;
    memcpy(&u0, &d0, sizeof u0);
    float best = d0;
    int found = 0;
    unsigned best_tz = 0;
    for (int k = -3; k <= 3; k++) {
        /* neighbours within the same sign and exponent range (the bit
         * pattern of an f32 of one sign is monotonic in its value) */
        const uint32_t u = u0 + (uint32_t)k; /* modulo 2^32: -0.0f - 1 wraps, then skipped */
        if ((u ^ u0) & 0x80000000u)
            continue;
        float c;
        memcpy(&c, &u, sizeof c);
        if (!(c - c == 0.0f) || proto_deg_to_rad(c) != rad)
            continue;
        const unsigned tz = proto_units_trailing_zeros_(u);
        if (!found || tz > best_tz || (tz == best_tz && c == d0)) {
            best = c;
            best_tz = tz;
            found = 1;
        }
    }
    return best;
}

#endif
