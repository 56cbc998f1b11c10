/* app.h - the firmware application: the control layer, the stage list, the
 * console, the binary protocol, the sensor stream and the report wired
 * together. Portable: the target's main() and the host shim both call it. */
#ifndef RTROTOR_APP_H
#define RTROTOR_APP_H

/* Initialise: the control layer over the stage list (executive, IC, step
 * timer at the rotor's step rate: steps/rev x rev/s, 1050 Hz for 60
 * steps/rev at 1050 rpm) and, if autostart, OPERATE. Returns 0 or a
 * negative CONTROL_E_ code (control/control.h). */
int app_init(int autostart);

/* One pass of the background loop: UART input to the console or the
 * protocol, what the step published out, the control layer's hooks, the
 * once-per-second report. Never blocks except on UART output space. */
void app_poll(void);

/* The step interrupt's entry point. */
void app_tick(void);

/* The far end of the UART has changed (host_sim --tcp: a client left or a
 * new one connected; a target's UART has no such event). What a client set
 * up on the line is undone, as the protocol's TEXT_MODE does and more: the
 * UART back to the text console, telemetry, snapshot and the lock-step link
 * off, the text stream stopped and its queued records dropped, a partial
 * console line dropped. The model's own state (mode, configuration,
 * operator inputs, trim, report on/off) is kept. Background only. */
void app_uart_reset(void);

#endif
