/* qemu_lockstep.c - a deterministic controller in lock-step with the
 * firmware under QEMU (tests/proto/test_qemu_lockstep.sh runs it twice
 * and compares), through the host client every tool uses (tools/link):
 * switches the console to binary, IC, selects channels, lock-step on with
 * delay D, OPERATE; answers every step's sensor frame with a per-blade pitch
 * command computed from that frame only; writes every sensor frame's
 * payload (hex) to OUT; then checks the counters, switches back to text and
 * prints the stage statistics.
 *   qemu_lockstep OUT STEPS QEMU-ARGS...   (QEMU-ARGS: the command line) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "link/link.h"
#include "proto/proto.h"

#define TIMEOUT_S 20.0 /* longest silence of QEMU (icount, an IC) */
#define BOOT_S 60.0    /* boot and the power-on IC */

static uint32_t g_tag_of_seq[65536]; /* the step of each PITCH_CMD sent, by sequence */

static void expect_ack(uint8_t type, const void *p, size_t len)
{
    const link_frame_t *f = link_request(type, p, len);
    if (f->type != PROTO_T_ACK)
        link_die("request 0x%02x refused", type);
}

/* step, fz, mx, my, m_flap1..4, pitch1..4: the telemetry selection */
enum {
    SEL_STEP,
    SEL_FZ,
    SEL_MX,
    SEL_MY,
    SEL_M_FLAP1,
    SEL_PITCH1 = SEL_M_FLAP1 + 4,
    SEL_N = SEL_PITCH1 + 4
};
static const char *const g_sel_names[SEL_N] = { "step",    "fz",      "mx",      "my",
                                                "m_flap1", "m_flap2", "m_flap3", "m_flap4",
                                                "pitch1",  "pitch2",  "pitch3",  "pitch4" };

static void select_channels(void)
{
    uint8_t tc[PW_TELEM_IDS + SEL_N] = { [PW_TELEM_FORMAT] = PROTO_FMT_F32, [PW_TELEM_N] = SEL_N };
    proto_put_u16(&tc[PW_TELEM_DECIMATION], 1);
    for (unsigned i = 0; i < SEL_N; i++) {
        const int id = link_channel(g_sel_names[i]);
        if (id < 0)
            link_die("channel %s not in the catalog", g_sel_names[i]);
        tc[PW_TELEM_IDS + i] = (uint8_t)id;
    }
    expect_ack(PROTO_T_TELEM_CONFIG, tc, sizeof tc);
}

/* A NAK in the run: a command came after its step (the host was too slow;
 * the shell test repeats the run on code 8) or was refused. */
static void report_nak(const link_frame_t *f, long got)
{
    fprintf(stderr,
            "qemu_lockstep: NAK of type 0x%02x, code %u: %.*s (after %ld steps; "
            "command for step %u)\n",
            f->p[PW_NAK_TYPE], f->p[PW_NAK_CODE],
            (int)(f->len > PW_NAK_TEXT ? f->len - PW_NAK_TEXT : 0),
            (const char *)&f->p[PW_NAK_TEXT], got, g_tag_of_seq[proto_get_u16(&f->p[PW_SEQ])]);
    const link_frame_t *s = link_request(PROTO_T_STATS, NULL, 0);
    fprintf(stderr, "qemu_lockstep: firmware at step %u, rx dropped %u, tel dropped %u\n",
            link_stat(s, PW_ST_LINK_STEP), link_stat(s, PW_ST_UART_RX_DROPPED),
            link_stat(s, PW_ST_TEL_DROPPED));
    link_die("a command was refused");
}

