/* test_proto_e2e.c - the binary protocol end to end: host_sim in real-time
 * mode on a pair of pipes (its UART on stdin/stdout), driven through the
 * host client every tool uses (tools/link): text console -> `binary`,
 * HELLO, catalog, collective, telemetry frames, a snapshot, a short
 * lock-step run, statistics, and back to the text console. Finds host_sim
 * as $RTROTOR_BUILD/host_sim (default build/host_sim). */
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

#define N_ELEM 9                    /* blade elements per blade (MODEL.md) */
enum { ROW_R_E = 0, ROW_MA_X = 2 }; /* SNAPSHOT_DATA rows (proto_wire.h) */

/* A fatal link error (a timeout, a closed line) fails the running test. */
static void on_link_failure(const char *msg)
{
    fail_msg("%s", msg);
}

static int setup(void **state)
{
    (void)state;
    const char *b = getenv("RTROTOR_BUILD");
    static char path[1024];
    snprintf(path, sizeof path, "%s/host_sim", b && *b ? b : "build");
    link_set_name("test_proto_e2e");
    link_set_fail_hook(on_link_failure);
    const char *const argv[] = { path, "--realtime", "--seconds", "120", "--quiet", NULL };
    link_spawn(argv, 0);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    link_terminate();
    return 0;
}

static void test_text_console_then_binary(void **state)
{
    (void)state;
    link_write("status\n", 7);
    const char *t = link_text_until("ok\r\n", 10.0);
    assert_non_null(strstr(t, "status board=host mode=OPERATE"));
    link_write("binary\n", 7);
    t = link_text_until("ok\r\n", 5.0);
    assert_string_equal(t, "ok\r\n");
    /* a delimiter first, as docs/PROTOCOL.md recommends */
    link_write("\0", 1);
}

static void test_hello(void **state)
{
    (void)state;
    const link_frame_t *f = link_request(PROTO_T_HELLO, NULL, 0);
    assert_int_equal(f->type, PROTO_T_HELLO_R);
    assert_int_equal(f->p[PW_HELLO_VERSION], PROTO_VERSION);
    assert_int_equal(f->p[PW_HELLO_N_CHANNELS], PROTO_N_CHANNELS);
    assert_int_equal(proto_get_u32(&f->p[PW_HELLO_RATE_HZ]), 1050);
    assert_int_equal(f->p[PW_HELLO_MODE], 1); /* OPERATE */
    assert_string_equal((const char *)&f->p[PW_HELLO_STRINGS], "host");
}

static int g_ch_thrust = -1, g_ch_pitch1 = -1, g_ch_step = -1;

static void test_catalog(void **state)
{
    (void)state;
    link_read_catalog(); /* every page a CATALOG_R, or the test fails */
    assert_int_equal(link_channel_count(), PROTO_N_CHANNELS);
    g_ch_thrust = link_channel("thrust");
    g_ch_pitch1 = link_channel("pitch1");
    g_ch_step = link_channel("step");
    assert_true(g_ch_thrust >= 0 && g_ch_pitch1 >= 0 && g_ch_step >= 0);
}

/* TELEM_CONFIG (f32): n channels every `decimation` steps; n = 0: off.
 * Frames of the previous selection are forgotten. */
static void telem_config(unsigned decimation, unsigned n, const int *ids)
{
    uint8_t tc[PW_TELEM_IDS + PROTO_MAX_CHANNELS] = {
        [PW_TELEM_FORMAT] = PROTO_FMT_F32, [PW_TELEM_N] = (uint8_t)n
    };
    proto_put_u16(&tc[PW_TELEM_DECIMATION], (uint16_t)decimation);
    for (unsigned i = 0; i < n; i++)
        tc[PW_TELEM_IDS + i] = (uint8_t)ids[i];
    assert_int_equal(link_request(PROTO_T_TELEM_CONFIG, tc, PW_TELEM_IDS + n)->type, PROTO_T_ACK);
    link_drop_pending();
}

static void test_collective_and_telemetry(void **state)
{
    (void)state;
    /* telemetry every 10th step: step, thrust, pitch1 */
    const int ch[3] = { g_ch_step, g_ch_thrust, g_ch_pitch1 };
    telem_config(10, 3, ch);
    /* collective to 10 deg (scenario b trims at less); SET_OPERATOR has
     * PARAM_SET's layout (u8 which, f32 value: deg for an angle), and the
     * value reads back as sent */
    uint8_t op[PW_SET_OPERATOR_LEN] = { PW_OP_THETA_0 };
    proto_put_f32(&op[PW_PARAM_SET_VALUE], 10.0f);
    const link_frame_t *f = link_request(PROTO_T_SET_OPERATOR, op, sizeof op);
    assert_int_equal(f->type, PROTO_T_ACK);
    f = link_request(PROTO_T_GET_INPUTS, NULL, 0);
    assert_int_equal(f->type, PROTO_T_INPUTS_R);
    assert_true(proto_get_f32(&f->p[PW_INPUTS_OPERATOR + 4 * PW_OP_THETA_0]) == 10.0f);
    /* 60 telemetry frames after the collective was set: steps 10 apart,
     * thrust rising as the collective slews up (rate-limited at 50 deg/s) */
    link_drop_pending();
    uint32_t last = 0;
    float t_first = 0, t_last = 0;
    int n = 0;
    while (n < 60) {
        const link_frame_t *t = link_next_frame();
        if (t->type != PROTO_T_TELEMETRY)
            continue;
        assert_int_equal(t->len, PW_TEL_VALUES + 3 * 4);
        const uint32_t step = proto_get_u32(&t->p[PW_TEL_STEP]);
        assert_true(proto_get_f32(&t->p[PW_TEL_VALUES]) == (float)step);
        if (n > 0)
            assert_int_equal(step, last + 10);
        last = step;
        if (n == 0)
            t_first = proto_get_f32(&t->p[PW_TEL_VALUES + 4]);
        t_last = proto_get_f32(&t->p[PW_TEL_VALUES + 4]);
        n++;
    }
    assert_true(t_last > t_first);
    telem_config(1, 0, NULL); /* off */
}

