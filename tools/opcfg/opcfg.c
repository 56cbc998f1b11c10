/* opcfg.c - operating-point configurations (see opcfg.h, docs/CONFIG.md). */
#include "opcfg/opcfg.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "struct/rotor_config.h"

/* pitch_validate()'s bounds (firmware/pitch/pitch.c), in the file's units;
 * checked against it by tests/opcfg/test_opcfg_limits.c. */
const opcfg_input_info_t opcfg_inputs[OPCFG_IN_COUNT] = {
    [OPCFG_IN_TUNNEL] = { "tunnel", "m/s", 0.0, 100.0, 1.0 },
    [OPCFG_IN_SHAFT] = { "shaft", "deg", -30.0, 30.0, 1.0 },
    [OPCFG_IN_COLLECTIVE] = { "collective", "deg", -10.0, 20.0, 1.0 },
    [OPCFG_IN_CYCLIC_C] = { "cyclic_c", "deg", -15.0, 15.0, 1.0 },
    [OPCFG_IN_CYCLIC_S] = { "cyclic_s", "deg", -15.0, 15.0, 1.0 },
};
const double opcfg_harm_amp_max_deg = 5.0, opcfg_harm_phase_max_deg = 360.0;

#define HARMONIC_KEY "harmonic"
#define MAX_TOKENS 8

static void say(char *err, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say(char *err, size_t n, const char *fmt, ...)
{
    if (err == NULL || n == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

/* --- numbers ------------------------------------------------------------ */

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

int opcfg_number(const char *tok, double *v)
{
    const char *s = tok;
    if (*s == '+' || *s == '-')
        s++;
    int digits = 0;
    for (; is_digit(*s); s++)
        digits++;
    if (*s == '.')
        for (s++; is_digit(*s); s++)
            digits++;
    if (digits == 0)
        return -1;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!is_digit(*s))
            return -1;
        while (is_digit(*s))
            s++;
    }
    if (*s != '\0')
        return -1;
    /* the grammar is checked; strtod gives the correctly rounded value (the
     * program never calls setlocale, so the point is '.') */
    errno = 0;
    char *end;
    const double x = strtod(tok, &end);
    if (*end != '\0' || !isfinite(x))
        return -1;
    *v = x;
    return 0;
}

int opcfg_integer(const char *tok, long *v)
{
    const char *s = tok;
    if (*s == '+' || *s == '-')
        s++;
    if (!is_digit(*s))
        return -1;
    while (is_digit(*s))
        s++;
    if (*s != '\0')
        return -1;
    errno = 0;
    char *end;
    const long x = strtol(tok, &end, 10);
    if (errno == ERANGE || *end != '\0')
        return -1;
    *v = x;
    return 0;
}

/* --- the parameter table ------------------------------------------------ */

static int input_key(const char *key)
{
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++)
        if (strcmp(opcfg_inputs[k].key, key) == 0)
            return (int)k;
    return -1;
}

int opcfg_table_add(opcfg_table_t *t, const char *name, const char *unit, double min, double max,
                    unsigned flags)
{
    if (t->n >= OPCFG_MAX_PARAMS || name[0] == '\0' || strlen(name) >= OPCFG_NAME_LEN ||
        strlen(unit) >= OPCFG_UNIT_LEN || !(min <= max) || input_key(name) >= 0 ||
        strcmp(name, HARMONIC_KEY) == 0 || opcfg_table_find(t, name) >= 0)
        return -1;
    opcfg_param_t *p = &t->p[t->n++];
    snprintf(p->name, sizeof p->name, "%s", name);
    snprintf(p->unit, sizeof p->unit, "%s", unit);
    p->min = min;
    p->max = max;
    p->flags = flags;
    return 0;
}

int opcfg_table_find(const opcfg_table_t *t, const char *name)
{
    for (unsigned i = 0; i < t->n; i++)
        if (strcmp(t->p[i].name, name) == 0)
            return (int)i;
    return -1;
}

