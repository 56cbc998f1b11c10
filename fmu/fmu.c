/* fmu.c - rtrotor.so, the FMI 2.0 Co-Simulation interface of the host
 * build (docs/FMU.md).
 *
 * Every instance is a heap block (fmi2Component) that owns a worker
 * process running the model (fmu_worker.c, fmu_link.c); this file has no
 * object with static storage that is written, so instances in one
 * importer share nothing. The instance keeps the parameters and inputs as
 * the importer gave them, the last outputs, and the state of the FMI
 * Co-Simulation state machine (FMI 2.0, 4.2.4):
 *
 *   instantiated --EnterInitializationMode--> initialisation
 *   initialisation --ExitInitializationMode (IC, OPERATE)--> stepping
 *   stepping --DoStep cut short (fault, safety trip)--> step failed
 *   stepping, step failed --Terminate--> terminated
 *   any --Reset--> instantiated (a new worker);  worker lost --> fatal
 *
 * A call that is refused (wrong state, unknown value reference, a value out
 * of range, a communication step that is not a whole number of model
 * steps) logs why and returns fmi2Error without changing anything: the
 * instance stays usable. */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2/fmi2Functions.h"
#include "fmu_link.h"
#include "fmu_md.h"

typedef enum {
    ST_INSTANTIATED,
    ST_INIT,
    ST_STEPPING,
    ST_STEP_FAILED,
    ST_TERMINATED,
    ST_ERROR,
    ST_FATAL,
} state_t;

static const char *const state_name[] = { "instantiated", "initialization mode", "stepping",
                                          "step failed",  "terminated",          "error",
                                          "fatal" };

/* Log categories (modelDescription.xml LogCategories). */
enum { LOG_EVENTS = 1u, LOG_DISCARD = 2u, LOG_ERROR = 4u, LOG_FATAL = 8u, LOG_ALL = 15u };
static const struct {
    const char *name;
    unsigned bits;
} log_categories[] = {
    { "logEvents", LOG_EVENTS },     { "logStatusDiscard", LOG_DISCARD },
    { "logStatusError", LOG_ERROR }, { "logStatusFatal", LOG_FATAL },
    { "logAll", LOG_ALL },
};

typedef struct {
    char *name;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    unsigned log_on; /* LOG_* */
    state_t state;
    char worker[4096];
    fmu_link_t link;
    int worker_used; /* an IC was asked of this worker: another needs a new one */
    int ic_valid;    /* its IC is of the parameters and inputs as they are now */
    /* parameters and inputs as the importer gave them (FMU units) */
    int32_t scenario, rpm, steps_per_rev;
    double in[FMU_N_INPUTS];
    uint32_t in_given; /* inputs set before the IC: they replace the scenario's */
    /* the model */
    double out[FMU_IPC_MAX_CH];
    uint32_t step;
    uint64_t steps; /* since the IC */
    double period;  /* s */
    double t_start, t_stop;
    int stop_defined, wants_to_terminate;
} inst_t;

/* ---------------------------------------------------------------------- */
/* Logging: the message through the importer's logger, '#' doubled (it is
 * the logger's escape for variable references, FMI 2.0 2.1.5). */

static void vlog(inst_t *c, fmi2Status status, const char *fmt, va_list ap)
{
    unsigned bit;
    const char *cat;
    switch (status) {
    case fmi2OK: bit = LOG_EVENTS, cat = "logEvents"; break;
    case fmi2Discard: bit = LOG_DISCARD, cat = "logStatusDiscard"; break;
    case fmi2Fatal: bit = LOG_FATAL, cat = "logStatusFatal"; break;
    default: bit = LOG_ERROR, cat = "logStatusError"; break;
    }
    if (c->logger == NULL || !(c->log_on & bit))
        return;
    char raw[768], msg[1536];
    vsnprintf(raw, sizeof raw, fmt, ap);
    size_t n = 0;
    for (const char *p = raw; *p && n + 2 < sizeof msg; p++) {
        if (*p == '#')
            msg[n++] = '#';
        msg[n++] = *p;
    }
    msg[n] = '\0';
    c->logger(c->env, c->name, status, cat, "%s", msg);
}

