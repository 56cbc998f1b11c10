/* console.h - the operator's text console on the UART (background only): a
 * thin parser over the control layer (control/control.h).
 *
 * Line-oriented: a command per line, words separated by spaces; every
 * command gets exactly one reply line starting with "ok" or "error:" (plus,
 * for queries, the lines it prints before that). A line longer than the
 * buffer is discarded whole and answered with an error, never executed
 * truncated. Output waits for UART ring space: only the background loop
 * ever waits, never the step interrupt.
 */
#ifndef RTROTOR_CONSOLE_H
#define RTROTOR_CONSOLE_H

#include <stddef.h>

#define CONSOLE_LINE_MAX 80

/* Feed received bytes; complete lines are executed. Returns how many were
 * consumed: fewer than n if a line (`binary`) gave the UART to the binary
 * protocol, which then owns the rest. */
size_t console_feed(const char *bytes, size_t n);

/* Forget a partial line (a new peer on the line: app_uart_reset). */
void console_reset(void);

/* Execute one command line (NUL-terminated, no line ending). */
void console_execute(char *line);

#endif
