/* test_opcfg.c - the configuration format (docs/CONFIG.md, tools/opcfg):
 * the parameter table is the firmware's own (control_params[], as host_sim
 * builds it), write -> parse -> write is identical, and every class of bad
 * file is refused with its line number and reason and leaves the result
 * untouched. Format tests: nothing physical, no tolerances. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "control/params.h"
#include "opcfg/opcfg.h"

static opcfg_table_t g_t;

/* The firmware's table, as a program linked with it builds opcfg's. */
static void firmware_table(void)
{
    g_t.n = 0;
    for (unsigned i = 0; i < control_n_params; i++)
        assert_int_equal(opcfg_table_add(&g_t, control_params[i].name, control_params[i].unit,
                                         control_params[i].min, control_params[i].max,
                                         control_params[i].flags & PARAM_INT ? OPCFG_P_INT : 0),
                         0);
    assert_int_equal(g_t.n, control_n_params);
}

static int parse(const char *text, opcfg_t *cfg, char *err)
{
    return opcfg_parse(text, strlen(text), "t.cfg", &g_t, cfg, err, OPCFG_ERR_LEN);
}

static char *write_str(const opcfg_t *cfg)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    assert_non_null(f);
    assert_int_equal(opcfg_write(f, &g_t, cfg, "a comment\nof two lines"), 0);
    fclose(f);
    return buf;
}

static void test_numbers(void **state)
{
    (void)state;
    static const char *const good[] = { "9", "-9.5", "+.5", "5.", "1e3", "1E-3", "0", "-0" };
    static const double val[] = { 9, -9.5, 0.5, 5, 1000, 1e-3, 0, 0 };
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        double v = 99;
        assert_int_equal(opcfg_number(good[i], &v), 0);
        assert_true(v == val[i]);
    }
    static const char *const bad[] = { "nine", "9,5",   "0x10", "1e", "e3",  ".",     "",    "inf",
                                       "nan",  "1e999", " 9",   "9 ", "--1", "1.2.3", "9deg" };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        double v = 99;
        assert_int_equal(opcfg_number(bad[i], &v), -1);
        assert_true(v == 99);
    }
    long k = 7;
    assert_int_equal(opcfg_integer("-12", &k), 0);
    assert_int_equal(k, -12);
    assert_int_equal(opcfg_integer("1.0", &k), -1);
    assert_int_equal(opcfg_integer("1e2", &k), -1);
    assert_int_equal(opcfg_integer("99999999999999999999", &k), -1);
    assert_int_equal(k, -12);
}

static const char *const g_full = "rtrotor-config 1\r\n"
                                  "# a comment\n"
                                  "\n"
                                  "scenario c   # letters a..d\n"
                                  "rpm 1100\n"
                                  "steps_per_rev 120\n"
                                  "rho 1.1\n"
                                  "\tzeta 0.02\n"
                                  "rate_pitch 0.5\n"
                                  "aero_on 1\n"
                                  "tunnel 40\n"
                                  "shaft -4.5\n"
                                  "collective 9\n"
                                  "cyclic_c 1.5\n"
                                  "cyclic_s -2\n"
                                  "harmonic 1 4 0.5 -30\n"
                                  "harmonic 3 0 0 0\n";

static void test_parse_values(void **state)
{
    (void)state;
    opcfg_t c;
    char err[OPCFG_ERR_LEN] = "";
    assert_int_equal(parse(g_full, &c, err), 0);
    const int sc = opcfg_table_find(&g_t, "scenario"), rpm = opcfg_table_find(&g_t, "rpm");
    const int rho = opcfg_table_find(&g_t, "rho"), tau = opcfg_table_find(&g_t, "tau_inflow");
    assert_true(sc >= 0 && rpm >= 0 && rho >= 0 && tau >= 0);
    assert_true(c.param[sc].set && c.param[sc].v == 2.0 && c.param[sc].line == 4);
    assert_true(c.param[rpm].v == 1100.0);
    assert_true(c.param[rho].v == 1.1 && c.param[rho].line == 7);
    assert_false(c.param[tau].set);
    assert_true(c.input[OPCFG_IN_COLLECTIVE].set && c.input[OPCFG_IN_COLLECTIVE].v == 9.0);
    assert_true(c.input[OPCFG_IN_SHAFT].v == -4.5);
    assert_true(c.harmonic[1].set && c.harmonic[1].order == 4 && c.harmonic[1].amp == 0.5 &&
                c.harmonic[1].phase == -30.0 && c.harmonic[1].line == 16);
    assert_false(c.harmonic[0].set);
}

/* write -> parse -> write: the same text, the same single-precision values
 * (values as the firmware reports them: f32 in the protocol's units). */
