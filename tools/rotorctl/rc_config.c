/* rc_config.c - `save FILE` and `load FILE`: configurations in the format
 * of docs/CONFIG.md (tools/opcfg) read from and applied to the firmware
 * (see rc.h).
 *
 * A configuration holds the firmware's IC-time parameters (PARAM_INFO flag
 * IC: the model's configuration; the protocol's own settings are not part
 * of it) and the operator inputs. `load` checks the whole file first
 * (opcfg: syntax, names, ranges) and that every IC-time parameter that
 * differs from the firmware's value can be set now (IC mode); only then
 * does it send anything: the changed parameters in table order (each one
 * re-runs the IC from the scenario's initial inputs), then the inputs. If
 * the firmware refuses one, what was sent is put back. */
#include <stdio.h>
#include <string.h>

#include "proto/proto_codec.h"
#include "rc.h"

typedef struct {
    float op[PW_OP_COUNT];
    uint8_t order[OPCFG_N_HARMONICS];
    float amp[OPCFG_N_HARMONICS], phase[OPCFG_N_HARMONICS];
} inputs_t;

static int get_inputs(inputs_t *in)
{
    const link_frame_t *f = link_request(PROTO_T_GET_INPUTS, NULL, 0);
    if (f->type != PROTO_T_INPUTS_R ||
        f->len < PW_INPUTS_HARMONICS + OPCFG_N_HARMONICS * PW_INPUTS_HARMONIC_SIZE) {
        (void)rc_reply("inputs", f);
        return -1;
    }
    for (unsigned k = 0; k < PW_OP_COUNT; k++)
        in->op[k] = proto_get_f32(&f->p[PW_INPUTS_OPERATOR + 4 * k]);
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++) {
        const uint8_t *h = &f->p[PW_INPUTS_HARMONICS + s * PW_INPUTS_HARMONIC_SIZE];
        in->order[s] = h[0];
        in->amp[s] = proto_get_f32(&h[1]);
        in->phase[s] = proto_get_f32(&h[5]);
    }
    return 0;
}

static const link_frame_t *set_operator(unsigned k, float v)
{
    uint8_t p[PW_SET_OPERATOR_LEN] = { (uint8_t)k };
    proto_put_f32(&p[PW_PARAM_SET_VALUE], v);
    return link_request(PROTO_T_SET_OPERATOR, p, sizeof p);
}

static const link_frame_t *set_harmonic(unsigned s, unsigned order, float amp, float phase)
{
    uint8_t p[PW_SET_HARMONIC_LEN] = { (uint8_t)s, (uint8_t)order };
    proto_put_f32(&p[PW_HARM_AMPLITUDE], amp);
    proto_put_f32(&p[PW_HARM_PHASE], phase);
    return link_request(PROTO_T_SET_HARMONIC, p, sizeof p);
}

static const link_frame_t *set_param(unsigned id, float v)
{
    uint8_t q[PW_PARAM_SET_LEN] = { (uint8_t)id };
    proto_put_f32(&q[PW_PARAM_SET_VALUE], v);
    return link_request(PROTO_T_PARAM_SET, q, sizeof q);
}

int rc_cmd_save(int argc, char **argv)
{
    (void)argc;
    rc_params_read();
    opcfg_table_t t;
    unsigned id[OPCFG_MAX_PARAMS];
    rc_params_table(&t, id, 1);
    inputs_t in;
    if (get_inputs(&in) != 0)
        return -1;
    opcfg_t cfg;
    opcfg_init(&cfg);
    for (unsigned i = 0; i < t.n; i++) {
        cfg.param[i].set = 1;
        cfg.param[i].v = (double)rc_par[id[i]].value;
    }
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++) {
        cfg.input[k].set = 1;
        cfg.input[k].v = (double)in.op[k] / opcfg_inputs[k].to_si;
    }
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++) {
        opcfg_harmonic_t *h = &cfg.harmonic[s];
        h->set = 1;
        h->order = in.order[s];
        h->amp = (double)in.amp[s]; /* deg, in the file as on the wire */
        h->phase = (double)in.phase[s];
    }
    char comment[160], err[OPCFG_ERR_LEN];
    snprintf(comment, sizeof comment,
             "saved by rotorctl from board %s: the IC-time parameters and the operator inputs",
             rc_board);
    if (opcfg_write_file(argv[1], &t, &cfg, comment, err, sizeof err) != 0) {
        printf("save: %s (nothing written)\n", err);
        return -1;
    }
    printf("save %s: ok, %u parameters, %d inputs, %d harmonic slots\n", argv[1], t.n,
           OPCFG_IN_COUNT, OPCFG_N_HARMONICS);
    return 0;
}