static void logf_(inst_t *c, fmi2Status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void logf_(inst_t *c, fmi2Status status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlog(c, status, fmt, ap);
    va_end(ap);
}

/* Refused: logged, nothing changed. */
static fmi2Status refuse(inst_t *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static fmi2Status refuse(inst_t *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlog(c, fmi2Error, fmt, ap);
    va_end(ap);
    return fmi2Error;
}

static fmi2Status fatal(inst_t *c, const char *why)
{
    c->state = ST_FATAL;
    logf_(c, fmi2Fatal, "%s", why);
    return fmi2Fatal;
}

static int state_is(inst_t *c, const char *fn, unsigned allowed)
{
    if (allowed & (1u << c->state))
        return 1;
    refuse(c, "%s: not allowed in state %s", fn, state_name[c->state]);
    return 0;
}
#define IN(s) (1u << (s))

/* ---------------------------------------------------------------------- */
/* The worker */

/* One request: 0, or -1 with the instance fatal (worker gone). */
static int call(inst_t *c, fmu_req_t *q, fmu_resp_t *r)
{
    q->scenario = c->scenario;
    q->rpm = c->rpm;
    q->steps_per_rev = c->steps_per_rev;
    if (fmu_link_call(&c->link, q, r) != 0) {
        fatal(c, c->link.why);
        return -1;
    }
    return 0;
}

static void take_state(inst_t *c, const fmu_resp_t *r)
{
    if (r->n_ch == fmu_md.n_channels) {
        memcpy(c->out, r->out, sizeof c->out);
        c->step = r->step;
        memcpy(c->in, r->in, sizeof c->in);
    }
}

static int start_worker(inst_t *c)
{
    if (fmu_link_start(&c->link, c->worker) != 0)
        return -1;
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_HELLO;
    if (fmu_link_call(&c->link, &q, &r) != 0)
        return -1;
    if (r.n_ch != fmu_md.n_channels) {
        snprintf(c->link.why, sizeof c->link.why,
                 "the worker %.300s has %u channels, modelDescription.xml %u: another build",
                 c->worker, (unsigned)r.n_ch, fmu_md.n_channels);
        fmu_link_stop(&c->link);
        return -1;
    }
    c->worker_used = 0;
    c->ic_valid = 0;
    return 0;
}

static void defaults(inst_t *c)
{
    c->scenario = fmu_md.scenario_start;
    c->rpm = fmu_md.rpm_start;
    c->steps_per_rev = fmu_md.steps_per_rev_start;
    memcpy(c->in, fmu_md.input_start, sizeof c->in);
    c->in_given = 0;
    memset(c->out, 0, sizeof c->out);
    c->step = 0;
    c->steps = 0;
    c->t_start = 0.0;
    c->stop_defined = 0;
    c->wants_to_terminate = 0;
}

/* The IC of the current parameters and inputs, in a fresh worker if this
 * one has run an IC already (the firmware's IC runs once per process in
 * this design: a fresh process is the same start as host_sim's).
 * fmi2OK, fmi2Error (IC refused: logged) or fmi2Fatal. */
static fmi2Status ensure_ic(inst_t *c)
{
    if (c->ic_valid)
        return fmi2OK;
    if (c->worker_used) {
        fmu_link_stop(&c->link);
        if (start_worker(c) != 0)
            return fatal(c, c->link.why);
    }
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_INIT;
    q.in_mask = c->in_given;
    memcpy(q.in, c->in, sizeof q.in);
    c->worker_used = 1;
    if (call(c, &q, &r) != 0)
        return fmi2Fatal;
    if (r.rc != FMU_RC_OK)
        return refuse(c, "the IC was refused: %s", r.msg);
    take_state(c, &r);
    c->ic_valid = 1;
    c->steps = 0;
    logf_(c, fmi2OK, "%s", r.msg);
    return fmi2OK;
}

/* Would the worker accept these parameters and inputs before the IC? */
static fmi2Status check(inst_t *c, const char *fn, int32_t scenario, int32_t rpm, int32_t spr,
                        const double in[FMU_N_INPUTS], uint32_t given)
{
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_CHECK;
    q.in_mask = given;
    memcpy(q.in, in, sizeof q.in);
    const int32_t s0 = c->scenario, r0 = c->rpm, p0 = c->steps_per_rev;
    c->scenario = scenario;
    c->rpm = rpm;
    c->steps_per_rev = spr;
    const int rc = call(c, &q, &r);
    c->scenario = s0;
    c->rpm = r0;
    c->steps_per_rev = p0;
    if (rc != 0)
        return fmi2Fatal;
    return r.rc == FMU_RC_OK ? fmi2OK : refuse(c, "%s: %s", fn, r.msg);
}

static double now(const inst_t *c)
{
    return c->t_start + (double)c->steps * c->period;
}

/* ---------------------------------------------------------------------- */
/* Creation, logging, experiment set-up */

const char *fmi2GetTypesPlatform(void)
{
    return fmi2TypesPlatform;
}

const char *fmi2GetVersion(void)
{
    return fmi2Version;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation; /* the worker is found beside this object */
    (void)visible;
    fmi2CallbackLogger logger = functions ? functions->logger : NULL;
    fmi2ComponentEnvironment env = functions ? functions->componentEnvironment : NULL;
    const char *name = instanceName && instanceName[0] ? instanceName : "rtrotor";
    const char *why = NULL;
    if (instanceName == NULL || instanceName[0] == '\0')
        why = "fmi2Instantiate: the instance name must not be empty";
    else if (fmuType != fmi2CoSimulation)
        why = "fmi2Instantiate: this FMU is for Co-Simulation only";
    else if (fmuGUID == NULL || strcmp(fmuGUID, fmu_md.guid) != 0)
        why = "fmi2Instantiate: the GUID is not this binary's (modelDescription.xml of "
              "another build?)";
    inst_t *c = why ? NULL : calloc(1, sizeof *c);
    if (c == NULL || (c->name = strdup(name)) == NULL) {
        if (logger)
            logger(env, name, fmi2Error, "logStatusError", "%s",
                   why ? why : "fmi2Instantiate: out of memory");
        free(c);
        return NULL;
    }
    c->logger = logger;
    c->env = env;
    c->log_on = LOG_ERROR | LOG_FATAL | LOG_DISCARD | (loggingOn ? LOG_EVENTS : 0u);
    c->link.fd = -1;
    defaults(c);
    char reason[256];
    if (fmu_link_worker_path(c->worker, sizeof c->worker, reason, sizeof reason) != 0 ||
        start_worker(c) != 0) {
        logf_(c, fmi2Error, "fmi2Instantiate: %s", c->worker[0] ? c->link.why : reason);
        free(c->name);
        free(c);
        return NULL;
    }
    c->state = ST_INSTANTIATED;
    logf_(c, fmi2OK, "instantiated: worker %s, process %ld", c->worker, (long)c->link.pid);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    inst_t *c = comp;
    if (c == NULL)
        return;
    fmu_link_stop(&c->link);
    free(c->name);
    free(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    unsigned bits = 0;
    if (nCategories == 0)
        bits = LOG_ALL;
    for (size_t k = 0; k < nCategories; k++) {
        unsigned b = 0;
        for (size_t j = 0; j < sizeof log_categories / sizeof log_categories[0]; j++)
            if (categories[k] && strcmp(categories[k], log_categories[j].name) == 0)
                b = log_categories[j].bits;
        if (b == 0)
            return refuse(c, "fmi2SetDebugLogging: no log category '%s'",
                          categories[k] ? categories[k] : "(null)");
        bits |= b;
    }
    c->log_on = loggingOn ? (c->log_on | bits) : (c->log_on & ~bits);
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    inst_t *c = comp;
    (void)toleranceDefined; /* fixed-step model: no error control */
    (void)tolerance;
    if (c == NULL || !state_is(c, "fmi2SetupExperiment", IN(ST_INSTANTIATED)))
        return fmi2Error;
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime)))
        return refuse(c, "fmi2SetupExperiment: start time %g, stop time %g", startTime, stopTime);
    c->t_start = startTime;
    c->stop_defined = stopTimeDefined != fmi2False;
    c->t_stop = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    inst_t *c = comp;
    if (c == NULL || !state_is(c, "fmi2EnterInitializationMode", IN(ST_INSTANTIATED)))
        return fmi2Error;
    c->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    inst_t *c = comp;
    if (c == NULL || !state_is(c, "fmi2ExitInitializationMode", IN(ST_INIT)))
        return fmi2Error;
    const fmi2Status s = ensure_ic(c);
    if (s != fmi2OK) {
        if (s == fmi2Error)
            c->state = ST_ERROR;
        return s;
    }
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_OPERATE;
    memcpy(q.in, c->in, sizeof q.in);
    if (call(c, &q, &r) != 0)
        return fmi2Fatal;
    if (r.rc != FMU_RC_OK) {
        c->state = ST_ERROR;
        return refuse(c, "fmi2ExitInitializationMode: %s", r.msg);
    }
    take_state(c, &r);
    c->period = 60.0 / ((double)c->rpm * (double)c->steps_per_rev);
    c->steps = 0;
    c->state = ST_STEPPING;
    logf_(c, fmi2OK, "operating: one step %.17g s (60 / (%d rpm x %d steps/rev))", c->period,
          (int)c->rpm, (int)c->steps_per_rev);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    inst_t *c = comp;
    if (c == NULL || !state_is(c, "fmi2Terminate", IN(ST_STEPPING) | IN(ST_STEP_FAILED)))
        return fmi2Error;
    c->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    fmu_link_stop(&c->link);
    defaults(c);
    if (start_worker(c) != 0)
        return fatal(c, c->link.why);
    c->state = ST_INSTANTIATED;
    return fmi2OK;
}