static void test_round_trip(void **state)
{
    (void)state;
    opcfg_t a, b;
    char err[OPCFG_ERR_LEN] = "";
    assert_int_equal(parse(g_full, &a, err), 0);
    /* values read back from the firmware: radians in f32, as degrees */
    a.input[OPCFG_IN_COLLECTIVE].v = (double)(float)(9.0 * OPCFG_DEG) / OPCFG_DEG;
    a.param[opcfg_table_find(&g_t, "zeta")].v = (double)0.02f;
    char *w1 = write_str(&a);
    assert_int_equal(parse(w1, &b, err), 0);
    char *w2 = write_str(&b);
    assert_string_equal(w1, w2);
    assert_non_null(strstr(w1, "\ncollective 9 ")); /* the shortest spelling of that f32 */
    assert_non_null(strstr(w1, "\nzeta 0.02\n"));
    assert_non_null(strstr(w1, "\nscenario c\n"));
    assert_non_null(strstr(w1, "# of two lines\n"));
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++)
        assert_true((float)(a.input[k].v * opcfg_inputs[k].to_si) ==
                    (float)(b.input[k].v * opcfg_inputs[k].to_si));
    for (unsigned i = 0; i < g_t.n; i++)
        assert_true(a.param[i].set == b.param[i].set && (float)a.param[i].v == (float)b.param[i].v);
    free(w1);
    free(w2);
}

/* A bad file: refused, the message names the line and says why, and the
 * result is untouched. */
static void expect_bad(const char *text, unsigned line, const char *why)
{
    opcfg_t c;
    memset(&c, 0x5a, sizeof c);
    char err[OPCFG_ERR_LEN] = "";
    assert_int_equal(parse(text, &c, err), -1);
    char where[32];
    snprintf(where, sizeof where, "t.cfg:%u: ", line);
    if (strncmp(err, where, strlen(where)) != 0 || strstr(err, why) == NULL)
        fail_msg("for\n%s\nexpected '%s...%s', got '%s'", text, where, why, err);
    const unsigned char *p = (const unsigned char *)&c;
    for (size_t i = 0; i < sizeof c; i++)
        assert_int_equal(p[i], 0x5a);
}

#define HEAD "rtrotor-config 1\n"

static void test_bad_files(void **state)
{
    (void)state;
    /* header */
    expect_bad("", 1, "not an rtrotor configuration");
    expect_bad("collective 9\n", 1, "not an rtrotor configuration");
    expect_bad("rtrotor-config 2\ncollective 9\n", 1, "version '2' not supported");
    expect_bad("# comment first\n" HEAD, 1, "not an rtrotor configuration");
    /* unknown and duplicate keys */
    expect_bad(HEAD "tunnel 10\ncolective 9\n", 3, "unknown key 'colective'");
    expect_bad(HEAD "telem_decimation 5\n", 2, "unknown key 'telem_decimation'");
    expect_bad(HEAD "collective 9\n\nrho 1.2\ncollective 8\n", 5,
               "duplicate key 'collective' (first on line 2)");
    expect_bad(HEAD "rho 1.2\nrho 1.2\n", 3, "duplicate key 'rho' (first on line 2)");
    expect_bad(HEAD "harmonic 1 4 1 0\nharmonic 1 3 1 0\n", 3,
               "duplicate harmonic slot 1 (first on line 2)");
    /* malformed numbers (defect 2's spellings) */
    expect_bad(HEAD "collective nine\n", 2, "collective: 'nine' is not a decimal number");
    expect_bad(HEAD "collective 9,5\n", 2, "'9,5' is not a decimal number");
    expect_bad(HEAD "collective 0x10\n", 2, "'0x10' is not a decimal number");
    expect_bad(HEAD "collective inf\n", 2, "'inf' is not a decimal number");
    expect_bad(HEAD "rho nan\n", 2, "rho: 'nan' is not a decimal number");
    expect_bad(HEAD "harmonic one 4 1 0\n", 2, "slot 'one' is not a whole number");
    expect_bad(HEAD "harmonic 0 4.0 1 0\n", 2, "order '4.0' is not a whole number");
    expect_bad(HEAD "rpm 1050.5\n", 2, "rpm: '1050.5' is not a whole number");
    expect_bad(HEAD "harmonic 0 4 x 0\n", 2, "amplitude 'x' is not a decimal number");
    expect_bad(HEAD "harmonic 0 4 1 y\n", 2, "phase 'y' is not a decimal number");
    /* out of range: the firmware's table, pitch_validate's limits */
    expect_bad(HEAD "collective 30\n", 2, "collective: 30 deg is out of range -10..20 deg");
    expect_bad(HEAD "tunnel -1\n", 2, "out of range 0..100 m/s");
    expect_bad(HEAD "rho 2\n", 2, "rho: 2 kg/m^3 is out of range 0.5..1.5 kg/m^3");
    expect_bad(HEAD "rpm 1600\n", 2, "rpm: 1600 rpm is out of range");
    expect_bad(HEAD "steps_per_rev 100\n", 2, "steps_per_rev: 100 is not one of 60, 120, 240");
    expect_bad(HEAD "scenario e\n", 2, "scenario: 'e' is not one of a..d");
    expect_bad(HEAD "scenario 1\n", 2, "scenario: '1' is not one of a..d");
    expect_bad(HEAD "harmonic 4 4 1 0\n", 2, "slot '4' is not a whole number 0..3");
    expect_bad(HEAD "harmonic 0 9 1 0\n", 2, "order '9' is not a whole number 0..8");
    expect_bad(HEAD "harmonic 0 4 6 0\n", 2, "amplitude 6 deg is out of range 0..5 deg");
    expect_bad(HEAD "harmonic 0 4 -1 0\n", 2, "amplitude -1 deg is out of range");
    expect_bad(HEAD "harmonic 0 4 1 400\n", 2, "phase 400 deg is out of range -360..360 deg");
    /* values per key */
    expect_bad(HEAD "collective\n", 2, "collective takes 1 value (deg), not 0");
    expect_bad(HEAD "collective 9 5\n", 2, "collective takes 1 value (deg), not 2");
    expect_bad(HEAD "rho 1 2\n", 2, "rho takes 1 value (kg/m^3), not 2");
    expect_bad(HEAD "harmonic 0 4 1\n", 2, "harmonic takes 4 values");
    expect_bad(HEAD "a b c d e f g h i\n", 2, "more than 8 words");
    /* the bytes */
    expect_bad(HEAD "collective 9\001\n", 2, "control character 0x01");
    {
        const char nul[] = HEAD "tunnel 1\nrho\0 1.2\n";
        opcfg_t c;
        char err[OPCFG_ERR_LEN];
        assert_int_equal(opcfg_parse(nul, sizeof nul - 1, "t.cfg", &g_t, &c, err, sizeof err), -1);
        assert_non_null(strstr(err, "t.cfg:3: control character 0x00"));
    }
    char longline[OPCFG_MAX_LINE + 64];
    snprintf(longline, sizeof longline, HEAD "tunnel 1 #%0*d\n", OPCFG_MAX_LINE, 0);
    expect_bad(longline, 2, "line longer than 256 characters");
}

