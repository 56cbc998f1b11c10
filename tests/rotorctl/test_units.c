/* test_units.c - the unit token of rotorctl's CSV headers and how a
 * header column is split back into name and unit (tools/rotorctl/units.c,
 * docs/ROTORCTL.md "Units"). Format tests: no tolerances. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "rotorctl/units.h"
#include "struct/sensors.h"

static void test_token(void **state)
{
    (void)state;
    static const char *const unit[] = { "N", "N m", "m/s", "kg/m^3", "m/s^2",
                                        "1", "rad", "deg", "N m/m",  "" };
    static const char *const tok[] = { "N", "Nm",  "m_s", "kg_m3", "m_s2",
                                       "",  "rad", "deg", "Nm_m",  "" };
    for (size_t i = 0; i < sizeof unit / sizeof unit[0]; i++) {
        char out[32];
        units_token(unit[i], out, sizeof out);
        assert_string_equal(out, tok[i]);
    }
    char col[64];
    units_column("thrust", "N", col, sizeof col);
    assert_string_equal(col, "thrust_N");
    units_column("m_flap1", "N m", col, sizeof col);
    assert_string_equal(col, "m_flap1_Nm");
    units_column("v0", "m/s", col, sizeof col);
    assert_string_equal(col, "v0_m_s");
    units_column("tip_flap1", "m", col, sizeof col);
    assert_string_equal(col, "tip_flap1_m");
    units_column("mu", "1", col, sizeof col);
    assert_string_equal(col, "mu");
}

static void expect_split(const char *column, const char *name, const char *unit, int known)
{
    char n[64], u[64];
    assert_int_equal(units_split(column, n, sizeof n, u, sizeof u), known);
    assert_string_equal(n, name);
    assert_string_equal(u, unit);
}

static void test_split(void **state)
{
    (void)state;
    /* with units in the header, whatever the catalog of this build says */
    expect_split("thrust_N", "thrust", "N", 1);
    expect_split("m_flap1_Nm", "m_flap1", "N m", 1);
    expect_split("v0_m_s", "v0", "m/s", 1);
    expect_split("pitch1_deg", "pitch1", "deg", 1);
    expect_split("pitch1_rad", "pitch1", "rad", 1);
    expect_split("step_time_ns", "step_time", "ns", 1); /* not "step" + "time_ns" */
    expect_split("f_z_N_m", "f_z", "N/m", 1);           /* snapshot rows */
    expect_split("mu", "mu", "1", 1);
    /* a header without units: the catalog's */
    expect_split("thrust", "thrust", "N", 1);
    expect_split("tip_flap3", "tip_flap3", rotor_sensor_info[ROTOR_SI_tip_flap + 2].unit, 1);
    /* the timebase unit is known only while connected */
    expect_split("step_time", "step_time", "", 0);
    /* not rotorctl's */
    expect_split("rpm_x", "rpm_x", "", 0);
    expect_split("thrust_", "thrust_", "", 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = { cmocka_unit_test(test_token),
                                        cmocka_unit_test(test_split) };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
