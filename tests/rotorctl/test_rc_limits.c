/* test_rc_limits.c - rotorctl's copies of firmware limits that have no
 * header constant (tools/rotorctl/rc_limits.h) against the firmware code
 * that enforces them: trim_start() (firmware/trim/trim.c). With the
 * executive in IC a request that passes the trim's range check is refused
 * for the mode (TRIM_E_MODE), one that fails it with TRIM_E_REQUEST, so the
 * range check is observed on its own. Each limit must pass and the next
 * f32 beyond it fail: exact agreement, no tolerance. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "rotorctl/rc_limits.h"
#include "trim/trim.h"

static exec_t g_ex;

static int start_with(trim_mode_t mode, float thrust, float fx)
{
    trim_request_t r;
    trim_request_default(&r, mode);
    r.thrust = (real_t)thrust;
    r.fx = (real_t)fx;
    return trim_start(&r);
}

static void check(double limit, float outwards, int is_fx)
{
    const float x = (float)limit, beyond = nextafterf(x, outwards);
    const trim_mode_t m = is_fx ? TRIM_MODE_PROPULSIVE : TRIM_MODE_MOMENT;
    const float ok_thrust = 3652.0f;
    if (start_with(m, is_fx ? ok_thrust : x, is_fx ? x : 0.0f) != TRIM_E_MODE)
        fail_msg("%s limit %g refused by trim_start", is_fx ? "fx" : "thrust", limit);
    if (start_with(m, is_fx ? ok_thrust : beyond, is_fx ? beyond : 0.0f) != TRIM_E_REQUEST)
        fail_msg("%s: %.9g beyond the limit %g accepted by trim_start", is_fx ? "fx" : "thrust",
                 (double)beyond, limit);
}

static void test_trim_limits(void **state)
{
    (void)state;
    memset(&g_ex, 0, sizeof g_ex);
    g_ex.mode = EXEC_MODE_IC;
    trim_attach(&g_ex);
    check(RC_TRIM_THRUST_MIN, -INFINITY, 0);
    check(RC_TRIM_THRUST_MAX, INFINITY, 0);
    check(RC_TRIM_FX_MIN, -INFINITY, 1);
    check(RC_TRIM_FX_MAX, INFINITY, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = { cmocka_unit_test(test_trim_limits) };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