int main(int argc, char **argv)
{
    link_set_name("qemu_lockstep");
    if (argc < 4)
        link_die("usage: qemu_lockstep OUT STEPS QEMU-ARGS...");
    FILE *out = fopen(argv[1], "w");
    const long steps = atol(argv[2]);
    if (!out || steps <= 0)
        link_die("bad arguments");
    link_set_timeout(TIMEOUT_S);
    link_spawn((const char *const *)argv + 3, 0);

    (void)link_text_until("rtrotor: OPERATE", BOOT_S);
    link_write("report off\n", 11);
    (void)link_text_until("ok\r\n", TIMEOUT_S);
    (void)link_open();
    link_read_catalog();
    expect_ack(PROTO_T_SET_MODE, "\x00",
               PW_SET_MODE_LEN); /* IC: the step count and state restart */
    /* QEMU's CMSDK UART model under icount takes in only about 16 bytes
     * per step (docs/PROTOCOL.md 7), less than a 27-byte command per step:
     * this controller answers every EVERY-th step (default 3); the steps
     * between hold its last command (counted as missing, deterministically) */
    const long every = getenv("LOCKSTEP_EVERY") ? atol(getenv("LOCKSTEP_EVERY")) : 3;
    select_channels();
    const int delay = getenv("LOCKSTEP_D") ? atoi(getenv("LOCKSTEP_D")) : 30;
    const uint8_t ls[PW_LOCKSTEP_LEN] = { 1, (uint8_t)delay };
    expect_ack(PROTO_T_LOCKSTEP, ls, sizeof ls);
    if (getenv("LOCKSTEP_WAIT_MS"))
        usleep((useconds_t)atoi(getenv("LOCKSTEP_WAIT_MS")) * 1000u);
    expect_ack(PROTO_T_SET_MODE, "\x01", PW_SET_MODE_LEN);
    link_drop_pending(); /* the run starts with the first frame after OPERATE's ACK */
    long got = 0;
    while (got < steps) {
        const link_frame_t *f = link_next_frame();
        if (f->type == PROTO_T_NAK)
            report_nak(f, got);
        if (f->type != PROTO_T_TELEMETRY)
            continue;
        const uint32_t k = proto_get_u32(&f->p[PW_TEL_STEP]);
        if (getenv("LOCKSTEP_DEBUG") && got < 40) {
            struct timespec ts;
            clock_gettime(CLOCK_MONOTONIC, &ts);
            fprintf(stderr, "frame step %u at %.6f\n", k,
                    (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec);
        }
        for (size_t i = 0; i < f->len; i++)
            fprintf(out, "%02x", f->p[i]);
        fputc('\n', out);
        /* the controller: a deterministic function of this frame only -
         * a small per-blade pitch (deg) against each blade's flap moment */
        got++;
        if (k % (uint32_t)every != 0)
            continue;
        uint8_t c[PW_PITCH_CMD_LEN];
        proto_put_u32(c, k); /* tag: the step it answers */
        for (int b = 0; b < 4; b++) {
            const float m = proto_get_f32(&f->p[PW_TEL_VALUES + 4 * (SEL_M_FLAP1 + b)]);
            float d = -1.15e-3f * (m - 100.0f); /* deg per N m */
            d = d > 2.9f ? 2.9f : d < -2.9f ? -2.9f : d;
            proto_put_f32(&c[PW_PITCH_CMD_DTHETA + 4 * b], d);
        }
        g_tag_of_seq[link_send(PROTO_T_PITCH_CMD, c, sizeof c)] = k;
    }
    const uint8_t off[PW_LOCKSTEP_LEN] = { 0, 8 };
    expect_ack(PROTO_T_LOCKSTEP, off, sizeof off);
    const link_frame_t *s = link_request(PROTO_T_STATS, NULL, 0);
    const uint32_t applied = link_stat(s, PW_ST_LINK_APPLIED);
    const uint32_t missing = link_stat(s, PW_ST_LINK_MISSING);
    const uint32_t late = link_stat(s, PW_ST_LINK_LATE);
    const uint32_t bad = link_stat(s, PW_ST_RX_BAD_COBS) + link_stat(s, PW_ST_RX_BAD_CRC);
    const uint32_t dropped = link_stat(s, PW_ST_TEL_DROPPED);
    fprintf(stderr,
            "qemu_lockstep: %ld steps, commands applied %u, missing %u, late %u, bad rx %u, "
            "telemetry dropped %u\n",
            got, applied, missing, late, bad, dropped);
    link_rx_stats_t rx;
    link_rx_stats(&rx);
    fprintf(stderr,
            "qemu_lockstep: client side: frames %u, bad COBS %u, bad CRC %u, short %u, "
            "overlong %u, sequence gaps %u\n",
            rx.rx.frames, rx.rx.bad_cobs, rx.rx.bad_crc, rx.rx.short_frame, rx.rx.overlong,
            rx.seq_gaps);
    /* the counters depend on when LOCKSTEP off arrived: not part of the data */
    if (late) /* NAKed after the last frame was read (the replies above skip them) */
        fprintf(stderr,
                "qemu_lockstep: code 8: %u commands came after their step (host too slow)\n", late);
    fclose(out);
    expect_ack(PROTO_T_TEXT_MODE, NULL, 0);
    link_write("stats\n", 6);
    fputs(link_text_until("stage TELEM", TIMEOUT_S), stderr);
    fputs(link_text_until("\n", TIMEOUT_S), stderr);
    link_write("exit 0\n", 7);
    const int st = link_wait(TIMEOUT_S);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
        link_die("QEMU did not exit with 0");
    return late || bad || dropped || rx.seq_gaps || rx.rx.bad_crc || rx.rx.bad_cobs ? 1 : 0;
}
