/* test_trim_request.c - the trim's interface: bad requests are refused
 * with nothing changed; the model's modes (IC, HOLD, a latched fault) and
 * other commands stop or pause it with a message; the revolution means it
 * works from equal the plain mean of the sensor record. */
#include "trim_harness.h"

/* The executive state the trim watches: only mode and fault are read. */
static exec_t g_ex;

static void ic_scenario_b(void)
{
    ic_scenario_b_conditions();
    memset(&g_ex, 0, sizeof g_ex);
    g_ex.mode = EXEC_MODE_OPERATE;
    trim_attach(&g_ex);
}

static trim_request_t good_request(trim_mode_t mode)
{
    trim_request_t r;
    trim_request_default(&r, mode);
    r.thrust = (real_t)3652.0;
    return r;
}

/* trim_start(bad) must return the code and change neither the trim's
 * status nor the rotor's inputs. */
static void expect_refused(const trim_request_t *r, int code)
{
    trim_status_t before, after;
    pitch_in_t in_before, in_after;
    trim_get_status(&before);
    rotor_get_inputs(&in_before);
    const int pending = rotor_inputs_pending();
    assert_int_equal(trim_start(r), code);
    trim_get_status(&after);
    rotor_get_inputs(&in_after);
    assert_memory_equal(&before, &after, sizeof before);
    assert_memory_equal(&in_before, &in_after, sizeof in_before);
    assert_int_equal(rotor_inputs_pending(), pending);
}

static void test_bad_requests_change_nothing(void **state)
{
    (void)state;
    ic_scenario_b();
    harness_run(5);
    trim_request_t r;
    trim_request_default(&r, TRIM_MODE_MOMENT);
    expect_refused(&r, TRIM_E_REQUEST); /* thrust 0: not set */
    expect_refused(NULL, TRIM_E_REQUEST);
    const double bad_thrust[] = { NAN, INFINITY, -INFINITY, -3652.0, 5.0, 12001.0 };
    for (unsigned i = 0; i < sizeof bad_thrust / sizeof bad_thrust[0]; i++) {
        r = good_request(TRIM_MODE_MOMENT);
        r.thrust = (real_t)bad_thrust[i];
        expect_refused(&r, TRIM_E_REQUEST);
    }
    r = good_request(TRIM_MODE_PROPULSIVE);
    r.fx = (real_t)NAN;
    expect_refused(&r, TRIM_E_REQUEST);
    r.fx = (real_t)2500.0;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.mode = (trim_mode_t)7;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.tol_thrust = 0;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.tol_moment = (real_t)NAN;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_FLAP);
    r.tol_flap = (real_t)-1e-3;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.avg_revs = 0;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.avg_fine_revs = 21;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.settle_revs = 51;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.max_iter = 0;
    expect_refused(&r, TRIM_E_REQUEST);
    r = good_request(TRIM_MODE_MOMENT);
    r.damping = (real_t)1.5;
    expect_refused(&r, TRIM_E_REQUEST);
    /* the model's state */
    r = good_request(TRIM_MODE_MOMENT);
    g_ex.mode = EXEC_MODE_IC;
    expect_refused(&r, TRIM_E_MODE);
    g_ex.mode = EXEC_MODE_HOLD;
    g_ex.fault = ROTOR_FAULT_NONFINITE;
    expect_refused(&r, TRIM_E_FAULT);
    /* in HOLD a good one starts paused, and runs on OPERATE */
    g_ex.fault = 0;
    assert_int_equal(trim_start(&r), 0);
    trim_status_t st;
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_RUNNING);
    assert_int_equal(st.paused, 1);
    assert_string_equal(st.message, "paused: model in HOLD");
    g_ex.mode = EXEC_MODE_OPERATE;
    trim_step();
    trim_get_status(&st);
    assert_int_equal(st.paused, 0);
    /* a good one is taken while running */
    assert_int_equal(trim_start(&r), 0);
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_RUNNING);
    assert_int_equal(st.paused, 0);
    /* a bad request while running changes nothing either */
    r.thrust = (real_t)NAN;
    expect_refused(&r, TRIM_E_REQUEST);
    trim_stop();
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_OFF);
    assert_string_equal(st.message, "stopped by the operator");
}

