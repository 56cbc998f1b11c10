/* md_check.c - FMI 2.0 modelDescription.xml rules, checked on libxml2's
 * tree (see md_check.h). Written from the standard (FMI 2.0.x, 2.2 "FMI
 * Description Schema" and 4.3.1 "Co-Simulation FMU"), not from the
 * generator, for the elements and attributes this FMU uses:
 *
 *   root        fmiModelDescription, its attributes (fmiVersion "2.0",
 *               modelName, guid required), its children in the schema's
 *               order, each at most once, ModelVariables and ModelStructure
 *               required, CoSimulation or ModelExchange present
 *   CoSimulation  modelIdentifier required, a C identifier; the capability
 *               flags xs:boolean, maxOutputDerivativeOrder unsigned;
 *               canSerializeFMUstate only with canGetAndSetFMUstate
 *   units       Unit names unique and non-empty, one BaseUnit at most with
 *               integer exponents and real factor/offset, DisplayUnit names
 *               unique within their Unit; a list present is not empty
 *   types       SimpleType names unique, unlike any variable's, exactly one
 *               type element; an Enumeration has items with unique values
 *   LogCategories, DefaultExperiment  names unique; times and step real,
 *               stepSize > 0, stopTime >= startTime
 *   ScalarVariable  name unique and non-empty, valueReference an unsigned
 *               integer unique within its base type (Real, Integer with
 *               Enumeration, Boolean, String: this FMU declares no
 *               aliases), causality and variability from their lists and
 *               an allowed pair (the table of 2.2.7), initial allowed for
 *               the pair (and never for inputs and the independent
 *               variable), start required or forbidden as 2.2.7 says, only
 *               Real continuous, exactly one type element with the
 *               attributes of its type, unit and displayUnit defined,
 *               declaredType defined and of the same type (required for
 *               Enumeration), min <= start <= max, an enumeration start
 *               among its items; no Model-Exchange-only attributes in a
 *               Co-Simulation-only FMU
 *   ModelStructure  Outputs lists every output once and nothing else;
 *               InitialUnknowns is exactly the set 2.2.8 prescribes, in
 *               index order; Derivatives refer to variables with a
 *               derivative attribute; indices in range; dependencies
 *               ascending, in range, and only on the knowns of the list
 *               (inputs, states, the independent variable; in
 *               InitialUnknowns also initial="exact" variables);
 *               dependenciesKind of the same length and allowed values. */
#include "md_check.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#define MAX_UNITS 32
#define MAX_DISPLAY 8
#define MAX_TYPES 32
#define MAX_ITEMS 64

typedef struct {
    char *err;
    size_t n, len;
    int count;
} rep_t;

typedef struct {
    char name[64];
    char display[MAX_DISPLAY][64];
    int n_display;
} unit_t;

typedef struct {
    char name[64];
    md_type_t kind;
    char unit[64];
    long item[MAX_ITEMS];
    int n_items;
} stype_t;

typedef struct {
    rep_t rep;
    md_t *md;
    int cosim_only;
    unit_t unit[MAX_UNITS];
    int n_units;
    stype_t type[MAX_TYPES];
    int n_types;
    long derivative[MD_MAX_VARS]; /* the derivative attribute (1-based), 0 none */
    int is_state[MD_MAX_VARS], is_derivative[MD_MAX_VARS];
} ctx_t;

