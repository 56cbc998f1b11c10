/* c81.c - C81 airfoil table reader, evaluator and writer (c81.h). */
#include "c81.h"
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static const char *const table_name[3] = { "c_l", "c_d", "c_m" };
/* the header counts in their order, NML NAL NMD NAD NMM NAM */
static const char *const count_name[6] = { "NML", "NAL", "NMD", "NAD", "NMM", "NAM" };

typedef struct {
    const char *s; /* first byte of the line */
    int len;       /* bytes without the line end (LF, or CR LF) */
    int no;        /* 1-based line number */
    int present;   /* 0: past the end of the input */
} line_t;

typedef struct {
    const char *buf;
    size_t n, pos;
    int lineno;
    c81_error_t *e;
} reader_t;

static int fail(reader_t *r, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail(reader_t *r, int line, int col, const char *fmt, ...)
{
    va_list ap;
    r->e->line = line;
    r->e->col = col;
    va_start(ap, fmt);
    vsnprintf(r->e->msg, sizeof r->e->msg, fmt, ap);
    va_end(ap);
    return -1;
}

static int is_digit(char ch)
{
    return ch >= '0' && ch <= '9';
}

/* The next line into *ln, checked for bytes that have no place in a C81
 * file; title_cols leading columns may hold any byte >= 0x20 (the title). */
static int next_line(reader_t *r, line_t *ln, int title_cols)
{
    ln->no = ++r->lineno;
    ln->s = "";
    ln->len = 0;
    ln->present = r->pos < r->n;
    if (!ln->present)
        return 0;
    const char *s = r->buf + r->pos;
    size_t rest = r->n - r->pos;
    const char *nl = memchr(s, '\n', rest);
    size_t len = nl ? (size_t)(nl - s) : rest;
    r->pos += nl ? len + 1 : len;
    if (len > 0 && s[len - 1] == '\r')
        len--;
    if (len > C81_MAX_LINE)
        return fail(r, ln->no, C81_MAX_LINE + 1,
                    "line longer than %d characters (a C81 line has at most 70)", C81_MAX_LINE);
    ln->s = s;
    ln->len = (int)len;
    for (int i = 0; i < ln->len; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == 0)
            return fail(r, ln->no, i + 1, "NUL byte");
        if (ch == '\t')
            return fail(r, ln->no, i + 1,
                        "tab character: C81 fields are fixed columns, pad them with spaces");
        if (ch < 0x20 || ch == 0x7f)
            return fail(r, ln->no, i + 1, "control character 0x%02x", ch);
        if (ch >= 0x80 && i >= title_cols)
            return fail(r, ln->no, i + 1, "non-ASCII byte 0x%02x outside the title", ch);
    }
    return 0;
}

/* 0-based column of the first non-blank in [from, to) of the line, or -1 */
static int first_nonblank(const line_t *ln, int from, int to)
{
    if (to > ln->len)
        to = ln->len;
    for (int i = from; i < to; i++)
        if (ln->s[i] != ' ')
            return i;
    return -1;
}

/* Fortran F input without blanks inside: [sign] digits [. digits] [exponent],
 * at least one digit; exponent letter E or D (either case), signed digits. */
static int number_syntax(const char *s)
{
    int i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    for (; is_digit(s[i]); i++)
        digits++;
    if (s[i] == '.')
        for (i++; is_digit(s[i]); i++)
            digits++;
    if (!digits)
        return 0;
    if (s[i] == 'e' || s[i] == 'E' || s[i] == 'd' || s[i] == 'D') {
        int ed = 0;
        i++;
        if (s[i] == '+' || s[i] == '-')
            i++;
        for (; is_digit(s[i]); i++)
            ed++;
        if (!ed)
            return 0;
    }
    return s[i] == '\0';
}

/* The number in the 7 columns from 0-based column c0 of ln (the line may end
 * inside the field: Fortran reads the missing columns as blanks). */
