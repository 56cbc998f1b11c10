/* plot.c - `rotorctl plot` (see plot.h).
 *
 * Nothing the user or the file supplies reaches gnuplot as a command or a
 * file name: rotorctl reads the CSV itself and hands gnuplot the selected
 * columns as numbers in an inline data block, gnuplot writes the PNG to its
 * standard output, which is a temporary file beside OUT that is renamed to
 * OUT only when gnuplot succeeded and wrote a PNG. Text that gnuplot shows
 * (the title, the column labels) goes in single-quoted strings, in which
 * gnuplot expands nothing (no backquotes, no macros, no escapes); a quote
 * is joined in from a variable and a control character shown as '?'. Labels are not "enhanced"
 * text, so an underscore is an underscore. One y axis per unit: the columns
 * are grouped by unit, one panel each. */
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "opcfg/opcfg.h"
#include "units.h"

#define MAX_COLS 64
#define MAX_LINE 65536

typedef struct {
    int col;            /* index in the CSV */
    char label[256];    /* name [unit] */
    char unit_key[64];  /* grouping: the unit's token, "?" if unknown */
    char unit_text[64]; /* the axis label */
} series_t;

static char *g_header[1024];
static int g_ncol;

/* Text as a gnuplot string expression of single-quoted pieces, in which
 * gnuplot expands nothing; a quote is the variable Q (a double-quoted "'",
 * set once at the top: gnuplot's doubled '' fails at the start of a
 * string), a control character is shown as '?'. */
#define Q_VAR "rotorctl_q"
static void put_quoted(FILE *g, const char *s)
{
    fputc('\'', g);
    for (; *s != '\0'; s++) {
        const unsigned char c = (unsigned char)*s;
        if (c == '\'')
            fputs("'." Q_VAR ".'", g);
        else if (c < 0x20 || c == 0x7f)
            fputc('?', g);
        else
            fputc(c, g);
    }
    fputc('\'', g);
}

/* Split a CSV line in place at commas; the count, or -1 if too many. */
static int split_csv(char *line, char **f, int max)
{
    int n = 0;
    for (char *s = line;;) {
        if (n == max)
            return -1;
        f[n++] = s;
        s = strchr(s, ',');
        if (s == NULL)
            return n;
        *s++ = '\0';
    }
}

static void chomp(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r'))
        s[--n] = '\0';
}

/* The column the user named: the header's text, or its name without the
 * unit; -1 if none, -2 if two columns have that name. */
static int find_column(const char *want)
{
    int found = -1;
    for (int i = 0; i < g_ncol; i++) {
        char name[128], unit[64];
        (void)units_split(g_header[i], name, sizeof name, unit, sizeof unit);
        if (strcmp(g_header[i], want) == 0)
            return i;
        if (strcmp(name, want) == 0) {
            if (found >= 0)
                return -2;
            found = i;
        }
    }
    return found;
}

static void describe(int col, series_t *s)
{
    char name[128], unit[64];
    s->col = col;
    if (units_split(g_header[col], name, sizeof name, unit, sizeof unit)) {
        units_token(unit, s->unit_key, sizeof s->unit_key);
        if (strcmp(unit, "1") == 0) {
            snprintf(s->unit_text, sizeof s->unit_text, "dimensionless");
            snprintf(s->label, sizeof s->label, "%s", name);
        } else {
            snprintf(s->unit_text, sizeof s->unit_text, "%s", unit);
            snprintf(s->label, sizeof s->label, "%s [%s]", name, unit);
        }
    } else {
        snprintf(s->unit_key, sizeof s->unit_key, "?");
        snprintf(s->unit_text, sizeof s->unit_text, "unit unknown");
        snprintf(s->label, sizeof s->label, "%s", g_header[col]);
    }
}

/* A cell: a decimal number, or nan/inf as printf writes them (a missing
 * point for gnuplot). 0 or -1. */
static int cell(const char *s, double *v)
{
    if (opcfg_number(s, v) == 0)
        return 0;
    const char *t = (*s == '-' || *s == '+') ? s + 1 : s;
    if (!strcmp(t, "nan") || !strcmp(t, "inf") || !strcmp(t, "NaN") || !strcmp(t, "Inf")) {
        *v = NAN;
        return 0;
    }
    return -1;
}

