/* link.c - host side of protocol 1 (see link.h). */
#include "link.h"

#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "proto/proto_codec.h"

static const char *g_name = "link";
static void (*g_fail_hook)(const char *msg);
static double g_reply_timeout = 10.0, g_frame_timeout = 30.0; /* s */
static pid_t g_pid;
static int g_to = -1, g_from = -1;
static proto_decoder_t g_dec;
static uint16_t g_seq = 1;
static int g_have_rx_seq;
static uint16_t g_rx_seq;
static uint32_t g_seq_gaps;

#define QMAX 1024 /* decoded, not yet looked at */
static link_frame_t g_q[QMAX];
static unsigned g_qh, g_qt;
#define PMAX 4096 /* telemetry that came while a reply was awaited */
static link_frame_t g_pend[PMAX];
static unsigned g_ph, g_pt;
static link_frame_t g_snap, g_reply, g_tel, g_next;
static int g_snap_new;

static char g_ch[LINK_MAX_CHANNELS][32];
static char g_ch_unit[LINK_MAX_CHANNELS][16];
static unsigned g_n_ch;

void link_set_name(const char *name)
{
    g_name = name;
}

void link_set_fail_hook(void (*hook)(const char *msg))
{
    g_fail_hook = hook;
}

void link_set_timeout(double seconds)
{
    g_reply_timeout = g_frame_timeout = seconds;
}

static void close_line(void)
{
    if (g_from >= 0 && g_from != g_to)
        close(g_from);
    if (g_to >= 0)
        close(g_to);
    g_to = g_from = -1;
}

void link_die(const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "%s: %s\n", g_name, msg);
    if (g_pid > 0) {
        kill(g_pid, SIGTERM);
        waitpid(g_pid, NULL, 0);
        g_pid = 0;
    }
    close_line();
    if (g_fail_hook)
        g_fail_hook(msg);
    exit(1);
}