static int get_field(reader_t *r, const line_t *ln, int c0, const char *what, double *v)
{
    if (c0 >= ln->len)
        return fail(r, ln->no, c0 + 1, "short line (%d characters): %s expected in columns %d-%d",
                    ln->len, what, c0 + 1, c0 + C81_FIELD);
    int a = c0, b = c0 + C81_FIELD < ln->len ? c0 + C81_FIELD : ln->len;
    while (a < b && ln->s[a] == ' ')
        a++;
    while (b > a && ln->s[b - 1] == ' ')
        b--;
    if (a == b)
        return fail(r, ln->no, c0 + 1, "blank field in columns %d-%d: %s expected", c0 + 1,
                    c0 + C81_FIELD, what);
    char tmp[C81_FIELD + 1];
    memcpy(tmp, ln->s + a, (size_t)(b - a));
    tmp[b - a] = '\0';
    if (!number_syntax(tmp))
        return fail(r, ln->no, c0 + 1, "'%s' in columns %d-%d is not a number (%s)", tmp, c0 + 1,
                    c0 + C81_FIELD, what);
    for (char *p = tmp; *p; p++)
        if (*p == 'd' || *p == 'D')
            *p = 'e';
    double x = strtod(tmp, NULL);
    if (!isfinite(x))
        return fail(r, ln->no, c0 + 1, "'%s' in columns %d-%d is out of range (%s)", tmp, c0 + 1,
                    c0 + C81_FIELD, what);
    *v = x;
    return 0;
}

/* Nothing but blanks after 0-based column from. */
static int rest_blank(reader_t *r, const line_t *ln, int from, const char *hint)
{
    int nb = first_nonblank(ln, from, ln->len);
    if (nb < 0)
        return 0;
    return fail(r, ln->no, nb + 1, "text after the last field of the line (column %d on)%s",
                from + 1, hint);
}

static int parse_header(reader_t *r, c81_t *c, int n[6])
{
    line_t ln;
    if (next_line(r, &ln, C81_TITLE_LEN))
        return -1;
    if (!ln.present || ln.len == 0)
        return fail(r, 1, 1, "%s: a header line expected (title in columns 1-30, six counts)",
                    ln.present ? "blank first line" : "empty file");
    if (ln.len < C81_TITLE_LEN + 12)
        return fail(r, 1, ln.len + 1,
                    "short header (%d characters): the title fills columns 1-30 and the six "
                    "2-column counts NML NAL NMD NAD NMM NAM columns 31-42",
                    ln.len);
    memcpy(c->title, ln.s, C81_TITLE_LEN);
    c->title[C81_TITLE_LEN] = '\0';
    for (int i = C81_TITLE_LEN - 1; i >= 0 && c->title[i] == ' '; i--)
        c->title[i] = '\0';
    for (int k = 0; k < 6; k++) {
        int c0 = C81_TITLE_LEN + 2 * k;
        char f0 = ln.s[c0], f1 = ln.s[c0 + 1];
        const char *what = k % 2 ? "angles" : "Mach numbers";
        if (f0 == ' ' && f1 == ' ')
            return fail(r, 1, c0 + 1, "missing count %s (%s of the %s table) in columns %d-%d",
                        count_name[k], what, table_name[k / 2], c0 + 1, c0 + 2);
        if (!is_digit(f1) || !(f0 == ' ' || is_digit(f0)))
            return fail(r, 1, c0 + 1,
                        "count %s '%c%c' in columns %d-%d is not a number right-justified in its "
                        "2 columns",
                        count_name[k], f0, f1, c0 + 1, c0 + 2);
        int v = (f0 == ' ' ? 0 : f0 - '0') * 10 + (f1 - '0');
        int min = k % 2 ? 2 : 1;
        if (v < min)
            return fail(r, 1, c0 + 1, "count %s = %d: the %s table needs at least %s",
                        count_name[k], v, table_name[k / 2],
                        k % 2 ? "2 angles (-180 and 180 deg)" : "1 Mach number");
        n[k] = v;
    }
    int nb = first_nonblank(&ln, C81_TITLE_LEN + 12, ln.len);
    if (nb >= 0)
        return fail(r, 1, nb + 1,
                    "text after the six counts (columns 31-42): each count is 2 columns, so at "
                    "most %d",
                    C81_MAX_COUNT);
    return 0;
}

