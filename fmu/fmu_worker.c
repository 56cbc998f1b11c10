/* fmu_worker.c - one FMU instance's model: the firmware's host build (the
 * same objects as host_sim) driven by requests from rtrotor.so over the
 * socket on file descriptor FMU_WORKER_FD (fmu_ipc.h).
 *
 * The firmware keeps its model in static storage, one rotor per process;
 * the shared object therefore starts one of these per fmi2Instantiate, and
 * the instances of one importer are as independent as two host_sim runs.
 * The model is driven as host_sim drives it: control_configure() with the
 * scenario and the inputs given before the IC, app_init() (the IC), then
 * OPERATE, and bsp_host_run() in batch mode with app_poll() as the
 * background pass after every step - so an FMU run and a host_sim run with
 * the same inputs give the same sensor records to the last bit. The UART
 * is not connected (no console, no protocol). Ends at FMU_OP_QUIT or when
 * the socket closes (the importer freed the instance or died). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app.h"
#include "app/report.h"
#include "bsp.h"
#include "bsp_host.h"
#include "control/control.h"
#include "control/limits.h"
#include "control/params.h"
#include "core/consts.h"
#include "fmu_inputs.h"
#include "fmu_ipc.h"
#include "rotor/rotor.h"

_Static_assert(ROTOR_SENSOR_COUNT <= FMU_IPC_MAX_CH, "the response carries every channel");

static int g_initialised;
/* the scenario the IC starts from, with the inputs given before it (the
 * control layer keeps the pointer for every later IC) */
static scenario_t g_scenario;

static int read_full(int fd, void *buf, size_t n)
{
    char *p = buf;
    while (n > 0) {
        const ssize_t r = read(fd, p, n);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return -1;
        p += r;
        n -= (size_t)r;
    }
    return 0;
}

