/*
 * castfmu's C master: runs Casting.fmu or Bifilm.fmu through the FMI 2.0 co-simulation
 * interface the way a C or C++ master does, from the FMU's shared library loaded with
 * dlopen. One translation unit with the standard's fmi2Functions.h and castfmu's
 * generated castfmu_fmi2.h: every exported function is declared by both, so a
 * signature of the FMUs that differs from the standard's does not compile.
 *
 *   c_master FMU_DIR STEP_SIZE [NAME=VALUE]...
 *
 * FMU_DIR is an unzipped FMU (modelDescription.xml, binaries/linux64/<id>.so). The
 * master reads the model identifier, the GUID and the variables from
 * modelDescription.xml, instantiates with a logger, sets each NAME=VALUE parameter
 * (Real, Integer or Boolean: true/false), sets up, initialises and takes 10
 * communication steps of STEP_SIZE from t = 0, saving the FMU state after step 5
 * (fmi2GetFMUstate and its serialized form). It then restores the saved state and
 * repeats steps 6 to 10 ("replay"), and again from the deserialized copy
 * ("deserialized"); frees the states, terminates, frees the instance, unloads.
 *
 * Output (stdout), one line per output variable and point, in modelDescription order:
 *   PHASE STEP NAME VALUE
 * PHASE is init (STEP 0, after fmi2ExitInitializationMode), run, replay or deserialized;
 * a Real VALUE is its IEEE 754 bit pattern in 16 hex digits (exact, and the same text
 * in every language), an Integer or Boolean its decimal value. Log messages go to
 * stderr. Any status other than fmi2OK ends the run with exit code 1.
 *
 * The modelDescription.xml reader is minimal and made for the writer of castfmu-fmi2
 * (attributes in double quotes, entities escaped): it is not a general XML parser.
 */
#define _POSIX_C_SOURCE 200809L

#include <dlfcn.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "castfmu_fmi2.h"

#define STEPS 10
#define SAVE_AFTER 5

/* ---------------------------------------------------------------- failures */

static void die(const char *format, ...) {
    va_list ap;
    va_start(ap, format);
    fputs("c_master: ", stderr);
    vfprintf(stderr, format, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(1);
}

static const char *status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
    }
    return "(not an fmi2Status)";
}

static void check(fmi2Status s, const char *call) {
    if (s != fmi2OK) die("%s returned %s", call, status_name(s));
}

/* ---------------------------------------------------------------- logger */

/* The master's logger: a printf-like variadic function (fmi2CallbackLogger). */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    unsigned *count = env;
    va_start(ap, message);
    fprintf(stderr, "[%s] %s %s: ", instance ? instance : "?", status_name(status),
            category ? category : "?");
    vfprintf(stderr, message, ap);
    fputc('\n', stderr);
    va_end(ap);
    if (count) ++*count;
}

/* ---------------------------------------------------------------- modelDescription.xml */

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text;
    long n;
    if (!f) die("cannot open %s", path);
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0)
        die("cannot read %s", path);
    text = malloc((size_t)n + 1);
    if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) die("cannot read %s", path);
    text[n] = '\0';
    fclose(f);
    return text;
}

/* The value of attribute `name` of the element starting at `element` (its `<`), with
 * the five XML entities decoded; NULL when the element has no such attribute. */
