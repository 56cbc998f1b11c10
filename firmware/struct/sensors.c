/* sensors.c - the sensor catalog (see sensors.h). */
#include "struct/sensors.h"

_Static_assert(ROTOR_N_BLADES == 4, "per-blade channel names are generated for four blades");

const rotor_sensor_info_t rotor_sensor_info[ROTOR_SENSOR_COUNT] = {
    { "step", "1", 1.0f },
#define SENSOR_INFO_S(n, u, lsb) { #n, u, lsb },
#define SENSOR_INFO_B(n, u, lsb) \
    { #n "1", u, lsb }, { #n "2", u, lsb }, { #n "3", u, lsb }, { #n "4", u, lsb },
    ROTOR_SENSOR_LIST(SENSOR_INFO_S, SENSOR_INFO_B)
#undef SENSOR_INFO_S
#undef SENSOR_INFO_B
};

/* Appends c to buf (length *len, capacity n, room kept for the NUL);
 * 0 if it does not fit. */
static int put_char(char *buf, int n, int *len, char c)
{
    if (*len + 1 >= n)
        return 0;
    buf[(*len)++] = c;
    return 1;
}

int rotor_sensor_csv_name(int i, char *buf, int n)
{
    if (n <= 0)
        return -1;
    buf[0] = '\0';
    if (i < 0 || i >= ROTOR_SENSOR_COUNT)
        return -1;
    const char *u = rotor_sensor_info[i].unit;
    const int dimensionless = u[0] == '1' && u[1] == '\0';
    int len = 0, ok = 1;
    for (const char *p = rotor_sensor_info[i].name; *p && ok; p++)
        ok = put_char(buf, n, &len, *p);
    if (!dimensionless) {
        ok = ok && put_char(buf, n, &len, '_');
        for (const char *p = u; *p && ok; p++) {
            char c = *p;
            if (c == '/')
                c = '_';
            if (c != ' ' && c != '^')
                ok = put_char(buf, n, &len, c);
        }
    }
    buf[ok ? len : 0] = '\0';
    return ok ? len : -1;
}

void rotor_sensors_to_array(const rotor_sensors_t *s, real_t out[ROTOR_SENSOR_COUNT])
{
    int i = 0;
    out[i++] = (real_t)s->step;
#define SENSOR_COPY_S(n, u, lsb) out[i++] = s->n;
#define SENSOR_COPY_B(n, u, lsb) \
    for (int k = 0; k < ROTOR_N_BLADES; k++) \
        out[i++] = s->n[k];
    ROTOR_SENSOR_LIST(SENSOR_COPY_S, SENSOR_COPY_B)
#undef SENSOR_COPY_S
#undef SENSOR_COPY_B
}
