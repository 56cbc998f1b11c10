/* stream.h - the sensor stream: every Nth step's sensor record, sent over
 * the UART by the background loop.
 *
 * The step interrupt only copies the record into a ring of slots (the
 * PUBLISH stage, constant work); the background formats and sends. A record
 * that finds the ring full is dropped and counted, never blocks the step.
 * Line format (text, one record per line, every value exact):
 *   H <name> <name> ...          once, when streaming starts: the catalog
 *   S <hex> <hex> ...            a record: IEEE-754 bit patterns of real_t
 *                                (8 hex digits for float, 16 for double)
 *                                in catalog order (struct/sensors.h)
 *   E records=<n> dropped=<n>    when a bounded stream is complete
 * Bandwidth: 45 values x 9 characters = about 410 bytes per record, i.e.
 * 430 kB/s at 1050 Hz: fine under QEMU (its UART has no baud-rate limit),
 * but a real 115200-baud UART carries about 28 records per second, so on a
 * board use a decimation of 40 or more (the binary telemetry protocol is
 * the issue after this one).
 */
#ifndef RTROTOR_STREAM_H
#define RTROTOR_STREAM_H

#include <stdint.h>

/* Background: stream every `decimation`-th step (1..10000), `count`
 * records then stop (0: until stream_stop()). */
void stream_start(uint32_t decimation, uint32_t count);
void stream_stop(void);
/* Stop and forget: records not yet sent are dropped, no end line (a new
 * peer on the line: app_uart_reset). */
void stream_reset(void);
/* Records dropped because the ring was full. */
uint32_t stream_dropped(void);

/* The PUBLISH stage (step interrupt). */
int stream_stage(void);

/* Background: send what the step published. */
void stream_poll(void);

#endif
