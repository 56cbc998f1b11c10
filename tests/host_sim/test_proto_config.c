/* test_proto_config.c - configuration changes over the binary protocol
 * (issue 14, defect 4): a rejected PARAM_SET is a NAK with its reason code
 * and text and changes nothing, and the program keeps running and ends
 * with status 0.
 *   host_sim: rotor speed and steps per revolution outside the table's
 *     ranges (struct/rotor_config.h: 500..1400 rpm; 60, 120, 240) or not
 *     whole are NAKed BAD_VALUE, an IC-only parameter in OPERATE is NAKed
 *     WRONG_MODE; the ends of the range are accepted.
 *   soft_blade_sim (the same application with a blade that has no
 *     equilibrium below 700 rpm, see its header): a legal rotor speed whose
 *     IC fails is NAKed IC_FAILED; every parameter, the step rate and the
 *     mode are as before, and the restored model runs: its thrust is the
 *     default rotor's, as host_sim computes it, within 1 % (the soft blade
 *     is the rotest blade at 1050 rpm up to the rounding of
 *     nu^2 = nu0^2 + K Omega^2 in single precision, a few ulp of nu^2; a
 *     model left at the refused 600 rpm would have about a third of it).
 * Programs: $RTROTOR_BUILD/host_sim and
 * $RTROTOR_BUILD/tests/host_sim/soft_blade_sim (default build/). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "link/link.h"
#include "proto/proto.h"

#define MAX_PARAMS 64
static char g_name[MAX_PARAMS][32];
static unsigned g_n_params;
static int g_id_rpm = -1, g_id_steps = -1, g_id_scenario = -1;

static void on_link_failure(const char *msg)
{
    fail_msg("%s", msg);
}

static const char *build_path(const char *rel)
{
    static char path[2][1024];
    static int k;
    const char *b = getenv("RTROTOR_BUILD");
    k ^= 1;
    snprintf(path[k], sizeof path[k], "%s/%s", b && *b ? b : "build", rel);
    return path[k];
}

/* Spawn argv on pipes and switch its console to the binary protocol. */
static void start(const char *const argv[])
{
    link_spawn(argv, 0);
    (void)link_open();
}

/* After each test, passed or failed: no simulator left running (a failed
 * assertion skips finish(); an orphan holding the output pipe would hang
 * the test runner). */
static int stop_child(void **state)
{
    (void)state;
    link_terminate();
    return 0;
}

/* Ends the program the clean way: text console, `exit 0`, status 0. */
static void finish(void)
{
    assert_int_equal(link_request(PROTO_T_TEXT_MODE, NULL, 0)->type, PROTO_T_ACK);
    link_write("exit 0\n", 7);
    const int st = link_wait(10.0);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
}

/* Every parameter's value (PARAM_INFO pages), names on the first call. */
static void read_params(float *v)
{
    unsigned first = 0, total = 1;
    while (first < total) {
        const uint8_t a = (uint8_t)first;
        const link_frame_t *f = link_request(PROTO_T_PARAM_INFO, &a, 1);
        assert_int_equal(f->type, PROTO_T_PARAM_INFO_R);
        assert_true(f->p[PW_PAGE_COUNT] > 0);
        total = f->p[PW_PAGE_TOTAL];
        assert_true(total <= MAX_PARAMS);
        size_t at = PW_PAGE_ENTRIES;
        for (unsigned i = 0; i < f->p[PW_PAGE_COUNT]; i++) {
            const unsigned id = f->p[at];
            const char *name = (const char *)&f->p[at + PW_PRM_NAME];
            const char *unit = name + strlen(name) + 1;
            v[id] = proto_get_f32(&f->p[at + PW_PRM_VALUE]);
            snprintf(g_name[id], sizeof g_name[id], "%.31s", name);
            at = (size_t)(unit + strlen(unit) + 1 - (const char *)f->p);
        }
        first += f->p[PW_PAGE_COUNT];
    }
    g_n_params = total;
    for (unsigned i = 0; i < g_n_params; i++) {
        if (!strcmp(g_name[i], "rpm"))
            g_id_rpm = (int)i;
        if (!strcmp(g_name[i], "steps_per_rev"))
            g_id_steps = (int)i;
        if (!strcmp(g_name[i], "scenario"))
            g_id_scenario = (int)i;
    }
    assert_true(g_id_rpm >= 0 && g_id_steps >= 0 && g_id_scenario >= 0);
}

static const link_frame_t *param_set(int id, float value)
{
    uint8_t p[PW_PARAM_SET_LEN] = { (uint8_t)id };
    proto_put_f32(&p[PW_PARAM_SET_VALUE], value);
    return link_request(PROTO_T_PARAM_SET, p, sizeof p);
}