static int usage(void)
{
    fprintf(stderr, "usage: rotorctl plot [--dry-run] LOG.csv OUT.png XCOL YCOL [YCOL...]\n");
    return 2;
}

/* The data and the commands for gnuplot. */
static void script(FILE *g, const char *log, const series_t *x, const series_t *y, int ny,
                   const double *data, size_t rows)
{
    /* panels: the distinct units in the order the columns name them */
    int panel[MAX_COLS], npanel = 0;
    for (int i = 0; i < ny; i++) {
        panel[i] = -1;
        for (int j = 0; j < i; j++)
            if (strcmp(y[j].unit_key, y[i].unit_key) == 0)
                panel[i] = panel[j];
        if (panel[i] < 0)
            panel[i] = npanel++;
    }
    const char *base = strrchr(log, '/') ? strrchr(log, '/') + 1 : log;
    fprintf(g, "set terminal pngcairo noenhanced size 900,%d\n", npanel > 1 ? 300 * npanel : 540);
    fprintf(g, Q_VAR " = \"'\"\n");
    fprintf(g, "$data << EOD\n");
    for (size_t r = 0; r < rows; r++) {
        for (int c = 0; c <= ny; c++) {
            const double v = data[r * (size_t)(ny + 1) + (size_t)c];
            if (isnan(v))
                fprintf(g, c ? " NaN" : "NaN");
            else
                fprintf(g, c ? " %.9g" : "%.9g", v);
        }
        fputc('\n', g);
    }
    fprintf(g, "EOD\nset grid\nset key noenhanced\nset xlabel ");
    put_quoted(g, x->label);
    fputc('\n', g);
    if (npanel > 1) {
        fprintf(g, "set multiplot layout %d,1 title ", npanel);
        put_quoted(g, base);
        fputc('\n', g);
    } else {
        fprintf(g, "set title ");
        put_quoted(g, base);
        fputc('\n', g);
    }
    for (int p = 0; p < npanel; p++) {
        int first = -1;
        for (int i = 0; i < ny && first < 0; i++)
            if (panel[i] == p)
                first = i;
        fprintf(g, "set ylabel ");
        put_quoted(g, y[first].unit_text);
        fprintf(g, "\nplot ");
        int k = 0;
        for (int i = 0; i < ny; i++) {
            if (panel[i] != p)
                continue;
            fprintf(g, "%s$data using 1:%d with lines title ", k++ ? ", " : "", i + 2);
            put_quoted(g, y[i].label);
        }
        fputc('\n', g);
    }
    if (npanel > 1)
        fprintf(g, "unset multiplot\n");
}

/* gnuplot with the script on its stdin and its stdout in OUT's temporary. */
static int run_gnuplot(const char *out, const char *log, const series_t *x, const series_t *y,
                       int ny, const double *data, size_t rows)
{
    const size_t n = strlen(out) + 8;
    char *tmp = malloc(n);
    if (tmp == NULL)
        return 1;
    snprintf(tmp, n, "%s.XXXXXX", out);
    const int fd = mkstemp(tmp);
    if (fd < 0) {
        fprintf(stderr, "rotorctl plot: cannot write beside %s: %s\n", out, strerror(errno));
        free(tmp);
        return 1;
    }
    const mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask); /* as a file made by open(): mkstemp's is 0600 */
    int in[2];
    if (pipe(in) != 0) {
        close(fd);
        unlink(tmp);
        free(tmp);
        return 1;
    }
    signal(SIGPIPE, SIG_IGN);
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(in[0], 0);
        dup2(fd, 1);
        close(in[0]);
        close(in[1]);
        close(fd);
        execlp("gnuplot", "gnuplot", (char *)NULL);
        perror("rotorctl plot: gnuplot");
        _exit(127);
    }
    close(in[0]);
    close(fd);
    FILE *g = fdopen(in[1], "w");
    if (g != NULL) {
        script(g, log, x, y, ny, data, rows);
        fclose(g);
    } else {
        close(in[1]);
    }
    int st = 0;
    while (pid > 0 && waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    struct stat sb;
    unsigned char magic[4] = { 0 };
    FILE *chk = fopen(tmp, "rb");
    const size_t got = chk ? fread(magic, 1, 4, chk) : 0;
    if (chk)
        fclose(chk);
    const int ok = pid > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0 && stat(tmp, &sb) == 0 &&
                   sb.st_size > 0 && got == 4 && !memcmp(magic, "\x89PNG", 4);
    if (!ok || rename(tmp, out) != 0) {
        unlink(tmp);
        fprintf(stderr, "rotorctl plot: gnuplot failed (%s); %s not written\n",
                pid > 0 && WIFEXITED(st) ? (WEXITSTATUS(st) == 127 ? "not found" : "error")
                                         : "killed",
                out);
        free(tmp);
        return 1;
    }
    free(tmp);
    return 0;
}

