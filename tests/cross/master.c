/* A minimal FMI 2.0 / 3.0 master for the cross-platform bit-identity tests (tests/cross).
 *
 * The same source is built natively for Linux (gcc), for Windows (x86_64-w64-mingw32-gcc, run
 * under wine) and for aarch64 Linux (run under qemu-user). It loads one or more FMU binaries,
 * runs a fixed-step simulation described by a plan file (written by tests/cross/plan.py from the
 * modelDescription.xml files) and prints every output of every FMU at every step as the hex bits
 * of the double, so two platforms' runs are compared byte for byte with cmp.
 *
 * Plan (whitespace-separated tokens, one record a line):
 *   fmu <fmi 2|3> <CS|ME> <library> <guid/token> <n_states> <resource URI or ->
 *   out <fmu index> <vr>          an output to record (and to feed connected inputs)
 *   in <fmu index> <vr>           an input: driven by the excitation unless connected
 *   connect <from fmu> <from vr> <to fmu> <to vr>
 *   run <step size> <steps>
 * ME FMUs are integrated by explicit Euler at the step size (time events are not used).
 * The excitation of input i at step k is an integer pattern scaled by a power of two, so it is
 * the same double on every platform without calling a maths library.
 * Exit status: 0 ok, 1 an FMI call failed, 2 bad plan. Compile with -ffp-contract=off. */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <windows.h>
#define LOAD(p) ((void *)LoadLibraryA(p))
#define SYM(h, n) ((void *)GetProcAddress((HMODULE)(h), n))
#else
#include <dlfcn.h>
#define LOAD(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define SYM(h, n) dlsym(h, n)
#endif

#define MAX_FMUS 4
#define MAX_VARS 128
#define MAX_STATES 64

typedef void *Inst;
/* FMI 2.0 */
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, int);
    void *env;
} Fmi2Callbacks;
typedef struct {
    int new_discrete_states_needed, terminate_simulation, nominals_changed, values_changed,
        next_event_time_defined;
    double next_event_time;
} Fmi2EventInfo;

typedef struct {
    int fmi, me, n_states;
    void *lib;
    Inst inst;
    /* common */
    int (*set_real)(Inst, const unsigned *, size_t, const double *);
    int (*get_real)(Inst, const unsigned *, size_t, double *);
    /* fmi2 */
    Inst (*f2_instantiate)(const char *, int, const char *, const char *, const Fmi2Callbacks *,
                           int, int);
    int (*f2_setup)(Inst, int, double, double, int, double);
    int (*f2_enter_init)(Inst), (*f2_exit_init)(Inst), (*f2_terminate)(Inst);
    void (*f2_free)(Inst);
    int (*f2_do_step)(Inst, double, double, int);
    int (*f2_new_discrete)(Inst, Fmi2EventInfo *), (*f2_enter_ct)(Inst);
    int (*f2_get_x)(Inst, double *, size_t), (*f2_set_x)(Inst, const double *, size_t);
    int (*f2_get_dx)(Inst, double *, size_t), (*f2_set_time)(Inst, double);
    int (*f2_completed)(Inst, int, int *, int *);
    /* fmi3 */
    Inst (*f3_inst_cs)(const char *, const char *, const char *, bool, bool, bool, bool,
                       const unsigned *, size_t, void *, void *, void *);
    Inst (*f3_inst_me)(const char *, const char *, const char *, bool, bool, void *, void *);
    int (*f3_enter_init)(Inst, bool, double, double, bool, double), (*f3_exit_init)(Inst);
    int (*f3_terminate)(Inst);
    void (*f3_free)(Inst);
    int (*f3_do_step)(Inst, double, double, bool, bool *, bool *, bool *, double *);
    int (*f3_update_discrete)(Inst, bool *, bool *, bool *, bool *, bool *, double *);
    int (*f3_enter_ct)(Inst), (*f3_set_time)(Inst, double);
    int (*f3_get_x)(Inst, double *, size_t), (*f3_set_x)(Inst, const double *, size_t);
    int (*f3_get_dx)(Inst, double *, size_t);
    int (*f3_completed)(Inst, bool, bool *, bool *);
    char token[128], resource[1024];
} Fmu;