static int is_scenario(const opcfg_param_t *p)
{
    return strcmp(p->name, "scenario") == 0;
}

static int is_steps(const opcfg_param_t *p)
{
    return strcmp(p->name, "steps_per_rev") == 0;
}

/* The values of min..max that rotor_steps_per_rev_valid() allows, "60, 120, 240". */
static void allowed_steps(const opcfg_param_t *p, char *buf, size_t n)
{
    size_t at = 0;
    buf[0] = '\0';
    for (long s = (long)p->min; s <= (long)p->max && at < n; s++)
        if (s >= 0 && rotor_steps_per_rev_valid((unsigned)s)) {
            const int w = snprintf(buf + at, n - at, "%s%ld", at ? ", " : "", s);
            if (w < 0)
                return;
            at += (size_t)w;
        }
}

int opcfg_param_value(const opcfg_table_t *t, unsigned i, const char *tok, double *v, char *err,
                      size_t errsz)
{
    const opcfg_param_t *p = &t->p[i];
    double x;
    if (is_scenario(p)) {
        const long n = (long)(p->max - p->min) + 1;
        if (strlen(tok) != 1 || tok[0] < 'a' || tok[0] >= 'a' + n) {
            say(err, errsz, "%s: '%s' is not one of a..%c", p->name, tok, (char)('a' + n - 1));
            return -1;
        }
        *v = p->min + (double)(tok[0] - 'a');
        return 0;
    }
    if (p->flags & OPCFG_P_INT) {
        long k;
        if (opcfg_integer(tok, &k) != 0) {
            say(err, errsz, "%s: '%s' is not a whole number", p->name, tok);
            return -1;
        }
        x = (double)k;
    } else if (opcfg_number(tok, &x) != 0) {
        say(err, errsz, "%s: '%s' is not a decimal number", p->name, tok);
        return -1;
    }
    /* in single precision, as the firmware's param_check() compares */
    const float f = (float)x;
    if (!(f >= (float)p->min && f <= (float)p->max)) {
        char lo[32], hi[32];
        opcfg_format_number(lo, sizeof lo, p->min, 1.0);
        opcfg_format_number(hi, sizeof hi, p->max, 1.0);
        const char *sp = strcmp(p->unit, "1") ? " " : "", *u = strcmp(p->unit, "1") ? p->unit : "";
        say(err, errsz, "%s: %s%s%s is out of range %s..%s%s%s", p->name, tok, sp, u, lo, hi, sp,
            u);
        return -1;
    }
    if (is_steps(p) && !rotor_steps_per_rev_valid((unsigned)x)) {
        char allowed[64];
        allowed_steps(p, allowed, sizeof allowed);
        say(err, errsz, "%s: %s is not one of %s", p->name, tok, allowed);
        return -1;
    }
    *v = x;
    return 0;
}

int opcfg_input_value(unsigned k, const char *tok, double *v, char *err, size_t errsz)
{
    const opcfg_input_info_t *in = &opcfg_inputs[k];
    double x;
    if (opcfg_number(tok, &x) != 0) {
        say(err, errsz, "%s: '%s' is not a decimal number", in->key, tok);
        return -1;
    }
    if (!(x >= in->min && x <= in->max)) {
        say(err, errsz, "%s: %s %s is out of range %g..%g %s", in->key, tok, in->unit, in->min,
            in->max, in->unit);
        return -1;
    }
    *v = x;
    return 0;
}

