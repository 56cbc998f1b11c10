/* exec.c - operating modes and the step scheduler (see exec.h). */
#include "exec/exec.h"

#include <string.h>

#include "bsp.h"
#include "core/barrier.h"

static void span_reset(exec_span_t *s)
{
    s->min = UINT32_MAX;
    s->max = 0;
    s->sum = 0;
}

static void span_add(exec_span_t *s, uint32_t d)
{
    if (d < s->min)
        s->min = d;
    if (d > s->max)
        s->max = d;
    s->sum += d;
}

static void stats_reset(exec_t *ex)
{
    exec_stats_t *s = &ex->stats;
    memset(s, 0, sizeof *s);
    span_reset(&s->step);
    for (unsigned i = 0; i < EXEC_MAX_STAGES; i++)
        span_reset(&s->stage[i]);
    s->tick_gap_min = UINT32_MAX;
    ex->mark_countdown = ex->cfg.rate_hz;
}

exec_status_t exec_init(exec_t *ex, const exec_config_t *cfg)
{
    if (cfg == NULL || cfg->clock == NULL || cfg->clock_hz == 0 || cfg->rate_hz == 0 ||
        cfg->rate_hz > cfg->clock_hz || cfg->n_stages > EXEC_MAX_STAGES ||
        (cfg->n_stages > 0 && cfg->stages == NULL))
        return EXEC_E_CONFIG;
    for (unsigned i = 0; i < cfg->n_stages; i++)
        if (cfg->stages[i].run == NULL)
            return EXEC_E_CONFIG;
    memset(ex, 0, sizeof *ex);
    ex->cfg = *cfg;
    ex->period = cfg->clock_hz / cfg->rate_hz;
    ex->mode = EXEC_MODE_IC;
    ex->fault_stage = -1;
    ex->last_tick = cfg->clock();
    stats_reset(ex);
    return EXEC_OK;
}

exec_status_t exec_run_ic(exec_t *ex)
{
    /* Leave OPERATE first: from here on ticks only count. */
    ex->mode = EXEC_MODE_IC;
    ex->ic_done = 0;
    int rc = ex->cfg.ic ? ex->cfg.ic() : 0;
    if (rc != 0)
        return EXEC_E_IC_FAILED;
    ex->fault = 0;
    ex->fault_stage = -1;
    ex->ic_done = 1;
    return EXEC_OK;
}

exec_status_t exec_set_mode(exec_t *ex, exec_mode_t mode)
{
    exec_mode_t cur = ex->mode;
    switch (mode) {
    case EXEC_MODE_IC: return exec_run_ic(ex);
    case EXEC_MODE_OPERATE:
        if (ex->fault != 0)
            return EXEC_E_FAULTED;
        if (cur == EXEC_MODE_OPERATE)
            return EXEC_OK;
        if ((cur == EXEC_MODE_IC && ex->ic_done) || cur == EXEC_MODE_HOLD) {
            ex->mode = EXEC_MODE_OPERATE;
            return EXEC_OK;
        }
        return EXEC_E_TRANSITION;
    case EXEC_MODE_HOLD:
        if (cur == EXEC_MODE_HOLD)
            return EXEC_OK;
        if (cur == EXEC_MODE_OPERATE) {
            ex->mode = EXEC_MODE_HOLD;
            return EXEC_OK;
        }
        return EXEC_E_TRANSITION;
    }
    return EXEC_E_TRANSITION;
}