/* ---------------------------------------------------------------------- */
/* Values */

static int is_output_real(fmi2ValueReference vr)
{
    return vr > FMU_VR_OUT && vr < FMU_VR_OUT + fmu_md.n_channels;
}

static int is_input(fmi2ValueReference vr)
{
    return vr - FMU_VR_IN < FMU_N_INPUTS;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    inst_t *c = comp;
    const unsigned ok = IN(ST_INIT) | IN(ST_STEPPING) | IN(ST_STEP_FAILED) | IN(ST_TERMINATED) |
                        IN(ST_ERROR);
    if (c == NULL || !state_is(c, "fmi2GetReal", ok))
        return fmi2Error;
    for (size_t k = 0; k < nvr; k++)
        if (!is_input(vr[k]) && !is_output_real(vr[k]))
            return refuse(c, "fmi2GetReal: no Real variable with value reference %u",
                          (unsigned)vr[k]);
    if (c->state == ST_INIT) {
        for (size_t k = 0; k < nvr; k++)
            if (is_output_real(vr[k])) {
                const fmi2Status s = ensure_ic(c); /* the outputs of the IC */
                if (s != fmi2OK)
                    return s;
                break;
            }
    }
    for (size_t k = 0; k < nvr; k++)
        value[k] = is_input(vr[k]) ? c->in[vr[k] - FMU_VR_IN] : c->out[vr[k] - FMU_VR_OUT];
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    inst_t *c = comp;
    if (c == NULL ||
        !state_is(c, "fmi2SetReal", IN(ST_INSTANTIATED) | IN(ST_INIT) | IN(ST_STEPPING)))
        return fmi2Error;
    double in[FMU_N_INPUTS];
    memcpy(in, c->in, sizeof in);
    uint32_t changed = 0;
    for (size_t k = 0; k < nvr; k++) {
        if (!is_input(vr[k]))
            return refuse(c, "fmi2SetReal: value reference %u is not an input (%s)",
                          (unsigned)vr[k],
                          is_output_real(vr[k]) ? "an output" : "no Real variable");
        const unsigned i = vr[k] - FMU_VR_IN;
        if (!isfinite(value[k]))
            return refuse(c, "fmi2SetReal: input %s = %g refused: not a finite number",
                          fmu_md.input_name[i], value[k]);
        if (c->state != ST_STEPPING || value[k] != in[i])
            changed |= 1u << i;
        in[i] = value[k];
    }
    if (changed == 0)
        return fmi2OK;
    if (c->state != ST_STEPPING) {
        /* before the IC: checked against the scenario, used by the IC */
        const uint32_t given = c->in_given | changed;
        const fmi2Status s = check(c, "fmi2SetReal", c->scenario, c->rpm, c->steps_per_rev, in,
                                   given);
        if (s != fmi2OK)
            return s;
        memcpy(c->in, in, sizeof in);
        c->in_given = given;
        c->ic_valid = 0;
        return fmi2OK;
    }
    /* operating: the control layer's validation; taken by the next step */
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_SET;
    q.in_mask = changed;
    memcpy(q.in, in, sizeof q.in);
    if (call(c, &q, &r) != 0)
        return fmi2Fatal;
    if (r.rc != FMU_RC_OK)
        return refuse(c, "fmi2SetReal: %s", r.msg);
    take_state(c, &r);
    return fmi2OK;
}

