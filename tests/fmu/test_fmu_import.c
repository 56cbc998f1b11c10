/* test_fmu_import - a small FMI 2.0 Co-Simulation importer run against
 * build/rtrotor.fmu (docs/FMU.md): it unpacks the FMU, checks
 * modelDescription.xml (md_check.c), dlopens the binary and co-simulates.
 *
 * Environment (tests/fmu/test_fmu.sh sets it): RTROTOR_FMU the .fmu,
 * RTROTOR_FMU_REF a directory of host_sim --csv runs of the same cases:
 *   b.csv       --scenario b --revs 3
 *   a.csv       --scenario a --revs 12 (the +1 deg collective step at rev 10
 *               and the inflow-shape refresh a revolution later)
 *   c.csv       --scenario c --revs 3
 *   b_coll9.csv --scenario b --collective 9 --revs 3
 *   b_rpm.csv   --scenario b --config (rpm 1000, steps_per_rev 120) --revs 1
 *
 * Equality with host_sim is a regression comparison of two drivers of the
 * same model (the FMU's worker links host_sim's objects): the rows are
 * compared as host_sim prints them (%.9g, which tells every float apart),
 * and each FMU output is checked to be exactly a float, so equal strings
 * are equal bits. The input path is checked against the PITCH law itself
 * (MODEL.md 9): root pitch = swashplate + per-blade pitch, so a collective
 * or per-blade change shows in the pitch channels as the change itself. */
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "fmu_load.h"
#include "md_check.h"

/* ---------------------------------------------------------------------- */
/* The unpacked FMU, shared by the tests */

static struct {
    char dir[256], md_path[300], resources[320];
    md_t md;
    fmu_lib_t lib;
    unsigned n_out;
    fmi2ValueReference out_vr[MD_MAX_VARS];
    int out_int[MD_MAX_VARS];
    char header[4096]; /* the CSV header the outputs' names and units give */
    const char *ref;
} g;

#define LIB (&g.lib)

/* ---------------------------------------------------------------------- */
/* The importer's logger: every message of an instance, in order. */

typedef struct {
    char text[16384];
    size_t len;
    int n;
    fmi2Status worst;
} logbuf_t;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    logbuf_t *lb = env;
    char msg[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(msg, sizeof msg, message, ap);
    va_end(ap);
    if (getenv("FMU_TEST_VERBOSE"))
        fprintf(stderr, "[%s %s %d] %s\n", name, category ? category : "-", (int)status, msg);
    if (lb == NULL)
        return;
    const int k = snprintf(lb->text + lb->len, sizeof lb->text - lb->len, "%s: %s\n",
                           category ? category : "-", msg);
    if (k > 0 && lb->len + (size_t)k < sizeof lb->text)
        lb->len += (size_t)k;
    lb->n++;
    if (status > lb->worst)
        lb->worst = status;
}

static void log_clear(logbuf_t *lb)
{
    memset(lb, 0, sizeof *lb);
}

static fmi2Component instantiate(const char *name, logbuf_t *lb, const char *guid)
{
    const fmi2CallbackFunctions cb = { .logger = logger, .componentEnvironment = lb };
    return LIB->Instantiate(name, fmi2CoSimulation, guid ? guid : g.md.guid, g.resources, &cb,
                            fmi2False, fmi2False);
}

/* ---------------------------------------------------------------------- */
/* A run: parameters, inputs set in initialization mode, then rows. */

typedef struct {
    const char *scenario;   /* "a".."d"; NULL: the start value */
    int rpm, steps_per_rev; /* 0: the start value */
    int n_in;
    const char *in_name[9];
    double in_value[9];
} setup_t;

static fmi2ValueReference vr_of(const char *name)
{
    const md_var_t *v = md_find(&g.md, name);
    if (v == NULL)
        fail_msg("no variable %s in modelDescription.xml", name);
    return v->vr;
}

static double period_of(const setup_t *s)
{
    const int rpm = s->rpm ? s->rpm : (int)md_find(&g.md, "rpm")->start;
    const int spr = s->steps_per_rev ? s->steps_per_rev
                                     : (int)md_find(&g.md, "steps_per_rev")->start;
    return 60.0 / ((double)rpm * (double)spr);
}