static Fmu fmus[MAX_FMUS];
static int n_fmus;
static struct { int fmu; unsigned vr; double value; } outs[MAX_VARS * MAX_FMUS];
static int n_outs;
static struct { int fmu; unsigned vr; int from_out; } ins[MAX_VARS * MAX_FMUS];
static int n_ins;

static void fail(const char *what, int fmu) {
    fprintf(stderr, "master: %s failed (FMU %d)\n", what, fmu);
    exit(1);
}
#define CHECK(call, what, i) do { if ((call) > 1) fail(what, i); } while (0)

static void logger2(void *env, const char *name, int status, const char *cat, const char *msg, ...) {
    (void)env;
    fprintf(stderr, "[%s %d %s] %s\n", name, status, cat, msg);
}
static void logger3(void *env, int status, const char *cat, const char *msg) {
    (void)env;
    fprintf(stderr, "[fmi3 %d %s] %s\n", status, cat, msg);
}
static void *need(void *lib, const char *name) {
    void *p = SYM(lib, name);
    if (!p) {
        fprintf(stderr, "master: symbol %s missing\n", name);
        exit(1);
    }
    return p;
}

static void load(Fmu *f, const char *path) {
    f->lib = LOAD(path);
    if (!f->lib) {
        fprintf(stderr, "master: cannot load %s\n", path);
        exit(1);
    }
#define N(field, name) *(void **)&f->field = need(f->lib, name)
    if (f->fmi == 2) {
        N(set_real, "fmi2SetReal"); N(get_real, "fmi2GetReal");
        N(f2_instantiate, "fmi2Instantiate"); N(f2_setup, "fmi2SetupExperiment");
        N(f2_enter_init, "fmi2EnterInitializationMode"); N(f2_exit_init, "fmi2ExitInitializationMode");
        N(f2_terminate, "fmi2Terminate"); N(f2_free, "fmi2FreeInstance"); N(f2_do_step, "fmi2DoStep");
        N(f2_new_discrete, "fmi2NewDiscreteStates"); N(f2_enter_ct, "fmi2EnterContinuousTimeMode");
        N(f2_get_x, "fmi2GetContinuousStates"); N(f2_set_x, "fmi2SetContinuousStates");
        N(f2_get_dx, "fmi2GetDerivatives"); N(f2_set_time, "fmi2SetTime");
        N(f2_completed, "fmi2CompletedIntegratorStep");
    } else {
        N(set_real, "fmi3SetFloat64"); N(get_real, "fmi3GetFloat64");
        N(f3_inst_cs, "fmi3InstantiateCoSimulation"); N(f3_inst_me, "fmi3InstantiateModelExchange");
        N(f3_enter_init, "fmi3EnterInitializationMode"); N(f3_exit_init, "fmi3ExitInitializationMode");
        N(f3_terminate, "fmi3Terminate"); N(f3_free, "fmi3FreeInstance"); N(f3_do_step, "fmi3DoStep");
        N(f3_update_discrete, "fmi3UpdateDiscreteStates"); N(f3_enter_ct, "fmi3EnterContinuousTimeMode");
        N(f3_get_x, "fmi3GetContinuousStates"); N(f3_set_x, "fmi3SetContinuousStates");
        N(f3_get_dx, "fmi3GetContinuousStateDerivatives"); N(f3_set_time, "fmi3SetTime");
        N(f3_completed, "fmi3CompletedIntegratorStep");
    }
#undef N
}

/* fmi3's GetFloat64/SetFloat64 take nValues after the values pointer. */
static void set_value(Fmu *f, int i, unsigned vr, double v) {
    if (f->fmi == 2) {
        CHECK(f->set_real(f->inst, &vr, 1, &v), "set input", i);
    } else {
        int (*set3)(Inst, const unsigned *, size_t, const double *, size_t) = (void *)f->set_real;
        CHECK(set3(f->inst, &vr, 1, &v, 1), "set input", i);
    }
}
static double get_value(Fmu *f, int i, unsigned vr) {
    double v = 0.0;
    if (f->fmi == 2) {
        CHECK(f->get_real(f->inst, &vr, 1, &v), "get output", i);
    } else {
        int (*get3)(Inst, const unsigned *, size_t, double *, size_t) = (void *)f->get_real;
        CHECK(get3(f->inst, &vr, 1, &v, 1), "get output", i);
    }
    return v;
}