static int is_param(fmi2ValueReference vr)
{
    return vr == FMU_VR_SCENARIO || vr == FMU_VR_RPM || vr == FMU_VR_STEPS_PER_REV;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    inst_t *c = comp;
    const unsigned ok = IN(ST_INSTANTIATED) | IN(ST_INIT) | IN(ST_STEPPING) | IN(ST_STEP_FAILED) |
                        IN(ST_TERMINATED) | IN(ST_ERROR);
    if (c == NULL || !state_is(c, "fmi2GetInteger", ok))
        return fmi2Error;
    for (size_t k = 0; k < nvr; k++) {
        if (is_param(vr[k]))
            continue;
        if (vr[k] != FMU_VR_OUT)
            return refuse(c, "fmi2GetInteger: no Integer variable with value reference %u",
                          (unsigned)vr[k]);
        if (c->state == ST_INSTANTIATED)
            return refuse(c, "fmi2GetInteger: the step count exists from initialization mode on");
        if (c->state == ST_INIT) {
            const fmi2Status s = ensure_ic(c);
            if (s != fmi2OK)
                return s;
        }
    }
    for (size_t k = 0; k < nvr; k++)
        value[k] = vr[k] == FMU_VR_SCENARIO        ? c->scenario
                   : vr[k] == FMU_VR_RPM           ? c->rpm
                   : vr[k] == FMU_VR_STEPS_PER_REV ? c->steps_per_rev
                                                   : (fmi2Integer)c->step;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    for (size_t k = 0; k < nvr; k++)
        if (!is_param(vr[k]))
            return refuse(c, "fmi2SetInteger: value reference %u is not a parameter",
                          (unsigned)vr[k]);
    if (!state_is(c, "fmi2SetInteger (fixed parameters: before the IC only)",
                  IN(ST_INSTANTIATED) | IN(ST_INIT)))
        return fmi2Error;
    int32_t p[3] = { c->scenario, c->rpm, c->steps_per_rev };
    for (size_t k = 0; k < nvr; k++)
        p[vr[k] - FMU_VR_SCENARIO] = value[k];
    const fmi2Status s = check(c, "fmi2SetInteger", p[0], p[1], p[2], c->in, c->in_given);
    if (s != fmi2OK)
        return s;
    if (p[0] != c->scenario || p[1] != c->rpm || p[2] != c->steps_per_rev)
        c->ic_valid = 0;
    c->scenario = p[0];
    c->rpm = p[1];
    c->steps_per_rev = p[2];
    return fmi2OK;
}

