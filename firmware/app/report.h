/* report.h - what the simulator prints on its own (background): the
 * statistics, the rotor's headline sensors, and the once-per-second lines;
 * the end of a scripted run (stop-after). Text console only: nothing is
 * printed while the UART carries the binary protocol. */
#ifndef RTROTOR_REPORT_H
#define RTROTOR_REPORT_H

#include <stdint.h>

#include "control/limits.h"
#include "core/fmt.h"

/* The statistics: one line of key=value pairs (durations in the timebase
 * unit named in the line), with detailed: tick gaps and every stage. */
void report_print_stats(int detailed);
/* The rotor in one line (SI units, mm for tip deflections). */
void report_print_rotor(void);

/* A safety-limit crossing: `m_flap3=412.345 > 400.000 N m at step 1234`. */
void report_put_limit(fmt_t *f, const limit_event_t *ev);

/* The once-per-second lines on or off. A limit trip is reported as it
 * happens, at the next background pass (`limit trip: ...: HOLD`), and new
 * warnings at most once per second (`limit warning: ...`), either way:
 * they are safety notices, not the periodic report. */
void report_set(int on);
/* End the run (exit status 0) after `seconds` more seconds of timer time,
 * printing the detailed statistics first. */
void report_stop_after(uint32_t seconds);

/* Background pass. */
void report_poll(void);

#endif
