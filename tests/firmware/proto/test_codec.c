/* test_codec.c - the wire protocol's byte level: CRC-16/CCITT-FALSE, COBS,
 * frame round trip of every frame type, resynchronisation after garbage,
 * and the counters of bad frames. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "proto/proto.h"
#include "proto/proto_codec.h"

typedef struct {
    int n;
    uint8_t type[16];
    uint16_t seq[16];
    size_t len[16];
    uint8_t payload[16][PROTO_MAX_PAYLOAD];
} got_t;

static void collect(uint8_t type, uint16_t seq, const uint8_t *p, size_t len, void *ctx)
{
    got_t *g = ctx;
    if (g->n >= 16)
        return;
    g->type[g->n] = type;
    g->seq[g->n] = seq;
    g->len[g->n] = len;
    memcpy(g->payload[g->n], p, len);
    g->n++;
}

static void feed(proto_decoder_t *d, const uint8_t *b, size_t n, got_t *g)
{
    for (size_t i = 0; i < n; i++)
        proto_decoder_byte(d, b[i], collect, g);
}

static void test_crc16_check_value(void **state)
{
    (void)state;
    assert_int_equal(proto_crc16((const uint8_t *)"123456789", 9), 0x29B1);
    assert_int_equal(proto_crc16(NULL, 0), 0xFFFF);
    /* the table agrees with the bitwise definition */
    for (int v = 0; v < 256; v++) {
        uint8_t b = (uint8_t)v;
        uint16_t c = 0xFFFF;
        c ^= (uint16_t)(b << 8);
        for (int k = 0; k < 8; k++)
            c = (uint16_t)(c & 0x8000 ? (c << 1) ^ 0x1021 : c << 1);
        assert_int_equal(proto_crc16(&b, 1), c);
    }
}

static void test_cobs_known_vectors(void **state)
{
    (void)state;
    uint8_t out[600];
    const uint8_t a[] = { 0x00 };
    assert_int_equal(proto_cobs_encode(a, 1, out), 2);
    assert_memory_equal(out, ((uint8_t[]){ 0x01, 0x01 }), 2);
    const uint8_t b[] = { 0x11, 0x22, 0x00, 0x33 };
    assert_int_equal(proto_cobs_encode(b, 4, out), 5);
    assert_memory_equal(out, ((uint8_t[]){ 0x03, 0x11, 0x22, 0x02, 0x33 }), 5);
    assert_int_equal(proto_cobs_encode(NULL, 0, out), 1);
    assert_int_equal(out[0], 0x01);
    /* invalid: a zero inside, a code past the end */
    assert_int_equal(proto_cobs_decode((const uint8_t[]){ 0x03, 0x11, 0x00 }, 3, out), -1);
    assert_int_equal(proto_cobs_decode((const uint8_t[]){ 0x05, 0x11 }, 2, out), -1);
}

static void test_cobs_round_trip_lengths(void **state)
{
    (void)state;
    uint8_t in[600], enc[700], dec[700];
    srand(7);
    const size_t lens[] = { 0, 1, 2, 253, 254, 255, 256, 508, 509, 510, 600 };
    for (size_t li = 0; li < sizeof lens / sizeof lens[0]; li++) {
        for (int pattern = 0; pattern < 3; pattern++) {
            const size_t n = lens[li];
            for (size_t i = 0; i < n; i++)
                in[i] = pattern == 0 ? 0 : pattern == 1 ? (uint8_t)(1 + i % 255) : (uint8_t)rand();
            const size_t e = proto_cobs_encode(in, n, enc);
            assert_true(e <= n + n / 254 + 1);
            for (size_t i = 0; i < e; i++)
                assert_int_not_equal(enc[i], 0);
            assert_int_equal(proto_cobs_decode(enc, e, dec), (int)n);
            assert_memory_equal(dec, in, n);
        }
    }
}