static int parse_mach(reader_t *r, c81_table_t *t, int k)
{
    const char *tn = table_name[k];
    int nlines = (t->nm + C81_PER_LINE - 1) / C81_PER_LINE;
    for (int l = 0; l < nlines; l++) {
        line_t ln;
        if (next_line(r, &ln, 0))
            return -1;
        if (!ln.present)
            return fail(r, ln.no, 1, "end of file: the %s table's Mach line%s expected", tn,
                        l ? " continuation" : "");
        int nb = first_nonblank(&ln, 0, C81_FIELD);
        if (nb >= 0)
            return fail(r, ln.no, nb + 1,
                        "columns 1-7 of the %s table's Mach line%s must be blank, found '%.*s'%s",
                        tn, l ? " continuation" : "", ln.len < C81_FIELD ? ln.len : C81_FIELD, ln.s,
                        l == 0 && k > 0 ? " (more angle rows in the table before than its count "
                                          "in line 1?)"
                                        : "");
        int nf = t->nm - l * C81_PER_LINE < C81_PER_LINE ? t->nm - l * C81_PER_LINE : C81_PER_LINE;
        for (int f = 0; f < nf; f++) {
            int im = l * C81_PER_LINE + f, c0 = C81_FIELD * (f + 1);
            char what[96];
            snprintf(what, sizeof what, "Mach number %d of %d of the %s table", im + 1, t->nm, tn);
            if (get_field(r, &ln, c0, what, &t->mach[im]))
                return -1;
            if (t->mach[im] < 0.0)
                return fail(r, ln.no, c0 + 1, "Mach number %g < 0 (%s)", t->mach[im], what);
            if (im > 0 && !(t->mach[im] > t->mach[im - 1]))
                return fail(r, ln.no, c0 + 1, "Mach numbers must increase: %g after %g (%s)",
                            t->mach[im], t->mach[im - 1], what);
        }
        char hint[96];
        snprintf(hint, sizeof hint, ": more Mach numbers than the count %s = %d in line 1?",
                 count_name[2 * k], t->nm);
        if (rest_blank(r, &ln, C81_FIELD * (nf + 1), hint))
            return -1;
    }
    return 0;
}

static int parse_rows(reader_t *r, c81_table_t *t, int k)
{
    const char *tn = table_name[k];
    int nlines = (t->nm + C81_PER_LINE - 1) / C81_PER_LINE;
    for (int ia = 0; ia < t->na; ia++) {
        for (int l = 0; l < nlines; l++) {
            line_t ln;
            if (next_line(r, &ln, 0))
                return -1;
            if (!ln.present)
                return fail(r, ln.no, 1,
                            "end of file: %s of angle row %d of %d of the %s table "
                            "expected",
                            l ? "a continuation line" : "the first line", ia + 1, t->na, tn);
            int nb = first_nonblank(&ln, 0, C81_FIELD);
            if (l == 0) {
                char what[96];
                snprintf(what, sizeof what, "the angle of row %d of %d of the %s table", ia + 1,
                         t->na, tn);
                if (nb < 0 && ln.len > C81_FIELD)
                    return fail(r, ln.no, 1,
                                "columns 1-7 blank where %s belongs (a Mach line or a "
                                "continuation line here: is the count %s = %d in line 1 or %s = "
                                "%d right?)",
                                what, count_name[2 * k + 1], t->na, count_name[2 * k], t->nm);
                double a;
                if (get_field(r, &ln, 0, what, &a))
                    return -1;
                if (a < -180.0 || a > 180.0)
                    return fail(r, ln.no, 1, "angle %g outside -180..180 deg (%s)", a, what);
                if (ia == 0 && a != -180.0)
                    return fail(r, ln.no, 1,
                                "the %s table starts at %g deg: its angles must cover -180..180 "
                                "deg (first -180)",
                                tn, a);
                if (ia > 0 && !(a > t->alpha[ia - 1]))
                    return fail(r, ln.no, 1, "angles must increase: %g after %g (%s)", a,
                                t->alpha[ia - 1], what);
                if (ia == t->na - 1 && a != 180.0)
                    return fail(r, ln.no, 1,
                                "the %s table ends at %g deg: its angles must cover -180..180 deg "
                                "(last 180)",
                                tn, a);
                t->alpha[ia] = a;
            } else if (nb >= 0) {
                return fail(r, ln.no, nb + 1,
                            "missing continuation line: angle row %d of the %s table has %d "
                            "values, so this line must carry values %d-%d after 7 blank "
                            "columns; found '%.*s'",
                            ia + 1, tn, t->nm, l * C81_PER_LINE + 1,
                            l * C81_PER_LINE + C81_PER_LINE < t->nm ? l * C81_PER_LINE + 9 : t->nm,
                            ln.len < C81_FIELD ? ln.len : C81_FIELD, ln.s);
            }
            int nf = t->nm - l * C81_PER_LINE < C81_PER_LINE ? t->nm - l * C81_PER_LINE
                                                             : C81_PER_LINE;
            for (int f = 0; f < nf; f++) {
                int im = l * C81_PER_LINE + f, c0 = C81_FIELD * (f + 1);
                char what[112];
                snprintf(what, sizeof what, "%s at angle row %d, Mach %g, value %d of %d", tn,
                         ia + 1, t->mach[im], im + 1, t->nm);
                if (get_field(r, &ln, c0, what, &t->v[(size_t)ia * (size_t)t->nm + (size_t)im]))
                    return -1;
            }
            char hint[96];
            snprintf(hint, sizeof hint, ": more values than the count %s = %d in line 1?",
                     count_name[2 * k], t->nm);
            if (rest_blank(r, &ln, C81_FIELD * (nf + 1), hint))
                return -1;
        }
    }
    return 0;
}

