/* app.c - the application wired together (see app.h). Nothing here decides
 * anything: the control layer changes the model, the trim drives its
 * inputs, the console and the protocol parse, the stream and the report
 * print. */
#include "app/app.h"

#include <stdint.h>

#include "app/console.h"
#include "app/report.h"
#include "app/stages.h"
#include "app/stream.h"
#include "bsp.h"
#include "control/control.h"
#include "proto/proto.h"
#include "trim/trim.h"

static uart_owner_t g_owner_seen = UART_OWNER_TEXT;

int app_init(int autostart)
{
    static int hooked;
    if (!hooked) {
        /* the lock-step link counts steps since the IC */
        (void)control_on_reconfigure(proto_link_stop);
        hooked = 1;
    }
    const int rc = control_init(app_stages, app_n_stages, autostart);
    trim_attach(control_exec()); /* the trim follows the mode and a latched fault */
    return rc;
}

void app_tick(void)
{
    control_tick();
}

/* The owner changed (console `binary`, protocol TEXT_MODE): the protocol
 * starts from a clean decoder, the text stream stops. */
static void owner_changed(void)
{
    const uart_owner_t now = control_uart_owner();
    if (now == g_owner_seen)
        return;
    g_owner_seen = now;
    if (now == UART_OWNER_BINARY)
        proto_enter();
}

void app_uart_reset(void)
{
    proto_telem_reset();
    control_set_uart_owner(UART_OWNER_TEXT);
    owner_changed();
    stream_reset();
    console_reset();
}

/* The UART's bytes go to the text console or to the binary protocol;
 * either may hand the rest of a read over to the other when it switches. */
void app_poll(void)
{
    char in[64];
    size_t n;
    while ((n = bsp_uart_read(in, sizeof in)) > 0) {
        size_t done = 0;
        while (done < n) {
            owner_changed();
            if (control_uart_owner() == UART_OWNER_BINARY)
                done += proto_feed((const uint8_t *)in + done, n - done);
            else
                done += console_feed(in + done, n - done);
        }
    }
    owner_changed();
    if (control_uart_owner() == UART_OWNER_BINARY)
        proto_poll();
    else
        stream_poll();
    control_poll();
    trim_poll();
    report_poll();
}
