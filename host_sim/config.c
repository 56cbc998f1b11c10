/* config.c - host_sim --config FILE: an operating point in the
 * rtrotor-config 1 format (docs/CONFIG.md, tools/opcfg), read and checked
 * whole before anything runs. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "control/control.h"
#include "control/params.h"
#include "opcfg/opcfg.h"

static opcfg_table_t g_table;
static opcfg_t g_cfg;
static const char *g_path;

int host_config_read(const char *path, host_config_t *out)
{
    memset(&g_table, 0, sizeof g_table);
    for (unsigned i = 0; i < control_n_params; i++)
        if (opcfg_table_add(&g_table, control_params[i].name, control_params[i].unit,
                            (double)control_params[i].min, (double)control_params[i].max,
                            (control_params[i].flags & PARAM_INT) ? OPCFG_P_INT : 0u) != 0) {
            fprintf(stderr, "host_sim: --config: parameter table does not fit opcfg\n");
            return -1;
        }
    char err[OPCFG_ERR_LEN];
    opcfg_init(&g_cfg);
    if (opcfg_parse_file(path, &g_table, &g_cfg, err, sizeof err) != 0) {
        fprintf(stderr, "host_sim: --config %s\n", err);
        return -1;
    }
    g_path = path;
    memset(out, 0, sizeof *out);
    for (unsigned i = 0; i < g_table.n; i++) {
        if (!g_cfg.param[i].set)
            continue;
        const char *name = g_table.p[i].name;
        const double v = g_cfg.param[i].v;
        if (strcmp(name, "scenario") == 0) {
            out->scenario[0] = (char)('a' + (int)(v - g_table.p[i].min));
            out->scenario[1] = '\0';
        } else if (strcmp(name, "rpm") == 0) {
            out->rpm = v;
        } else if (strcmp(name, "steps_per_rev") == 0) {
            out->steps_per_rev = (unsigned long)v;
        }
    }
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++)
        out->input[k] = g_cfg.input[k].set ? g_cfg.input[k].v : (double)NAN;
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++)
        out->harmonic_set[s] = g_cfg.harmonic[s].set;
    return 0;
}

void host_config_harmonics(pitch_in_t *in)
{
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++) {
        const opcfg_harmonic_t *h = &g_cfg.harmonic[s];
        if (!h->set)
            continue;
        in->harmonic[s].order = h->order;
        in->harmonic[s].amplitude = (real_t)(h->amp * OPCFG_DEG);
        in->harmonic[s].phase = (real_t)(h->phase * OPCFG_DEG);
    }
}

int host_config_apply_params(void)
{
    /* the parameters other than the three the IC was built from, in table
     * order (each IC-time one re-runs the IC; the control layer checks the
     * range again and rolls back a failed IC) */
    for (unsigned i = 0; i < g_table.n; i++) {
        const char *name = g_table.p[i].name;
        if (!g_cfg.param[i].set || strcmp(name, "scenario") == 0 || strcmp(name, "rpm") == 0 ||
            strcmp(name, "steps_per_rev") == 0)
            continue;
        const int id = param_find(control_params, control_n_params, name);
        const int rc = id < 0 ? CONTROL_E_UNKNOWN
                              : control_param_set((unsigned)id, (float)g_cfg.param[i].v);
        if (rc != CONTROL_OK) {
            fprintf(stderr, "host_sim: --config %s:%u: %s: %s\n", g_path, g_cfg.param[i].line, name,
                    control_error_text(rc));
            return -1;
        }
    }
    return 0;
}
