/* sensorcmp - sensor streams and CSVs: decode the firmware's stream, and
 * compare two runs channel by channel (MODEL.md section 13).
 *
 *   sensorcmp decode LOG            firmware console log (H/S lines) -> CSV on stdout,
 *       the header in host_sim's form (name_unit, rotor_sensor_csv_name() of
 *       struct/sensors.c: the stream's H line names the channels, their units
 *       come from this tool's catalog; a name it does not know is an error)
 *   sensorcmp compare TEST REF [--tol T] [--rows N]
 *       For every channel: max |TEST - REF| / max |REF| over the first N
 *       rows (all by default), rows matched by position; both files must
 *       have the same header. Prints one line per channel, worst first,
 *       and exits 1 if any channel's figure exceeds T (default 1e-5: "more
 *       than five significant digits"), 2 on malformed input.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "struct/sensors.h"

#define MAX_COLS 128
#define MAX_ROWS 200000
#define LINE_MAX_LEN 65536

static char line[LINE_MAX_LEN];

static int split(char *s, char sep, char **out, int max)
{
    int n = 0;
    char *save = NULL;
    const char seps[3] = { sep, '\n', '\0' };
    for (char *t = strtok_r(s, seps, &save); t && n < max; t = strtok_r(NULL, seps, &save)) {
        size_t len = strlen(t);
        while (len && (t[len - 1] == '\r' || t[len - 1] == ' '))
            t[--len] = '\0';
        out[n++] = t;
    }
    return n;
}

static int decode(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return 2;
    }
    int cols = 0, rows = 0;
    char *w[MAX_COLS + 1];
    while (fgets(line, sizeof line, f)) {
        if (line[0] == 'H' && line[1] == ' ') {
            int n = split(line + 2, ' ', w, MAX_COLS);
            if (cols && n != cols) {
                fprintf(stderr, "sensorcmp: header changed within %s\n", path);
                fclose(f);
                return 2;
            }
            if (!cols) {
                cols = n;
                for (int i = 0; i < n; i++) {
                    int id = 0;
                    while (id < ROTOR_SENSOR_COUNT && strcmp(rotor_sensor_info[id].name, w[i]))
                        id++;
                    char col[48];
                    if (rotor_sensor_csv_name(id, col, (int)sizeof col) < 0) {
                        fprintf(stderr, "sensorcmp: stream channel '%s' is not in the catalog\n",
                                w[i]);
                        fclose(f);
                        return 2;
                    }
                    printf(i ? ",%s" : "%s", col);
                }
                putchar('\n');
            }
        } else if (line[0] == 'S' && line[1] == ' ' && cols) {
            int n = split(line + 2, ' ', w, MAX_COLS);
            if (n != cols) {
                fprintf(stderr, "sensorcmp: record with %d of %d values in %s\n", n, cols, path);
                fclose(f);
                return 2;
            }
            for (int i = 0; i < n; i++) {
                size_t len = strlen(w[i]);
                char *end;
                uint64_t bits = strtoull(w[i], &end, 16);
                double v;
                if (*end != '\0' || (len != 8 && len != 16)) {
                    fprintf(stderr, "sensorcmp: bad value '%s' in %s\n", w[i], path);
                    fclose(f);
                    return 2;
                }
                if (len == 8) {
                    uint32_t b32 = (uint32_t)bits;
                    float x;
                    memcpy(&x, &b32, sizeof x);
                    v = x;
                } else {
                    memcpy(&v, &bits, sizeof v);
                }
                printf(i ? ",%.17g" : "%.17g", v);
            }
            putchar('\n');
            rows++;
        }
    }
    fclose(f);
    if (!cols) {
        fprintf(stderr, "sensorcmp: no stream header in %s\n", path);
        return 2;
    }
    fprintf(stderr, "sensorcmp: %d records of %d channels\n", rows, cols);
    return 0;
}

typedef struct {
    int cols, rows;
    char names[MAX_COLS][32];
    double *v; /* rows x cols */
} table_t;