static void on_frame(uint8_t type, uint16_t seq, const uint8_t *p, size_t len, void *ctx)
{
    (void)ctx;
    if (g_have_rx_seq && seq != (uint16_t)(g_rx_seq + 1))
        g_seq_gaps++;
    g_have_rx_seq = 1;
    g_rx_seq = seq;
    if (g_qh - g_qt >= QMAX)
        link_die("frame queue overflow");
    link_frame_t *f = &g_q[g_qh++ % QMAX];
    f->type = type;
    f->seq = seq;
    f->len = len;
    memcpy(f->p, p, len);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Read and decode until at least one frame is queued. */
static void fill(double timeout)
{
    const double end = now_s() + timeout;
    while (g_qt == g_qh) {
        const double left = end - now_s();
        if (left <= 0)
            link_die("timeout waiting for the simulator");
        struct pollfd pfd = { .fd = g_from, .events = POLLIN };
        if (poll(&pfd, 1, (int)(left * 1000) + 1) <= 0)
            continue;
        uint8_t b[1024];
        const ssize_t n = read(g_from, b, sizeof b);
        if (n <= 0)
            link_die("the simulator closed the line");
        for (ssize_t i = 0; i < n; i++)
            proto_decoder_byte(&g_dec, b[i], on_frame, NULL);
    }
}

static const link_frame_t *take(double timeout)
{
    fill(timeout);
    return &g_q[g_qt++ % QMAX];
}

static void keep_telemetry(const link_frame_t *f)
{
    if (g_ph - g_pt >= PMAX)
        link_die("pending telemetry overflow");
    g_pend[g_ph++ % PMAX] = *f;
}

void link_write(const void *buf, size_t n)
{
    const uint8_t *w = buf;
    size_t done = 0;
    while (done < n) {
        const ssize_t k = write(g_to, w + done, n - done);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            link_die("write failed");
        done += (size_t)k;
    }
}

uint16_t link_send(uint8_t type, const void *p, size_t len)
{
    uint8_t w[PROTO_MAX_ENC + 1];
    const uint16_t seq = g_seq++;
    link_write(w, proto_frame_build(type, seq, p, len, w));
    return seq;
}

const link_frame_t *link_request(uint8_t type, const void *p, size_t len)
{
    const uint16_t seq = link_send(type, p, len);
    for (;;) {
        const link_frame_t *f = take(g_reply_timeout);
        if (f->type == PROTO_T_TELEMETRY) {
            keep_telemetry(f);
        } else if (f->type == PROTO_T_SNAPSHOT_DATA) {
            g_snap = *f;
            g_snap_new = 1;
        } else if (f->type < PROTO_T_TELEMETRY /* 0xC0..: sent unasked, never replies */
                   && f->len >= PW_SEQ + 2 && proto_get_u16(&f->p[PW_SEQ]) == seq) {
            g_reply = *f;
            return &g_reply;
        }
    }
}

const link_frame_t *link_next_frame(void)
{
    if (g_pt != g_ph)
        g_next = g_pend[g_pt++ % PMAX];
    else
        g_next = *take(g_frame_timeout);
    return &g_next;
}

const link_frame_t *link_next_telemetry(int nak_fatal)
{
    if (g_pt != g_ph) {
        g_tel = g_pend[g_pt++ % PMAX];
        return &g_tel;
    }
    for (;;) {
        const link_frame_t *f = take(g_frame_timeout);
        if (f->type == PROTO_T_TELEMETRY) {
            g_tel = *f;
            return &g_tel;
        }
        if (f->type == PROTO_T_SNAPSHOT_DATA) {
            g_snap = *f;
            g_snap_new = 1;
        } else if (f->type == PROTO_T_NAK && nak_fatal) {
            link_die("NAK of request type 0x%02x, code %u (%.*s)", f->p[PW_NAK_TYPE],
                     f->p[PW_NAK_CODE], (int)(f->len > PW_NAK_TEXT ? f->len - PW_NAK_TEXT : 0),
                     (const char *)&f->p[PW_NAK_TEXT]);
        }
    }
}

void link_drop_pending(void)
{
    g_ph = g_pt = 0;
}

const link_frame_t *link_next_snapshot(void)
{
    while (!g_snap_new) {
        const link_frame_t *f = take(g_frame_timeout);
        if (f->type == PROTO_T_TELEMETRY)
            keep_telemetry(f);
        else if (f->type == PROTO_T_SNAPSHOT_DATA) {
            g_snap = *f;
            g_snap_new = 1;
        }
    }
    g_snap_new = 0;
    return &g_snap;
}

#define TEXT_MAX 16384
static char g_text[TEXT_MAX];

const char *link_text_until(const char *want, double timeout_s)
{
    const size_t w = strlen(want);
    const double end = now_s() + timeout_s;
    size_t n = 0;
    g_text[0] = '\0';
    /* byte by byte: the frames that follow a console's `ok` stay unread */
    while (n < w || memcmp(g_text + n - w, want, w) != 0) {
        if (n == TEXT_MAX - 1) { /* keep the last half */
            memmove(g_text, g_text + n / 2, n - n / 2);
            n -= n / 2;
        }
        const double left = end - now_s();
        if (left <= 0)
            link_die("no '%.*s' from the console in %.0f s", (int)strcspn(want, "\r\n"), want,
                     timeout_s);
        struct pollfd pfd = { .fd = g_from, .events = POLLIN };
        if (poll(&pfd, 1, (int)(left * 1000) + 1) <= 0)
            continue;
        if (read(g_from, g_text + n, 1) != 1)
            link_die("the simulator closed the line");
        g_text[++n] = '\0';
    }
    return g_text;
}

void link_spawn(const char *const argv[], int small_pipe)
{
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0)
        link_die("pipe");
    if (small_pipe && fcntl(out[1], F_SETPIPE_SZ, 4096) < 0)
        fprintf(stderr, "%s: cannot shrink the pipe; lock-step commands may be late\n", g_name);
    signal(SIGPIPE, SIG_IGN);
    g_pid = fork();
    if (g_pid == 0) {
        dup2(in[0], 0);
        dup2(out[1], 1);
        close(in[1]);
        close(out[0]);
        execvp(argv[0], (char *const *)argv);
        perror(argv[0]);
        _exit(127);
    }
    close(in[0]);
    close(out[1]);
    g_to = in[1];
    g_from = out[0];
}

void link_tcp(const char *hp)
{
    char host[256];
    snprintf(host, sizeof host, "%s", hp);
    char *c = strrchr(host, ':');
    if (!c)
        link_die("--tcp needs HOST:PORT");
    *c = '\0';
    struct addrinfo hints = { .ai_family = AF_INET, .ai_socktype = SOCK_STREAM }, *ai;
    if (getaddrinfo(host, c + 1, &hints, &ai) != 0)
        link_die("cannot resolve %s", hp);
    const double end = now_s() + 10.0;
    int s = -1;
    while (now_s() < end) {
        s = socket(AF_INET, SOCK_STREAM, 0);
        if (connect(s, ai->ai_addr, ai->ai_addrlen) == 0)
            break;
        close(s);
        s = -1;
        usleep(100000);
    }
    freeaddrinfo(ai);
    if (s < 0)
        link_die("cannot connect to %s", hp);
    signal(SIGPIPE, SIG_IGN);
    g_to = g_from = s;
}