static void bad(ctx_t *x, const xmlNode *node, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void bad(ctx_t *x, const xmlNode *node, const char *fmt, ...)
{
    rep_t *r = &x->rep;
    r->count++;
    if (r->err == NULL || r->len + 1 >= r->n)
        return;
    int k = snprintf(r->err + r->len, r->n - r->len, "line %d: ", node ? node->line : 0);
    if (k > 0)
        r->len = r->len + (size_t)k < r->n ? r->len + (size_t)k : r->n - 1;
    va_list ap;
    va_start(ap, fmt);
    k = vsnprintf(r->err + r->len, r->n - r->len, fmt, ap);
    va_end(ap);
    if (k > 0)
        r->len = r->len + (size_t)k < r->n ? r->len + (size_t)k : r->n - 1;
    if (r->len + 1 < r->n) {
        r->err[r->len++] = '\n';
        r->err[r->len] = '\0';
    }
}

/* ---------------------------------------------------------------------- */
/* Attributes and values */

static int is_elem(const xmlNode *n, const char *name)
{
    return n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

/* The attribute's value copied into buf; NULL if absent. */
static const char *attr(const xmlNode *n, const char *name, char *buf, size_t bn)
{
    xmlChar *v = xmlGetNoNsProp(n, (const xmlChar *)name);
    if (v == NULL)
        return NULL;
    snprintf(buf, bn, "%s", (const char *)v);
    xmlFree(v);
    return buf;
}

static void only_attrs(ctx_t *x, const xmlNode *n, const char *const *allowed)
{
    for (const xmlAttr *a = n->properties; a; a = a->next) {
        int ok = 0;
        for (const char *const *p = allowed; *p && !ok; p++)
            ok = strcmp((const char *)a->name, *p) == 0;
        if (!ok)
            bad(x, n, "attribute %s is not one of <%s>'s", (const char *)a->name,
                (const char *)n->name);
    }
}

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return *s != '\0' && !isspace((unsigned char)*s) && *end == '\0' && errno == 0;
}

static int parse_real(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return *s != '\0' && !isspace((unsigned char)*s) && *end == '\0' && errno == 0 && isfinite(*v);
}

/* xs:boolean */
static int parse_bool(const char *s, int *v)
{
    if (!strcmp(s, "true") || !strcmp(s, "1"))
        return *v = 1, 1;
    if (!strcmp(s, "false") || !strcmp(s, "0"))
        return *v = 0, 1;
    return 0;
}

static void want_bool(ctx_t *x, const xmlNode *n, const char *name, int *v)
{
    char b[32];
    *v = 0;
    if (attr(n, name, b, sizeof b) && !parse_bool(b, v))
        bad(x, n, "%s=\"%s\" is not an xs:boolean", name, b);
}

static int want_real(ctx_t *x, const xmlNode *n, const char *name, double *v)
{
    char b[64];
    if (attr(n, name, b, sizeof b) == NULL)
        return 0;
    if (parse_real(b, v))
        return 1;
    bad(x, n, "%s=\"%s\" is not a finite real number", name, b);
    return 0;
}

static int want_long(ctx_t *x, const xmlNode *n, const char *name, long *v)
{
    char b[64];
    if (attr(n, name, b, sizeof b) == NULL)
        return 0;
    if (parse_long(b, v))
        return 1;
    bad(x, n, "%s=\"%s\" is not an integer", name, b);
    return 0;
}

static int c_identifier(const char *s)
{
    if (!(isalpha((unsigned char)s[0]) || s[0] == '_'))
        return 0;
    for (; *s; s++)
        if (!(isalnum((unsigned char)*s) || *s == '_'))
            return 0;
    return 1;
}

/* ---------------------------------------------------------------------- */
/* Sections */

static void check_cosim(ctx_t *x, const xmlNode *n)
{
    static const char *const a[] = { "modelIdentifier",
                                     "needsExecutionTool",
                                     "canHandleVariableCommunicationStepSize",
                                     "canInterpolateInputs",
                                     "maxOutputDerivativeOrder",
                                     "canRunAsynchronuously",
                                     "canBeInstantiatedOnlyOncePerProcess",
                                     "canNotUseMemoryManagementFunctions",
                                     "canGetAndSetFMUstate",
                                     "canSerializeFMUstate",
                                     "providesDirectionalDerivative",
                                     NULL };
    only_attrs(x, n, a);
    char id[64];
    if (attr(n, "modelIdentifier", id, sizeof id) == NULL)
        bad(x, n, "CoSimulation: modelIdentifier is required");
    else if (!c_identifier(id))
        bad(x, n, "CoSimulation: modelIdentifier \"%s\" is not a C identifier", id);
    else
        snprintf(x->md->model_identifier, sizeof x->md->model_identifier, "%s", id);
    int v, get_set, serialize;
    for (const char *const *p = a + 1; *p; p++)
        if (strcmp(*p, "maxOutputDerivativeOrder") != 0)
            want_bool(x, n, *p, &v);
    want_bool(x, n, "canGetAndSetFMUstate", &get_set);
    want_bool(x, n, "canSerializeFMUstate", &serialize);
    if (serialize && !get_set)
        bad(x, n, "CoSimulation: canSerializeFMUstate needs canGetAndSetFMUstate");
    long order;
    if (want_long(x, n, "maxOutputDerivativeOrder", &order) && order < 0)
        bad(x, n, "CoSimulation: maxOutputDerivativeOrder must be unsigned");
    for (const xmlNode *c = n->children; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && !is_elem(c, "SourceFiles"))
            bad(x, c, "CoSimulation: unexpected element <%s>", (const char *)c->name);
}

static const unit_t *unit_find(const ctx_t *x, const char *name)
{
    for (int i = 0; i < x->n_units; i++)
        if (strcmp(x->unit[i].name, name) == 0)
            return &x->unit[i];
    return NULL;
}

static void check_units(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    static const char *const base[] = { "kg", "m",   "s",      "A",      "K", "mol",
                                        "cd", "rad", "factor", "offset", NULL };
    for (const xmlNode *u = n->children; u; u = u->next) {
        if (u->type != XML_ELEMENT_NODE)
            continue;
        if (!is_elem(u, "Unit")) {
            bad(x, u, "UnitDefinitions: unexpected element <%s>", (const char *)u->name);
            continue;
        }
        only_attrs(x, u, (const char *const[]){ "name", NULL });
        char name[64];
        if (attr(u, "name", name, sizeof name) == NULL || name[0] == '\0') {
            bad(x, u, "Unit: name is required");
            continue;
        }
        if (unit_find(x, name))
            bad(x, u, "Unit: name \"%s\" defined twice", name);
        if (x->n_units == MAX_UNITS) {
            bad(x, u, "Unit: more than %d units (this checker's limit)", MAX_UNITS);
            continue;
        }
        unit_t *ut = &x->unit[x->n_units++];
        memset(ut, 0, sizeof *ut);
        snprintf(ut->name, sizeof ut->name, "%s", name);
        int n_base = 0, seen_display = 0;
        for (const xmlNode *c = u->children; c; c = c->next) {
            if (c->type != XML_ELEMENT_NODE)
                continue;
            if (is_elem(c, "BaseUnit")) {
                if (n_base++ || seen_display)
                    bad(x, c, "Unit %s: one BaseUnit at most, before the DisplayUnits", name);
                only_attrs(x, c, base);
                long e;
                double d;
                for (int k = 0; k < 8; k++)
                    (void)want_long(x, c, base[k], &e);
                (void)want_real(x, c, "factor", &d);
                (void)want_real(x, c, "offset", &d);
            } else if (is_elem(c, "DisplayUnit")) {
                seen_display = 1;
                only_attrs(x, c, (const char *const[]){ "name", "factor", "offset", NULL });
                char dn[48];
                double d;
                if (attr(c, "name", dn, sizeof dn) == NULL || dn[0] == '\0') {
                    bad(x, c, "DisplayUnit of %s: name is required", name);
                    continue;
                }
                for (int k = 0; k < ut->n_display; k++)
                    if (strcmp(ut->display[k], dn) == 0)
                        bad(x, c, "DisplayUnit \"%s\" twice in unit %s", dn, name);
                if (ut->n_display < MAX_DISPLAY)
                    snprintf(ut->display[ut->n_display++], sizeof ut->display[0], "%s", dn);
                (void)want_real(x, c, "factor", &d);
                (void)want_real(x, c, "offset", &d);
            } else {
                bad(x, c, "Unit %s: unexpected element <%s>", name, (const char *)c->name);
            }
        }
    }
    if (x->n_units == 0)
        bad(x, n, "UnitDefinitions: present but empty");
}

static const char *const type_names[] = { "Real", "Integer", "Boolean", "String", "Enumeration" };

/* The one type element of n (ScalarVariable or SimpleType), or NULL. */
static const xmlNode *type_elem(ctx_t *x, const xmlNode *n, md_type_t *kind, int annotations_ok)
{
    const xmlNode *found = NULL;
    for (const xmlNode *c = n->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        int k = -1;
        for (int t = 0; t < 5; t++)
            if (is_elem(c, type_names[t]))
                k = t;
        if (k < 0) {
            if (!(annotations_ok && is_elem(c, "Annotations") && found))
                bad(x, c, "<%s>: unexpected element <%s>", (const char *)n->name,
                    (const char *)c->name);
            continue;
        }
        if (found)
            bad(x, c, "<%s>: more than one type element", (const char *)n->name);
        found = c;
        *kind = (md_type_t)k;
    }
    if (found == NULL)
        bad(x, n, "<%s>: no type element (Real, Integer, Boolean, String, Enumeration)",
            (const char *)n->name);
    return found;
}

static const stype_t *stype_find(const ctx_t *x, const char *name)
{
    for (int i = 0; i < x->n_types; i++)
        if (strcmp(x->type[i].name, name) == 0)
            return &x->type[i];
    return NULL;
}

static void check_types(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    for (const xmlNode *s = n->children; s; s = s->next) {
        if (s->type != XML_ELEMENT_NODE)
            continue;
        if (!is_elem(s, "SimpleType")) {
            bad(x, s, "TypeDefinitions: unexpected element <%s>", (const char *)s->name);
            continue;
        }
        only_attrs(x, s, (const char *const[]){ "name", "description", NULL });
        char name[64];
        if (attr(s, "name", name, sizeof name) == NULL || name[0] == '\0') {
            bad(x, s, "SimpleType: name is required");
            continue;
        }
        if (stype_find(x, name))
            bad(x, s, "SimpleType: name \"%s\" defined twice", name);
        md_type_t kind;
        const xmlNode *t = type_elem(x, s, &kind, 0);
        if (t == NULL || x->n_types == MAX_TYPES)
            continue;
        stype_t *st = &x->type[x->n_types++];
        memset(st, 0, sizeof *st);
        snprintf(st->name, sizeof st->name, "%s", name);
        st->kind = kind;
        if (kind == MD_REAL) {
            only_attrs(x, t,
                       (const char *const[]){ "quantity", "unit", "displayUnit", "relativeQuantity",
                                              "min", "max", "nominal", "unbounded", NULL });
            if (attr(t, "unit", st->unit, sizeof st->unit) && !unit_find(x, st->unit))
                bad(x, t, "SimpleType %s: unit \"%s\" is not defined", name, st->unit);
        } else if (kind == MD_INTEGER) {
            only_attrs(x, t, (const char *const[]){ "quantity", "min", "max", NULL });
        } else if (kind == MD_ENUMERATION) {
            only_attrs(x, t, (const char *const[]){ "quantity", "min", "max", NULL });
            for (const xmlNode *it = t->children; it; it = it->next) {
                if (it->type != XML_ELEMENT_NODE)
                    continue;
                long v;
                char in[64];
                if (!is_elem(it, "Item")) {
                    bad(x, it, "Enumeration %s: unexpected element <%s>", name,
                        (const char *)it->name);
                    continue;
                }
                only_attrs(x, it, (const char *const[]){ "name", "value", "description", NULL });
                if (attr(it, "name", in, sizeof in) == NULL || in[0] == '\0')
                    bad(x, it, "Enumeration %s: an Item without a name", name);
                if (!want_long(x, it, "value", &v)) {
                    bad(x, it, "Enumeration %s: Item value is required", name);
                    continue;
                }
                for (int k = 0; k < st->n_items; k++)
                    if (st->item[k] == v)
                        bad(x, it, "Enumeration %s: item value %ld twice", name, v);
                if (st->n_items < MAX_ITEMS)
                    st->item[st->n_items++] = v;
            }
            if (st->n_items == 0)
                bad(x, t, "Enumeration %s: no Item", name);
        } else {
            only_attrs(x, t, (const char *const[]){ NULL });
        }
    }
    if (x->n_types == 0)
        bad(x, n, "TypeDefinitions: present but empty");
}

static void check_log_categories(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    char names[32][64];
    int k = 0;
    for (const xmlNode *c = n->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (!is_elem(c, "Category")) {
            bad(x, c, "LogCategories: unexpected element <%s>", (const char *)c->name);
            continue;
        }
        only_attrs(x, c, (const char *const[]){ "name", "description", NULL });
        char nm[64];
        if (attr(c, "name", nm, sizeof nm) == NULL || nm[0] == '\0') {
            bad(x, c, "Category: name is required");
            continue;
        }
        for (int j = 0; j < k; j++)
            if (strcmp(names[j], nm) == 0)
                bad(x, c, "Category \"%s\" twice", nm);
        if (k < 32)
            snprintf(names[k++], sizeof names[0], "%s", nm);
    }
    if (k == 0)
        bad(x, n, "LogCategories: present but empty");
}

static void check_default_experiment(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n,
               (const char *const[]){ "startTime", "stopTime", "tolerance", "stepSize", NULL });
    double t0 = 0.0, t1 = 0.0, tol, h;
    const int has0 = want_real(x, n, "startTime", &t0), has1 = want_real(x, n, "stopTime", &t1);
    if (has0 && has1 && t1 < t0)
        bad(x, n, "DefaultExperiment: stopTime %g before startTime %g", t1, t0);
    if (want_real(x, n, "tolerance", &tol) && !(tol > 0.0))
        bad(x, n, "DefaultExperiment: tolerance must be > 0");
    if (want_real(x, n, "stepSize", &h)) {
        if (!(h > 0.0))
            bad(x, n, "DefaultExperiment: stepSize must be > 0");
        x->md->step_size = h;
    }
}

