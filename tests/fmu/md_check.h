/* md_check.h - reads an FMI 2.0 modelDescription.xml with libxml2 and
 * checks it against the rules of the standard for the elements and
 * attributes it uses (FMI 2.0, sections 2.2 and 4.3; md_check.c lists
 * them), independently of the generator that wrote it. */
#ifndef RTROTOR_TESTS_FMU_MD_CHECK_H
#define RTROTOR_TESTS_FMU_MD_CHECK_H

#include <stddef.h>

typedef enum { MD_REAL, MD_INTEGER, MD_BOOLEAN, MD_STRING, MD_ENUMERATION } md_type_t;

#define MD_MAX_VARS 256

typedef struct {
    char name[64];
    unsigned vr;
    md_type_t type;
    char causality[64], variability[64], initial[64];
    char unit[64];
    int has_start, has_min, has_max;
    double start, min, max;
} md_var_t;

typedef struct {
    char guid[80];
    char model_identifier[64];
    double step_size; /* DefaultExperiment stepSize, 0 if none */
    unsigned n_vars;
    md_var_t var[MD_MAX_VARS];
    unsigned n_outputs;
    unsigned output[MD_MAX_VARS]; /* indices into var[], ModelStructure/Outputs order */
} md_t;

/* Parse xml[0..len) and check it. Returns the number of rules broken (0:
 * none), each as one line "rule: detail" in err (truncated to err_n). */
int md_check(const char *xml, size_t len, md_t *md, char *err, size_t err_n);

/* The same for a file (a file that cannot be read counts as one). */
int md_check_file(const char *path, md_t *md, char *err, size_t err_n);

/* The variable called name, or NULL. */
const md_var_t *md_find(const md_t *md, const char *name);

#endif