static int write_full(int fd, const void *buf, size_t n)
{
    const char *p = buf;
    while (n > 0) {
        const ssize_t w = send(fd, p, n, MSG_NOSIGNAL);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return -1;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

static void say(fmu_resp_t *r, int rc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say(fmu_resp_t *r, int rc, const char *fmt, ...)
{
    r->rc = rc;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->msg, sizeof r->msg, fmt, ap);
    va_end(ap);
}

/* The model's record and inputs into the response (after the IC). An
 * input is reported as the request's own value where that converts to the
 * model's (so the shared object can tell a value it already gave from a
 * new one without converting), else as the model's value converted. */
static void fill_state(const fmu_req_t *q, fmu_resp_t *r)
{
    if (!g_initialised)
        return;
    const rotor_sensors_t *s = rotor_sensors();
    real_t v[ROTOR_SENSOR_COUNT];
    rotor_sensors_to_array(s, v);
    r->n_ch = ROTOR_SENSOR_COUNT;
    r->step = s->step;
    for (unsigned i = 0; i < ROTOR_SENSOR_COUNT; i++)
        r->out[i] = (double)v[i];
    pitch_in_t in;
    control_get_inputs(&in);
    for (unsigned i = 0; i < FMU_N_INPUTS; i++) {
        const real_t x = *fmu_input_field(&in, i);
        r->in[i] = isfinite(q->in[i]) && fmu_input_to_model(i, q->in[i]) == x
                       ? q->in[i]
                       : fmu_input_from_model(i, x);
    }
}

/* The parameter table's check of one of the FMU's parameters. */
static int param_ok(const char *name, int32_t v, fmu_resp_t *r)
{
    const int id = param_find(control_params, control_n_params, name);
    if (id < 0) {
        say(r, FMU_RC_BAD, "the firmware has no parameter '%s'", name);
        return 0;
    }
    const param_t *p = &control_params[id];
    if (param_check(p, (float)v) == 0)
        return 1;
    if (p->kind == PARAM_K_STEPS)
        say(r, FMU_RC_REFUSED, "%s = %ld refused: not one of 60, 120, 240", name, (long)v);
    else if (p->kind == PARAM_K_SCENARIO)
        say(r, FMU_RC_REFUSED, "%s = %ld refused: not one of 0..%u (a..%c)", name, (long)v,
            scenario_count - 1u, 'a' + (int)scenario_count - 1);
    else
        say(r, FMU_RC_REFUSED, "%s = %ld refused: out of range %g..%g", name, (long)v,
            (double)p->min, (double)p->max);
    return 0;
}

/* Why input i = v is refused by pitch_validate with the others as in *base
 * (or 0 if it is not). */
static int input_refused(const pitch_in_t *base, unsigned i, double v, const char *why,
                         fmu_resp_t *r)
{
    const fmu_input_info_t *f = &fmu_input_info[i];
    if (!isfinite(v)) {
        say(r, FMU_RC_REFUSED, "input %s = %g refused: not a finite number", f->name, v);
        return 1;
    }
    if (fmu_input_ok(base, i, v))
        return 0;
    double lo, hi;
    if (fmu_input_range(base, i, &lo, &hi) == 0)
        say(r, FMU_RC_REFUSED, "input %s = %g %s refused: %s, range %.6g..%.6g %s", f->name, v,
            f->unit, why, lo, hi, f->unit);
    else
        say(r, FMU_RC_REFUSED, "input %s = %g %s refused: %s", f->name, v, f->unit, why);
    return 1;
}

/* CHECK and INIT: parameters, then the given inputs against the
 * scenario's initial ones; 1 if all would be accepted. */
static int check(const fmu_req_t *q, fmu_resp_t *r, pitch_in_t *initial)
{
    if (!param_ok("scenario", q->scenario, r) || !param_ok("rpm", q->rpm, r) ||
        !param_ok("steps_per_rev", q->steps_per_rev, r))
        return 0;
    *initial = scenario_list[q->scenario].initial;
    for (unsigned i = 0; i < FMU_N_INPUTS; i++)
        if ((q->in_mask >> i) & 1u) {
            if (input_refused(initial, i, q->in[i], "outside the PITCH bounds", r))
                return 0;
            *initial = fmu_input_with(initial, i, q->in[i]);
        }
    return 1;
}

/* The rotor speed as host_sim --config sets it; the default speed (1050
 * rpm) stays the configuration's own 109.956 rad/s, as in a plain
 * host_sim run. */
static int default_rpm(const rotor_config_t *cfg)
{
    return (int)(cfg->omega / RT_RPM + RC(0.5));
}

static void op_init(const fmu_req_t *q, fmu_resp_t *r)
{
    pitch_in_t initial;
    if (g_initialised) {
        say(r, FMU_RC_BAD, "the IC has already been run in this worker");
        return;
    }
    if (!check(q, r, &initial))
        return;
    rotor_config_t cfg;
    rotor_config_default(&cfg);
    if (q->rpm != default_rpm(&cfg))
        cfg.omega = (real_t)(q->rpm * 0.10471975511965977); /* rpm -> rad/s, as host_sim */
    cfg.steps_per_rev = (unsigned)q->steps_per_rev;
    g_scenario = scenario_list[q->scenario];
    g_scenario.initial = initial;
    const int events_dropped = q->in_mask != 0 && g_scenario.n_events > 0;
    if (events_dropped)
        g_scenario.n_events = 0; /* as host_sim with operator inputs given */
    control_configure(&cfg, &g_scenario);
    const int rc = app_init(0);
    if (rc != CONTROL_OK) {
        say(r, FMU_RC_REFUSED, "%s", control_error_text(rc));
        return;
    }
    report_set(0);
    g_initialised = 1;
    say(r, FMU_RC_OK, "IC of scenario %s (%s) at %ld rpm, %ld steps/rev%s", g_scenario.name,
        g_scenario.title, (long)q->rpm, (long)q->steps_per_rev,
        events_dropped ? "; its timed input changes are not applied (inputs given)" : "");
}

static void op_set(const fmu_req_t *q, fmu_resp_t *r)
{
    pitch_in_t in, cur;
    control_get_inputs(&cur);
    in = cur;
    for (unsigned i = 0; i < FMU_N_INPUTS; i++)
        if ((q->in_mask >> i) & 1u) {
            if (input_refused(&cur, i, q->in[i], "outside the PITCH bounds", r))
                return;
            in = fmu_input_with(&in, i, q->in[i]);
        }
    const int rc = control_set_inputs(&in);
    if (rc == CONTROL_OK) {
        say(r, FMU_RC_OK, "inputs taken by the next step");
        return;
    }
    /* not one input alone: the combination (tunnel speed and shaft tilt
     * against the section tables' Mach range) */
    char names[FMU_IPC_MSG / 2] = "";
    size_t n = 0;
    for (unsigned i = 0; i < FMU_N_INPUTS && n < sizeof names; i++)
        if ((q->in_mask >> i) & 1u)
            n += (size_t)snprintf(names + n, sizeof names - n, "%s%s = %g %s", n ? ", " : "",
                                  fmu_input_info[i].name, q->in[i], fmu_input_info[i].unit);
    say(r, FMU_RC_REFUSED, "inputs %s refused: %s", names, control_error_text(rc));
}

/* Why the model is no longer in OPERATE. */
static void halted(fmu_resp_t *r, uint32_t done, uint32_t asked)
{
    control_status_t st;
    control_get_status(&st);
    limits_status_t ls;
    limits_get_status(&ls);
    const unsigned step = (unsigned)rotor_sensors()->step;
    if (st.fault) {
        const char *stage = st.fault_stage >= 0 && (unsigned)st.fault_stage < st.n_stages
                                ? st.stages[st.fault_stage].name
                                : "?";
        say(r, FMU_RC_HALTED,
            "the model stopped after %u of %u steps (step %u): fault %d latched in stage %s "
            "(a non-finite state); the outputs are the last finite record",
            (unsigned)done, (unsigned)asked, step, st.fault, stage);
    } else if (ls.tripped && ls.trip.channel >= 0 && ls.trip.channel < ROTOR_SENSOR_COUNT) {
        say(r, FMU_RC_HALTED,
            "the model stopped after %u of %u steps: safety limit tripped at step %u, %s "
            "|value| %g over its trip level %g %s; the model is in HOLD",
            (unsigned)done, (unsigned)asked, (unsigned)ls.trip.step,
            rotor_sensor_info[ls.trip.channel].name, (double)ls.trip.value, (double)ls.trip.level,
            limit_info[ls.trip.id].unit);
    } else {
        say(r, FMU_RC_HALTED, "the model left OPERATE after %u of %u steps (step %u)",
            (unsigned)done, (unsigned)asked, step);
    }
}

static void op_step(const fmu_req_t *q, fmu_resp_t *r)
{
    if (control_exec()->mode != EXEC_MODE_OPERATE) {
        halted(r, 0, q->n_steps);
        return;
    }
    const uint32_t before = rotor_sensors()->step;
    bsp_host_timing_t timing;
    bsp_host_run(BSP_HOST_BATCH, q->n_steps, app_poll, &timing);
    const uint32_t done = rotor_sensors()->step - before;
    r->steps_done = done;
    if (done != q->n_steps || control_exec()->mode != EXEC_MODE_OPERATE)
        halted(r, done, q->n_steps);
    else
        say(r, FMU_RC_OK, "%u steps", (unsigned)done);
}

static void serve(int fd)
{
    fmu_req_t q;
    static fmu_resp_t r; /* 1 KB: not on the stack of every pass */
    while (read_full(fd, &q, sizeof q) == 0) {
        memset(&r, 0, sizeof r);
        r.magic = FMU_IPC_MAGIC;
        r.version = FMU_IPC_VERSION;
        r.op = q.op;
        if (q.magic != FMU_IPC_MAGIC || q.version != FMU_IPC_VERSION) {
            say(&r, FMU_RC_BAD, "request of another build (magic %08x, version %u)",
                (unsigned)q.magic, (unsigned)q.version);
        } else if (q.op == FMU_OP_QUIT) {
            return;
        } else if (q.op == FMU_OP_HELLO) {
            r.n_ch = ROTOR_SENSOR_COUNT;
            say(&r, FMU_RC_OK, "rtrotor worker, %u channels", (unsigned)ROTOR_SENSOR_COUNT);
        } else if (q.op == FMU_OP_CHECK) {
            pitch_in_t initial;
            if (check(&q, &r, &initial))
                say(&r, FMU_RC_OK, "accepted");
        } else if (q.op == FMU_OP_INIT) {
            op_init(&q, &r);
        } else if (!g_initialised) {
            say(&r, FMU_RC_BAD, "request %u before the IC", (unsigned)q.op);
        } else if (q.op == FMU_OP_OPERATE) {
            const int rc = control_set_mode(EXEC_MODE_OPERATE);
            if (rc == CONTROL_OK)
                say(&r, FMU_RC_OK, "operating");
            else
                say(&r, FMU_RC_REFUSED, "OPERATE refused: %s", control_error_text(rc));
        } else if (q.op == FMU_OP_SET) {
            op_set(&q, &r);
        } else if (q.op == FMU_OP_STEP) {
            op_step(&q, &r);
        } else {
            say(&r, FMU_RC_BAD, "unknown request %u", (unsigned)q.op);
        }
        fill_state(&q, &r);
        if (write_full(fd, &r, sizeof r) != 0)
            return;
    }
}

int main(void)
{
    struct stat st;
    if (fstat(FMU_WORKER_FD, &st) != 0 || !S_ISSOCK(st.st_mode)) {
        fprintf(stderr,
                "rtrotor_worker: started by the FMU's rtrotor.so (fmi2Instantiate) with "
                "its socket on file descriptor %d, not by hand\n",
                FMU_WORKER_FD);
        return 2;
    }
    bsp_init();
    bsp_host_uart_fds(-1, -1); /* no console: the FMU's requests are the only input */
    serve(FMU_WORKER_FD);
    return 0;
}