/* ---------------------------------------------------------------------- */
/* ModelVariables */

static const char *const causalities[] = { "parameter", "calculatedParameter", "input", "output",
                                           "local",     "independent" };
static const char *const variabilities[] = { "constant", "fixed", "tunable", "discrete",
                                             "continuous" };

/* FMI 2.0 2.2.7: the variability/causality pairs allowed ('-': not), and
 * for each the class of `initial`: 'A' exact only (default exact), 'B'
 * approx or calculated (default calculated), 'C' exact, approx or
 * calculated (default calculated), 'D' and 'E' no initial at all. */
static const char initial_class[5][7] = {
    /* parameter, calculatedParameter, input, output, local, independent */
    { '-', '-', '-', 'A', 'A', '-' }, /* constant */
    { 'A', 'B', '-', '-', 'B', '-' }, /* fixed */
    { 'A', 'B', '-', '-', 'B', '-' }, /* tunable */
    { '-', '-', 'D', 'C', 'C', '-' }, /* discrete */
    { '-', '-', 'D', 'C', 'C', 'E' }, /* continuous */
};

static int index_of(const char *const *list, int n, const char *s)
{
    for (int i = 0; i < n; i++)
        if (strcmp(list[i], s) == 0)
            return i;
    return -1;
}

static void check_type_attrs(ctx_t *x, const xmlNode *t, md_var_t *v, long *derivative)
{
    static const char *const real_a[] = {
        "declaredType", "quantity",  "unit",  "displayUnit", "relativeQuantity", "min", "max",
        "nominal",      "unbounded", "start", "derivative",  "reinit",           NULL
    };
    static const char *const int_a[] = { "declaredType", "quantity", "min", "max", "start", NULL };
    static const char *const bool_a[] = { "declaredType", "start", NULL };
    static const char *const enum_a[] = { "declaredType", "quantity", "min", "max", "start", NULL };
    const char *const *allowed = v->type == MD_REAL          ? real_a
                                 : v->type == MD_INTEGER     ? int_a
                                 : v->type == MD_ENUMERATION ? enum_a
                                                             : bool_a;
    only_attrs(x, t, allowed);
    char b[64];
    const stype_t *st = NULL;
    if (attr(t, "declaredType", b, sizeof b)) {
        st = stype_find(x, b);
        if (st == NULL)
            bad(x, t, "%s: declaredType \"%s\" is not a SimpleType", v->name, b);
        else if (st->kind != v->type)
            bad(x, t, "%s: declaredType \"%s\" is a %s, the variable a %s", v->name, b,
                type_names[st->kind], type_names[v->type]);
    } else if (v->type == MD_ENUMERATION) {
        bad(x, t, "%s: an Enumeration needs a declaredType", v->name);
    }
    if (v->type == MD_REAL) {
        if (attr(t, "unit", v->unit, sizeof v->unit) == NULL && st)
            snprintf(v->unit, sizeof v->unit, "%s", st->unit);
        const unit_t *u = v->unit[0] ? unit_find(x, v->unit) : NULL;
        if (v->unit[0] && u == NULL)
            bad(x, t, "%s: unit \"%s\" is not defined in UnitDefinitions", v->name, v->unit);
        if (attr(t, "displayUnit", b, sizeof b)) {
            int found = 0;
            for (int k = 0; u && k < u->n_display; k++)
                found |= strcmp(u->display[k], b) == 0;
            if (!found)
                bad(x, t, "%s: displayUnit \"%s\" is not a DisplayUnit of its unit", v->name, b);
        }
        if (attr(t, "reinit", b, sizeof b) && x->cosim_only)
            bad(x, t, "%s: reinit is for Model Exchange only", v->name);
        if (want_long(x, t, "derivative", derivative) &&
            (*derivative < 1 || *derivative > MD_MAX_VARS))
            bad(x, t, "%s: derivative=\"%ld\" is no ScalarVariable index", v->name, *derivative);
    }
    if (v->type == MD_REAL || v->type == MD_INTEGER || v->type == MD_ENUMERATION) {
        long l;
        if (v->type == MD_REAL) {
            v->has_min = want_real(x, t, "min", &v->min);
            v->has_max = want_real(x, t, "max", &v->max);
            v->has_start = want_real(x, t, "start", &v->start);
        } else {
            if ((v->has_min = want_long(x, t, "min", &l)))
                v->min = (double)l;
            if ((v->has_max = want_long(x, t, "max", &l)))
                v->max = (double)l;
            if ((v->has_start = want_long(x, t, "start", &l)))
                v->start = (double)l;
        }
        if (v->has_min && v->has_max && v->min > v->max)
            bad(x, t, "%s: min %g > max %g", v->name, v->min, v->max);
        if (v->has_start &&
            ((v->has_min && v->start < v->min) || (v->has_max && v->start > v->max)))
            bad(x, t, "%s: start %g outside min..max", v->name, v->start);
        if (v->type == MD_ENUMERATION && v->has_start && st && st->kind == MD_ENUMERATION) {
            int found = 0;
            for (int k = 0; k < st->n_items; k++)
                found |= st->item[k] == (long)v->start;
            if (!found)
                bad(x, t, "%s: start %g is not an item of %s", v->name, v->start, st->name);
        }
    } else {
        v->has_start = attr(t, "start", b, sizeof b) != NULL;
        int bv;
        if (v->type == MD_BOOLEAN && v->has_start && !parse_bool(b, &bv))
            bad(x, t, "%s: start \"%s\" is not an xs:boolean", v->name, b);
    }
}