static void test_snapshot(void **state)
{
    (void)state;
    uint8_t s[PW_SNAPSHOT_LEN] = { 3 }; /* blade 3 */
    proto_put_u16(&s[PW_SNAPSHOT_AZ], 30);
    const link_frame_t *f = link_request(PROTO_T_SNAPSHOT, s, sizeof s);
    assert_int_equal(f->type, PROTO_T_ACK);
    const link_frame_t *d = link_next_snapshot();
    assert_int_equal(d->len, PW_SNAP_VALUES + PW_SNAP_N_ROWS * N_ELEM * 4);
    assert_int_equal(proto_get_u16(&d->p[PW_SNAP_AZ]), 30);
    assert_int_equal(d->p[PW_SNAP_BLADE], 3);
    float prev = 0;
    for (int e = 0; e < N_ELEM; e++) {
        const float r = proto_get_f32(&d->p[PW_SNAP_VALUES + 4 * (ROW_R_E * N_ELEM + e)]);
        assert_true(r > prev && r < 2.0f);
        prev = r;
        const float ma_x = proto_get_f32(&d->p[PW_SNAP_VALUES + 4 * (ROW_MA_X * N_ELEM + e)]);
        assert_true(ma_x > 0.0f && ma_x < 0.9f); /* blade 3 at 180 deg: no reversed flow */
    }
}

static void test_lockstep(void **state)
{
    (void)state;
    telem_config(1, 1, &g_ch_step);
    const uint8_t on[PW_LOCKSTEP_LEN] = { 1, 8 }; /* D = 8 steps */
    const link_frame_t *f = link_request(PROTO_T_LOCKSTEP, on, sizeof on);
    assert_int_equal(f->type, PROTO_T_ACK);
    link_drop_pending(); /* frames from before lock-step */
    int got = 0, naks = 0;
    while (got < 200) {
        const link_frame_t *t = link_next_frame();
        if (t->type == PROTO_T_NAK) {
            assert_int_equal(t->p[PW_NAK_CODE], PROTO_E_LATE);
            naks++;
            continue;
        }
        if (t->type != PROTO_T_TELEMETRY)
            continue;
        uint8_t c[PW_PITCH_CMD_LEN];
        proto_put_u32(c, proto_get_u32(&t->p[PW_TEL_STEP])); /* tag: the frame's step */
        for (int k = 0; k < 4; k++)
            proto_put_f32(&c[PW_PITCH_CMD_DTHETA + 4 * k], 0.1f * (float)(got % 5)); /* deg */
        (void)link_send(PROTO_T_PITCH_CMD, c, sizeof c);
        got++;
    }
    const uint8_t off[PW_LOCKSTEP_LEN] = { 0, 8 };
    f = link_request(PROTO_T_LOCKSTEP, off, sizeof off);
    assert_int_equal(f->type, PROTO_T_ACK);
    f = link_request(PROTO_T_STATS, NULL, 0);
    assert_int_equal(f->type, PROTO_T_STATS_R);
    const uint32_t applied = link_stat(f, PW_ST_LINK_APPLIED);
    const uint32_t late = link_stat(f, PW_ST_LINK_LATE);
    print_message("lock-step over a pipe, D = 8 steps: %u applied, %u late (NAKs seen %d)\n",
                  applied, late, naks);
    /* on an idle host all are in time; allow a loaded one some late ones */
    assert_true(applied >= 150);
    assert_int_equal(link_stat(f, PW_ST_RX_BAD_CRC), 0); /* no bad CRC */
    telem_config(1, 0, NULL);                            /* off */
}

static void test_back_to_text_and_exit(void **state)
{
    (void)state;
    const link_frame_t *f = link_request(PROTO_T_TEXT_MODE, NULL, 0);
    assert_int_equal(f->type, PROTO_T_ACK);
    /* the client's side of the line: every frame whole, none missing */
    link_rx_stats_t rx;
    link_rx_stats(&rx);
    print_message("client side: %u frames, bad COBS %u, bad CRC %u, sequence gaps %u\n",
                  rx.rx.frames, rx.rx.bad_cobs, rx.rx.bad_crc, rx.seq_gaps);
    assert_true(rx.rx.frames > 0);
    assert_int_equal(rx.rx.bad_cobs + rx.rx.bad_crc + rx.rx.short_frame + rx.rx.overlong, 0);
    assert_int_equal(rx.seq_gaps, 0);
    link_write("status\n", 7);
    const char *t = link_text_until("ok\r\n", 5.0);
    assert_non_null(strstr(t, "status board=host"));
    link_write("exit 0\n", 7);
    const int st = link_wait(10.0);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_text_console_then_binary),
        cmocka_unit_test(test_hello),
        cmocka_unit_test(test_catalog),
        cmocka_unit_test(test_collective_and_telemetry),
        cmocka_unit_test(test_snapshot),
        cmocka_unit_test(test_lockstep),
        cmocka_unit_test(test_back_to_text_and_exit),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