static void test_round_trip_every_frame_type(void **state)
{
    (void)state;
    const uint8_t types[] = {
        PROTO_T_HELLO,         PROTO_T_TEXT_MODE,    PROTO_T_STATS,         PROTO_T_RESET_COUNTERS,
        PROTO_T_SET_MODE,      PROTO_T_GET_INPUTS,   PROTO_T_SET_OPERATOR,  PROTO_T_SET_HARMONIC,
        PROTO_T_SET_EXT_PITCH, PROTO_T_PARAM_INFO,   PROTO_T_PARAM_GET,     PROTO_T_PARAM_SET,
        PROTO_T_CATALOG,       PROTO_T_TELEM_CONFIG, PROTO_T_SNAPSHOT,      PROTO_T_LOCKSTEP,
        PROTO_T_PITCH_CMD,     PROTO_T_ACK,          PROTO_T_NAK,           PROTO_T_HELLO_R,
        PROTO_T_STATS_R,       PROTO_T_INPUTS_R,     PROTO_T_PARAM_INFO_R,  PROTO_T_PARAM_VALUE_R,
        PROTO_T_CATALOG_R,     PROTO_T_TELEMETRY,    PROTO_T_SNAPSHOT_DATA,
    };
    proto_decoder_t d;
    memset(&d, 0, sizeof d);
    uint8_t payload[PROTO_MAX_PAYLOAD], wire[PROTO_MAX_ENC + 1];
    for (size_t t = 0; t < sizeof types; t++) {
        const size_t len = (t * 37) % (PROTO_MAX_PAYLOAD + 1);
        for (size_t i = 0; i < len; i++)
            payload[i] = (uint8_t)(i * 7 + t); /* zeros included */
        const size_t n = proto_frame_build(types[t], (uint16_t)(0xFF00 + t), payload, len, wire);
        assert_true(n > 0 && n <= PROTO_MAX_ENC + 1);
        assert_int_equal(wire[n - 1], 0);
        got_t g = { 0 };
        feed(&d, wire, n, &g);
        assert_int_equal(g.n, 1);
        assert_int_equal(g.type[0], types[t]);
        assert_int_equal(g.seq[0], 0xFF00 + t);
        assert_int_equal(g.len[0], len);
        assert_memory_equal(g.payload[0], payload, len);
    }
    /* the largest payload, and one byte more is refused */
    const size_t n = proto_frame_build(PROTO_T_TELEMETRY, 1, payload, PROTO_MAX_PAYLOAD, wire);
    assert_true(n > 0);
    assert_int_equal(proto_frame_build(PROTO_T_TELEMETRY, 1, payload, PROTO_MAX_PAYLOAD + 1, wire),
                     0);
    assert_int_equal(d.stats.frames, sizeof types);
    assert_int_equal(d.stats.bad_crc + d.stats.bad_cobs + d.stats.short_frame + d.stats.overlong,
                     0);
}

/* The example frame of docs/PROTOCOL.md: HELLO, seq 1. */
static void test_documented_example(void **state)
{
    (void)state;
    uint8_t wire[16];
    const size_t n = proto_frame_build(PROTO_T_HELLO, 1, NULL, 0, wire);
    const uint8_t expect[] = { 0x03, 0x10, 0x01, 0x03, 0xce, 0xbc, 0x00 };
    assert_int_equal(n, sizeof expect);
    assert_memory_equal(wire, expect, sizeof expect);
    /* SET_OPERATOR collective 9 deg, seq 2 */
    uint8_t pl[5] = { 2 };
    proto_put_f32(&pl[1], 9.0f); /* deg on the wire (protocol 2) */
    uint8_t w2[32];
    const size_t n2 = proto_frame_build(PROTO_T_SET_OPERATOR, 2, pl, sizeof pl, w2);
    const uint8_t expect2[] = { 0x03, 0x16, 0x02, 0x02, 0x02, 0x01,
                                0x05, 0x10, 0x41, 0xb7, 0xf3, 0x00 };
    assert_int_equal(n2, sizeof expect2);
    assert_memory_equal(w2, expect2, sizeof expect2);
}