static void check_variable(ctx_t *x, const xmlNode *n, md_var_t *v, long *derivative)
{
    only_attrs(x, n,
               (const char *const[]){ "name", "valueReference", "description", "causality",
                                      "variability", "initial",
                                      "canHandleMultipleSetPerTimeInstant", NULL });
    char b[64];
    if (attr(n, "name", v->name, sizeof v->name) == NULL || v->name[0] == '\0')
        bad(x, n, "ScalarVariable: name is required");
    long vr;
    if (!want_long(x, n, "valueReference", &vr))
        bad(x, n, "%s: valueReference is required", v->name);
    else if (vr < 0 || vr > 4294967295L)
        bad(x, n, "%s: valueReference %ld is not an unsigned int", v->name, vr);
    else
        v->vr = (unsigned)vr;
    snprintf(v->causality, sizeof v->causality, "%s",
             attr(n, "causality", b, sizeof b) ? b : "local");
    snprintf(v->variability, sizeof v->variability, "%s",
             attr(n, "variability", b, sizeof b) ? b : "continuous");
    const int ci = index_of(causalities, 6, v->causality);
    const int vi = index_of(variabilities, 5, v->variability);
    if (ci < 0)
        bad(x, n, "%s: causality \"%s\" is not one of FMI 2.0's", v->name, v->causality);
    if (vi < 0)
        bad(x, n, "%s: variability \"%s\" is not one of FMI 2.0's", v->name, v->variability);
    if (attr(n, "canHandleMultipleSetPerTimeInstant", b, sizeof b) && x->cosim_only)
        bad(x, n, "%s: canHandleMultipleSetPerTimeInstant is for Model Exchange only", v->name);
    md_type_t kind = MD_REAL;
    const xmlNode *t = type_elem(x, n, &kind, 1);
    v->type = kind;
    if (t)
        check_type_attrs(x, t, v, derivative);
    if (t && kind != MD_REAL && vi == 4)
        bad(x, n, "%s: only a Real can be continuous (give the %s a variability)", v->name,
            type_names[kind]);
    if (ci < 0 || vi < 0)
        return;
    const char cls = initial_class[vi][ci];
    if (cls == '-') {
        bad(x, n, "%s: causality %s with variability %s is not allowed", v->name, v->causality,
            v->variability);
        return;
    }
    const int has_initial = attr(n, "initial", b, sizeof b) != NULL;
    if (has_initial) {
        const int ok = (cls == 'A' && !strcmp(b, "exact")) ||
                       (cls == 'B' && (!strcmp(b, "approx") || !strcmp(b, "calculated"))) ||
                       (cls == 'C' &&
                        (!strcmp(b, "exact") || !strcmp(b, "approx") || !strcmp(b, "calculated")));
        if (!ok)
            bad(x, n, "%s: initial=\"%s\" is not allowed for a %s %s", v->name, b, v->variability,
                v->causality);
        snprintf(v->initial, sizeof v->initial, "%s", b);
    } else {
        snprintf(v->initial, sizeof v->initial, "%s",
                 cls == 'A'                   ? "exact"
                 : (cls == 'B' || cls == 'C') ? "calculated"
                                              : "");
    }
    const int needs_start = !strcmp(v->initial, "exact") || !strcmp(v->initial, "approx") ||
                            ci == 2 || ci == 0 || vi == 0;
    const int no_start = !strcmp(v->initial, "calculated") || ci == 5;
    if (t && needs_start && !v->has_start)
        bad(x, n, "%s: a start value is required (%s %s, initial %s)", v->name, v->variability,
            v->causality, v->initial[0] ? v->initial : "none");
    if (t && no_start && v->has_start)
        bad(x, n, "%s: a start value is not allowed (%s %s, initial %s)", v->name, v->variability,
            v->causality, v->initial[0] ? v->initial : "none");
    if (ci == 5 && kind != MD_REAL)
        bad(x, n, "%s: the independent variable must be a Real", v->name);
}