const link_frame_t *link_open(void)
{
    memset(&g_dec, 0, sizeof g_dec);
    proto_decoder_reset(&g_dec);
    g_have_rx_seq = 0;
    g_seq_gaps = 0;
    link_write("\nbinary\n", 8);
    (void)link_text_until("ok\r\n", 10.0);
    link_write("\0", 1); /* a frame delimiter: the decoder starts clean */
    const link_frame_t *f = link_request(PROTO_T_HELLO, NULL, 0);
    if (f->type != PROTO_T_HELLO_R || f->p[PW_HELLO_VERSION] != PROTO_VERSION)
        link_die("HELLO: not protocol %u", PROTO_VERSION);
    return f;
}

void link_terminate(void)
{
    if (g_pid > 0) {
        kill(g_pid, SIGTERM);
        waitpid(g_pid, NULL, 0);
        g_pid = 0;
    }
    close_line();
}

int link_wait(double timeout_s)
{
    if (g_pid <= 0)
        link_die("no spawned program to wait for");
    const double end = now_s() + timeout_s;
    int st = 0;
    for (;;) {
        const pid_t r = waitpid(g_pid, &st, WNOHANG);
        if (r == g_pid)
            break;
        if (r < 0 && errno != EINTR)
            link_die("waitpid failed");
        if (now_s() > end)
            link_die("the spawned program did not exit in %.0f s", timeout_s);
        usleep(10000);
    }
    g_pid = 0;
    close_line();
    return st;
}

void link_close(void)
{
    const uint8_t off[PW_TELEM_IDS] = { PROTO_FMT_F32, 1, 0, 0 }; /* no channels: off */
    (void)link_request(PROTO_T_TELEM_CONFIG, off, sizeof off);
    (void)link_request(PROTO_T_TEXT_MODE, NULL, 0);
    link_terminate();
}

uint32_t link_stat(const link_frame_t *f, unsigned i)
{
    if (f->type != PROTO_T_STATS_R || i >= f->p[PW_STATS_COUNT] ||
        PW_STATS_VALUES + 4 * (size_t)(i + 1) > f->len)
        link_die("STATS_R without value %u", i);
    return proto_get_u32(&f->p[PW_STATS_VALUES + 4 * i]);
}

void link_rx_stats(link_rx_stats_t *s)
{
    s->rx = g_dec.stats;
    s->seq_gaps = g_seq_gaps;
}

void link_read_catalog(void)
{
    unsigned first = 0, total = 1;
    while (first < total) {
        const uint8_t a = (uint8_t)first;
        const link_frame_t *f = link_request(PROTO_T_CATALOG, &a, 1);
        if (f->type != PROTO_T_CATALOG_R || f->p[PW_PAGE_COUNT] == 0)
            link_die("CATALOG failed");
        total = f->p[PW_PAGE_TOTAL];
        size_t at = PW_PAGE_ENTRIES;
        for (unsigned i = 0; i < f->p[PW_PAGE_COUNT]; i++) {
            const unsigned id = f->p[at];
            const char *name = (const char *)&f->p[at + PW_CAT_NAME];
            const char *unit = name + strlen(name) + 1;
            if (id < LINK_MAX_CHANNELS) {
                snprintf(g_ch[id], sizeof g_ch[id], "%.*s", (int)sizeof g_ch[id] - 1, name);
                snprintf(g_ch_unit[id], sizeof g_ch_unit[id], "%.*s", (int)sizeof g_ch_unit[id] - 1,
                         unit);
            }
            at = (size_t)(unit + strlen(unit) + 1 - (const char *)f->p);
        }
        first += f->p[PW_PAGE_COUNT];
    }
    g_n_ch = total;
}

int link_channel(const char *name)
{
    for (unsigned i = 0; i < g_n_ch && i < LINK_MAX_CHANNELS; i++)
        if (!strcmp(g_ch[i], name))
            return (int)i;
    return -1;
}

const char *link_channel_name(unsigned id)
{
    return id < LINK_MAX_CHANNELS ? g_ch[id] : "?";
}

const char *link_channel_unit(unsigned id)
{
    return id < LINK_MAX_CHANNELS ? g_ch_unit[id] : "?";
}

unsigned link_channel_count(void)
{
    return g_n_ch;
}
