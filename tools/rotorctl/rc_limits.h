/* rc_limits.h - limits rotorctl checks before it sends a request, where the
 * firmware has no header constant or protocol table to read them from.
 * Copies: tests/rotorctl/test_rc_limits.c checks each against the firmware
 * function that enforces it. (The operator-input limits are opcfg's,
 * tools/opcfg/opcfg.h; parameter and decimation ranges come from the
 * firmware's PARAM_INFO at run time.) */
#ifndef RTROTOR_ROTORCTL_LIMITS_H
#define RTROTOR_ROTORCTL_LIMITS_H

/* trim_start()'s request_valid() (firmware/trim/trim.c): target thrust Fz
 * and the propulsive target force X, N. */
#define RC_TRIM_THRUST_MIN 10.0
#define RC_TRIM_THRUST_MAX 12000.0
#define RC_TRIM_FX_MIN (-2000.0)
#define RC_TRIM_FX_MAX 2000.0

#endif