/* No Boolean or String variables. */
static fmi2Status none(fmi2Component comp, const char *fn, size_t nvr)
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    return nvr == 0 ? fmi2OK : refuse(c, "%s: this FMU has no such variables", fn);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    (void)vr;
    (void)value;
    return none(c, "fmi2GetBoolean", nvr);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    (void)vr;
    (void)value;
    return none(c, "fmi2SetBoolean", nvr);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)vr;
    (void)value;
    return none(c, "fmi2GetString", nvr);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)vr;
    (void)value;
    return none(c, "fmi2SetString", nvr);
}

/* ---------------------------------------------------------------------- */
/* Co-Simulation */

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    inst_t *c = comp;
    (void)noSetFMUStatePriorToCurrentPoint; /* no FMU states are kept */
    if (c == NULL || !state_is(c, "fmi2DoStep", IN(ST_STEPPING)))
        return fmi2Error;
    const double t = now(c), h = communicationStepSize, T = c->period;
    if (!(fabs(currentCommunicationPoint - t) <= 1e-9 * fmax(fabs(t), T)))
        return refuse(c,
                      "fmi2DoStep: communication point %.17g s is not the FMU's time %.17g s "
                      "(%llu steps of %.17g s from %.17g s)",
                      currentCommunicationPoint, t, (unsigned long long)c->steps, T, c->t_start);
    const double n_real = h / T;
    const double n = floor(n_real + 0.5);
    if (!(h > 0.0) || !(n >= 1.0) || n > 4294967295.0 || !(fabs(h - n * T) <= 1e-9 * h)) {
        const double below = fmax(floor(n_real), 1.0), above = fmax(ceil(n_real), 1.0);
        char near[128];
        if (below == above)
            snprintf(near, sizeof near, "%.17g s (%.0f step) is", below * T, below);
        else
            snprintf(near, sizeof near, "%.17g s or %.17g s (%.0f or %.0f steps) are", below * T,
                     above * T, below, above);
        return refuse(c,
                      "fmi2DoStep: communication step size %.17g s refused: it must be a whole "
                      "multiple of the model step 60 / (%d rpm x %d steps/rev) = %.17g s "
                      "(relative tolerance 1e-9); %s",
                      h, (int)c->rpm, (int)c->steps_per_rev, T, near);
    }
    if (c->stop_defined && t + h > c->t_stop + 1e-9 * fmax(fabs(c->t_stop), T))
        return refuse(c, "fmi2DoStep: %.17g s + %.17g s passes the stop time %.17g s", t, h,
                      c->t_stop);
    fmu_req_t q;
    fmu_resp_t r;
    memset(&q, 0, sizeof q);
    q.op = FMU_OP_STEP;
    q.n_steps = (uint32_t)n;
    memcpy(q.in, c->in, sizeof q.in);
    if (call(c, &q, &r) != 0)
        return fmi2Fatal;
    if (r.rc == FMU_RC_OK && r.steps_done == q.n_steps) {
        take_state(c, &r);
        c->steps += q.n_steps;
        return fmi2OK;
    }
    if (r.rc == FMU_RC_HALTED) {
        take_state(c, &r);
        c->steps += r.steps_done;
        c->wants_to_terminate = 1;
        c->state = ST_STEP_FAILED;
        logf_(c, fmi2Discard, "fmi2DoStep: %s; last successful time %.17g s", r.msg, now(c));
        return fmi2Discard;
    }
    return refuse(c, "fmi2DoStep: %s", r.msg);
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    inst_t *c = comp;
    return c ? refuse(c, "fmi2CancelStep: fmi2DoStep is never asynchronous here") : fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    inst_t *c = comp;
    (void)value;
    if (c == NULL)
        return fmi2Error;
    logf_(c, fmi2Discard, "fmi2GetStatus: no status %d (fmi2DoStep is never asynchronous)", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    if (s == fmi2LastSuccessfulTime && value != NULL) {
        *value = c->state >= ST_STEPPING ? now(c) : c->t_start;
        return fmi2OK;
    }
    logf_(c, fmi2Discard, "fmi2GetRealStatus: no status %d", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    inst_t *c = comp;
    (void)value;
    if (c == NULL)
        return fmi2Error;
    logf_(c, fmi2Discard, "fmi2GetIntegerStatus: no status %d", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    inst_t *c = comp;
    if (c == NULL)
        return fmi2Error;
    if (s == fmi2Terminated && value != NULL) {
        *value = c->wants_to_terminate ? fmi2True : fmi2False;
        return fmi2OK;
    }
    logf_(c, fmi2Discard, "fmi2GetBooleanStatus: no status %d", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    inst_t *c = comp;
    (void)value;
    if (c == NULL)
        return fmi2Error;
    logf_(c, fmi2Discard, "fmi2GetStringStatus: no status %d", (int)s);
    return fmi2Discard;
}

/* ---------------------------------------------------------------------- */
/* Capabilities this FMU does not have (modelDescription.xml says so). */

static fmi2Status unsupported(fmi2Component comp, const char *fn)
{
    inst_t *c = comp;
    return c ? refuse(c, "%s: not supported by this FMU (see its capability flags)", fn)
             : fmi2Error;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)order;
    (void)value;
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)order;
    (void)value;
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2GetFMUstate");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2SetFMUstate");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2FreeFMUstate");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    (void)FMUstate;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size)
{
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
