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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_failure_names_its_step),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