int opcfg_harmonic_value(const char *const tok[4], unsigned *slot, opcfg_harmonic_t *h, char *err,
                         size_t errsz)
{
    long s, order;
    double amp, phase;
    if (opcfg_integer(tok[0], &s) != 0 || s < 0 || s >= OPCFG_N_HARMONICS) {
        say(err, errsz, "harmonic: slot '%s' is not a whole number 0..%d", tok[0],
            OPCFG_N_HARMONICS - 1);
        return -1;
    }
    if (opcfg_integer(tok[1], &order) != 0 || order < 0 || order > PITCH_MAX_ORDER) {
        say(err, errsz, "harmonic: order '%s' is not a whole number 0..%d (0: off)", tok[1],
            PITCH_MAX_ORDER);
        return -1;
    }
    if (opcfg_number(tok[2], &amp) != 0) {
        say(err, errsz, "harmonic: amplitude '%s' is not a decimal number", tok[2]);
        return -1;
    }
    if (!(amp >= 0.0 && amp <= opcfg_harm_amp_max_deg)) {
        say(err, errsz, "harmonic: amplitude %s deg is out of range 0..%g deg", tok[2],
            opcfg_harm_amp_max_deg);
        return -1;
    }
    if (opcfg_number(tok[3], &phase) != 0) {
        say(err, errsz, "harmonic: phase '%s' is not a decimal number", tok[3]);
        return -1;
    }
    if (!(phase >= -opcfg_harm_phase_max_deg && phase <= opcfg_harm_phase_max_deg)) {
        say(err, errsz, "harmonic: phase %s deg is out of range %g..%g deg", tok[3],
            -opcfg_harm_phase_max_deg, opcfg_harm_phase_max_deg);
        return -1;
    }
    *slot = (unsigned)s;
    h->order = (unsigned)order;
    h->amp = amp;
    h->phase = phase;
    return 0;
}

/* --- parsing ------------------------------------------------------------ */

void opcfg_init(opcfg_t *cfg)
{
    memset(cfg, 0, sizeof *cfg);
}

/* Split a line (comment removed) into tokens; -1 if there are too many. */
static int split(char *line, char *tok[MAX_TOKENS])
{
    int n = 0;
    for (char *s = line;;) {
        while (*s == ' ' || *s == '\t')
            s++;
        if (*s == '\0')
            return n;
        if (n == MAX_TOKENS)
            return -1;
        tok[n++] = s;
        while (*s != '\0' && *s != ' ' && *s != '\t')
            s++;
        if (*s != '\0')
            *s++ = '\0';
    }
}

/* One key line into *c; 0, or -1 with "reason" in err. */
static int parse_key(char **tok, int n, unsigned line, const opcfg_table_t *t, opcfg_t *c,
                     char *err, size_t errsz)
{
    const char *key = tok[0];
    const int values = n - 1;
    int k = input_key(key);
    if (k >= 0) {
        opcfg_value_t *v = &c->input[k];
        if (v->set) {
            say(err, errsz, "duplicate key '%s' (first on line %u)", key, v->line);
            return -1;
        }
        if (values != 1) {
            say(err, errsz, "%s takes 1 value (%s), not %d", key, opcfg_inputs[k].unit, values);
            return -1;
        }
        if (opcfg_input_value((unsigned)k, tok[1], &v->v, err, errsz) != 0)
            return -1;
        v->set = 1;
        v->line = line;
        return 0;
    }
    if (strcmp(key, HARMONIC_KEY) == 0) {
        if (values != 4) {
            say(err, errsz, "harmonic takes 4 values (SLOT ORDER AMP_DEG PHASE_DEG), not %d",
                values);
            return -1;
        }
        unsigned slot;
        opcfg_harmonic_t h;
        const char *const four[4] = { tok[1], tok[2], tok[3], tok[4] };
        if (opcfg_harmonic_value(four, &slot, &h, err, errsz) != 0)
            return -1;
        if (c->harmonic[slot].set) {
            say(err, errsz, "duplicate harmonic slot %u (first on line %u)", slot,
                c->harmonic[slot].line);
            return -1;
        }
        h.set = 1;
        h.line = line;
        c->harmonic[slot] = h;
        return 0;
    }
    k = opcfg_table_find(t, key);
    if (k < 0) {
        say(err, errsz, "unknown key '%s'", key);
        return -1;
    }
    opcfg_value_t *v = &c->param[k];
    if (v->set) {
        say(err, errsz, "duplicate key '%s' (first on line %u)", key, v->line);
        return -1;
    }
    if (values != 1) {
        say(err, errsz, "%s takes 1 value (%s), not %d", key,
            is_scenario(&t->p[k]) ? "a letter" : t->p[k].unit, values);
        return -1;
    }
    if (opcfg_param_value(t, (unsigned)k, tok[1], &v->v, err, errsz) != 0)
        return -1;
    v->set = 1;
    v->line = line;
    return 0;
}