static int load(const char *path, table_t *t, int max_rows)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return -1;
    }
    char *w[MAX_COLS + 1];
    if (!fgets(line, sizeof line, f)) {
        fprintf(stderr, "sensorcmp: %s is empty\n", path);
        fclose(f);
        return -1;
    }
    t->cols = split(line, ',', w, MAX_COLS);
    for (int i = 0; i < t->cols; i++)
        snprintf(t->names[i], sizeof t->names[i], "%s", w[i]);
    t->v = malloc(sizeof(double) * (size_t)t->cols * MAX_ROWS);
    t->rows = 0;
    while (t->rows < max_rows && fgets(line, sizeof line, f)) {
        int n = split(line, ',', w, MAX_COLS);
        if (n != t->cols) {
            fprintf(stderr, "sensorcmp: %s row %d has %d of %d values\n", path, t->rows + 2, n,
                    t->cols);
            fclose(f);
            return -1;
        }
        for (int i = 0; i < n; i++) {
            char *end;
            t->v[(size_t)t->rows * (size_t)t->cols + (size_t)i] = strtod(w[i], &end);
            if (*end != '\0') {
                fprintf(stderr, "sensorcmp: %s row %d: bad number '%s'\n", path, t->rows + 2, w[i]);
                fclose(f);
                return -1;
            }
        }
        t->rows++;
    }
    fclose(f);
    return 0;
}

typedef struct {
    double rel, maxdiff, maxref;
    int col;
} result_t;

static int by_rel(const void *a, const void *b)
{
    const result_t *x = a, *y = b;
    return (x->rel < y->rel) - (x->rel > y->rel);
}

static int compare(const char *test, const char *ref, double tol, int rows)
{
    table_t a, b;
    if (load(test, &a, rows) || load(ref, &b, rows))
        return 2;
    if (a.cols != b.cols) {
        fprintf(stderr, "sensorcmp: %d columns against %d\n", a.cols, b.cols);
        return 2;
    }
    for (int i = 0; i < a.cols; i++)
        if (strcmp(a.names[i], b.names[i]) != 0) {
            fprintf(stderr, "sensorcmp: column %d is %s against %s\n", i, a.names[i], b.names[i]);
            return 2;
        }
    const int n = a.rows < b.rows ? a.rows : b.rows;
    if (n == 0 || (rows > 0 && n < rows)) {
        fprintf(stderr, "sensorcmp: only %d rows to compare (wanted %d)\n", n, rows);
        return 2;
    }
    result_t r[MAX_COLS];
    int fail = 0;
    for (int c = 0; c < a.cols; c++) {
        double md = 0, mr = 0;
        for (int i = 0; i < n; i++) {
            const double x = a.v[(size_t)i * (size_t)a.cols + (size_t)c];
            const double y = b.v[(size_t)i * (size_t)b.cols + (size_t)c];
            if (!isfinite(x) || !isfinite(y))
                md = INFINITY;
            else if (fabs(x - y) > md)
                md = fabs(x - y);
            if (fabs(y) > mr)
                mr = fabs(y);
        }
        r[c] = (result_t){ mr > 0 ? md / mr : md, md, mr, c };
        if (!(r[c].rel <= tol))
            fail = 1;
    }
    qsort(r, (size_t)a.cols, sizeof r[0], by_rel);
    printf("sensorcmp: %d rows, %d channels, tolerance %.1e (max |diff| / max |ref|)\n", n, a.cols,
           tol);
    for (int c = 0; c < a.cols; c++)
        printf("  %-14s %.3e  (max diff %.4g, max |ref| %.6g)%s\n", a.names[r[c].col], r[c].rel,
               r[c].maxdiff, r[c].maxref, r[c].rel <= tol ? "" : "  EXCEEDS");
    free(a.v);
    free(b.v);
    return fail;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "decode"))
        return decode(argv[2]);
    if (argc >= 4 && !strcmp(argv[1], "compare")) {
        double tol = 1e-5;
        int rows = 0;
        for (int i = 4; i < argc; i++) {
            if (!strcmp(argv[i], "--tol") && i + 1 < argc)
                tol = atof(argv[++i]);
            else if (!strcmp(argv[i], "--rows") && i + 1 < argc)
                rows = atoi(argv[++i]);
            else {
                fprintf(stderr, "sensorcmp: unknown option %s\n", argv[i]);
                return 2;
            }
        }
        return compare(argv[2], argv[3], tol, rows);
    }
    fprintf(stderr,
            "usage: sensorcmp decode LOG | sensorcmp compare TEST REF [--tol T] [--rows N]\n");
    return 2;
}
