/* test_rotor_inputs.c - operator inputs reach the model through the
 * pending buffer: a newer input replaces one that no step has taken yet
 * (in IC and HOLD no step runs), a step takes the latest whole, and an
 * out-of-range input is refused with nothing changed. */
#include "rotor_harness.h"

static void test_latest_input_wins_and_bad_input_changes_nothing(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    pitch_in_t in = harness_inputs(0, 0, 6, 0, 0);
    assert_int_equal(rotor_ic(&cfg, &in), 0);
    /* two inputs before any step: must not wait, the second one wins */
    pitch_in_t a = harness_inputs(10, 0, 7, 0, 0), b = harness_inputs(20, 0, 7.5, 0.5, 0);
    assert_int_equal(rotor_set_inputs(&a), 0);
    assert_int_equal(rotor_set_inputs(&b), 0);
    pitch_in_t got;
    rotor_get_inputs(&got);
    assert_memory_equal(&got, &b, sizeof got);
    /* out of range: refused, the pending input stays */
    pitch_in_t bad = harness_inputs(20, 0, 45, 0, 0);
    assert_int_equal(rotor_set_inputs(&bad), -1);
    bad = harness_inputs(NAN, 0, 7, 0, 0);
    assert_int_equal(rotor_set_inputs(&bad), -1);
    rotor_get_inputs(&got);
    assert_memory_equal(&got, &b, sizeof got);
    /* a step takes it: collective and lateral cyclic each move one
     * rate-limited step toward 7.5 and 0.5 deg; blade 1 is then at 6 deg */
    harness_step();
    rotor_get_inputs(&got);
    assert_memory_equal(&got, &b, sizeof got);
    const double per_step = D(cfg.rates.pitch) * D(rotor_step_seconds());
    const double want = 6 * DEG_D + per_step + per_step * cos(6 * DEG_D);
    assert_true(fabs(D(rotor_sensors()->pitch[0]) * DEG_D - want) < 1e-6); /* record in deg */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_latest_input_wins_and_bad_input_changes_nothing),
    };
    return cmocka_run_group_tests_name("rotor inputs (" BUILD_NAME ")", tests, NULL, NULL);
}