static void test_files(void **state)
{
    (void)state;
    char dir[] = "/tmp/test_opcfg.XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256], path2[256];
    snprintf(path, sizeof path, "%s/a.cfg", dir);
    snprintf(path2, sizeof path2, "%s/a.cfg.tmp", dir);
    opcfg_t a, b;
    char err[OPCFG_ERR_LEN] = "";
    assert_int_equal(parse(g_full, &a, err), 0);
    assert_int_equal(opcfg_write_file(path, &g_t, &a, NULL, err, sizeof err), 0);
    FILE *f = fopen(path2, "r");
    assert_null(f); /* renamed, not left behind */
    assert_int_equal(opcfg_parse_file(path, &g_t, &b, err, sizeof err), 0);
    assert_true(b.input[OPCFG_IN_TUNNEL].v == 40.0);
    char missing[300];
    snprintf(missing, sizeof missing, "%s/none.cfg", dir);
    assert_int_equal(opcfg_parse_file(missing, &g_t, &b, err, sizeof err), -1);
    assert_non_null(strstr(err, "none.cfg: No such file"));
    snprintf(missing, sizeof missing, "%s/no/dir.cfg", dir);
    assert_int_equal(opcfg_write_file(missing, &g_t, &a, NULL, err, sizeof err), -1);
    remove(path);
    rmdir(dir);
}

static void test_table_rules(void **state)
{
    (void)state;
    opcfg_table_t t = { .n = 0 };
    assert_int_equal(opcfg_table_add(&t, "x", "1", 0, 1, 0), 0);
    assert_int_equal(opcfg_table_add(&t, "x", "1", 0, 1, 0), -1);          /* twice */
    assert_int_equal(opcfg_table_add(&t, "collective", "1", 0, 1, 0), -1); /* an input key */
    assert_int_equal(opcfg_table_add(&t, "harmonic", "1", 0, 1, 0), -1);
    assert_int_equal(opcfg_table_add(&t, "y", "1", 2, 1, 0), -1); /* min > max */
}

int main(void)
{
    firmware_table();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_numbers),    cmocka_unit_test(test_parse_values),
        cmocka_unit_test(test_round_trip), cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_files),      cmocka_unit_test(test_table_rules),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
