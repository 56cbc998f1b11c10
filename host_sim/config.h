/* config.h - host_sim --config FILE (docs/CONFIG.md): read the whole file
 * first (any error: its line and reason, nothing applied), hand host_sim
 * what the IC is built from, then set the other parameters once the
 * executive is up. Options given on the command line win over the file. */
#ifndef HOST_SIM_CONFIG_H
#define HOST_SIM_CONFIG_H

#include "opcfg/opcfg.h"
#include "pitch/pitch.h"

typedef struct {
    char scenario[2];             /* "" if the file has none */
    double rpm;                   /* 0 if none */
    unsigned long steps_per_rev;  /* 0 if none */
    double input[OPCFG_IN_COUNT]; /* m/s, deg as the file's keys; NAN if none */
    int harmonic_set[OPCFG_N_HARMONICS];
} host_config_t;

/* 0, or -1 with the message printed. */
int host_config_read(const char *path, host_config_t *out);
/* The file's harmonic slots into the scenario's initial inputs. */
void host_config_harmonics(pitch_in_t *in);
/* In IC mode: the file's other parameters. 0, or -1 with the message. */
int host_config_apply_params(void);

#endif