static void set_mode(uint8_t mode)
{
    assert_int_equal(link_request(PROTO_T_SET_MODE, &mode, 1)->type, PROTO_T_ACK);
}

/* A NAK with this code and a reason text starting with `why`. */
static void assert_nak(const link_frame_t *f, int code, const char *why)
{
    assert_int_equal(f->type, PROTO_T_NAK);
    assert_int_equal(f->p[PW_NAK_TYPE], PROTO_T_PARAM_SET);
    assert_int_equal(f->p[PW_NAK_CODE], code);
    char text[PW_NAK_TEXT_MAX + 1] = "";
    const size_t n = f->len - PW_NAK_TEXT;
    assert_true(n > 0 && n <= PW_NAK_TEXT_MAX);
    memcpy(text, &f->p[PW_NAK_TEXT], n);
    assert_true(strncmp(text, why, strlen(why)) == 0);
}

/* Nothing changed: every parameter, the step rate, steps/rev, the mode. */
static void assert_unchanged(const float *before, uint32_t rate_hz, unsigned spr, int mode)
{
    float now[MAX_PARAMS];
    read_params(now);
    for (unsigned i = 0; i < g_n_params; i++)
        if (memcmp(&now[i], &before[i], sizeof now[i]) != 0)
            fail_msg("parameter %s changed from %g to %g", g_name[i], (double)before[i],
                     (double)now[i]);
    const link_frame_t *h = link_request(PROTO_T_HELLO, NULL, 0);
    assert_int_equal(proto_get_u32(&h->p[PW_HELLO_RATE_HZ]), rate_hz);
    assert_int_equal(proto_get_u16(&h->p[PW_HELLO_STEPS_PER_REV]), spr);
    assert_int_equal(h->p[PW_HELLO_MODE], mode);
}

/* Thrust of the first telemetry frame at step `at` after OPERATE. */
static float thrust_at_step(uint32_t at)
{
    link_read_catalog();
    const int ch[2] = { link_channel("step"), link_channel("thrust") };
    assert_true(ch[0] >= 0 && ch[1] >= 0);
    uint8_t tc[PW_TELEM_IDS + 2] = { [PW_TELEM_FORMAT] = PROTO_FMT_F32, [PW_TELEM_N] = 2 };
    proto_put_u16(&tc[PW_TELEM_DECIMATION], 1);
    tc[PW_TELEM_IDS] = (uint8_t)ch[0];
    tc[PW_TELEM_IDS + 1] = (uint8_t)ch[1];
    set_mode(0); /* IC: the step count restarts */
    assert_int_equal(link_request(PROTO_T_TELEM_CONFIG, tc, sizeof tc)->type, PROTO_T_ACK);
    link_drop_pending();
    set_mode(1); /* OPERATE */
    for (;;) {
        const link_frame_t *t = link_next_telemetry(1);
        const uint32_t step = proto_get_u32(&t->p[PW_TEL_STEP]);
        if (step < at)
            continue;
        assert_int_equal(step, at);
        const float thrust = proto_get_f32(&t->p[PW_TEL_VALUES + 4]);
        uint8_t off[PW_TELEM_IDS] = { [PW_TELEM_FORMAT] = PROTO_FMT_F32 };
        proto_put_u16(&off[PW_TELEM_DECIMATION], 1);
        assert_int_equal(link_request(PROTO_T_TELEM_CONFIG, off, sizeof off)->type, PROTO_T_ACK);
        link_drop_pending();
        return thrust;
    }
}

static float g_thrust_default;