static char *attribute(const char *element, const char *name) {
    const char *end = strchr(element, '>');
    size_t len = strlen(name);
    const char *p;
    for (p = element; end && p < end; ++p) {
        if ((p[0] == ' ' || p[0] == '\n' || p[0] == '\t' || p[0] == '\r') &&
            strncmp(p + 1, name, len) == 0 && p[len + 1] == '=' && p[len + 2] == '"') {
            const char *v = p + len + 3;
            const char *close = strchr(v, '"');
            char *out, *o;
            if (!close) die("unterminated attribute %s", name);
            out = o = malloc((size_t)(close - v) + 1);
            if (!out) die("out of memory");
            while (v < close) {
                static const char *const entity[5][2] = {
                    {"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}};
                int k, matched = 0;
                for (k = 0; k < 5 && *v == '&'; ++k) {
                    size_t n = strlen(entity[k][0]);
                    if (strncmp(v, entity[k][0], n) == 0) {
                        *o++ = entity[k][1][0];
                        v += n;
                        matched = 1;
                        break;
                    }
                }
                if (!matched) *o++ = *v++;
            }
            *o = '\0';
            return out;
        }
    }
    return NULL;
}

static char *required_attribute(const char *element, const char *name) {
    char *v = attribute(element, name);
    if (!v) die("modelDescription.xml: an element has no %s attribute", name);
    return v;
}

static const char *required_element(const char *xml, const char *tag) {
    const char *e = strstr(xml, tag);
    if (!e) die("modelDescription.xml has no %s element", tag);
    return e;
}

enum kind { REAL, INTEGER, BOOLEAN, OTHER };

struct variable {
    char *name;
    fmi2ValueReference vr;
    enum kind kind;
    int output;
};

struct model {
    char *identifier;
    char *guid;
    struct variable *vars;
    size_t n;
};

static enum kind kind_of(const char *type_element) {
    if (strncmp(type_element, "<Real", 5) == 0) return REAL;
    if (strncmp(type_element, "<Integer", 8) == 0) return INTEGER;
    if (strncmp(type_element, "<Boolean", 8) == 0) return BOOLEAN;
    return OTHER; /* String, Enumeration: not read or set here */
}

static struct model read_model(const char *fmu_dir) {
    struct model m;
    size_t cap = 0;
    char path[4096];
    char *xml;
    const char *p;
    snprintf(path, sizeof path, "%s/modelDescription.xml", fmu_dir);
    xml = read_file(path);
    m.guid = required_attribute(required_element(xml, "<fmiModelDescription"), "guid");
    m.identifier = required_attribute(required_element(xml, "<CoSimulation"), "modelIdentifier");
    m.vars = NULL;
    m.n = 0;
    for (p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        struct variable v;
        char *vr = required_attribute(p, "valueReference");
        char *causality = attribute(p, "causality");
        const char *type = strchr(strchr(p, '>') + 1, '<');
        v.name = required_attribute(p, "name");
        v.vr = (fmi2ValueReference)strtoul(vr, NULL, 10);
        v.kind = type ? kind_of(type) : OTHER;
        v.output = causality && strcmp(causality, "output") == 0;
        free(vr);
        free(causality);
        if (m.n == cap) {
            cap = cap ? 2 * cap : 256;
            m.vars = realloc(m.vars, cap * sizeof *m.vars);
            if (!m.vars) die("out of memory");
        }
        m.vars[m.n++] = v;
    }
    free(xml);
    return m;
}

static void free_model(struct model *m) {
    size_t i;
    for (i = 0; i < m->n; ++i) free(m->vars[i].name);
    free(m->vars);
    free(m->identifier);
    free(m->guid);
}

static const struct variable *find(const struct model *m, const char *name) {
    size_t i;
    for (i = 0; i < m->n; ++i)
        if (strcmp(m->vars[i].name, name) == 0) return &m->vars[i];
    die("the FMU declares no variable %s", name);
    return NULL;
}

/* ---------------------------------------------------------------- the library */

/* The functions used here, with the standard's types (fmi2FunctionTypes.h). */
struct api {
    void *handle;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *getReal;
    fmi2GetIntegerTYPE *getInteger;
    fmi2GetBooleanTYPE *getBoolean;
    fmi2SetRealTYPE *setReal;
    fmi2SetIntegerTYPE *setInteger;
    fmi2SetBooleanTYPE *setBoolean;
    fmi2GetFMUstateTYPE *getFMUstate;
    fmi2SetFMUstateTYPE *setFMUstate;
    fmi2FreeFMUstateTYPE *freeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *serializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *serializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *deSerializeFMUstate;
    fmi2DoStepTYPE *doStep;
};

static void *symbol(void *handle, const char *name) {
    void *f = dlsym(handle, name);
    if (!f) die("the library does not export %s", name);
    return f;
}

/* dlsym returns an object pointer; POSIX guarantees it converts to the function's. */
#define LOAD(member, name) (api.member = (name##TYPE *)symbol(api.handle, #name))

static struct api load(const char *fmu_dir, const char *identifier) {
    struct api api;
    char path[4096];
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", fmu_dir, identifier);
    api.handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!api.handle) die("dlopen %s: %s", path, dlerror());
    LOAD(instantiate, fmi2Instantiate);
    LOAD(freeInstance, fmi2FreeInstance);
    LOAD(setupExperiment, fmi2SetupExperiment);
    LOAD(enterInitializationMode, fmi2EnterInitializationMode);
    LOAD(exitInitializationMode, fmi2ExitInitializationMode);
    LOAD(terminate, fmi2Terminate);
    LOAD(getReal, fmi2GetReal);
    LOAD(getInteger, fmi2GetInteger);
    LOAD(getBoolean, fmi2GetBoolean);
    LOAD(setReal, fmi2SetReal);
    LOAD(setInteger, fmi2SetInteger);
    LOAD(setBoolean, fmi2SetBoolean);
    LOAD(getFMUstate, fmi2GetFMUstate);
    LOAD(setFMUstate, fmi2SetFMUstate);
    LOAD(freeFMUstate, fmi2FreeFMUstate);
    LOAD(serializedFMUstateSize, fmi2SerializedFMUstateSize);
    LOAD(serializeFMUstate, fmi2SerializeFMUstate);
    LOAD(deSerializeFMUstate, fmi2DeSerializeFMUstate);
    LOAD(doStep, fmi2DoStep);
    return api;
}

/* ---------------------------------------------------------------- parameters, outputs */

static void set_parameter(const struct api *api, fmi2Component c, const struct model *m,
                          const char *assignment) {
    char name[512];
    const char *eq = strchr(assignment, '=');
    const struct variable *v;
    char *end;
    if (!eq || (size_t)(eq - assignment) >= sizeof name) die("not NAME=VALUE: %s", assignment);
    memcpy(name, assignment, (size_t)(eq - assignment));
    name[eq - assignment] = '\0';
    v = find(m, name);
    if (v->kind == REAL) {
        fmi2Real x = strtod(eq + 1, &end);
        if (*end) die("%s: not a Real: %s", name, eq + 1);
        check(api->setReal(c, &v->vr, 1, &x), "fmi2SetReal");
    } else if (v->kind == INTEGER) {
        fmi2Integer x = (fmi2Integer)strtol(eq + 1, &end, 10);
        if (*end) die("%s: not an Integer: %s", name, eq + 1);
        check(api->setInteger(c, &v->vr, 1, &x), "fmi2SetInteger");
    } else if (v->kind == BOOLEAN) {
        fmi2Boolean x = strcmp(eq + 1, "true") == 0 ? fmi2True : fmi2False;
        if (!x && strcmp(eq + 1, "false") != 0) die("%s: not true or false: %s", name, eq + 1);
        check(api->setBoolean(c, &v->vr, 1, &x), "fmi2SetBoolean");
    } else {
        die("%s: only Real, Integer and Boolean parameters are set here", name);
    }
}

/* The outputs of one kind, gathered for one fmi2Get call. */
struct outputs {
    const struct variable **var;
    fmi2ValueReference *vr;
    size_t n;
};

static struct outputs outputs_of(const struct model *m, enum kind kind) {
    struct outputs o;
    size_t i;
    o.n = 0;
    o.var = malloc((m->n + 1) * sizeof *o.var);
    o.vr = malloc((m->n + 1) * sizeof *o.vr);
    if (!o.var || !o.vr) die("out of memory");
    for (i = 0; i < m->n; ++i)
        if (m->vars[i].output && m->vars[i].kind == kind) {
            o.var[o.n] = &m->vars[i];
            o.vr[o.n++] = m->vars[i].vr;
        }
    return o;
}

static void free_outputs(struct outputs *o) {
    free(o->var);
    free(o->vr);
}

struct run {
    const struct api *api;
    fmi2Component c;
    struct outputs real, integer, boolean;
    fmi2Real *real_values;
    fmi2Integer *int_values;
};

static void print_outputs(struct run *r, const char *phase, int step) {
    size_t i;
    if (r->real.n) check(r->api->getReal(r->c, r->real.vr, r->real.n, r->real_values), "fmi2GetReal");
    for (i = 0; i < r->real.n; ++i) {
        uint64_t bits;
        memcpy(&bits, &r->real_values[i], sizeof bits);
        printf("%s %d %s %016" PRIx64 "\n", phase, step, r->real.var[i]->name, bits);
    }
    if (r->integer.n)
        check(r->api->getInteger(r->c, r->integer.vr, r->integer.n, r->int_values), "fmi2GetInteger");
    for (i = 0; i < r->integer.n; ++i)
        printf("%s %d %s %d\n", phase, step, r->integer.var[i]->name, r->int_values[i]);
    if (r->boolean.n)
        check(r->api->getBoolean(r->c, r->boolean.vr, r->boolean.n, r->int_values), "fmi2GetBoolean");
    for (i = 0; i < r->boolean.n; ++i)
        printf("%s %d %s %d\n", phase, step, r->boolean.var[i]->name, r->int_values[i]);
}

static void steps(struct run *r, const char *phase, int first, int last, fmi2Real h) {
    int k;
    for (k = first; k <= last; ++k) {
        /* t = (k - 1) h exactly as the fmpy master computes it */
        check(r->api->doStep(r->c, (k - 1) * h, h, fmi2False), "fmi2DoStep");
        print_outputs(r, phase, k);
    }
}

/* ---------------------------------------------------------------- main */

int main(int argc, char **argv) {
    struct model m;
    struct api api;
    struct run r;
    fmi2CallbackFunctions callbacks;
    fmi2FMUstate saved = NULL, restored = NULL;
    fmi2Byte *serialized;
    size_t size = 0, most;
    unsigned messages = 0;
    char resources[4200];
    fmi2Real h;
    char *end;
    int i;

    if (argc < 3) die("usage: c_master FMU_DIR STEP_SIZE [NAME=VALUE]...");
    h = strtod(argv[2], &end);
    if (*end || !(h > 0)) die("STEP_SIZE must be a positive number: %s", argv[2]);

    m = read_model(argv[1]);
    api = load(argv[1], m.identifier);

    callbacks.logger = logger;
    callbacks.allocateMemory = calloc;
    callbacks.freeMemory = free;
    callbacks.stepFinished = NULL;
    callbacks.componentEnvironment = &messages;
    snprintf(resources, sizeof resources, "file://%s/resources", argv[1]);
    r.api = &api;
    r.c = api.instantiate("c_master", fmi2CoSimulation, m.guid, resources, &callbacks, fmi2False,
                          fmi2False);
    if (!r.c) die("fmi2Instantiate returned NULL");
    for (i = 3; i < argc; ++i) set_parameter(&api, r.c, &m, argv[i]);
    check(api.setupExperiment(r.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    check(api.enterInitializationMode(r.c), "fmi2EnterInitializationMode");
    check(api.exitInitializationMode(r.c), "fmi2ExitInitializationMode");

    r.real = outputs_of(&m, REAL);
    r.integer = outputs_of(&m, INTEGER);
    r.boolean = outputs_of(&m, BOOLEAN);
    most = r.integer.n > r.boolean.n ? r.integer.n : r.boolean.n;
    r.real_values = malloc((r.real.n + 1) * sizeof *r.real_values);
    r.int_values = malloc((most + 1) * sizeof *r.int_values);
    if (!r.real_values || !r.int_values) die("out of memory");

    print_outputs(&r, "init", 0);
    steps(&r, "run", 1, SAVE_AFTER, h);
    check(api.getFMUstate(r.c, &saved), "fmi2GetFMUstate");
    check(api.serializedFMUstateSize(r.c, saved, &size), "fmi2SerializedFMUstateSize");
    serialized = malloc(size);
    if (!serialized) die("out of memory");
    check(api.serializeFMUstate(r.c, saved, serialized, size), "fmi2SerializeFMUstate");
    steps(&r, "run", SAVE_AFTER + 1, STEPS, h);

    check(api.setFMUstate(r.c, saved), "fmi2SetFMUstate");
    steps(&r, "replay", SAVE_AFTER + 1, STEPS, h);

    check(api.deSerializeFMUstate(r.c, serialized, size, &restored), "fmi2DeSerializeFMUstate");
    check(api.setFMUstate(r.c, restored), "fmi2SetFMUstate");
    steps(&r, "deserialized", SAVE_AFTER + 1, STEPS, h);

    check(api.freeFMUstate(r.c, &saved), "fmi2FreeFMUstate");
    check(api.freeFMUstate(r.c, &restored), "fmi2FreeFMUstate");
    if (saved || restored) die("fmi2FreeFMUstate left the state pointer set");
    check(api.terminate(r.c), "fmi2Terminate");
    api.freeInstance(r.c);
    if (dlclose(api.handle) != 0) die("dlclose: %s", dlerror());

    fprintf(stderr, "c_master: %s, %lu serialized state bytes, %u log messages\n", m.identifier,
            (unsigned long)size, messages);
    free(serialized);
    free(r.real_values);
    free(r.int_values);
    free_outputs(&r.real);
    free_outputs(&r.integer);
    free_outputs(&r.boolean);
    free_model(&m);
    return fflush(stdout) == 0 ? 0 : 1;
}