/* Value references: unique within Real, Integer+Enumeration, Boolean, String. */
static int vr_class(md_type_t t)
{
    return t == MD_ENUMERATION ? MD_INTEGER : (int)t;
}

static void check_variables(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    md_t *md = x->md;
    int independents = 0;
    for (const xmlNode *c = n->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (!is_elem(c, "ScalarVariable")) {
            bad(x, c, "ModelVariables: unexpected element <%s>", (const char *)c->name);
            continue;
        }
        if (md->n_vars == MD_MAX_VARS) {
            bad(x, c, "more than %d variables (this checker's limit)", MD_MAX_VARS);
            break;
        }
        md_var_t *v = &md->var[md->n_vars];
        memset(v, 0, sizeof *v);
        long der = 0;
        check_variable(x, c, v, &der);
        x->derivative[md->n_vars] = der;
        for (unsigned k = 0; k < md->n_vars; k++) {
            if (strcmp(md->var[k].name, v->name) == 0)
                bad(x, c, "variable name \"%s\" twice", v->name);
            if (vr_class(md->var[k].type) == vr_class(v->type) && md->var[k].vr == v->vr)
                bad(x, c, "%s: valueReference %u already %s's (%s)", v->name, v->vr,
                    md->var[k].name, type_names[vr_class(v->type)]);
        }
        if (stype_find(x, v->name))
            bad(x, c, "%s: a variable may not have a SimpleType's name", v->name);
        independents += strcmp(v->causality, "independent") == 0;
        md->n_vars++;
    }
    if (independents > 1)
        bad(x, n, "more than one independent variable");
    for (unsigned k = 0; k < md->n_vars; k++)
        if (x->derivative[k] > (long)md->n_vars)
            bad(x, n, "%s: derivative=\"%ld\" is no ScalarVariable index", md->var[k].name,
                x->derivative[k]);
}