void exec_tick(exec_t *ex)
{
    exec_stats_t *s = &ex->stats;
    const uint32_t t0 = ex->cfg.clock();
    ex->seq++;
    compiler_barrier();

    const uint32_t gap = t0 - ex->last_tick;
    ex->last_tick = t0;
    if (s->ticks > 0) {
        if (gap < s->tick_gap_min)
            s->tick_gap_min = gap;
        if (gap > s->tick_gap_max)
            s->tick_gap_max = gap;
    }
    s->ticks++;
    if (--ex->mark_countdown == 0) {
        ex->mark_countdown = ex->cfg.rate_hz;
        s->mark_prev = s->mark_stamp;
        s->mark_stamp = t0;
        s->mark_count++;
    }

    if (ex->mode != EXEC_MODE_OPERATE) {
        compiler_barrier();
        ex->seq++;
        return;
    }

    uint32_t t = t0;
    int hold = 0;
    for (unsigned i = 0; i < ex->cfg.n_stages; i++) {
        const int rc = ex->cfg.stages[i].run();
        const uint32_t t1 = ex->cfg.clock();
        span_add(&s->stage[i], t1 - t);
        t = t1;
        if (rc == EXEC_STAGE_HOLD) {
            hold = 1; /* the step's outputs are good: publish them, then hold */
        } else if (rc != 0) {
            /* Freeze: later stages would work on a state that is no longer
             * trusted. The step still counts so its time is accounted. */
            ex->fault = rc;
            ex->fault_stage = (int)i;
            ex->mode = EXEC_MODE_HOLD;
            break;
        }
    }
    if (hold && ex->mode == EXEC_MODE_OPERATE)
        ex->mode = EXEC_MODE_HOLD;
    if (ex->cfg.n_stages == 0)
        t = ex->cfg.clock(); /* an empty step still has a measured end */
    const uint32_t d = t - t0;
    span_add(&s->step, d);
    s->steps++;
    if (d > ex->period) {
        const uint32_t over = d - ex->period;
        s->overruns++;
        s->overrun_sum += over;
        if (over > s->overrun_max)
            s->overrun_max = over;
    }
    compiler_barrier();
    ex->seq++;
}

void exec_get_stats(const exec_t *ex, exec_stats_t *out)
{
    /* The interrupt preempts this loop, never the reverse, so a copy that
     * starts and ends on the same even sequence number is consistent. A
     * retry happens at most once per tick and the copy is far shorter than
     * a step period. */
    uint32_t before, after;
    do {
        before = ex->seq;
        compiler_barrier();
        *out = ex->stats;
        compiler_barrier();
        after = ex->seq;
    } while (before != after || (before & 1u));
}

void exec_reset_stats(exec_t *ex)
{
    const uint32_t irq = bsp_irq_save();
    stats_reset(ex);
    bsp_irq_restore(irq);
}

/* a / b in parts per million, saturating; b == 0 gives 0. */
static uint32_t ppm(uint64_t a, uint64_t b)
{
    if (b == 0)
        return 0;
    const uint64_t r = (a * 1000000u + b / 2) / b;
    return r > UINT32_MAX ? UINT32_MAX : (uint32_t)r;
}

void exec_summarise(const exec_stats_t *s, uint32_t period, exec_summary_t *out)
{
    out->step_mean = s->steps ? (uint32_t)((s->step.sum + s->steps / 2) / s->steps) : 0;
    out->step_max_ppm = ppm(s->step.max, period);
    out->overrun_frac_ppm = ppm(s->overruns, s->steps);
    out->overrun_mean_ppm = s->overruns ? ppm(s->overrun_sum, s->overruns * (uint64_t)period) : 0;
    out->overrun_max_ppm = ppm(s->overrun_max, period);
}

const char *exec_mode_name(exec_mode_t mode)
{
    switch (mode) {
    case EXEC_MODE_IC: return "IC";
    case EXEC_MODE_OPERATE: return "OPERATE";
    case EXEC_MODE_HOLD: return "HOLD";
    }
    return "?";
}

const char *exec_status_text(exec_status_t st)
{
    switch (st) {
    case EXEC_OK: return "ok";
    case EXEC_E_CONFIG: return "invalid executive configuration";
    case EXEC_E_TRANSITION: return "mode change not allowed from the current mode";
    case EXEC_E_FAULTED: return "a fault is latched: enter IC first";
    case EXEC_E_IC_FAILED: return "initial-condition computation failed";
    }
    return "?";
}