static fmi2Component start(const setup_t *s, logbuf_t *lb, const char *name)
{
    fmi2Component c = instantiate(name, lb, NULL);
    assert_non_null(c);
    if (s->scenario || s->rpm || s->steps_per_rev) {
        const fmi2ValueReference vr[3] = { vr_of("scenario"), vr_of("rpm"),
                                           vr_of("steps_per_rev") };
        fmi2Integer v[3];
        assert_int_equal(LIB->GetInteger(c, vr, 3, v), fmi2OK);
        if (s->scenario)
            v[0] = s->scenario[0] - 'a'; /* the enumeration's items: a = 0 .. d = 3 */
        if (s->rpm)
            v[1] = s->rpm;
        if (s->steps_per_rev)
            v[2] = s->steps_per_rev;
        assert_int_equal(LIB->SetInteger(c, vr, 3, v), fmi2OK);
    }
    assert_int_equal(LIB->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_int_equal(LIB->EnterInitializationMode(c), fmi2OK);
    for (int k = 0; k < s->n_in; k++) {
        const fmi2ValueReference vr = vr_of(s->in_name[k]);
        assert_int_equal(LIB->SetReal(c, &vr, 1, &s->in_value[k]), fmi2OK);
    }
    assert_int_equal(LIB->ExitInitializationMode(c), fmi2OK);
    return c;
}

/* The outputs as host_sim --csv prints a row. */
static void row(fmi2Component c, char *line, size_t n)
{
    size_t len = 0;
    for (unsigned k = 0; k < g.n_out; k++) {
        double v;
        if (g.out_int[k]) {
            fmi2Integer i;
            assert_int_equal(LIB->GetInteger(c, &g.out_vr[k], 1, &i), fmi2OK);
            v = (double)i;
        } else {
            assert_int_equal(LIB->GetReal(c, &g.out_vr[k], 1, &v), fmi2OK);
        }
        if ((double)(float)v != v)
            fail_msg("output %u = %.17g is not a float: the model's outputs are", k, v);
        len += (size_t)snprintf(line + len, n - len, k ? ",%.9g" : "%.9g", v);
        assert_true(len < n);
    }
}

typedef struct {
    char **line;
    int n;
} csv_t;

/* A reference CSV: its header must be the outputs' (names, units). */
static csv_t csv_load(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", g.ref, name);
    FILE *f = fopen(path, "r");
    if (f == NULL)
        fail_msg("no reference %s", path);
    csv_t c = { NULL, 0 };
    char *buf = NULL;
    size_t cap = 0;
    ssize_t r;
    int first = 1;
    while ((r = getline(&buf, &cap, f)) > 0) {
        if (buf[r - 1] == '\n')
            buf[r - 1] = '\0';
        if (first) {
            if (strcmp(buf, g.header) != 0)
                fail_msg("%s header\n  %s\nis not the FMU's outputs\n  %s", name, buf, g.header);
            first = 0;
            continue;
        }
        c.line = realloc(c.line, sizeof *c.line * (size_t)(c.n + 1));
        c.line[c.n++] = strdup(buf);
    }
    free(buf);
    fclose(f);
    assert_true(c.n > 0);
    return c;
}

static void csv_free(csv_t *c)
{
    for (int i = 0; i < c->n; i++)
        free(c->line[i]);
    free(c->line);
}

static void expect_row(fmi2Component c, const csv_t *ref, int step, const char *what)
{
    char line[8192];
    row(c, line, sizeof line);
    assert_true(step >= 1 && step <= ref->n);
    if (strcmp(line, ref->line[step - 1]) != 0)
        fail_msg("%s: step %d differs from host_sim\n  fmu      %s\n  host_sim %s", what, step,
                 line, ref->line[step - 1]);
}

/* Run the whole reference one step per fmi2DoStep, comparing every row. */
static void run_against(const setup_t *s, const char *ref_name)
{
    csv_t ref = csv_load(ref_name);
    logbuf_t lb;
    log_clear(&lb);
    fmi2Component c = start(s, &lb, ref_name);
    const double T = period_of(s);
    for (int k = 1; k <= ref.n; k++) {
        assert_int_equal(LIB->DoStep(c, (k - 1) * T, T, fmi2True), fmi2OK);
        expect_row(c, &ref, k, ref_name);
    }
    assert_int_equal(LIB->Terminate(c), fmi2OK);
    LIB->FreeInstance(c);
    csv_free(&ref);
}

/* ---------------------------------------------------------------------- */
/* Set-up: unpack, check, load */

static void csv_token(const char *unit, char *out, size_t n)
{
    size_t k = 0;
    for (; *unit && k + 1 < n; unit++)
        if (*unit == '/')
            out[k++] = '_';
        else if (*unit != ' ' && *unit != '^')
            out[k++] = *unit;
    out[k] = '\0';
}

static int group_setup(void **state)
{
    (void)state;
    const char *fmu = getenv("RTROTOR_FMU");
    g.ref = getenv("RTROTOR_FMU_REF");
    if (fmu == NULL || g.ref == NULL) {
        fprintf(stderr, "test_fmu_import: set RTROTOR_FMU and RTROTOR_FMU_REF "
                        "(tests/fmu/test_fmu.sh)\n");
        return -1;
    }
    char err[8192];
    if (fmu_unpack(fmu, g.dir, sizeof g.dir, err, sizeof err) != 0) {
        fprintf(stderr, "test_fmu_import: %s\n", err);
        return -1;
    }
    snprintf(g.md_path, sizeof g.md_path, "%s/modelDescription.xml", g.dir);
    snprintf(g.resources, sizeof g.resources, "file://%s/resources", g.dir);
    const int broken = md_check_file(g.md_path, &g.md, err, sizeof err);
    if (broken) {
        fprintf(stderr, "test_fmu_import: modelDescription.xml breaks %d rule(s):\n%s", broken,
                err);
        return -1;
    }
    if (fmu_lib_open(&g.lib, g.dir, g.md.model_identifier, err, sizeof err) != 0) {
        fprintf(stderr, "test_fmu_import: %s\n", err);
        return -1;
    }
    size_t len = 0;
    for (unsigned k = 0; k < g.md.n_outputs; k++) {
        const md_var_t *v = &g.md.var[g.md.output[k]];
        g.out_vr[k] = v->vr;
        g.out_int[k] = v->type == MD_INTEGER;
        char tok[32];
        csv_token(v->unit, tok, sizeof tok);
        len += (size_t)snprintf(g.header + len, sizeof g.header - len, "%s%s%s%s", k ? "," : "",
                                v->name, tok[0] ? "_" : "", tok);
    }
    g.n_out = g.md.n_outputs;
    return 0;
}

static int group_teardown(void **state)
{
    (void)state;
    fmu_lib_close(&g.lib);
    fmu_remove_tree(g.dir);
    return 0;
}

/* ---------------------------------------------------------------------- */
/* modelDescription.xml */

static void test_model_description(void **state)
{
    (void)state;
    /* what this FMU must declare (docs/FMU.md), beyond the generic rules
     * group_setup has checked */
    assert_string_equal(LIB->GetVersion(), "2.0");
    assert_string_equal(LIB->GetTypesPlatform(), "default");
    static const char *const in[] = { "v_tunnel", "shaft",   "collective", "cyclic_c", "cyclic_s",
                                      "dtheta1",  "dtheta2", "dtheta3",    "dtheta4" };
    for (unsigned k = 0; k < 9; k++) {
        const md_var_t *v = md_find(&g.md, in[k]);
        assert_non_null(v);
        assert_string_equal(v->causality, "input");
        assert_string_equal(v->unit, k == 0 ? "m/s" : "deg");
        assert_true(v->has_min && v->has_max && v->has_start);
    }
    static const char *const par[] = { "scenario", "rpm", "steps_per_rev" };
    for (unsigned k = 0; k < 3; k++) {
        const md_var_t *v = md_find(&g.md, par[k]);
        assert_non_null(v);
        assert_string_equal(v->causality, "parameter");
        assert_string_equal(v->variability, "fixed");
    }
    assert_int_equal(md_find(&g.md, "scenario")->type, MD_ENUMERATION);
    /* the outputs: every catalog channel (the CSV header is checked
     * against host_sim's in each comparison), step first */
    assert_true(g.n_out >= 40);
    assert_string_equal(g.md.var[g.md.output[0]].name, "step");
    assert_true(g.out_int[0]);
    /* the default experiment's step: one model step at 1050 rpm, 60/rev */
    assert_true(fabs(g.md.step_size - 60.0 / (1050.0 * 60.0)) < 1e-18);
}

/* The checker against documents that break one rule each (mutations of
 * the FMU's own file): each must be caught, with the rule named. */
static void test_md_checker_catches(void **state)
{
    (void)state;
    static char orig[1 << 20];
    FILE *f = fopen(g.md_path, "rb");
    assert_non_null(f);
    const size_t n = fread(orig, 1, sizeof orig - 1, f);
    fclose(f);
    orig[n] = '\0';
    static const struct {
        const char *from, *to, *expect;
    } mut[] = {
        { "valueReference=\"101\"", "valueReference=\"102\"", "already" },
        { "name=\"collective\" valueReference=\"2\" causality=\"input\"",
          "name=\"collective\" valueReference=\"2\" causality=\"input\" initial=\"exact\"",
          "initial" },
        { "causality=\"output\" variability=\"continuous\"",
          "causality=\"output\" variability=\"fixed\"", "not allowed" },
        { "<Unit name=\"N m\">", "<Unit name=\"N.m\">", "not defined" },
        { "fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", "fmiVersion" },
        { " guid=\"", " guidx=\"", "guid" },
        { "<Unknown index=\"14\" dependencies=\"\"/>", "", "not listed" },
        { "<Integer min=\"500\" max=\"1400\" start=\"1050\"/>",
          "<Integer min=\"500\" max=\"1400\" start=\"1500\"/>", "outside" },
        { "<Enumeration declaredType=\"Scenario\" start=\"1\"/>",
          "<Enumeration declaredType=\"Scenario\" start=\"7\"/>", "not an item" },
        { "<Real unit=\"m/s\" min=\"0\" max=\"100\" start=\"65.9736\"/>",
          "<Real unit=\"m/s\" min=\"0\" max=\"100\"/>", "start value is required" },
        { "variability=\"discrete\" description=\"model steps since the IC\">",
          "description=\"model steps since the IC\">", "only a Real can be continuous" },
        { "modelIdentifier=\"rtrotor\"", "modelIdentifier=\"rt-rotor\"", "C identifier" },
        { "<ModelVariables>", "<ModelVariables><Bogus/>", "unexpected element" },
        { "canSerializeFMUstate=\"false\"", "canSerializeFMUstate=\"true\"", "canSerialize" },
        { "<InitialUnknowns>\n      <Unknown index=\"13\"/>", "<InitialUnknowns>", "missing" },
        { "<Unknown index=\"14\" dependencies=\"\"/>", "<Unknown index=\"14\" dependencies=\"2\"/>",
          "not a known" },
    };
    static char buf[1 << 20];
    char err[4096];
    md_t *md = malloc(sizeof *md);
    assert_non_null(md);
    assert_int_equal(md_check(orig, n, md, err, sizeof err), 0);
    for (unsigned k = 0; k < sizeof mut / sizeof mut[0]; k++) {
        const char *at = strstr(orig, mut[k].from);
        if (at == NULL)
            fail_msg("mutation %u: '%s' is not in the file", k, mut[k].from);
        const size_t pre = (size_t)(at - orig), lf = strlen(mut[k].from), lt = strlen(mut[k].to);
        memcpy(buf, orig, pre);
        memcpy(buf + pre, mut[k].to, lt);
        memcpy(buf + pre + lt, at + lf, n - pre - lf + 1);
        const int broken = md_check(buf, n - lf + lt, md, err, sizeof err);
        if (broken == 0 || strstr(err, mut[k].expect) == NULL)
            fail_msg("mutation %u (%s -> %s): %d rule(s) broken, expected '%s':\n%s", k,
                     mut[k].from, mut[k].to, broken, mut[k].expect, err);
    }
    free(md);
}

/* ---------------------------------------------------------------------- */
/* Co-simulation against host_sim */

static void test_scenario_b_as_host_sim(void **state)
{
    (void)state;
    const setup_t s = { 0 };
    run_against(&s, "b.csv");
}

/* Whole revolutions per call: the same records at the communication points. */
static void test_scenario_b_many_steps_per_call(void **state)
{
    (void)state;
    csv_t ref = csv_load("b.csv");
    logbuf_t lb;
    log_clear(&lb);
    const setup_t s = { 0 };
    fmi2Component c = start(&s, &lb, "b60");
    const double T = period_of(&s);
    double t = 0.0;
    for (int k = 60; k <= ref.n; k += 60) {
        assert_int_equal(LIB->DoStep(c, t, 60 * T, fmi2True), fmi2OK);
        t += 60 * T;
        expect_row(c, &ref, k, "b, 60 steps per call");
    }
    fmi2Real last;
    assert_int_equal(LIB->GetRealStatus(c, fmi2LastSuccessfulTime, &last), fmi2OK);
    assert_true(fabs(last - ref.n * T) <= 1e-12);
    LIB->FreeInstance(c);
    csv_free(&ref);
}

static void test_scenario_a_collective_step(void **state)
{
    (void)state;
    const setup_t s = { .scenario = "a" };
    run_against(&s, "a.csv");
}

/* An input set in initialization mode is the IC's, as host_sim's option.
 * Outputs read in initialization mode are the record the firmware
 * publishes at its IC: step 0 and zeros (it fills the record from the
 * first step on, rotor.c); reading them runs the IC, so the input set
 * afterwards has the IC run again (in a new worker) at
 * fmi2ExitInitializationMode - the run must still be host_sim's. */
static void test_input_at_initialization(void **state)
{
    (void)state;
    csv_t ref = csv_load("b_coll9.csv");
    logbuf_t lb;
    log_clear(&lb);
    fmi2Component c = instantiate("b_coll9", &lb, NULL);
    assert_non_null(c);
    assert_int_equal(LIB->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_int_equal(LIB->EnterInitializationMode(c), fmi2OK);
    char line[8192], zeros[8192];
    row(c, line, sizeof line);
    size_t len = 0;
    for (unsigned k = 0; k < g.n_out; k++)
        len += (size_t)snprintf(zeros + len, sizeof zeros - len, k ? ",0" : "0");
    assert_string_equal(line, zeros);
    const fmi2ValueReference cvr = vr_of("collective");
    const double nine = 9.0;
    assert_int_equal(LIB->SetReal(c, &cvr, 1, &nine), fmi2OK);
    assert_int_equal(LIB->ExitInitializationMode(c), fmi2OK);
    const setup_t s = { 0 };
    const double T = period_of(&s);
    for (int k = 1; k <= ref.n; k++) {
        assert_int_equal(LIB->DoStep(c, (k - 1) * T, T, fmi2True), fmi2OK);
        expect_row(c, &ref, k, "b, collective 9 at the IC");
    }
    LIB->FreeInstance(c);
    csv_free(&ref);
}

static void test_rpm_and_steps_per_rev(void **state)
{
    (void)state;
    const setup_t s = { .rpm = 1000, .steps_per_rev = 120 };
    run_against(&s, "b_rpm.csv");
}

/* Two instances in one process, stepped in turn: each is its own rotor. */
static void test_two_instances_independent(void **state)
{
    (void)state;
    csv_t rb = csv_load("b.csv"), rc = csv_load("c.csv");
    logbuf_t lb1, lb2;
    log_clear(&lb1);
    log_clear(&lb2);
    const setup_t sb = { 0 }, sc = { .scenario = "c" };
    fmi2Component b = start(&sb, &lb1, "one");
    fmi2Component c = start(&sc, &lb2, "two");
    const double T = period_of(&sb);
    assert_int_equal(rb.n, rc.n);
    for (int k = 1; k <= rb.n; k++) {
        assert_int_equal(LIB->DoStep(c, (k - 1) * T, T, fmi2True), fmi2OK);
        assert_int_equal(LIB->DoStep(b, (k - 1) * T, T, fmi2True), fmi2OK);
        expect_row(b, &rb, k, "instance one (b) beside two (c)");
        expect_row(c, &rc, k, "instance two (c) beside one (b)");
    }
    LIB->FreeInstance(b);
    LIB->FreeInstance(c);
    csv_free(&rb);
    csv_free(&rc);
}

/* ---------------------------------------------------------------------- */
/* Inputs while operating: the control law's own response */

static double get1(fmi2Component c, const char *name)
{
    const fmi2ValueReference vr = vr_of(name);
    double v;
    assert_int_equal(LIB->GetReal(c, &vr, 1, &v), fmi2OK);
    return v;
}

static double to_deg(const char *name, double v)
{
    const md_var_t *var = md_find(&g.md, name);
    return strcmp(var->unit, "rad") == 0 ? v * 57.29577951308232 : v;
}

/* +1 deg collective at step K and +0.5 deg on blade 2 at step L, against a
 * run without: before, the same records as host_sim; then the root pitch
 * of every blade moves by the collective change at the rate limit and the
 * pitch of blade 2 alone by the per-blade step at once. Tolerance: the
 * pitch channels are floats of about 10 deg (ulp 1e-6 deg) formed from a
 * few float terms; 1e-4 deg is a hundred ulps, a thousandth of the 0.05
 * deg one step of the ramp moves. */
static void test_inputs_while_operating(void **state)
{
    (void)state;
    csv_t ref = csv_load("b.csv");
    logbuf_t lb1, lb2;
    log_clear(&lb1);
    log_clear(&lb2);
    const setup_t s = { 0 };
    fmi2Component base = start(&s, &lb1, "base"), moved = start(&s, &lb2, "moved");
    const double T = period_of(&s);
    const int K = 30, L = 120;
    const fmi2ValueReference cvr = vr_of("collective"), d2 = vr_of("dtheta2");
    const double coll0 = get1(moved, "collective");
    assert_true(fabs(coll0 - 8.0) < 1e-5);
    static const char *const pitch[4] = { "pitch1", "pitch2", "pitch3", "pitch4" };
    /* the rate limit: rate_pitch (50 deg/s by default, MODEL.md 9) per
     * model step; the ramp of 1 deg takes ceil(1 / (50 T)) steps */
    const double per_step = 50.0 * T;
    const int ramp = (int)ceil(1.0 / per_step);
    for (int k = 1; k <= ref.n; k++) {
        if (k == K + 1) {
            const double v = coll0 + 1.0;
            assert_int_equal(LIB->SetReal(moved, &cvr, 1, &v), fmi2OK);
        }
        if (k == L + 1) {
            const double v = 0.5;
            assert_int_equal(LIB->SetReal(moved, &d2, 1, &v), fmi2OK);
        }
        assert_int_equal(LIB->DoStep(base, (k - 1) * T, T, fmi2True), fmi2OK);
        assert_int_equal(LIB->DoStep(moved, (k - 1) * T, T, fmi2True), fmi2OK);
        if (k <= K) {
            expect_row(moved, &ref, k, "before the collective change");
            continue;
        }
        const int j = k - K; /* steps since the change was taken */
        const double want_coll = fmin(j * per_step, 1.0);
        for (int b = 0; b < 4; b++) {
            const double want = want_coll + (b == 1 && k > L ? 0.5 : 0.0);
            const double d = to_deg(pitch[b], get1(moved, pitch[b])) -
                             to_deg(pitch[b], get1(base, pitch[b]));
            if (fabs(d - want) > 1e-4)
                fail_msg("step %d (%d after the collective step, ramp %d steps): blade %d "
                         "pitch moved %.6f deg, the control law says %.6f deg",
                         k, j, ramp, b + 1, d, want);
        }
    }
    assert_true(ref.n > L + 2 && L > K + ramp);
    assert_true(fabs(get1(moved, "collective") - (coll0 + 1.0)) < 1e-12);
    LIB->FreeInstance(base);
    LIB->FreeInstance(moved);
    csv_free(&ref);
}

/* ---------------------------------------------------------------------- */
/* Refusals: logged, nothing changed */

static void test_bad_step_size(void **state)
{
    (void)state;
    csv_t ref = csv_load("b.csv");
    logbuf_t lb;
    log_clear(&lb);
    const setup_t s = { 0 };
    fmi2Component c = start(&s, &lb, "bad_step");
    const double T = period_of(&s);
    /* a whole multiple within the relative 1e-9 is taken */
    assert_int_equal(LIB->DoStep(c, 0.0, T * (1.0 + 3e-10), fmi2True), fmi2OK);
    expect_row(c, &ref, 1, "step within tolerance");
    static const double bad[] = { 1.5, 1.0 + 1e-8, 0.4, 0.0, -1.0, 2.5 };
    for (unsigned k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        log_clear(&lb);
        assert_int_equal(LIB->DoStep(c, T, bad[k] * T, fmi2True), fmi2Error);
        if (strstr(lb.text, "whole multiple") == NULL || lb.worst != fmi2Error)
            fail_msg("step %g T: no reason logged: '%s'", bad[k], lb.text);
    }
    /* a communication point that is not the FMU's time */
    log_clear(&lb);
    assert_int_equal(LIB->DoStep(c, 2.0 * T, T, fmi2True), fmi2Error);
    assert_non_null(strstr(lb.text, "communication point"));
    /* nothing has moved: the run goes on as host_sim's */
    for (int k = 2; k <= 60; k++) {
        assert_int_equal(LIB->DoStep(c, (k - 1) * T, T, fmi2True), fmi2OK);
        expect_row(c, &ref, k, "after refused steps");
    }
    LIB->FreeInstance(c);
    csv_free(&ref);
}

static void test_out_of_range_input(void **state)
{
    (void)state;
    csv_t ref = csv_load("b.csv");
    logbuf_t lb;
    log_clear(&lb);
    fmi2Component c = instantiate("range", &lb, NULL);
    assert_non_null(c);
    /* parameters: the parameter table's checks */
    const fmi2ValueReference spr = vr_of("steps_per_rev"), rpm = vr_of("rpm");
    const fmi2Integer bad_spr = 100, bad_rpm = 1500;
    assert_int_equal(LIB->SetInteger(c, &spr, 1, &bad_spr), fmi2Error);
    assert_non_null(strstr(lb.text, "60, 120, 240"));
    assert_int_equal(LIB->SetInteger(c, &rpm, 1, &bad_rpm), fmi2Error);
    assert_non_null(strstr(lb.text, "rpm = 1500"));
    assert_int_equal(LIB->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_int_equal(LIB->EnterInitializationMode(c), fmi2OK);
    /* an input before the IC: PITCH's bounds */
    const fmi2ValueReference cvr = vr_of("collective"), vvr = vr_of("v_tunnel");
    const double c25 = 25.0;
    log_clear(&lb);
    assert_int_equal(LIB->SetReal(c, &cvr, 1, &c25), fmi2Error);
    assert_non_null(strstr(lb.text, "collective = 25"));
    assert_int_equal(LIB->ExitInitializationMode(c), fmi2OK);
    const double T = period_of(&(setup_t){ 0 });
    for (int k = 1; k <= 30; k++) {
        assert_int_equal(LIB->DoStep(c, (k - 1) * T, T, fmi2True), fmi2OK);
        if (k == 10 || k == 20) {
            /* operating: PITCH's bounds, the section tables' Mach range, NaN */
            const double before = get1(c, "collective");
            log_clear(&lb);
            assert_int_equal(LIB->SetReal(c, &cvr, 1, &c25), fmi2Error);
            assert_non_null(strstr(lb.text, "collective = 25 deg refused"));
            const double v100 = 100.0, nan = NAN;
            log_clear(&lb);
            assert_int_equal(LIB->SetReal(c, &vvr, 1, &v100), fmi2Error);
            assert_non_null(strstr(lb.text, "Mach"));
            log_clear(&lb);
            assert_int_equal(LIB->SetReal(c, &cvr, 1, &nan), fmi2Error);
            assert_non_null(strstr(lb.text, "finite"));
            /* two at once, one bad: neither taken */
            const fmi2ValueReference two[2] = { vvr, cvr };
            const double vals[2] = { 50.0, 25.0 };
            assert_int_equal(LIB->SetReal(c, two, 2, vals), fmi2Error);
            assert_true(get1(c, "collective") == before);
            assert_true(fabs(get1(c, "v_tunnel") - 65.9736) < 1e-4);
            /* a fixed parameter while operating */
            const fmi2Integer spr120 = 120;
            assert_int_equal(LIB->SetInteger(c, &spr, 1, &spr120), fmi2Error);
        }
        expect_row(c, &ref, k, "after refused inputs");
    }
    LIB->FreeInstance(c);
    csv_free(&ref);
}

/* An IC the model refuses: scenario b's advancing tip at 1400 rpm is past
 * the section tables (README, `rotor`): ExitInitializationMode says why. */
static void test_ic_refused(void **state)
{
    (void)state;
    logbuf_t lb;
    log_clear(&lb);
    fmi2Component c = instantiate("ic", &lb, NULL);
    assert_non_null(c);
    const fmi2ValueReference rpm = vr_of("rpm");
    const fmi2Integer r1400 = 1400;
    assert_int_equal(LIB->SetInteger(c, &rpm, 1, &r1400), fmi2OK);
    assert_int_equal(LIB->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_int_equal(LIB->EnterInitializationMode(c), fmi2OK);
    assert_int_equal(LIB->ExitInitializationMode(c), fmi2Error);
    assert_non_null(strstr(lb.text, "Mach"));
    assert_int_equal(LIB->Reset(c), fmi2OK); /* a new worker: usable again */
    assert_int_equal(LIB->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_int_equal(LIB->EnterInitializationMode(c), fmi2OK);
    assert_int_equal(LIB->ExitInitializationMode(c), fmi2OK);
    LIB->FreeInstance(c);
}

static void test_instantiate_refused(void **state)
{
    (void)state;
    logbuf_t lb;
    log_clear(&lb);
    assert_null(instantiate("guid", &lb, "{00000000-0000-0000-0000-000000000000}"));
    assert_non_null(strstr(lb.text, "GUID"));
    log_clear(&lb);
    const fmi2CallbackFunctions cb = { .logger = logger, .componentEnvironment = &lb };
    assert_null(LIB->Instantiate("me", fmi2ModelExchange, g.md.guid, g.resources, &cb, fmi2False,
                                 fmi2False));
    assert_non_null(strstr(lb.text, "Co-Simulation only"));
}

/* A safety limit trips (root pitch past its 19 deg trip level with 20 deg
 * collective and 15 deg cyclic): the step is cut short, fmi2Discard. */
static void test_step_cut_short(void **state)
{
    (void)state;
    logbuf_t lb;
    log_clear(&lb);
    const setup_t s = { 0 };
    fmi2Component c = start(&s, &lb, "trip");
    const double T = period_of(&s);
    const fmi2ValueReference vr[2] = { vr_of("collective"), vr_of("cyclic_s") };
    const double v[2] = { 20.0, -15.0 };
    assert_int_equal(LIB->SetReal(c, vr, 2, v), fmi2OK);
    assert_int_equal(LIB->DoStep(c, 0.0, 600 * T, fmi2True), fmi2Discard);
    assert_non_null(strstr(lb.text, "safety limit"));
    fmi2Boolean terminated = fmi2False;
    fmi2Real last = -1.0;
    assert_int_equal(LIB->GetBooleanStatus(c, fmi2Terminated, &terminated), fmi2OK);
    assert_int_equal(LIB->GetRealStatus(c, fmi2LastSuccessfulTime, &last), fmi2OK);
    assert_true(terminated == fmi2True);
    fmi2Integer step;
    const fmi2ValueReference svr = vr_of("step");
    assert_int_equal(LIB->GetInteger(c, &svr, 1, &step), fmi2OK);
    assert_true(step > 0 && step < 600);
    assert_true(fabs(last - step * T) < 1e-12);
    assert_int_equal(LIB->DoStep(c, last, T, fmi2True), fmi2Error); /* step failed: no more */
    assert_int_equal(LIB->Terminate(c), fmi2OK);
    LIB->FreeInstance(c);
}

/* The worker of the instance killed: the next call is fmi2Fatal, with how. */
static pid_t worker_of_this_process(void)
{
    DIR *d = opendir("/proc");
    assert_non_null(d);
    pid_t found = 0;
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        char path[300], buf[512];
        snprintf(path, sizeof path, "/proc/%s/stat", e->d_name);
        FILE *f = fopen(path, "r");
        if (f == NULL)
            continue;
        const size_t n = fread(buf, 1, sizeof buf - 1, f);
        fclose(f);
        buf[n] = '\0';
        const char *close_paren = strrchr(buf, ')');
        int ppid = 0;
        char st;
        if (strstr(buf, "(rtrotor_worker)") && close_paren &&
            sscanf(close_paren + 1, " %c %d", &st, &ppid) == 2 && ppid == getpid())
            found = (pid_t)atoi(e->d_name);
    }
    closedir(d);
    return found;
}

static void test_worker_killed(void **state)
{
    (void)state;
    logbuf_t lb;
    log_clear(&lb);
    const setup_t s = { 0 };
    fmi2Component c = start(&s, &lb, "killed");
    const double T = period_of(&s);
    assert_int_equal(LIB->DoStep(c, 0.0, T, fmi2True), fmi2OK);
    const pid_t w = worker_of_this_process();
    assert_true(w > 0);
    assert_int_equal(kill(w, SIGKILL), 0);
    assert_int_equal(LIB->DoStep(c, T, T, fmi2True), fmi2Fatal);
    assert_non_null(strstr(lb.text, "killed by signal 9"));
    assert_int_equal(LIB->DoStep(c, T, T, fmi2True), fmi2Error); /* fatal: nothing more */
    LIB->FreeInstance(c);
}

/* ---------------------------------------------------------------------- */
/* The cost of a call: 10500 steps (10 s of model time) in one fmi2DoStep
 * and one step per call. Printed, not judged (docs/FMU.md). */

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void test_dostep_overhead(void **state)
{
    (void)state;
    const setup_t s = { 0 };
    const double T = period_of(&s);
    const int N = 10500;
    double best_one = 1e9, best_many = 1e9;
    static double out[MD_MAX_VARS];
    for (int rep = 0; rep < 3; rep++) {
        fmi2Component a = start(&s, NULL, "one_call"), b = start(&s, NULL, "per_step");
        double t0 = seconds();
        assert_int_equal(LIB->DoStep(a, 0.0, N * T, fmi2True), fmi2OK);
        const double one = seconds() - t0;
        t0 = seconds();
        for (int k = 0; k < N; k++) {
            assert_int_equal(LIB->DoStep(b, k * T, T, fmi2True), fmi2OK);
            assert_int_equal(LIB->GetReal(b, g.out_vr + 1, g.n_out - 1, out), fmi2OK);
        }
        const double many = seconds() - t0;
        best_one = fmin(best_one, one);
        best_many = fmin(best_many, many);
        LIB->FreeInstance(a);
        LIB->FreeInstance(b);
    }
    printf("fmu: %d model steps in one fmi2DoStep %.1f ms (%.2f us/step, %.0fx real time); "
           "one step per fmi2DoStep + fmi2GetReal of %u outputs %.1f ms (%.2f us/step): "
           "%.2f us per call over the model's step\n",
           N, best_one * 1e3, best_one / N * 1e6, N * T / best_one, g.n_out - 1, best_many * 1e3,
           best_many / N * 1e6, (best_many - best_one) / N * 1e6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model_description),
        cmocka_unit_test(test_md_checker_catches),
        cmocka_unit_test(test_scenario_b_as_host_sim),
        cmocka_unit_test(test_scenario_b_many_steps_per_call),
        cmocka_unit_test(test_scenario_a_collective_step),
        cmocka_unit_test(test_input_at_initialization),
        cmocka_unit_test(test_rpm_and_steps_per_rev),
        cmocka_unit_test(test_two_instances_independent),
        cmocka_unit_test(test_inputs_while_operating),
        cmocka_unit_test(test_bad_step_size),
        cmocka_unit_test(test_out_of_range_input),
        cmocka_unit_test(test_ic_refused),
        cmocka_unit_test(test_instantiate_refused),
        cmocka_unit_test(test_step_cut_short),
        cmocka_unit_test(test_worker_killed),
        cmocka_unit_test(test_dostep_overhead),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