/* The first refusal while load applies (a reply is overwritten by the next
 * request's, so the NAK is copied). */
typedef struct {
    int refused;
    link_frame_t nak;
    const char *key;
    unsigned line;
} outcome_t;

static void sent(outcome_t *o, const link_frame_t *f, const char *key, unsigned line)
{
    if (f->type != PROTO_T_NAK)
        return;
    o->refused = 1;
    o->nak = *f;
    o->key = key;
    o->line = line;
}

/* Put back what load sent before the firmware refused something. */
static void roll_back(const unsigned *ids, const float *old, unsigned n, const inputs_t *in)
{
    int bad = 0;
    for (unsigned j = n; j-- > 0;)
        bad |= set_param(ids[j], old[j])->type == PROTO_T_NAK;
    for (unsigned k = 0; k < PW_OP_COUNT; k++)
        bad |= set_operator(k, in->op[k])->type == PROTO_T_NAK;
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++)
        bad |= set_harmonic(s, in->order[s], in->amp[s], in->phase[s])->type == PROTO_T_NAK;
    printf("load: %s\n", bad ? "roll-back incomplete: check `save` against the file"
                             : "rolled back: parameters and inputs as before the load");
}

int rc_cmd_load(int argc, char **argv)
{
    (void)argc;
    const char *file = argv[1];
    rc_params_read();
    opcfg_table_t t;
    unsigned id[OPCFG_MAX_PARAMS];
    rc_params_table(&t, id, 1);
    opcfg_t cfg;
    char err[OPCFG_ERR_LEN];
    if (opcfg_parse_file(file, &t, &cfg, err, sizeof err) != 0) {
        printf("load: %s (nothing applied)\n", err);
        return -1;
    }
    /* IC-time parameters that would change need IC mode */
    const unsigned mode = rc_mode();
    unsigned n_change = 0;
    for (unsigned i = 0; i < t.n; i++) {
        if (!cfg.param[i].set || (float)cfg.param[i].v == rc_par[id[i]].value)
            continue;
        if (mode != 0) {
            char want[32], have[32];
            opcfg_format_number(want, sizeof want, cfg.param[i].v, 1.0);
            opcfg_format_number(have, sizeof have, (double)rc_par[id[i]].value, 1.0);
            printf("load: %s:%u: %s %s differs from the firmware's %s and is set in IC mode "
                   "only: `mode ic` first (nothing applied)\n",
                   file, cfg.param[i].line, t.p[i].name, want, have);
            return -1;
        }
        n_change++;
    }
    inputs_t before;
    if (get_inputs(&before) != 0)
        return -1;
    unsigned done_id[OPCFG_MAX_PARAMS], n_done = 0;
    float done_old[OPCFG_MAX_PARAMS];
    static outcome_t o; /* static: a frame is large */
    memset(&o, 0, sizeof o);
    for (unsigned i = 0; i < t.n && !o.refused; i++) {
        if (!cfg.param[i].set || (float)cfg.param[i].v == rc_par[id[i]].value)
            continue;
        sent(&o, set_param(id[i], (float)cfg.param[i].v), t.p[i].name, cfg.param[i].line);
        if (!o.refused) {
            done_id[n_done] = id[i];
            done_old[n_done++] = rc_par[id[i]].value;
        }
    }
    unsigned n_inputs = 0, n_harm = 0;
    for (unsigned k = 0; k < OPCFG_IN_COUNT && !o.refused; k++) {
        if (!cfg.input[k].set)
            continue;
        sent(&o, set_operator(k, (float)(cfg.input[k].v * opcfg_inputs[k].to_si)),
             opcfg_inputs[k].key, cfg.input[k].line);
        n_inputs++;
    }
    for (unsigned s = 0; s < OPCFG_N_HARMONICS && !o.refused; s++) {
        const opcfg_harmonic_t *h = &cfg.harmonic[s];
        if (!h->set)
            continue;
        sent(&o, set_harmonic(s, h->order, (float)h->amp, (float)h->phase), "harmonic", h->line);
        n_harm++;
    }
    if (o.refused) {
        printf("load: %s:%u: %s refused by the firmware: NAK %u %.*s\n", file, o.line, o.key,
               o.nak.p[PW_NAK_CODE], (int)(o.nak.len > PW_NAK_TEXT ? o.nak.len - PW_NAK_TEXT : 0),
               (const char *)&o.nak.p[PW_NAK_TEXT]);
        roll_back(done_id, done_old, n_done, &before);
        rc_params_read();
        return -1;
    }
    rc_params_read();
    printf("load %s: ok, %u parameters changed%s, %u inputs and %u harmonic slots set\n", file,
           n_change, n_change ? " (IC re-run)" : "", n_inputs, n_harm);
    return 0;
}