/* Runs until the trim's first input change has been given to the rotor. */
static void run_until_inputs_move(void)
{
    pitch_in_t in0, in;
    rotor_get_inputs(&in0);
    for (int i = 0; i < 60 * 30; i++) {
        trim_step();
        rotor_get_inputs(&in);
        if (memcmp(&in, &in0, sizeof in) != 0)
            return;
    }
    fail_msg("the trim never moved the inputs");
}

static void test_hold_pauses_ic_stops(void **state)
{
    (void)state;
    ic_scenario_b();
    trim_request_t r = good_request(TRIM_MODE_MOMENT);
    assert_int_equal(trim_start(&r), 0);
    run_until_inputs_move();
    /* HOLD: no step runs, the trim pauses and does nothing */
    g_ex.mode = EXEC_MODE_HOLD;
    trim_poll();
    trim_status_t st, st2;
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_RUNNING);
    assert_int_equal(st.paused, 1);
    assert_string_equal(st.message, "paused: model in HOLD");
    pitch_in_t in0, in;
    rotor_get_inputs(&in0);
    for (int i = 0; i < 100; i++)
        trim_poll();
    rotor_get_inputs(&in);
    assert_memory_equal(&in, &in0, sizeof in);
    trim_get_status(&st2);
    assert_memory_equal(&st, &st2, sizeof st);
    /* back to OPERATE: it resumes */
    g_ex.mode = EXEC_MODE_OPERATE;
    trim_step();
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_RUNNING);
    assert_int_equal(st.paused, 0);
    /* IC: the operating point is gone, the trim stops */
    g_ex.mode = EXEC_MODE_IC;
    trim_poll();
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_OFF);
    assert_string_equal(st.message, "stopped: the model was re-initialised (IC)");
}

static void test_new_ic_without_exec_stops(void **state)
{
    (void)state;
    ic_scenario_b();
    trim_attach(NULL);
    trim_request_t r = good_request(TRIM_MODE_FLAP);
    assert_int_equal(trim_start(&r), 0);
    for (int i = 0; i < 200; i++)
        trim_step();
    ic_scenario_b(); /* a new IC: the sensor step count starts again */
    trim_attach(NULL);
    trim_step();
    trim_status_t st;
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_OFF);
    assert_string_equal(st.message, "stopped: the model was re-initialised (IC)");
}

static void test_fault_fails(void **state)
{
    (void)state;
    ic_scenario_b();
    trim_request_t r = good_request(TRIM_MODE_MOMENT);
    assert_int_equal(trim_start(&r), 0);
    for (int i = 0; i < 100; i++)
        trim_step();
    g_ex.mode = EXEC_MODE_HOLD;
    g_ex.fault = ROTOR_FAULT_NONFINITE;
    trim_poll();
    trim_status_t st;
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_FAILED);
    assert_string_equal(st.message, "failed: model fault latched (code 1)");
}

static void test_other_command_stops(void **state)
{
    (void)state;
    ic_scenario_b();
    trim_request_t r = good_request(TRIM_MODE_MOMENT);
    assert_int_equal(trim_start(&r), 0);
    run_until_inputs_move();
    pitch_in_t in;
    rotor_get_inputs(&in);
    in.target.theta_1s += (real_t)(0.1 * DEG_D); /* the console's "cyclic" */
    assert_int_equal(rotor_set_inputs(&in), 0);
    trim_step();
    trim_status_t st;
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_OFF);
    assert_string_equal(st.message, "stopped: another command changed theta_1s");
    /* the tunnel speed is the operator's: changing it does not stop a trim */
    assert_int_equal(trim_start(&r), 0);
    run_until_inputs_move();
    rotor_get_inputs(&in);
    in.target.v_tunnel += (real_t)1.0;
    assert_int_equal(rotor_set_inputs(&in), 0);
    trim_step();
    trim_get_status(&st);
    assert_int_equal(st.state, TRIM_RUNNING);
    trim_stop();
}

/* The revolution means handed to the background equal the plain mean of
 * the records of the steps they name (computed here in double), for every
 * channel; the multiblade flap with libm sine and cosine. Float tolerance:
 * 60 values summed in single precision, relative 60 x 2^-24 ~ 4e-6 of the
 * largest |value| in the revolution; 1e-5 of it. Reference 1e-12. */
