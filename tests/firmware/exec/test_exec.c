/* test_exec.c - the executive: mode transitions, stage scheduling, timing
 * and overrun accounting, driven by a fake clock that the stages advance. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "exec/exec.h"

static uint32_t fake_now;
static uint32_t fake_clock(void)
{
    return fake_now;
}

/* Each stage advances the clock by its configured cost and may fault. */
static uint32_t cost[3];
static int fault_in[3];
static int runs[3];
static int stage0(void)
{
    runs[0]++;
    fake_now += cost[0];
    return fault_in[0];
}
static int stage1(void)
{
    runs[1]++;
    fake_now += cost[1];
    return fault_in[1];
}
static int stage2(void)
{
    runs[2]++;
    fake_now += cost[2];
    return fault_in[2];
}
static const exec_stage_t stages[3] = { { "A", stage0 }, { "B", stage1 }, { "C", stage2 } };

static int ic_result, ic_calls;
static int ic_fn(void)
{
    ic_calls++;
    return ic_result;
}

static exec_t ex;

/* period = 1000 counts: clock 1 MHz, 1000 Hz step */
static exec_config_t config(void)
{
    exec_config_t c = { .stages = stages,
                        .n_stages = 3,
                        .ic = ic_fn,
                        .clock = fake_clock,
                        .clock_hz = 1000000,
                        .rate_hz = 1000 };
    return c;
}

static int setup(void **state)
{
    (void)state;
    fake_now = 12345;
    for (int i = 0; i < 3; i++) {
        cost[i] = 10;
        fault_in[i] = 0;
        runs[i] = 0;
    }
    ic_result = 0;
    ic_calls = 0;
    exec_config_t c = config();
    assert_int_equal(exec_init(&ex, &c), EXEC_OK);
    return 0;
}

static void tick_at_period(void)
{
    /* the timer ticks every period; stages consumed part of it already */
    exec_tick(&ex);
}

static void test_init_rejects_bad_config(void **state)
{
    (void)state;
    exec_t e;
    exec_config_t c = config();
    c.clock = NULL;
    assert_int_equal(exec_init(&e, &c), EXEC_E_CONFIG);
    c = config();
    c.rate_hz = 0;
    assert_int_equal(exec_init(&e, &c), EXEC_E_CONFIG);
    c = config();
    c.n_stages = EXEC_MAX_STAGES + 1;
    assert_int_equal(exec_init(&e, &c), EXEC_E_CONFIG);
    c = config();
    c.rate_hz = c.clock_hz + 1;
    assert_int_equal(exec_init(&e, &c), EXEC_E_CONFIG);
    exec_stage_t bad[1] = { { "x", NULL } };
    c = config();
    c.stages = bad;
    c.n_stages = 1;
    assert_int_equal(exec_init(&e, &c), EXEC_E_CONFIG);
}

static void test_starts_in_ic_and_needs_ic_work(void **state)
{
    (void)state;
    assert_int_equal(ex.mode, EXEC_MODE_IC);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_E_TRANSITION);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_HOLD), EXEC_E_TRANSITION);
    assert_int_equal(ex.mode, EXEC_MODE_IC);
    assert_int_equal(exec_run_ic(&ex), EXEC_OK);
    assert_int_equal(ic_calls, 1);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
    assert_int_equal(ex.mode, EXEC_MODE_OPERATE);
}

static void test_transitions(void **state)
{
    (void)state;
    assert_int_equal(exec_run_ic(&ex), EXEC_OK);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_HOLD), EXEC_OK);
    assert_int_equal(ex.mode, EXEC_MODE_HOLD);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_IC), EXEC_OK);
    assert_int_equal(ex.mode, EXEC_MODE_IC);
    assert_int_equal(ic_calls, 2);
    /* from IC, HOLD is not a thing: nothing to hold */
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_HOLD), EXEC_E_TRANSITION);
    assert_int_equal(ex.mode, EXEC_MODE_IC);
}

static void test_ic_failure_stays_in_ic(void **state)
{
    (void)state;
    ic_result = -7;
    assert_int_equal(exec_run_ic(&ex), EXEC_E_IC_FAILED);
    assert_int_equal(ex.mode, EXEC_MODE_IC);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_E_TRANSITION);
}

static void test_stages_run_only_in_operate(void **state)
{
    (void)state;
    tick_at_period(); /* IC: counted, nothing runs */
    assert_int_equal(runs[0], 0);
    assert_int_equal(exec_run_ic(&ex), EXEC_OK);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
    tick_at_period();
    tick_at_period();
    assert_int_equal(runs[0], 2);
    assert_int_equal(runs[2], 2);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_HOLD), EXEC_OK);
    tick_at_period(); /* HOLD: frozen */
    assert_int_equal(runs[0], 2);
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.ticks, 4);
    assert_int_equal(s.steps, 2);
}

static void test_stage_fault_latches_hold(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    fault_in[1] = 42;
    tick_at_period();
    assert_int_equal(ex.mode, EXEC_MODE_HOLD);
    assert_int_equal(ex.fault, 42);
    assert_int_equal(ex.fault_stage, 1);
    assert_int_equal(runs[2], 0); /* later stages skipped */
    fault_in[1] = 0;
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_E_FAULTED);
    assert_int_equal(ex.mode, EXEC_MODE_HOLD);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_IC), EXEC_OK);
    assert_int_equal(ex.fault, 0);
    assert_int_equal(ex.fault_stage, -1);
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
}