void c81_free(c81_t *c)
{
    for (int k = 0; k < 3; k++) {
        free(c->t[k].mach);
        free(c->t[k].alpha);
        free(c->t[k].v);
    }
    memset(c, 0, sizeof *c);
}

int c81_parse(const char *text, size_t len, c81_t *c, c81_error_t *e)
{
    reader_t r = { text, len, 0, 0, e };
    int n[6];
    memset(c, 0, sizeof *c);
    memset(e, 0, sizeof *e);
    if (parse_header(&r, c, n))
        goto bad;
    for (int k = 0; k < 3; k++) {
        c81_table_t *t = &c->t[k];
        t->nm = n[2 * k];
        t->na = n[2 * k + 1];
        t->mach = calloc((size_t)t->nm, sizeof *t->mach);
        t->alpha = calloc((size_t)t->na, sizeof *t->alpha);
        t->v = calloc((size_t)t->nm * (size_t)t->na, sizeof *t->v);
        if (!t->mach || !t->alpha || !t->v) {
            fail(&r, 0, 0, "out of memory");
            goto bad;
        }
        if (parse_mach(&r, t, k) || parse_rows(&r, t, k))
            goto bad;
    }
    int last = r.lineno;
    for (;;) {
        line_t ln;
        if (next_line(&r, &ln, 0))
            goto bad;
        if (!ln.present)
            break;
        int nb = first_nonblank(&ln, 0, ln.len);
        if (nb >= 0) {
            fail(&r, ln.no, nb + 1,
                 "text after the end of the c_m table (line %d): more angle rows than the count "
                 "NAM = %d in line 1?",
                 last, c->t[C81_CM].na);
            goto bad;
        }
    }
    return 0;
bad:
    c81_free(c);
    return -1;
}

int c81_read_file(const char *path, c81_t *c, c81_error_t *e)
{
    memset(c, 0, sizeof *c);
    memset(e, 0, sizeof *e);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(e->msg, sizeof e->msg, "cannot open: %s", strerror(errno));
        return -1;
    }
    char *buf = malloc((size_t)C81_MAX_BYTES + 1);
    if (!buf) {
        fclose(f);
        snprintf(e->msg, sizeof e->msg, "out of memory");
        return -1;
    }
    size_t n = fread(buf, 1, (size_t)C81_MAX_BYTES + 1, f);
    int bad = ferror(f);
    fclose(f);
    int rc = -1;
    if (bad)
        snprintf(e->msg, sizeof e->msg, "read error");
    else if (n > (size_t)C81_MAX_BYTES)
        snprintf(e->msg, sizeof e->msg, "larger than %ld bytes: not a C81 table", C81_MAX_BYTES);
    else
        rc = c81_parse(buf, n, c, e);
    free(buf);
    return rc;
}

/* Index of the cell of x[0..n-1] (n >= 2) holding v and the fraction in it,
 * v clamped to [x[0], x[n-1]] (NaN to x[0]). */
static int c81_find(const double *x, int n, double v, double *f)
{
    if (!(v > x[0])) {
        *f = 0.0;
        return 0;
    }
    if (v >= x[n - 1]) {
        *f = 1.0;
        return n - 2;
    }
    int lo = 0, hi = n - 1; /* x[lo] <= v < x[hi] */
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (x[mid] <= v)
            lo = mid;
        else
            hi = mid;
    }
    *f = (v - x[lo]) / (x[lo + 1] - x[lo]);
    return lo;
}

double c81_table_eval(const c81_table_t *t, double alpha_deg, double mach)
{
    double a = alpha_deg, fa, fm = 0.0;
    /* +-180 deg from atan2 may come back from the degree conversion a rounding
     * over: that is still the end row, not the other end of the period */
    if (a > 180.0 + 1e-9 || a < -180.0 - 1e-9)
        a = remainder(a, 360.0);
    int ia = c81_find(t->alpha, t->na, a, &fa), im = 0;
    if (t->nm > 1)
        im = c81_find(t->mach, t->nm, mach, &fm); /* the end column held outside */
    const double *r0 = t->v + (size_t)ia * (size_t)t->nm, *r1 = r0 + t->nm;
    if (t->nm == 1)
        return (1.0 - fa) * r0[0] + fa * r1[0];
    /* weights (1 - f), f: exact at the breakpoints, f = 0 and f = 1 alike */
    return (1.0 - fa) * ((1.0 - fm) * r0[im] + fm * r0[im + 1]) +
           fa * ((1.0 - fm) * r1[im] + fm * r1[im + 1]);
}

