/* rc_params.c - `param NAME [VALUE]`: the firmware's parameter table by
 * name, values checked against its own ranges (PARAM_INFO) before
 * anything is sent (see rc.h). */
#include <stdio.h>
#include <string.h>

#include "proto/proto_codec.h"
#include "rc.h"

int rc_cmd_param(int argc, char **argv)
{
    opcfg_table_t t;
    unsigned id[OPCFG_MAX_PARAMS];
    rc_params_table(&t, id, 0);
    const int i = opcfg_table_find(&t, argv[1]);
    if (i < 0) {
        printf("param: no parameter %s; the firmware's:", argv[1]);
        for (unsigned k = 0; k < t.n; k++)
            printf(" %s", t.p[k].name);
        printf(" (nothing sent)\n");
        return -1;
    }
    const rc_param_t *p = &rc_par[id[i]];
    if (argc == 2) {
        const uint8_t q = (uint8_t)id[i];
        const link_frame_t *f = link_request(PROTO_T_PARAM_GET, &q, 1);
        if (f->type != PROTO_T_PARAM_VALUE_R)
            return rc_reply("param", f);
        char v[32], lo[32], hi[32];
        opcfg_format_number(v, sizeof v, (double)proto_get_f32(&f->p[PW_PARAM_VALUE_F32]), 1.0);
        opcfg_format_number(lo, sizeof lo, (double)p->min, 1.0);
        opcfg_format_number(hi, sizeof hi, (double)p->max, 1.0);
        const char *u = strcmp(p->unit, "1") ? p->unit : "";
        printf("param: %s = %s%s%s (%s..%s%s%s%s)\n", p->name, v, u[0] ? " " : "", u, lo, hi,
               u[0] ? " " : "", u, p->flags & RC_PARAM_IC ? ", set in IC mode only" : "");
        return 0;
    }
    double v;
    char why[OPCFG_ERR_LEN];
    if (opcfg_param_value(&t, (unsigned)i, argv[2], &v, why, sizeof why) != 0)
        return rc_refuse_why(why);
    if ((p->flags & RC_PARAM_IC) && rc_mode() != 0)
        return rc_refuse("param", "%s is set in IC mode only: `mode ic` first", p->name);
    uint8_t q[PW_PARAM_SET_LEN] = { (uint8_t)id[i] };
    proto_put_f32(&q[PW_PARAM_SET_VALUE], (float)v);
    const int rc = rc_reply("param", link_request(PROTO_T_PARAM_SET, q, sizeof q));
    if (rc == 0 && !strcmp(p->name, "telem_decimation"))
        rc_telem_set_decimation((unsigned)v);
    rc_params_read(); /* an IC may have changed more than this one */
    return rc;
}