/* EXEC_STAGE_HOLD (a safety limit): the step runs to its end, then HOLD,
 * no fault latched, so OPERATE is allowed again at once. */
static void test_stage_hold_request(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    fault_in[1] = EXEC_STAGE_HOLD;
    tick_at_period();
    assert_int_equal(ex.mode, EXEC_MODE_HOLD);
    assert_int_equal(ex.fault, 0);
    assert_int_equal(ex.fault_stage, -1);
    assert_int_equal(runs[2], 1); /* the rest of the step ran */
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.steps, 1);
    tick_at_period(); /* HOLD: frozen */
    assert_int_equal(runs[0], 1);
    fault_in[1] = 0;
    assert_int_equal(exec_set_mode(&ex, EXEC_MODE_OPERATE), EXEC_OK);
    tick_at_period();
    assert_int_equal(ex.mode, EXEC_MODE_OPERATE);
    assert_int_equal(runs[0], 2);
}

static void test_stage_and_step_timing(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    cost[0] = 100;
    cost[1] = 200;
    cost[2] = 300;
    tick_at_period();
    cost[0] = 50;
    cost[1] = 400;
    cost[2] = 100;
    tick_at_period();
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.stage[0].min, 50);
    assert_int_equal(s.stage[0].max, 100);
    assert_int_equal(s.stage[1].sum, 600);
    assert_int_equal(s.stage[2].max, 300);
    assert_int_equal(s.step.min, 550);
    assert_int_equal(s.step.max, 600);
    assert_int_equal(s.step.sum, 1150);
    assert_int_equal(s.overruns, 0);
}

static void test_overrun_accounting(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    const uint32_t durations[4] = { 500, 1200, 1000, 1500 }; /* period 1000 */
    for (int i = 0; i < 4; i++) {
        cost[0] = durations[i];
        cost[1] = cost[2] = 0;
        tick_at_period();
    }
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(ex.period, 1000);
    assert_int_equal(s.overruns, 2); /* 1000 exactly is on time */
    assert_int_equal(s.overrun_sum, 700);
    assert_int_equal(s.overrun_max, 500);
    exec_summary_t sum;
    exec_summarise(&s, ex.period, &sum);
    assert_int_equal(sum.overrun_frac_ppm, 500000); /* 2 of 4 steps */
    assert_int_equal(sum.overrun_mean_ppm, 350000); /* 350 of 1000 */
    assert_int_equal(sum.overrun_max_ppm, 500000);
    assert_int_equal(sum.step_max_ppm, 1500000);
    assert_int_equal(sum.step_mean, 1050);
}

static void test_timing_across_clock_wrap(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    fake_now = UINT32_MAX - 20; /* wraps inside the step */
    cost[0] = 30;
    cost[1] = 30;
    cost[2] = 30;
    tick_at_period();
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.step.max, 90);
    assert_int_equal(s.overruns, 0);
}

static void test_one_second_marks_and_tick_gaps(void **state)
{
    (void)state;
    /* 1000 Hz: a mark every 1000 ticks, stamped with the tick's entry time */
    for (int i = 0; i < 2500; i++) {
        fake_now += 1000;
        exec_tick(&ex);
    }
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.mark_count, 2);
    assert_int_equal(s.mark_stamp - s.mark_prev, 1000000);
    assert_int_equal(s.tick_gap_min, 1000);
    assert_int_equal(s.tick_gap_max, 1000);
}

static void test_reset_stats(void **state)
{
    (void)state;
    exec_run_ic(&ex);
    exec_set_mode(&ex, EXEC_MODE_OPERATE);
    cost[0] = 5000;
    tick_at_period();
    exec_reset_stats(&ex);
    exec_stats_t s;
    exec_get_stats(&ex, &s);
    assert_int_equal(s.steps, 0);
    assert_int_equal(s.overruns, 0);
    assert_int_equal(s.step.max, 0);
    assert_int_equal(ex.mode, EXEC_MODE_OPERATE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_init_rejects_bad_config, setup),
        cmocka_unit_test_setup(test_starts_in_ic_and_needs_ic_work, setup),
        cmocka_unit_test_setup(test_transitions, setup),
        cmocka_unit_test_setup(test_ic_failure_stays_in_ic, setup),
        cmocka_unit_test_setup(test_stages_run_only_in_operate, setup),
        cmocka_unit_test_setup(test_stage_fault_latches_hold, setup),
        cmocka_unit_test_setup(test_stage_hold_request, setup),
        cmocka_unit_test_setup(test_stage_and_step_timing, setup),
        cmocka_unit_test_setup(test_overrun_accounting, setup),
        cmocka_unit_test_setup(test_timing_across_clock_wrap, setup),
        cmocka_unit_test_setup(test_one_second_marks_and_tick_gaps, setup),
        cmocka_unit_test_setup(test_reset_stats, setup),
    };
    return cmocka_run_group_tests_name("exec", tests, NULL, NULL);
}