void c81_eval(const c81_t *c, double alpha_deg, double mach, double *cl, double *cd, double *cm)
{
    *cl = c81_table_eval(&c->t[C81_CL], alpha_deg, mach);
    *cd = c81_table_eval(&c->t[C81_CD], alpha_deg, mach);
    *cm = c81_table_eval(&c->t[C81_CM], alpha_deg, mach);
}

/* "0.25" -> ".25", "-0.25" -> "-.25" (a column gained) */
static void drop_leading_zero(char *s)
{
    char *p = s[0] == '-' ? s + 1 : s;
    if (p[0] == '0' && p[1] == '.' && is_digit(p[2]))
        memmove(p, p + 1, strlen(p));
}

/* "1.25E-07" -> "1.25E-7", "1.2E+07" -> "1.2E7" */
static void compact_exponent(char *s)
{
    char *e = strchr(s, 'E');
    if (!e)
        return;
    char *p = e + 1, *q = e + 1;
    if (*p == '+')
        p++;
    else if (*p == '-')
        *q++ = *p++;
    while (p[0] == '0' && is_digit(p[1]))
        p++;
    memmove(q, p, strlen(p) + 1);
}

int c81_format_field(double v, char out[8])
{
    if (!isfinite(v))
        return -1;
    char best[C81_FIELD + 1] = "";
    double best_err = INFINITY;
    /* fixed point if it fits (|v| < 1e7), the exponent form only beyond */
    for (int form = 0; form < 2 && !best[0]; form++)
        for (int prec = 0; prec <= 6; prec++) {
            char s[48];
            if (form == 0) {
                snprintf(s, sizeof s, prec ? "%.*f" : "%.*f.", prec, v);
                drop_leading_zero(s);
            } else {
                snprintf(s, sizeof s, "%.*E", prec, v);
                compact_exponent(s);
            }
            size_t n = strlen(s);
            if (n > C81_FIELD)
                continue;
            double err = fabs(strtod(s, NULL) - v);
            /* the closest; of equally close ones the shortest (0.25 -> ".25") */
            if (err < best_err || (err == best_err && n < strlen(best))) {
                best_err = err;
                memcpy(best, s, n + 1);
            }
        }
    if (!best[0])
        return -1;
    if (strtod(best, NULL) == 0.0)
        strcpy(best, "0."); /* not "-0." */
    snprintf(out, C81_FIELD + 1, "%*s", C81_FIELD, best);
    return 0;
}

double c81_field_value(double v)
{
    char s[C81_FIELD + 1];
    if (c81_format_field(v, s))
        return NAN;
    return strtod(s, NULL);
}

/* One Mach line (lead NULL) or angle row (lead = the angle): 9 fields per
 * line, continuation lines after 7 blank columns, no trailing blanks. */
static int write_row(FILE *f, const double *lead, const double *v, int n)
{
    char s[C81_FIELD + 1];
    if (lead) {
        if (c81_format_field(*lead, s))
            return -1;
        fputs(s, f);
    } else {
        fputs("       ", f);
    }
    for (int i = 0; i < n; i++) {
        if (i > 0 && i % C81_PER_LINE == 0)
            fputs("\n       ", f);
        if (c81_format_field(v[i], s))
            return -1;
        fputs(s, f);
    }
    fputc('\n', f);
    return 0;
}

int c81_write(FILE *f, const c81_t *c)
{
    char title[C81_TITLE_LEN + 1];
    snprintf(title, sizeof title, "%s", c->title);
    for (char *p = title; *p; p++)
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = ' ';
    fprintf(f, "%-30.30s", title);
    for (int k = 0; k < 3; k++) {
        const c81_table_t *t = &c->t[k];
        if (t->nm < 1 || t->nm > C81_MAX_COUNT || t->na < 2 || t->na > C81_MAX_COUNT)
            return -1;
        fprintf(f, "%2d%2d", t->nm, t->na);
    }
    fputc('\n', f);
    for (int k = 0; k < 3; k++) {
        const c81_table_t *t = &c->t[k];
        if (write_row(f, NULL, t->mach, t->nm))
            return -1;
        for (int ia = 0; ia < t->na; ia++)
            if (write_row(f, &t->alpha[ia], t->v + (size_t)ia * (size_t)t->nm, t->nm))
                return -1;
    }
    return ferror(f) ? -1 : 0;
}