/* ---------------------------------------------------------------------- */
/* ModelStructure */

typedef enum { LIST_OUTPUTS, LIST_DERIVATIVES, LIST_INITIAL } list_t;

static int is_known(const ctx_t *x, list_t list, unsigned k)
{
    const md_var_t *v = &x->md->var[k];
    if (!strcmp(v->causality, "input") || !strcmp(v->causality, "independent"))
        return 1;
    if (list == LIST_INITIAL)
        return !strcmp(v->initial, "exact");
    return x->is_state[k];
}

/* One list: the indices (0-based) in order into idx[], their count. */
static unsigned check_list(ctx_t *x, const xmlNode *n, list_t list, unsigned *idx)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    const unsigned nv = x->md->n_vars;
    unsigned count = 0;
    for (const xmlNode *u = n->children; u; u = u->next) {
        if (u->type != XML_ELEMENT_NODE)
            continue;
        if (!is_elem(u, "Unknown")) {
            bad(x, u, "<%s>: unexpected element <%s>", (const char *)n->name,
                (const char *)u->name);
            continue;
        }
        only_attrs(x, u,
                   (const char *const[]){ "index", "dependencies", "dependenciesKind", NULL });
        long i;
        if (!want_long(x, u, "index", &i) || i < 1 || i > (long)nv) {
            bad(x, u, "<%s>: an Unknown needs an index 1..%u", (const char *)n->name, nv);
            continue;
        }
        for (unsigned k = 0; k < count; k++)
            if (idx[k] == (unsigned)(i - 1))
                bad(x, u, "<%s>: index %ld twice", (const char *)n->name, i);
        if (count < MD_MAX_VARS)
            idx[count++] = (unsigned)(i - 1);
        char deps[4096], kinds[4096];
        const int has_deps = attr(u, "dependencies", deps, sizeof deps) != NULL;
        const int has_kinds = attr(u, "dependenciesKind", kinds, sizeof kinds) != NULL;
        if (has_kinds && !has_deps)
            bad(x, u, "Unknown %ld: dependenciesKind without dependencies", i);
        int n_deps = 0, n_kinds = 0;
        long last = 0;
        for (char *save = NULL, *tok = has_deps ? strtok_r(deps, " \t\n", &save) : NULL; tok;
             tok = strtok_r(NULL, " \t\n", &save)) {
            long d;
            n_deps++;
            if (!parse_long(tok, &d) || d < 1 || d > (long)nv) {
                bad(x, u, "Unknown %ld: dependency \"%s\" is no index 1..%u", i, tok, nv);
                continue;
            }
            if (d <= last)
                bad(x, u, "Unknown %ld: dependencies not in ascending order", i);
            last = d;
            if (!is_known(x, list, (unsigned)(d - 1)))
                bad(x, u, "Unknown %ld: depends on %s, which is not a known of this list", i,
                    x->md->var[d - 1].name);
        }
        static const char *const kind_all[] = { "dependent", "constant", "fixed", "tunable",
                                                "discrete" };
        for (char *save = NULL, *tok = has_kinds ? strtok_r(kinds, " \t\n", &save) : NULL; tok;
             tok = strtok_r(NULL, " \t\n", &save)) {
            n_kinds++;
            const int ki = index_of(kind_all, 5, tok);
            if (ki < 0 || (list == LIST_INITIAL && ki > 1))
                bad(x, u, "Unknown %ld: dependenciesKind \"%s\" not allowed here", i, tok);
        }
        if (has_kinds && n_kinds != n_deps)
            bad(x, u, "Unknown %ld: %d dependencies but %d dependenciesKind", i, n_deps, n_kinds);
    }
    return count;
}

