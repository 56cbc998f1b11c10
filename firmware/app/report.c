/* report.c - statistics, rotor line, once-per-second report (see report.h). */
#include "app/report.h"

#include "app/textio.h"
#include "bsp.h"
#include "control/control.h"
#include "core/fmt.h"
#include "rotor/rotor.h"

static int g_report = 1;
static uint32_t g_trip_seen, g_warn_seen; /* limits_status_t trip_seq, warn_seq reported */
static uint32_t g_warn_mark = UINT32_MAX; /* second mark of the last warning line */
static uint32_t g_marks_reported;
static uint32_t g_stop_at; /* mark count at which to end the run, 0 = never */

void report_set(int on)
{
    g_report = on;
}

void report_stop_after(uint32_t seconds)
{
    exec_stats_t s;
    control_get_stats(&s);
    g_stop_at = s.mark_count + seconds;
}

static void put_span(fmt_t *f, const char *name, const exec_span_t *s, uint64_t n)
{
    fmt_str(f, name);
    fmt_str(f, " min=");
    fmt_u64(f, n ? s->min : 0);
    fmt_str(f, " mean=");
    fmt_u64(f, n ? (s->sum + n / 2) / n : 0);
    fmt_str(f, " max=");
    fmt_u64(f, s->max);
}

/* Percentages in 0.01 %. */
void report_print_stats(int detailed)
{
    control_status_t st;
    control_get_status(&st);
    const exec_stats_t *s = &st.stats;
    const exec_summary_t *sum = &st.summary;

    char buf[256];
    fmt_t f;
    fmt_init(&f, buf, sizeof buf);
    fmt_str(&f, "stats mode=");
    fmt_str(&f, exec_mode_name(st.mode));
    fmt_str(&f, " fault=");
    fmt_i64(&f, st.fault);
    fmt_str(&f, " rate_hz=");
    fmt_u64(&f, st.rate_hz);
    fmt_str(&f, " unit=");
    fmt_str(&f, bsp_timebase_unit());
    fmt_str(&f, " period=");
    fmt_u64(&f, st.period);
    fmt_str(&f, " ticks=");
    fmt_u64(&f, s->ticks);
    fmt_str(&f, " steps=");
    fmt_u64(&f, s->steps);
    fmt_char(&f, ' ');
    put_span(&f, "step", &s->step, s->steps);
    fmt_str(&f, " max_pct=");
    fmt_fixed(&f, sum->step_max_ppm / 100, 2);
    fmt_str(&f, " overruns=");
    fmt_u64(&f, s->overruns);
    fmt_str(&f, " overrun_frac_pct=");
    fmt_fixed(&f, sum->overrun_frac_ppm / 100, 2);
    fmt_str(&f, " overrun_mean_pct=");
    fmt_fixed(&f, sum->overrun_mean_ppm / 100, 2);
    fmt_str(&f, " overrun_max_pct=");
    fmt_fixed(&f, sum->overrun_max_ppm / 100, 2);
    text_line(fmt_cstr(&f));

    if (!detailed)
        return;
    fmt_init(&f, buf, sizeof buf);
    fmt_str(&f, "ticks gap_min=");
    fmt_u64(&f, s->ticks > 1 ? s->tick_gap_min : 0);
    fmt_str(&f, " gap_max=");
    fmt_u64(&f, s->tick_gap_max);
    text_line(fmt_cstr(&f));
    for (unsigned i = 0; i < st.n_stages; i++) {
        fmt_init(&f, buf, sizeof buf);
        fmt_str(&f, "stage ");
        put_span(&f, st.stages[i].name, &s->stage[i], s->steps);
        text_line(fmt_cstr(&f));
    }
}

