/* test_rotor_ic_failure.c - an IC that cannot be built says which step
 * failed and why (issue 14, defect 4: "initial-condition computation
 * failed" alone named neither), and a failed IC leaves the live model as
 * it was. One bad field per case; the sentence must name the process. */
#include <string.h>

#include "rotor_harness.h"
#include "core/consts.h"

static void expect_failure(const rotor_config_t *cfg, const pitch_in_t *in, const char *step)
{
    assert_int_equal(rotor_ic(cfg, in), -1);
    print_message("IC failure: %s\n", rotor_ic_failure());
    assert_non_null(strstr(rotor_ic_failure(), step));
    /* the control layer's sentence (CONTROL_TEXT_MAX 200 with the NUL) is
     * "initial-condition computation failed in " (40) + this + at most
     * ": the previous configuration's IC failed too" (44): 115 left */
    assert_true(strlen(rotor_ic_failure()) <= 115);
}

static void test_each_failure_names_its_step(void **state)
{
    (void)state;
    rotor_config_t good;
    rotor_config_default(&good);
    const pitch_in_t in = harness_inputs(40, -4, 8, 0, 0);
    assert_int_equal(rotor_ic(&good, &in), 0);
    assert_string_equal(rotor_ic_failure(), "");
    const real_t thrust_before = rotor_sensors()->thrust;

    rotor_config_t c = good;
    c.steps_per_rev = 100;
    expect_failure(&c, &in, "steps per revolution");
    c = good;
    c.omega = RC(1500.0) * RT_RPM;
    expect_failure(&c, &in, "500..1400 rpm");
    pitch_in_t bad_in = harness_inputs(40, -4, 45, 0, 0);
    expect_failure(&good, &bad_in, "input is out of range");
    /* scenario b's tunnel speed at 1400 rpm: the advancing tip at Ma_x
     * (Omega r_9 + V_x) / a = (146.6 rad/s 1.946 m + 91 m/s) / 340 m/s = 1.11, past
     * the tables' 0.90 */
    c = good;
    c.omega = RC(1400.0) * RT_RPM;
    const pitch_in_t fast = harness_inputs(91, -4, 8, 0, 0);
    expect_failure(&c, &fast, "Mach range");
    c = good;
    c.temperature = RC(120.0);
    expect_failure(&c, &in, "AERO");
    c = good;
    c.zeta = RC(-0.1);
    expect_failure(&c, &in, "ROOT");
    c = good;
    c.rates.pitch = RC(0.0);
    expect_failure(&c, &in, "PITCH");
    c = good;
    c.inflow_mu_lo = RC(0.2);
    c.inflow_mu_hi = RC(0.1);
    expect_failure(&c, &in, "inflow");
    c = good;
    c.pitch_horn = RC(0.0);
    expect_failure(&c, &in, "THRUST");

    /* none of them touched the live model */
    assert_true(rotor_sensors()->thrust == thrust_before);
    assert_int_equal(rotor_ic(&good, &in), 0);
    assert_string_equal(rotor_ic_failure(), "");
}

/* In operation: a tunnel speed that pitch_validate allows but that takes
 * the advancing tip past the tables is refused (-2), the pending inputs
 * unchanged. At 1050 rpm, Omega r_9 = 214.0 m/s; a = 340.3 m/s at 288.2 K;
 * the tables end at Ma_x 0.90: V_x up to 92.3 m/s. */
static void test_tunnel_speed_beyond_tables_refused(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    const pitch_in_t in = harness_inputs(40, 0, 8, 0, 0);
    assert_int_equal(rotor_ic(&cfg, &in), 0);
    const pitch_in_t ok = harness_inputs(91, 0, 8, 0, 0), bad = harness_inputs(94, 0, 8, 0, 0);
    assert_int_equal(rotor_set_inputs(&bad), -2);
    pitch_in_t got;
    rotor_get_inputs(&got);
    assert_memory_equal(&got, &in, sizeof got);
    assert_int_equal(rotor_set_inputs(&ok), 0);
    /* 94 m/s with the shaft tilted 25 deg: V_x = 85 m/s, inside */
    const pitch_in_t tilted = harness_inputs(94, 25, 8, 0, 0);
    assert_int_equal(rotor_set_inputs(&tilted), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_failure_names_its_step),
        cmocka_unit_test(test_tunnel_speed_beyond_tables_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