int plot_main(int argc, char **argv)
{
    int a = 1, dry = 0;
    if (a < argc && !strcmp(argv[a], "--dry-run")) {
        dry = 1;
        a++;
    }
    if (argc - a < 4 || argc - a - 3 > MAX_COLS - 1)
        return usage();
    const char *log = argv[a], *out = argv[a + 1];
    FILE *f = fopen(log, "r");
    if (f == NULL) {
        fprintf(stderr, "rotorctl plot: cannot read %s: %s\n", log, strerror(errno));
        return 2;
    }
    static char header[MAX_LINE], line[MAX_LINE];
    if (!fgets(header, sizeof header, f)) {
        fprintf(stderr, "rotorctl plot: %s is empty\n", log);
        fclose(f);
        return 2;
    }
    chomp(header);
    g_ncol = split_csv(header, g_header, (int)(sizeof g_header / sizeof g_header[0]));
    series_t x, y[MAX_COLS];
    const int ny = argc - a - 3;
    for (int i = -1; i < ny; i++) {
        const char *want = argv[a + 3 + i];
        const int c = g_ncol > 0 ? find_column(want) : -1;
        if (c < 0) {
            fprintf(stderr, "rotorctl plot: %s %s column '%s'; its columns:", log,
                    c == -2 ? "has more than one" : "has no", want);
            for (int k = 0; k < g_ncol; k++)
                fprintf(stderr, " %s", g_header[k]);
            fprintf(stderr, " (nothing written)\n");
            fclose(f);
            return 2;
        }
        describe(c, i < 0 ? &x : &y[i]);
    }
    size_t rows = 0, cap = 0;
    double *data = NULL;
    unsigned lineno = 1;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        chomp(line);
        char *cells[1024];
        const int n = split_csv(line, cells, (int)(sizeof cells / sizeof cells[0]));
        if (n != g_ncol) {
            fprintf(stderr,
                    "rotorctl plot: %s:%u: %d fields, the header has %d (nothing written)\n", log,
                    lineno, n, g_ncol);
            free(data);
            fclose(f);
            return 2;
        }
        if (rows == cap) {
            cap = cap ? 2 * cap : 1024;
            double *d = realloc(data, cap * (size_t)(ny + 1) * sizeof *d);
            if (d == NULL) {
                free(data);
                fclose(f);
                return 1;
            }
            data = d;
        }
        for (int k = 0; k <= ny; k++) {
            const series_t *s = k == 0 ? &x : &y[k - 1];
            if (cell(cells[s->col], &data[rows * (size_t)(ny + 1) + (size_t)k]) != 0) {
                fprintf(stderr,
                        "rotorctl plot: %s:%u: column %s: '%s' is not a number (nothing written)\n",
                        log, lineno, g_header[s->col], cells[s->col]);
                free(data);
                fclose(f);
                return 2;
            }
        }
        rows++;
    }
    fclose(f);
    if (rows == 0) {
        fprintf(stderr, "rotorctl plot: %s has no data rows (nothing written)\n", log);
        free(data);
        return 2;
    }
    int rc = 0;
    if (dry)
        script(stdout, log, &x, y, ny, data, rows);
    else
        rc = run_gnuplot(out, log, &x, y, ny, data, rows);
    free(data);
    return rc;
}