void report_print_rotor(void)
{
    const rotor_sensors_t *s = rotor_sensors();
    char buf[200];
    fmt_t f;
    fmt_init(&f, buf, sizeof buf);
    fmt_str(&f, "rotor step=");
    fmt_u64(&f, s->step);
    fmt_str(&f, " thrust_N=");
    fmt_real(&f, s->thrust, 1);
    fmt_str(&f, " mx_Nm=");
    fmt_real(&f, s->mx, 1);
    fmt_str(&f, " my_Nm=");
    fmt_real(&f, s->my, 1);
    /* the record's own units, as in its CSV columns (one unit per kind) */
    fmt_str(&f, " power_W=");
    fmt_real(&f, s->power, 0);
    fmt_str(&f, " tip_flap1_m=");
    fmt_real(&f, s->tip_flap[0], 5);
    fmt_str(&f, " tip_lag1_m=");
    fmt_real(&f, s->tip_lag[0], 5);
    fmt_str(&f, " v0_m_s=");
    fmt_real(&f, s->v0, 3);
    fmt_str(&f, " mu=");
    fmt_real(&f, s->mu, 3);
    text_line(fmt_cstr(&f));
}

void report_put_limit(fmt_t *f, const limit_event_t *ev)
{
    if (ev->channel < 0) {
        fmt_str(f, "none");
        return;
    }
    fmt_str(f, rotor_sensor_info[ev->channel].name);
    fmt_char(f, '=');
    fmt_real(f, (real_t)ev->value, 3);
    fmt_str(f, " > ");
    fmt_real(f, (real_t)ev->level, 3);
    fmt_char(f, ' ');
    fmt_str(f, limit_info[ev->id].unit);
    fmt_str(f, " at step ");
    fmt_u64(f, ev->step);
}

/* A new trip at once; new warnings at most once per second of timer time. */
static void report_limits(const exec_stats_t *s, int text)
{
    uint32_t trip_seq, warn_seq;
    limits_get_seq(&trip_seq, &warn_seq);
    if (trip_seq == g_trip_seen && (warn_seq == g_warn_seen || s->mark_count == g_warn_mark))
        return;
    limits_status_t ls;
    limits_get_status(&ls);
    char buf[128];
    fmt_t f;
    if (ls.trip_seq != g_trip_seen) {
        g_trip_seen = ls.trip_seq;
        if (text && ls.tripped) {
            fmt_init(&f, buf, sizeof buf);
            fmt_str(&f, "limit trip: ");
            report_put_limit(&f, &ls.trip);
            fmt_str(&f, ": HOLD (limits reset or ic clears)");
            text_line(fmt_cstr(&f));
        }
    }
    if (ls.warn_seq != g_warn_seen && s->mark_count != g_warn_mark) {
        g_warn_seen = ls.warn_seq;
        g_warn_mark = s->mark_count;
        if (text) {
            fmt_init(&f, buf, sizeof buf);
            fmt_str(&f, "limit warning: ");
            report_put_limit(&f, &ls.warning);
            fmt_str(&f, " (warnings=");
            fmt_u64(&f, ls.warnings);
            fmt_char(&f, ')');
            text_line(fmt_cstr(&f));
        }
    }
}

/* Once per second of timer time (the executive latches the timebase every
 * rate_hz ticks): how long those rate_hz ticks took on the timebase, which
 * must be one second, then the statistics. */
void report_poll(void)
{
    exec_stats_t stats;
    control_get_stats(&stats);
    const exec_stats_t *s = &stats;
    const int text = control_uart_owner() == UART_OWNER_TEXT;
    report_limits(s, text);
    if (g_stop_at != 0 && s->mark_count >= g_stop_at) {
        if (text) {
            report_print_stats(1);
            text_line("stop: run complete");
        }
        bsp_exit(0);
    }
    if (!g_report || !text || s->mark_count == g_marks_reported) {
        g_marks_reported = s->mark_count;
        return;
    }
    const int missed = s->mark_count - g_marks_reported > 1;
    g_marks_reported = s->mark_count;

    char buf[128];
    fmt_t f;
    fmt_init(&f, buf, sizeof buf);
    fmt_str(&f, "second n=");
    fmt_u64(&f, s->mark_count);
    control_status_t st;
    control_get_status(&st);
    fmt_str(&f, " ticks=");
    fmt_u64(&f, st.rate_hz);
    fmt_str(&f, " elapsed=");
    /* the first mark has no predecessor inside this configuration */
    if (s->mark_count > 1 && !missed)
        fmt_u64(&f, s->mark_stamp - s->mark_prev);
    else
        fmt_str(&f, "-");
    fmt_str(&f, " hz=");
    fmt_u64(&f, bsp_timebase_hz());
    text_line(fmt_cstr(&f));
    report_print_rotor();
    report_print_stats(0);
}
