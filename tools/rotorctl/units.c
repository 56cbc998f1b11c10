/* units.c - units of rotorctl's columns (see units.h). */
#include "units.h"

#include <stdio.h>
#include <string.h>

#include "proto/proto.h"
#include "struct/sensors.h"

const char *const units_snap_name[UNITS_SNAP_ROWS] = { "r_e", "v_i", "ma_x", "ma_z", "f_z",
                                                       "f_y", "m_p", "w",    "v",    "phi" };
const char *const units_snap_unit[UNITS_SNAP_ROWS] = { "m",   "m/s",   "1", "1", "N/m",
                                                       "N/m", "N m/m", "m", "m", "deg" };

/* The protocol's channels after the sensor record (proto/proto.h); a NULL
 * unit is the firmware's timebase unit. */
static const struct {
    const char *name, *unit;
} g_extra[] = {
#define UNITS_EXTRA(n, u, lsb) { #n, u },
    PROTO_EXTRA_LIST(UNITS_EXTRA)
#undef UNITS_EXTRA
};

void units_token(const char *unit, char *out, size_t n)
{
    size_t k = 0;
    if (n == 0)
        return;
    if (strcmp(unit, "1") != 0)
        for (const char *s = unit; *s != '\0' && k + 1 < n; s++) {
            if (*s == ' ' || *s == '^')
                continue;
            out[k++] = *s == '/' ? '_' : *s;
        }
    out[k] = '\0';
}

void units_column(const char *name, const char *unit, char *out, size_t n)
{
    char tok[64];
    units_token(unit, tok, sizeof tok);
    snprintf(out, n, tok[0] ? "%s_%s" : "%s", name, tok);
}

const char *units_catalog(const char *name)
{
    for (unsigned i = 0; i < ROTOR_SENSOR_COUNT; i++)
        if (strcmp(rotor_sensor_info[i].name, name) == 0)
            return rotor_sensor_info[i].unit;
    for (size_t i = 0; i < sizeof g_extra / sizeof g_extra[0]; i++)
        if (strcmp(g_extra[i].name, name) == 0)
            return g_extra[i].unit ? g_extra[i].unit : "";
    for (unsigned i = 0; i < UNITS_SNAP_ROWS; i++)
        if (strcmp(units_snap_name[i], name) == 0)
            return units_snap_unit[i];
    return NULL;
}

int units_split(const char *column, char *name, size_t nn, char *unit, size_t nu)
{
    snprintf(name, nn, "%s", column);
    unit[0] = '\0';
    const char *u = units_catalog(column);
    if (u != NULL) {
        snprintf(unit, nu, "%s", u);
        return u[0] != '\0';
    }
    /* the longest catalog name N with column = N "_" TOKEN */
    char best[64] = "";
    for (size_t len = strlen(column); len > 1; len--) {
        if (column[len - 1] != '_' || len - 1 >= sizeof best)
            continue;
        memcpy(best, column, len - 1);
        best[len - 1] = '\0';
        if (units_catalog(best) != NULL)
            break;
        best[0] = '\0';
    }
    if (best[0] == '\0')
        return 0;
    const char *rest = column + strlen(best) + 1;
    if (rest[0] == '\0')
        return 0;
    char tok[64];
    units_token(units_catalog(best), tok, sizeof tok);
    snprintf(name, nn, "%s", best);
    if (strcmp(tok, rest) == 0 && units_catalog(best)[0] != '\0') {
        snprintf(unit, nu, "%s", units_catalog(best));
    } else {
        size_t k = 0;
        for (const char *s = rest; *s != '\0' && k + 1 < nu; s++)
            unit[k++] = *s == '_' ? '/' : *s;
        unit[k] = '\0';
    }
    return 1;
}