int opcfg_parse(const char *text, size_t len, const char *name, const opcfg_table_t *t,
                opcfg_t *cfg, char *err, size_t errsz)
{
    opcfg_t c;
    opcfg_init(&c);
    char why[OPCFG_ERR_LEN];
    unsigned line = 0;
    size_t at = 0;
    if (len > OPCFG_MAX_BYTES) {
        say(err, errsz, "%s: larger than %d bytes", name, OPCFG_MAX_BYTES);
        return -1;
    }
    while (at < len || line == 0) {
        line++;
        size_t end = at;
        while (end < len && text[end] != '\n')
            end++;
        size_t n = end - at;
        if (n > 0 && text[at + n - 1] == '\r')
            n--; /* CRLF line ends */
        char buf[OPCFG_MAX_LINE + 1];
        if (n > OPCFG_MAX_LINE) {
            say(err, errsz, "%s:%u: line longer than %d characters", name, line, OPCFG_MAX_LINE);
            return -1;
        }
        for (size_t i = 0; i < n; i++) {
            const unsigned char ch = (unsigned char)text[at + i];
            if ((ch < 0x20 && ch != '\t') || ch == 0x7f) {
                say(err, errsz, "%s:%u: control character 0x%02x", name, line, ch);
                return -1;
            }
        }
        memcpy(buf, text + at, n);
        buf[n] = '\0';
        at = end + 1;
        char *hash = strchr(buf, '#');
        if (hash != NULL)
            *hash = '\0';
        char *tok[MAX_TOKENS];
        const int nt = split(buf, tok);
        if (line == 1) {
            if (nt == 2 && strcmp(tok[0], OPCFG_MAGIC) == 0 && strcmp(tok[1], "1") != 0) {
                say(err, errsz, "%s:1: format version '%s' not supported (this reader: %d)", name,
                    tok[1], OPCFG_VERSION);
                return -1;
            }
            if (nt != 2 || strcmp(tok[0], OPCFG_MAGIC) != 0 || strcmp(tok[1], "1") != 0) {
                say(err, errsz,
                    "%s:1: not an rtrotor configuration (the first line must be '%s %d')", name,
                    OPCFG_MAGIC, OPCFG_VERSION);
                return -1;
            }
            continue;
        }
        if (nt < 0) {
            say(err, errsz, "%s:%u: more than %d words", name, line, MAX_TOKENS);
            return -1;
        }
        if (nt == 0)
            continue;
        if (parse_key(tok, nt, line, t, &c, why, sizeof why) != 0) {
            say(err, errsz, "%s:%u: %s", name, line, why);
            return -1;
        }
    }
    *cfg = c;
    return 0;
}

int opcfg_parse_file(const char *path, const opcfg_table_t *t, opcfg_t *cfg, char *err,
                     size_t errsz)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        say(err, errsz, "%s: %s", path, strerror(errno));
        return -1;
    }
    static char text[OPCFG_MAX_BYTES + 1];
    const size_t n = fread(text, 1, sizeof text, f);
    const int bad = ferror(f);
    fclose(f);
    if (bad) {
        say(err, errsz, "%s: read error", path);
        return -1;
    }
    return opcfg_parse(text, n, path, t, cfg, err, errsz);
}

/* --- writing ------------------------------------------------------------ */

void opcfg_format_number(char *buf, size_t n, double v, double to_si)
{
    if (v == 0.0) { /* also -0 */
        snprintf(buf, n, "0");
        return;
    }
    const float want = (float)(v * to_si);
    double back;
    /* plain decimals where they are short (200, 0.02), else the exponent form */
    if (fabs(v) >= 1e-4 && fabs(v) < 1e9)
        for (int d = 0; d <= 12; d++) {
            snprintf(buf, n, "%.*f", d, v);
            if (opcfg_number(buf, &back) == 0 && (float)(back * to_si) == want)
                return;
        }
    for (int p = 1; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, v);
        if (opcfg_number(buf, &back) == 0 && (float)(back * to_si) == want)
            return;
    }
}