static void print_bits(double v) {
    unsigned long long bits;
    memcpy(&bits, &v, sizeof bits);
    printf(" %016llx", bits);
}

int main(int argc, char **argv) {
    static Fmi2Callbacks callbacks = {logger2, calloc, free, NULL, NULL};
    double h = 0.0;
    long steps = 0;
    char word[1100];
    FILE *plan;
    int i, j;
#ifdef _WIN32
    _setmode(_fileno(stdout), _O_BINARY); /* the same bytes as on Linux: no CRLF */
#endif
    if (argc != 2 || !(plan = fopen(argv[1], "r"))) {
        fprintf(stderr, "usage: master <plan file>\n");
        return 2;
    }
    while (fscanf(plan, "%1099s", word) == 1) {
        if (!strcmp(word, "fmu") && n_fmus < MAX_FMUS) {
            Fmu *f = &fmus[n_fmus++];
            char type[8], lib[1024];
            if (fscanf(plan, "%d %7s %1023s %127s %d %1023s", &f->fmi, type, lib, f->token,
                       &f->n_states, f->resource) != 6 || f->n_states > MAX_STATES)
                return 2;
            f->me = !strcmp(type, "ME");
            load(f, lib);
        } else if (!strcmp(word, "out")) {
            if (fscanf(plan, "%d %u", &outs[n_outs].fmu, &outs[n_outs].vr) != 2) return 2;
            n_outs++;
        } else if (!strcmp(word, "in")) {
            if (fscanf(plan, "%d %u", &ins[n_ins].fmu, &ins[n_ins].vr) != 2) return 2;
            ins[n_ins++].from_out = -1;
        } else if (!strcmp(word, "connect")) {
            int ff, tf;
            unsigned fv, tv;
            if (fscanf(plan, "%d %u %d %u", &ff, &fv, &tf, &tv) != 4) return 2;
            for (i = 0; i < n_ins; i++)
                if (ins[i].fmu == tf && ins[i].vr == tv)
                    for (j = 0; j < n_outs; j++)
                        if (outs[j].fmu == ff && outs[j].vr == fv) ins[i].from_out = j;
        } else if (!strcmp(word, "run")) {
            if (fscanf(plan, "%lf %ld", &h, &steps) != 2) return 2;
        } else {
            fprintf(stderr, "master: unknown plan record %s\n", word);
            return 2;
        }
    }
    fclose(plan);
    if (n_fmus == 0 || !(h > 0.0) || steps <= 0) return 2;

    for (i = 0; i < n_fmus; i++) {
        Fmu *f = &fmus[i];
        const char *res = strcmp(f->resource, "-") ? f->resource : NULL;
        char name[16];
        snprintf(name, sizeof name, "fmu%d", i);
        if (f->fmi == 2) {
            f->inst = f->f2_instantiate(name, f->me ? 0 : 1, f->token, res, &callbacks, 0, 0);
            if (!f->inst) fail("fmi2Instantiate", i);
            CHECK(f->f2_setup(f->inst, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment", i);
            CHECK(f->f2_enter_init(f->inst), "fmi2EnterInitializationMode", i);
            CHECK(f->f2_exit_init(f->inst), "fmi2ExitInitializationMode", i);
            if (f->me) {
                Fmi2EventInfo info;
                do {
                    CHECK(f->f2_new_discrete(f->inst, &info), "fmi2NewDiscreteStates", i);
                } while (info.new_discrete_states_needed);
                CHECK(f->f2_enter_ct(f->inst), "fmi2EnterContinuousTimeMode", i);
            }
        } else {
            if (f->me)
                f->inst = f->f3_inst_me(name, f->token, res, false, false, NULL, (void *)logger3);
            else
                f->inst = f->f3_inst_cs(name, f->token, res, false, false, false, false, NULL, 0, NULL,
                                        (void *)logger3, NULL);
            if (!f->inst) fail("fmi3Instantiate", i);
            CHECK(f->f3_enter_init(f->inst, false, 0.0, 0.0, false, 0.0), "fmi3EnterInitializationMode", i);
            CHECK(f->f3_exit_init(f->inst), "fmi3ExitInitializationMode", i);
            if (f->me) {
                bool a = false, b = false, c = false, d = false, e = false;
                double next;
                do {
                    CHECK(f->f3_update_discrete(f->inst, &a, &b, &c, &d, &e, &next),
                          "fmi3UpdateDiscreteStates", i);
                } while (a);
                CHECK(f->f3_enter_ct(f->inst), "fmi3EnterContinuousTimeMode", i);
            }
        }
    }
    for (j = 0; j < n_outs; j++) outs[j].value = get_value(&fmus[outs[j].fmu], outs[j].fmu, outs[j].vr);

    for (long k = 0; k < steps; k++) {
        double t = (double)k * h;
        for (i = 0; i < n_ins; i++) {
            double u;
            if (ins[i].from_out >= 0) {
                u = outs[ins[i].from_out].value;
            } else {
                /* a triangle wave of period 200 steps and amplitude 50 / 2^14, phase by input */
                long p = (k + 37 * i) % 200;
                u = (double)(p < 100 ? p - 50 : 150 - p) / 16384.0;
            }
            set_value(&fmus[ins[i].fmu], ins[i].fmu, ins[i].vr, u);
        }
        for (i = 0; i < n_fmus; i++) {
            Fmu *f = &fmus[i];
            if (!f->me) {
                if (f->fmi == 2) {
                    CHECK(f->f2_do_step(f->inst, t, h, 1), "fmi2DoStep", i);
                } else {
                    bool ev = false, term = false, early = false;
                    double last;
                    CHECK(f->f3_do_step(f->inst, t, h, true, &ev, &term, &early, &last), "fmi3DoStep", i);
                }
            } else {
                double x[MAX_STATES], dx[MAX_STATES];
                int (*get_x)(Inst, double *, size_t) = f->fmi == 2 ? f->f2_get_x : f->f3_get_x;
                int (*get_dx)(Inst, double *, size_t) = f->fmi == 2 ? f->f2_get_dx : f->f3_get_dx;
                int (*set_x)(Inst, const double *, size_t) = f->fmi == 2 ? f->f2_set_x : f->f3_set_x;
                int (*set_time)(Inst, double) = f->fmi == 2 ? f->f2_set_time : f->f3_set_time;
                CHECK(get_x(f->inst, x, (size_t)f->n_states), "get states", i);
                CHECK(get_dx(f->inst, dx, (size_t)f->n_states), "get derivatives", i);
                for (j = 0; j < f->n_states; j++) x[j] += h * dx[j];
                CHECK(set_time(f->inst, t + h), "set time", i);
                CHECK(set_x(f->inst, x, (size_t)f->n_states), "set states", i);
                if (f->fmi == 2) {
                    int enter = 0, term = 0;
                    CHECK(f->f2_completed(f->inst, 1, &enter, &term), "completed integrator step", i);
                } else {
                    bool enter = false, term = false;
                    CHECK(f->f3_completed(f->inst, true, &enter, &term), "completed integrator step", i);
                }
            }
        }
        printf("%ld", k);
        for (j = 0; j < n_outs; j++) {
            outs[j].value = get_value(&fmus[outs[j].fmu], outs[j].fmu, outs[j].vr);
            print_bits(outs[j].value);
        }
        printf("\n");
    }
    for (i = 0; i < n_fmus; i++) {
        Fmu *f = &fmus[i];
        if (f->fmi == 2) {
            CHECK(f->f2_terminate(f->inst), "fmi2Terminate", i);
            f->f2_free(f->inst);
        } else {
            CHECK(f->f3_terminate(f->inst), "fmi3Terminate", i);
            f->f3_free(f->inst);
        }
    }
    return 0;
}
