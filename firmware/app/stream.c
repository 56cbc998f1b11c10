/* stream.c - the sensor stream (see stream.h). */
#include "app/stream.h"

#include "app/textio.h"
#include "core/barrier.h"
#include "core/fmt.h"
#include "core/spsc.h"
#include "rotor/rotor.h"

#define SLOTS 32u /* power of two; 30 ms of records at 1050 Hz */

static rotor_sensors_t g_slot[SLOTS];
static spsc_t g_ring = { .mask = SLOTS - 1u }; /* producer: interrupt; consumer: background */
static decim_t g_decim;
static volatile uint32_t g_to_publish; /* records left, 0 = unbounded */
static volatile int g_bounded;
static uint32_t g_sent;

void stream_start(uint32_t decimation, uint32_t count)
{
    decim_set(&g_decim, 0); /* the interrupt stops publishing while we set up */
    spsc_init(&g_ring, SLOTS);
    g_sent = 0;
    g_to_publish = count;
    g_bounded = count != 0;
    char line[16 + ROTOR_SENSOR_COUNT * 12];
    unsigned n = 0;
    line[n++] = 'H';
    for (int i = 0; i < ROTOR_SENSOR_COUNT; i++) {
        line[n++] = ' ';
        for (const char *p = rotor_sensor_info[i].name; *p && n < sizeof line - 1; p++)
            line[n++] = *p;
    }
    line[n] = '\0';
    text_line(line);
    decim_set(&g_decim, decimation);
}

void stream_stop(void)
{
    decim_set(&g_decim, 0);
}

void stream_reset(void)
{
    decim_set(&g_decim, 0); /* the interrupt stops publishing first */
    compiler_barrier();
    g_bounded = 0;
    spsc_discard(&g_ring);
}

uint32_t stream_dropped(void)
{
    return g_ring.dropped;
}

int stream_stage(void)
{
    if (!decim_due(&g_decim))
        return 0;
    const int32_t i = spsc_claim(&g_ring);
    if (i < 0)
        return 0;
    g_slot[i] = *rotor_sensors();
    spsc_publish(&g_ring);
    if (g_bounded && --g_to_publish == 0)
        g_decim.every = 0;
    return 0;
}

static char hex_digit(unsigned v)
{
    return (char)(v < 10 ? '0' + v : 'a' + v - 10);
}

static unsigned put_hex(char *out, const real_t *x)
{
    const unsigned char *b = (const unsigned char *)x;
    unsigned n = 0;
    /* most significant byte first (little-endian target and host) */
    for (int i = (int)sizeof *x - 1; i >= 0; i--) {
        out[n++] = hex_digit(b[i] >> 4);
        out[n++] = hex_digit(b[i] & 0xfu);
    }
    return n;
}

void stream_poll(void)
{
    int32_t i;
    while ((i = spsc_peek(&g_ring)) >= 0) {
        real_t v[ROTOR_SENSOR_COUNT];
        rotor_sensors_to_array(&g_slot[i], v);
        spsc_release(&g_ring);
        char line[4 + ROTOR_SENSOR_COUNT * (2 * sizeof(real_t) + 1)];
        unsigned n = 0;
        line[n++] = 'S';
        for (int k = 0; k < ROTOR_SENSOR_COUNT; k++) {
            line[n++] = ' ';
            n += put_hex(&line[n], &v[k]);
        }
        line[n] = '\0';
        text_line(line);
        g_sent++;
    }
    if (g_bounded && g_decim.every == 0 && spsc_peek(&g_ring) < 0) {
        g_bounded = 0;
        char line[64];
        fmt_t f;
        fmt_init(&f, line, sizeof line);
        fmt_str(&f, "E records=");
        fmt_u64(&f, g_sent);
        fmt_str(&f, " dropped=");
        fmt_u64(&f, g_ring.dropped);
        text_line(fmt_cstr(&f));
    }
}