static void check_structure(ctx_t *x, const xmlNode *n)
{
    only_attrs(x, n, (const char *const[]){ NULL });
    md_t *md = x->md;
    static const char *const order[] = { "Outputs", "Derivatives", "InitialUnknowns" };
    const xmlNode *list[3] = { NULL, NULL, NULL };
    int last = -1;
    for (const xmlNode *c = n->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        const int k = index_of(order, 3, (const char *)c->name);
        if (k < 0) {
            bad(x, c, "ModelStructure: unexpected element <%s>", (const char *)c->name);
            continue;
        }
        if (k <= last)
            bad(x, c, "ModelStructure: <%s> out of order or twice", (const char *)c->name);
        last = k;
        list[k] = c;
    }
    /* Derivatives first: they define the states, knowns of the others */
    static unsigned idx[MD_MAX_VARS];
    if (list[1]) {
        const unsigned nd = check_list(x, list[1], LIST_DERIVATIVES, idx);
        for (unsigned k = 0; k < nd; k++) {
            const long s = x->derivative[idx[k]];
            if (md->var[idx[k]].type != MD_REAL || s < 1)
                bad(x, list[1], "Derivatives: %s has no derivative attribute",
                    md->var[idx[k]].name);
            else {
                x->is_derivative[idx[k]] = 1;
                x->is_state[s - 1] = 1;
            }
        }
    }
    md->n_outputs = list[0] ? check_list(x, list[0], LIST_OUTPUTS, md->output) : 0;
    int listed[MD_MAX_VARS] = { 0 };
    for (unsigned k = 0; k < md->n_outputs; k++) {
        listed[md->output[k]] = 1;
        if (strcmp(md->var[md->output[k]].causality, "output") != 0)
            bad(x, list[0], "Outputs: %s is not an output", md->var[md->output[k]].name);
    }
    for (unsigned k = 0; k < md->n_vars; k++)
        if (!strcmp(md->var[k].causality, "output") && !listed[k])
            bad(x, list[0] ? list[0] : n, "Outputs: output %s is not listed", md->var[k].name);
    /* InitialUnknowns: exactly these, in index order (2.2.8) */
    const unsigned ni = list[2] ? check_list(x, list[2], LIST_INITIAL, idx) : 0;
    int want[MD_MAX_VARS] = { 0 }, got[MD_MAX_VARS] = { 0 };
    for (unsigned k = 0; k < md->n_vars; k++) {
        const md_var_t *v = &md->var[k];
        const int calc = !strcmp(v->initial, "approx") || !strcmp(v->initial, "calculated");
        want[k] = (!strcmp(v->causality, "output") && calc) ||
                  !strcmp(v->causality, "calculatedParameter") ||
                  ((x->is_state[k] || x->is_derivative[k]) && calc);
    }
    for (unsigned k = 0; k < ni; k++) {
        got[idx[k]] = 1;
        if (k > 0 && idx[k] < idx[k - 1])
            bad(x, list[2], "InitialUnknowns: not in ScalarVariable index order at %s",
                md->var[idx[k]].name);
    }
    for (unsigned k = 0; k < md->n_vars; k++) {
        if (want[k] && !got[k])
            bad(x, list[2] ? list[2] : n, "InitialUnknowns: %s (%s, initial %s) is missing",
                md->var[k].name, md->var[k].causality, md->var[k].initial);
        if (got[k] && !want[k])
            bad(x, list[2], "InitialUnknowns: %s (%s, initial %s) does not belong there",
                md->var[k].name, md->var[k].causality, md->var[k].initial);
    }
}