static void test_out_of_range_rotor_is_nakked(void **state)
{
    (void)state;
    const char *const argv[] = {
        build_path("host_sim"), "--realtime", "--seconds", "120", "--quiet", NULL
    };
    start(argv);
    float before[MAX_PARAMS];
    read_params(before);
    assert_true(before[g_id_rpm] == 1050.0f && before[g_id_steps] == 60.0f);
    /* IC-time parameters in OPERATE: wrong mode, nothing changes */
    assert_nak(param_set(g_id_rpm, 1200.0f), PROTO_E_WRONG_MODE, "not allowed in the current mode");
    assert_unchanged(before, 1050, 60, 1);
    set_mode(0);
    /* the documented range's neighbours, non-whole and non-finite values */
    const float bad_rpm[] = { 1401.0f,  1450.0f, 1500.0f, 499.0f,  0.0f,
                              -1050.0f, 1050.5f, NAN,     INFINITY };
    for (size_t i = 0; i < sizeof bad_rpm / sizeof bad_rpm[0]; i++) {
        assert_nak(param_set(g_id_rpm, bad_rpm[i]), PROTO_E_BAD_VALUE, "value out of range");
        assert_unchanged(before, 1050, 60, 0);
    }
    const float bad_steps[] = { 100.0f, 59.0f, 61.0f, 241.0f, 0.0f, 120.5f, NAN };
    for (size_t i = 0; i < sizeof bad_steps / sizeof bad_steps[0]; i++) {
        assert_nak(param_set(g_id_steps, bad_steps[i]), PROTO_E_BAD_VALUE, "value out of range");
        assert_unchanged(before, 1050, 60, 0);
    }
    /* the top of the range in scenario b's forward flight: the advancing tip
     * would pass the section tables' Mach range - refused with the step and
     * the reason, nothing changed; in hover (scenario a) it is inside */
    assert_nak(param_set(g_id_rpm, 1400.0f), PROTO_E_IC_FAILED,
               "initial-condition computation failed in AERO: the advancing tip");
    assert_unchanged(before, 1050, 60, 0);
    assert_int_equal(param_set(g_id_scenario, 0.0f)->type, PROTO_T_ACK);
    /* the ends of the range work: 1400 rpm x 60 = 1400 Hz, 500 rpm x 240 */
    assert_int_equal(param_set(g_id_rpm, 1400.0f)->type, PROTO_T_ACK);
    assert_int_equal(proto_get_u32(&link_request(PROTO_T_HELLO, NULL, 0)->p[PW_HELLO_RATE_HZ]),
                     1400);
    assert_int_equal(param_set(g_id_rpm, 500.0f)->type, PROTO_T_ACK);
    assert_int_equal(param_set(g_id_steps, 240.0f)->type, PROTO_T_ACK);
    assert_int_equal(proto_get_u32(&link_request(PROTO_T_HELLO, NULL, 0)->p[PW_HELLO_RATE_HZ]),
                     2000);
    assert_int_equal(param_set(g_id_steps, 60.0f)->type, PROTO_T_ACK);
    assert_int_equal(param_set(g_id_rpm, 1050.0f)->type, PROTO_T_ACK);
    assert_int_equal(param_set(g_id_scenario, 1.0f)->type, PROTO_T_ACK);
    assert_unchanged(before, 1050, 60, 0);
    /* the NAKs are counted by code */
    const link_frame_t *s = link_request(PROTO_T_STATS, NULL, 0);
    assert_int_equal(link_stat(s, PW_ST_NAK(PROTO_E_BAD_VALUE)), 16);
    assert_int_equal(link_stat(s, PW_ST_NAK(PROTO_E_WRONG_MODE)), 1);
    g_thrust_default = thrust_at_step(60);
    assert_true(isfinite(g_thrust_default) && g_thrust_default > 1000.0f);
    finish();
}

static void test_failed_ic_is_nakked_and_rolled_back(void **state)
{
    (void)state;
    const char *const argv[] = { build_path("tests/host_sim/soft_blade_sim"), NULL };
    start(argv);
    float before[MAX_PARAMS];
    read_params(before);
    set_mode(0);
    assert_nak(param_set(g_id_rpm, 600.0f), PROTO_E_IC_FAILED,
               "initial-condition computation failed in ");
    assert_unchanged(before, 1050, 60, 0);
    /* the same blade above its critical speed: the IC runs, so the NAK
     * was the rotor speed's and not a harness that cannot start */
    assert_int_equal(param_set(g_id_rpm, 800.0f)->type, PROTO_T_ACK);
    assert_int_equal(param_set(g_id_rpm, 1050.0f)->type, PROTO_T_ACK);
    assert_nak(param_set(g_id_rpm, 699.0f), PROTO_E_IC_FAILED,
               "initial-condition computation failed in ");
    assert_unchanged(before, 1050, 60, 0);
    /* the restored model runs as the default rotor does */
    const float thrust = thrust_at_step(60);
    print_message("thrust at step 60 after the roll-back %.2f N, host_sim's default rotor %.2f N\n",
                  (double)thrust, (double)g_thrust_default);
    assert_true(g_thrust_default > 0.0f);
    assert_true(fabsf(thrust - g_thrust_default) <= 0.01f * g_thrust_default);
    finish();
}

int main(void)
{
    link_set_name("test_proto_config");
    link_set_fail_hook(on_link_failure);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_teardown(test_out_of_range_rotor_is_nakked, stop_child),
        cmocka_unit_test_teardown(test_failed_ic_is_nakked_and_rolled_back, stop_child),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