static void test_resync_after_garbage(void **state)
{
    (void)state;
    proto_decoder_t d;
    memset(&d, 0, sizeof d);
    uint8_t wire[PROTO_MAX_ENC + 1];
    const uint8_t pl[] = { 2, 0, 0x80, 0x3f };
    const size_t n = proto_frame_build(PROTO_T_PARAM_SET, 42, pl, sizeof pl, wire);
    got_t g = { 0 };
    /* text remnants and random bytes without a zero: swallowed into the
     * first frame, which then fails its check; the next frame is good */
    const uint8_t junk[] = { 's', 't', 'a', 't', 'u', 's', '\r', '\n', 0xff, 0x13, 0x37 };
    feed(&d, junk, sizeof junk, &g);
    feed(&d, wire, n, &g);
    assert_int_equal(g.n, 0);
    assert_int_equal(d.stats.bad_crc + d.stats.bad_cobs, 1);
    feed(&d, wire, n, &g);
    assert_int_equal(g.n, 1);
    assert_int_equal(g.seq[0], 42);
    /* random garbage with zeros in it, then a good frame: found */
    srand(3);
    uint8_t rnd[3000];
    for (size_t i = 0; i < sizeof rnd; i++)
        rnd[i] = (uint8_t)rand();
    feed(&d, rnd, sizeof rnd, &g);
    feed(&d, (const uint8_t[]){ 0 }, 1, &g);
    const int before = g.n;
    feed(&d, wire, n, &g);
    assert_int_equal(g.n, before + 1);
    assert_int_equal(g.type[g.n - 1], PROTO_T_PARAM_SET);
    /* a frame cut in the middle by a zero, then a whole one */
    feed(&d, wire, n / 2, &g);
    feed(&d, (const uint8_t[]){ 0 }, 1, &g);
    feed(&d, wire, n, &g);
    assert_int_equal(g.n, before + 2);
}

static void test_bad_frames_counted(void **state)
{
    (void)state;
    proto_decoder_t d;
    memset(&d, 0, sizeof d);
    got_t g = { 0 };
    uint8_t wire[PROTO_MAX_ENC + 1];
    const size_t n = proto_frame_build(PROTO_T_HELLO, 7, NULL, 0, wire);
    /* one bit flipped in the CRC */
    uint8_t bad[16];
    memcpy(bad, wire, n);
    bad[n - 2] ^= 0x01;
    feed(&d, bad, n, &g);
    assert_int_equal(d.stats.bad_crc, 1);
    /* too short to hold header and CRC */
    feed(&d, (const uint8_t[]){ 0x03, 0x10, 0x01, 0x00 }, 4, &g);
    assert_int_equal(d.stats.short_frame, 1);
    /* not COBS: a code byte that runs past the end */
    feed(&d, (const uint8_t[]){ 0x09, 0x10, 0x01, 0x00 }, 4, &g);
    assert_int_equal(d.stats.bad_cobs, 1);
    /* longer than any frame: discarded up to the delimiter */
    uint8_t longer[PROTO_MAX_ENC + 10];
    memset(longer, 0x55, sizeof longer);
    feed(&d, longer, sizeof longer, &g);
    feed(&d, (const uint8_t[]){ 0 }, 1, &g);
    assert_int_equal(d.stats.overlong, 1);
    /* empty frames are ignored, not counted */
    feed(&d, (const uint8_t[]){ 0, 0, 0 }, 3, &g);
    assert_int_equal(g.n, 0);
    feed(&d, wire, n, &g);
    assert_int_equal(g.n, 1);
    assert_int_equal(d.stats.frames, 1);
}

static void test_le_fields(void **state)
{
    (void)state;
    uint8_t b[4];
    proto_put_u32(b, 0x12345678u);
    assert_memory_equal(b, ((uint8_t[]){ 0x78, 0x56, 0x34, 0x12 }), 4);
    assert_int_equal(proto_get_u32(b), 0x12345678u);
    proto_put_f32(b, 1.0f);
    assert_memory_equal(b, ((uint8_t[]){ 0x00, 0x00, 0x80, 0x3f }), 4);
    assert_true(proto_get_f32(b) == 1.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc16_check_value),
        cmocka_unit_test(test_cobs_known_vectors),
        cmocka_unit_test(test_cobs_round_trip_lengths),
        cmocka_unit_test(test_round_trip_every_frame_type),
        cmocka_unit_test(test_documented_example),
        cmocka_unit_test(test_resync_after_garbage),
        cmocka_unit_test(test_bad_frames_counted),
        cmocka_unit_test(test_le_fields),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