/* ---------------------------------------------------------------------- */

static void check_root(ctx_t *x, const xmlNode *root)
{
    if (root == NULL || !is_elem(root, "fmiModelDescription")) {
        bad(x, root, "the root element is not <fmiModelDescription>");
        return;
    }
    only_attrs(x, root,
               (const char *const[]){ "fmiVersion", "modelName", "guid", "description", "author",
                                      "version", "copyright", "license", "generationTool",
                                      "generationDateAndTime", "variableNamingConvention",
                                      "numberOfEventIndicators", NULL });
    char b[128];
    if (attr(root, "fmiVersion", b, sizeof b) == NULL || strcmp(b, "2.0") != 0)
        bad(x, root, "fmiVersion must be \"2.0\"");
    if (attr(root, "modelName", b, sizeof b) == NULL || b[0] == '\0')
        bad(x, root, "modelName is required");
    if (attr(root, "guid", x->md->guid, sizeof x->md->guid) == NULL || x->md->guid[0] == '\0')
        bad(x, root, "guid is required");
    if (attr(root, "variableNamingConvention", b, sizeof b) && strcmp(b, "flat") != 0 &&
        strcmp(b, "structured") != 0)
        bad(x, root, "variableNamingConvention \"%s\" is neither flat nor structured", b);
    long nei;
    if (want_long(x, root, "numberOfEventIndicators", &nei) && nei < 0)
        bad(x, root, "numberOfEventIndicators must be unsigned");

    static const char *const order[] = { "ModelExchange",     "CoSimulation",   "UnitDefinitions",
                                         "TypeDefinitions",   "LogCategories",  "DefaultExperiment",
                                         "VendorAnnotations", "ModelVariables", "ModelStructure" };
    const xmlNode *sec[9] = { NULL };
    int last = -1;
    for (const xmlNode *c = root->children; c; c = c->next) {
        if (c->type == XML_TEXT_NODE && !xmlIsBlankNode(c))
            bad(x, c, "text outside the elements");
        if (c->type != XML_ELEMENT_NODE)
            continue;
        const int k = index_of(order, 9, (const char *)c->name);
        if (k < 0) {
            bad(x, c, "<fmiModelDescription>: unexpected element <%s>", (const char *)c->name);
            continue;
        }
        if (k <= last)
            bad(x, c, "<%s> out of the schema's order or twice", (const char *)c->name);
        last = k;
        sec[k] = c;
    }
    if (!sec[0] && !sec[1])
        bad(x, root, "neither <ModelExchange> nor <CoSimulation>");
    x->cosim_only = sec[1] && !sec[0];
    if (!sec[7])
        bad(x, root, "<ModelVariables> is required");
    if (!sec[8])
        bad(x, root, "<ModelStructure> is required");
    if (sec[1])
        check_cosim(x, sec[1]);
    if (sec[2])
        check_units(x, sec[2]);
    if (sec[3])
        check_types(x, sec[3]);
    if (sec[4])
        check_log_categories(x, sec[4]);
    if (sec[5])
        check_default_experiment(x, sec[5]);
    if (sec[7])
        check_variables(x, sec[7]);
    if (sec[7] && sec[8])
        check_structure(x, sec[8]);
}

int md_check(const char *xml, size_t len, md_t *md, char *err, size_t err_n)
{
    static ctx_t x; /* 70 KB: the test is single-threaded */
    memset(&x, 0, sizeof x);
    memset(md, 0, sizeof *md);
    x.md = md;
    x.rep.err = err;
    x.rep.n = err_n;
    if (err && err_n)
        err[0] = '\0';
    xmlDoc *doc = xmlReadMemory(xml, (int)len, "modelDescription.xml", NULL,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (doc == NULL) {
        const xmlError *e = xmlGetLastError();
        bad(&x, NULL, "not well-formed XML: %s", e && e->message ? e->message : "?");
        return x.rep.count;
    }
    check_root(&x, xmlDocGetRootElement(doc));
    xmlFreeDoc(doc);
    return x.rep.count;
}

int md_check_file(const char *path, md_t *md, char *err, size_t err_n)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        snprintf(err, err_n, "%s: %s\n", path, strerror(errno));
        return 1;
    }
    static char buf[1 << 20];
    const size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    return md_check(buf, n, md, err, err_n);
}

const md_var_t *md_find(const md_t *md, const char *name)
{
    for (unsigned i = 0; i < md->n_vars; i++)
        if (strcmp(md->var[i].name, name) == 0)
            return &md->var[i];
    return NULL;
}