static int put_line(FILE *f, const char *text, const char *unit)
{
    if (unit != NULL && unit[0] != '\0')
        return fprintf(f, "%-31s # %s\n", text, unit) < 0 ? -1 : 0;
    return fprintf(f, "%s\n", text) < 0 ? -1 : 0;
}

int opcfg_write(FILE *f, const opcfg_table_t *t, const opcfg_t *cfg, const char *comment)
{
    int rc = fprintf(f, "%s %d\n", OPCFG_MAGIC, OPCFG_VERSION) < 0 ? -1 : 0;
    for (const char *s = comment; s != NULL && *s != '\0';) {
        const size_t k = strcspn(s, "\n");
        if (fprintf(f, "# %.*s\n", (int)k, s) < 0)
            rc = -1;
        s += k + (s[k] == '\n');
    }
    char text[OPCFG_MAX_LINE], num[4][32];
    for (unsigned i = 0; i < t->n; i++) {
        const opcfg_param_t *p = &t->p[i];
        const opcfg_value_t *v = &cfg->param[i];
        if (!v->set)
            continue;
        if (is_scenario(p))
            snprintf(num[0], sizeof num[0], "%c", (char)('a' + (int)(v->v - p->min)));
        else if (p->flags & OPCFG_P_INT)
            snprintf(num[0], sizeof num[0], "%ld", (long)v->v);
        else
            opcfg_format_number(num[0], sizeof num[0], v->v, 1.0);
        snprintf(text, sizeof text, "%s %s", p->name, num[0]);
        if (put_line(f, text, is_scenario(p) || !strcmp(p->unit, "1") ? NULL : p->unit) != 0)
            rc = -1;
    }
    for (unsigned k = 0; k < OPCFG_IN_COUNT; k++) {
        const opcfg_value_t *v = &cfg->input[k];
        if (!v->set)
            continue;
        opcfg_format_number(num[0], sizeof num[0], v->v, opcfg_inputs[k].to_si);
        snprintf(text, sizeof text, "%s %s", opcfg_inputs[k].key, num[0]);
        if (put_line(f, text, opcfg_inputs[k].unit) != 0)
            rc = -1;
    }
    for (unsigned s = 0; s < OPCFG_N_HARMONICS; s++) {
        const opcfg_harmonic_t *h = &cfg->harmonic[s];
        if (!h->set)
            continue;
        opcfg_format_number(num[2], sizeof num[2], h->amp, 1.0); /* deg on the wire too */
        opcfg_format_number(num[3], sizeof num[3], h->phase, 1.0);
        snprintf(text, sizeof text, "%s %u %u %s %s", HARMONIC_KEY, s, h->order, num[2], num[3]);
        if (put_line(f, text, "slot, order, amplitude deg, phase deg") != 0)
            rc = -1;
    }
    return rc;
}

int opcfg_write_file(const char *path, const opcfg_table_t *t, const opcfg_t *cfg,
                     const char *comment, char *err, size_t errsz)
{
    char tmp[4096];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp) {
        say(err, errsz, "%s: name too long", path);
        return -1;
    }
    FILE *f = fopen(tmp, "w");
    if (f == NULL) {
        say(err, errsz, "%s: %s", tmp, strerror(errno));
        return -1;
    }
    const int wrote = opcfg_write(f, t, cfg, comment);
    const int closed = fclose(f);
    if (wrote != 0 || closed != 0) {
        say(err, errsz, "%s: write error", tmp);
        remove(tmp);
        return -1;
    }
    if (rename(tmp, path) != 0) {
        say(err, errsz, "%s: %s", path, strerror(errno));
        remove(tmp);
        return -1;
    }
    return 0;
}