static void test_revolution_means(void **state)
{
    (void)state;
    ic_scenario_b();
    trim_rev_t rev;
    const unsigned n = rotor_config()->steps_per_rev;
    /* record 3 revolutions, then compare the latest completed one */
    static rotor_sensors_t rec[3 * 240];
    uint32_t first = 0;
    for (unsigned i = 0; i < 3 * n; i++) {
        trim_step();
        rec[i] = *rotor_sensors();
        if (i == 0)
            first = rec[i].step;
    }
    assert_int_equal(trim_rev_latest(&rev), 1);
    assert_int_equal(rev.last_step - rev.first_step + 1, n);
    assert_true(rev.first_step >= first && rev.last_step <= first + 3 * n - 1);
    double fz = 0, mx = 0, pw = 0, f1c = 0, f1s = 0, f0 = 0, mfz = 0, mmx = 0, mpw = 0, mf = 0;
    for (uint32_t s = rev.first_step; s <= rev.last_step; s++) {
        const rotor_sensors_t *r = &rec[s - first];
        assert_int_equal(r->step, s);
        fz += D(r->fz);
        mx += D(r->mx);
        pw += D(r->power);
        mfz = fmax(mfz, fabs(D(r->fz)));
        mmx = fmax(mmx, fabs(D(r->mx)));
        mpw = fmax(mpw, fabs(D(r->power)));
        for (int k = 0; k < 4; k++) {
            const double p = D(r->psi) * DEG_D + k * PI_D / 2; /* psi in deg */
            f0 += D(r->tip_flap[k]) / 4;
            f1c += D(r->tip_flap[k]) * cos(p) / 2;
            f1s += D(r->tip_flap[k]) * sin(p) / 2;
            mf = fmax(mf, fabs(D(r->tip_flap[k])));
        }
    }
#ifdef RTROTOR_REFERENCE
    const double tol = 1e-12;
#else
    const double tol = 1e-5;
#endif
    print_message("  rev %u: Fz %.3f mean %.3f; Mx %.4f; flap 1c %.4g 1s %.4g mm\n", rev.index,
                  D(rev.m.fz), fz / n, D(rev.m.mx), D(rev.m.flap_1c) * 1e3, D(rev.m.flap_1s) * 1e3);
    assert_true(fabs(D(rev.m.fz) - fz / n) <= tol * mfz);
    assert_true(fabs(D(rev.m.mx) - mx / n) <= tol * mmx);
    assert_true(fabs(D(rev.m.power) - pw / n) <= tol * mpw);
    assert_true(fabs(D(rev.m.flap_0) - f0 / n) <= tol * mf);
    assert_true(fabs(D(rev.m.flap_1c) - f1c / n) <= tol * mf);
    assert_true(fabs(D(rev.m.flap_1s) - f1s / n) <= tol * mf);
}

/* A thrust the rotor cannot give (12000 N in hover, C_T/sigma = 0.21:
 * beyond stall before the 20 deg collective limit): the trim must end
 * FAILED, with a "failed: " message, within a bounded time (the default
 * 20 iterations and three Jacobians: at most about 40 averages of about 6
 * revolutions, 300 revolutions bound), and leave the rotor at the
 * controls it reports (the best point it measured). */
static void test_unreachable_target_fails(void **state)
{
    (void)state;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    pitch_in_t in = harness_inputs(0.0, 0.0, 8.0, 0.0, 0.0);
    assert_int_equal(rotor_ic(&cfg, &in), 0);
    trim_attach(NULL);
    trim_request_t r = good_request(TRIM_MODE_MOMENT);
    r.thrust = (real_t)12000.0;
    assert_int_equal(trim_start(&r), 0);
    assert_int_equal(trim_run_until_done(300), TRIM_FAILED);
    trim_status_t st;
    trim_get_status(&st);
    print_status(&st);
    assert_true(strncmp(st.message, "failed: ", 8) == 0);
    pitch_in_t now;
    rotor_get_inputs(&now);
    assert_true(now.target.theta_0 == st.controls[0] && now.target.theta_1c == st.controls[1] &&
                now.target.theta_1s == st.controls[2]);
    assert_true(D(st.residual[0]) < -0.1 * 12000.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_requests_change_nothing),
        cmocka_unit_test(test_hold_pauses_ic_stops),
        cmocka_unit_test(test_new_ic_without_exec_stops),
        cmocka_unit_test(test_fault_fails),
        cmocka_unit_test(test_other_command_stops),
        cmocka_unit_test(test_revolution_means),
        cmocka_unit_test(test_unreachable_target_fails),
    };
    return cmocka_run_group_tests_name("trim: interface (" BUILD_NAME ")", tests, NULL, NULL);
}
