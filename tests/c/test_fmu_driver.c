/* An importer of twst6.fmu written in C: it loads the FMU's shared library with dlopen and drives it
 * through the FMI 2.0 calls alone, as a simulation tool or a HIL rig would.  Run by tests/test_fmu.py
 * under AddressSanitizer and UndefinedBehaviorSanitizer, with the value references of the FMU's
 * modelDescription.xml in fmu_vr.h (written by the test).
 *
 *   test_fmu_driver LIBRARY GUID SPEED_KMH BUMP_HEIGHT BUMP_LENGTH T_END
 *
 * 1. Co-Simulation over the bump under the rear-left wheel: fmi2DoStep every 1 ms, the road and its
 *    exact slope set before each step (fmi2SetReal, fmi2SetRealInputDerivatives);
 * 2. Model Exchange: the driver's own integrator (classical RK4, h = 0.1 ms) on fmi2GetDerivatives,
 *    each sign change of fmi2GetEventIndicators bisected to 1e-12 s and handled by the event
 *    iteration (fmi2EnterEventMode, fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode);
 * 3. bad use: each call's status, and a logged message for every fmi2Error and fmi2Discard.
 *
 * Prints "cs_peak_roll_deg V", "cs_airborne_s V", "me_peak_roll_deg V", "me_airborne_s V",
 * "me_events N", then "N passed, M failed". */
#define _POSIX_C_SOURCE 200809L
#include "fmi2_types.h" /* the FMU's own declarations: types only, the functions come from dlsym */
#include "fmu_vr.h"
#include "expect.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* ---- the logger: counts messages by status, keeps the last one */
static int n_logged[6];
static char last_message[600];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    va_list ap;
    (void)env;
    (void)name;
    (void)category;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    if ((int)status >= 0 && (int)status < 6) ++n_logged[status];
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* ---- the functions, from dlsym */
static struct {
    const char *(*GetVersion)(void);
    const char *(*GetTypesPlatform)(void);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String[]);
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
    fmi2Status (*GetDirectionalDerivative)(fmi2Component, const fmi2ValueReference[], size_t,
                                           const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[]);
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*CompletedIntegratorStep)(fmi2Component, fmi2Boolean, fmi2Boolean *, fmi2Boolean *);
    fmi2Status (*SetTime)(fmi2Component, fmi2Real);
    fmi2Status (*SetContinuousStates)(fmi2Component, const fmi2Real[], size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*SetRealInputDerivatives)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                          const fmi2Real[]);
    fmi2Status (*GetRealOutputDerivatives)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                           fmi2Real[]);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*CancelStep)(fmi2Component);
    fmi2Status (*GetStatus)(fmi2Component, const fmi2StatusKind, fmi2Status *);
    fmi2Status (*GetRealStatus)(fmi2Component, const fmi2StatusKind, fmi2Real *);
    fmi2Status (*GetIntegerStatus)(fmi2Component, const fmi2StatusKind, fmi2Integer *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
    fmi2Status (*GetStringStatus)(fmi2Component, const fmi2StatusKind, fmi2String *);
} F;

static int load(void *lib)
{
    int ok = 1;
#define LOAD(name)                                                                                   \
    do {                                                                                             \
        void *sym = dlsym(lib, "fmi2" #name);                                                        \
        if (!sym) ok = 0;                                                                            \
        memcpy(&F.name, &sym, sizeof sym);                                                           \
    } while (0)
    LOAD(GetVersion); LOAD(GetTypesPlatform); LOAD(SetDebugLogging); LOAD(Instantiate); LOAD(FreeInstance);
    LOAD(SetupExperiment); LOAD(EnterInitializationMode); LOAD(ExitInitializationMode); LOAD(Terminate);
    LOAD(Reset); LOAD(GetReal); LOAD(GetInteger); LOAD(SetReal); LOAD(GetFMUstate); LOAD(SetFMUstate);
    LOAD(FreeFMUstate); LOAD(SerializedFMUstateSize); LOAD(SerializeFMUstate); LOAD(DeSerializeFMUstate);
    LOAD(GetDirectionalDerivative); LOAD(EnterEventMode); LOAD(NewDiscreteStates); LOAD(EnterContinuousTimeMode);
    LOAD(CompletedIntegratorStep); LOAD(SetTime); LOAD(SetContinuousStates); LOAD(GetDerivatives);
    LOAD(GetEventIndicators); LOAD(GetContinuousStates); LOAD(GetNominalsOfContinuousStates);
    LOAD(SetRealInputDerivatives); LOAD(GetRealOutputDerivatives); LOAD(DoStep); LOAD(CancelStep); LOAD(GetStatus);
    LOAD(GetRealStatus); LOAD(GetIntegerStatus); LOAD(GetBooleanStatus); LOAD(GetStringStatus);
#undef LOAD
    return ok;
}

/* ---- the road: the CROW bump of eq. (10) under the rear-left wheel, written here from the paper */
static double H, L, V, T_END;
static const fmi2ValueReference ROADS[3] = {VR_ROAD_FRONT, VR_ROAD_REAR_LEFT, VR_ROAD_REAR_RIGHT};

static void road(double t, double y[3], double dy[3])
{
    const double pi = 3.14159265358979323846, w = 2.0 * pi * V / L;
    y[0] = y[2] = dy[0] = dy[2] = 0.0;
    if (t < 0.0 || t > L / V) {
        y[1] = dy[1] = 0.0;
    } else {
        y[1] = 0.5 * H * (1.0 - cos(w * t));
        dy[1] = t < L / V ? 0.5 * H * w * sin(w * t) : 0.0;
    }
}

/* the largest |f| of uniform samples, refined by the parabola through it and its neighbours */
typedef struct {
    double a, b, c; /* the last three samples of |f| */
    double best;
    int n;
} peak_tracker;

static void peak_add(peak_tracker *pk, double f)
{
    f = fabs(f);
    pk->a = pk->b;
    pk->b = pk->c;
    pk->c = f;
    if (++pk->n < 3) return;
    if (pk->b >= pk->a && pk->b >= pk->c) {
        const double curv = pk->a - 2.0 * pk->b + pk->c;
        double v = pk->b;
        if (curv < 0.0) v = pk->b - (pk->c - pk->a) * (pk->c - pk->a) / (8.0 * curv);
        if (v > pk->best) pk->best = v;
    }
}

static void run_cs(const char *guid)
{
    const fmi2ValueReference out[3] = {VR_ROLL, VR_COMPRESSION_REAR_LEFT, VR_TYRE_FORCE_REAR_LEFT};
    const fmi2Integer order[3] = {1, 1, 1};
    const double dt = 1e-3;
    double y[3], dy[3], o[3], c_prev = 0.0, t_off = -1.0, airborne = 0.0, min_force = 1e300;
    peak_tracker pk;
    long k, n = (long)floor(T_END / dt + 0.5);
    int ok = 1;
    fmi2Component c = F.Instantiate("cs", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
    memset(&pk, 0, sizeof pk);
    expect(c != NULL, "CS: fmi2Instantiate");
    if (!c) return;
    expect(F.SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2True, T_END) == fmi2OK, "CS: setup");
    expect(F.EnterInitializationMode(c) == fmi2OK, "CS: enter initialization");
    expect(F.ExitInitializationMode(c) == fmi2OK, "CS: exit initialization");
    expect(F.GetReal(c, out, 3, o) == fmi2OK && o[0] == 0.0 && o[1] > 0.0, "CS: starts level, on the road");
    c_prev = o[1];
    peak_add(&pk, o[0]);
    for (k = 0; k < n && ok; ++k) {
        const double t = (double)k * dt;
        road(t, y, dy);
        ok &= F.SetReal(c, ROADS, 3, y) == fmi2OK;
        ok &= F.SetRealInputDerivatives(c, ROADS, 3, order, dy) == fmi2OK;
        ok &= F.DoStep(c, t, dt, fmi2True) == fmi2OK;
        ok &= F.GetReal(c, out, 3, o) == fmi2OK;
        peak_add(&pk, o[0]);
        if (o[2] < min_force) min_force = o[2];
        if (c_prev >= 0.0 && o[1] < 0.0) t_off = t + dt * c_prev / (c_prev - o[1]);
        if (c_prev < 0.0 && o[1] >= 0.0 && t_off >= 0.0) airborne += t + dt * c_prev / (c_prev - o[1]) - t_off;
        c_prev = o[1];
    }
    expect(ok, "CS: every step OK");
    expect(min_force >= 0.0, "CS: the tyre force is never negative");
    expect(F.Terminate(c) == fmi2OK, "CS: terminate");
    F.FreeInstance(c);
    printf("cs_peak_roll_deg %.12g\ncs_airborne_s %.12g\n", pk.best * 180.0 / 3.14159265358979323846, airborne);
}

/* ME: the driver's RK4 on the FMU's derivatives at the road of each stage */
static int me_eval(fmi2Component c, double t, const double *x, double *xdot)
{
    double y[3], dy[3];
    road(t, y, dy);
    return F.SetTime(c, t) == fmi2OK && F.SetReal(c, ROADS, 3, y) == fmi2OK &&
           F.SetContinuousStates(c, x, NX) == fmi2OK && F.GetDerivatives(c, xdot, NX) == fmi2OK;
}

static int rk4(fmi2Component c, double t, double h, const double *x0, double *x1)
{
    double k[4][NX], xs[NX];
    static const double at[4] = {0.0, 0.5, 0.5, 1.0};
    int s, i, ok = 1;
    for (s = 0; s < 4; ++s) {
        for (i = 0; i < NX; ++i) xs[i] = x0[i] + (s ? at[s] * h * k[s - 1][i] : 0.0);
        ok &= me_eval(c, t + at[s] * h, xs, k[s]);
    }
    for (i = 0; i < NX; ++i) x1[i] = x0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    return ok;
}

static int indicators(fmi2Component c, double t, const double *x, double *z)
{
    double y[3], dy[3];
    road(t, y, dy);
    return F.SetTime(c, t) == fmi2OK && F.SetReal(c, ROADS, 3, y) == fmi2OK &&
           F.SetContinuousStates(c, x, NX) == fmi2OK && F.GetEventIndicators(c, z, NZ) == fmi2OK;
}

static int event_iteration(fmi2Component c, int enter)
{
    fmi2EventInfo ev;
    int ok = 1, rounds = 0;
    if (enter) ok &= F.EnterEventMode(c) == fmi2OK;
    do {
        ok &= F.NewDiscreteStates(c, &ev) == fmi2OK;
    } while (ok && ev.newDiscreteStatesNeeded && !ev.terminateSimulation && ++rounds < 10);
    ok &= F.EnterContinuousTimeMode(c) == fmi2OK;
    return ok;
}

static int sign_changed(const double *a, const double *b)
{
    int i;
    for (i = 0; i < NZ; ++i)
        if ((a[i] > 0.0) != (b[i] > 0.0)) return 1;
    return 0;
}

static void run_me(const char *guid)
{
    const fmi2ValueReference out[2] = {VR_ROLL, VR_CONTACT_REAR_LEFT};
    const double h = 1e-4;
    double x[NX], xn[NX], xm[NX], z0[NZ], z1[NZ], zm[NZ], o[2], t = 0.0, t_off = -1.0, airborne = 0.0;
    double mode_prev = 1.0;
    peak_tracker pk;
    long grid = 0, n = (long)floor(T_END / h + 0.5);
    int ok = 1, events = 0, it;
    fmi2Boolean enter = fmi2False, term = fmi2False;
    fmi2Component c = F.Instantiate("me", fmi2ModelExchange, guid, NULL, &callbacks, fmi2False, fmi2False);
    memset(&pk, 0, sizeof pk);
    expect(c != NULL, "ME: fmi2Instantiate");
    if (!c) return;
    expect(F.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, T_END) == fmi2OK, "ME: setup");
    expect(F.EnterInitializationMode(c) == fmi2OK, "ME: enter initialization");
    expect(F.ExitInitializationMode(c) == fmi2OK, "ME: exit initialization");
    expect(event_iteration(c, 0), "ME: the initial event iteration (already in Event Mode)");
    expect(F.GetContinuousStates(c, x, NX) == fmi2OK, "ME: initial state");
    ok &= indicators(c, t, x, z0);
    peak_add(&pk, 0.0);
    while (ok && grid < n) {
        const double target = (double)(grid + 1) * h, hs = target - t;
        ok &= rk4(c, t, hs, x, xn) && indicators(c, target, xn, z1);
        if (ok && sign_changed(z0, z1)) { /* bisect for the first sign change, then go on from it */
            double a = 0.0, b = hs;
            for (it = 0; it < 60 && b - a > 1e-12; ++it) {
                const double m = 0.5 * (a + b);
                ok &= rk4(c, t, m, x, xm) && indicators(c, t + m, xm, zm);
                if (sign_changed(z0, zm)) b = m;
                else a = m;
            }
            ok &= rk4(c, t, b, x, xn); /* just past the change */
            t += b;
            ok &= F.SetTime(c, t) == fmi2OK && F.SetContinuousStates(c, xn, NX) == fmi2OK;
            ok &= event_iteration(c, 1);
            ++events;
        } else {
            t = target;
            ++grid;
        }
        ok &= F.SetTime(c, t) == fmi2OK && F.SetContinuousStates(c, xn, NX) == fmi2OK;
        ok &= F.CompletedIntegratorStep(c, fmi2True, &enter, &term) == fmi2OK && !enter && !term;
        memcpy(x, xn, sizeof x);
        ok &= indicators(c, t, x, z0);
        ok &= F.GetReal(c, out, 2, o) == fmi2OK;
        if (t == (double)grid * h) peak_add(&pk, o[0]); /* the uniform samples */
        if (mode_prev > 0.5 && o[1] < 0.5) t_off = t;
        if (mode_prev < 0.5 && o[1] > 0.5 && t_off >= 0.0) airborne += t - t_off;
        mode_prev = o[1];
    }
    expect(ok, "ME: every call OK");
    expect(F.Terminate(c) == fmi2OK, "ME: terminate");
    F.FreeInstance(c);
    printf("me_peak_roll_deg %.12g\nme_airborne_s %.12g\nme_events %d\n", pk.best * 180.0 / 3.14159265358979323846,
           airborne, events);
}

/* ---- bad use: each call's status, and a message logged for every refusal */
static int refused(fmi2Status got, fmi2Status want, int logged_before)
{
    return got == want && n_logged[want] > logged_before;
}

#define REFUSED(call, want, what)                                                                    \
    do {                                                                                             \
        const int before_ = n_logged[want];                                                          \
        const fmi2Status got_ = (call);                                                              \
        expect(refused(got_, want, before_), what);                                                  \
    } while (0)

static fmi2Component initialized(const char *guid, fmi2Type type)
{
    fmi2Component c = F.Instantiate("bad", type, guid, NULL, &callbacks, fmi2False, fmi2False);
    if (!c) return NULL;
    F.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    F.EnterInitializationMode(c);
    F.ExitInitializationMode(c);
    return c;
}

static void bad_use(const char *guid)
{
    const fmi2ValueReference vr_m1 = VR_M1, vr_c2 = VR_C2, vr_roll = VR_ROLL, vr_road = VR_ROAD_REAR_LEFT,
                             vr_unknown = 99999, vr_x1 = VR_X1;
    const fmi2Real minus = -5.0, nan = NAN, huge_mass = 1e9, ok_damping = 3000.0, big = 1e308, v = 0.1;
    const fmi2String unknown_category[1] = {"logNoSuchThing"};
    double x[NX], z[NZ], value = 0.0, m1 = 0.0;
    fmi2FMUstate state = NULL;
    size_t size = 0;
    fmi2Byte bytes[8];
    fmi2Status status;
    fmi2Boolean flag = fmi2False;
    fmi2Integer order = 1, iv = 0;
    fmi2String sv = NULL;
    fmi2EventInfo ev;
    fmi2Component c;
    int before;

    /* instantiation */
    before = n_logged[fmi2Error];
    expect(F.Instantiate("x", fmi2CoSimulation, "{not-this-guid}", NULL, &callbacks, 0, 0) == NULL &&
               n_logged[fmi2Error] > before && strstr(last_message, "GUID"),
           "a wrong GUID: no instance, an error logged");
    expect(F.Instantiate("x", fmi2CoSimulation, guid, NULL, NULL, 0, 0) == NULL, "no callbacks: no instance");
    expect(F.Instantiate("x", (fmi2Type)7, guid, NULL, &callbacks, 0, 0) == NULL, "unknown fmuType: no instance");
    /* a NULL instance is an error, never a crash */
    expect(F.SetReal(NULL, &vr_m1, 1, &v) == fmi2Error && F.DoStep(NULL, 0.0, 0.1, fmi2True) == fmi2Error &&
               F.GetFMUstate(NULL, &state) == fmi2Error && F.CancelStep(NULL) == fmi2Error,
           "a NULL instance: fmi2Error");
    F.FreeInstance(NULL);

    c = F.Instantiate("bad", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
    expect(c != NULL, "instantiate for bad use");
    if (!c) return;
    /* non-physical values: fmi2Discard, nothing applied */
    REFUSED(F.SetReal(c, &vr_m1, 1, &minus), fmi2Discard, "a negative mass: fmi2Discard");
    expect(strstr(last_message, "m1") != NULL, "the message names the parameter");
    REFUSED(F.SetReal(c, &vr_m1, 1, &huge_mass), fmi2Discard, "a mass outside the physical range: fmi2Discard");
    REFUSED(F.SetReal(c, &vr_c2, 1, &nan), fmi2Discard, "a NaN damping: fmi2Discard");
    REFUSED(F.SetReal(c, &vr_road, 1, &nan), fmi2Discard, "a NaN road input: fmi2Discard");
    REFUSED(F.SetReal(c, &vr_x1, 1, &nan), fmi2Discard, "a NaN start state: fmi2Discard");
    REFUSED(F.SetDebugLogging(c, fmi2True, 1, unknown_category), fmi2Error, "an unknown log category: fmi2Error");
    expect(F.Reset(c) == fmi2OK, "reset after an error");
    /* calls in the wrong state: fmi2Error */
    REFUSED(F.GetReal(c, &vr_m1, 1, &value), fmi2Error, "fmi2GetReal before initialization: fmi2Error");
    expect(F.Reset(c) == fmi2OK, "reset");
    REFUSED(F.DoStep(c, 0.0, 0.01, fmi2True), fmi2Error, "fmi2DoStep before initialization: fmi2Error");
    expect(F.Reset(c) == fmi2OK, "reset");
    REFUSED(F.SetReal(c, &vr_roll, 1, &v), fmi2Error, "setting an output: fmi2Error");
    F.FreeInstance(c);

    c = initialized(guid, fmi2CoSimulation);
    expect(c != NULL, "an initialized CS instance");
    if (!c) return;
    expect(F.GetReal(c, &vr_m1, 1, &m1) == fmi2OK && m1 > 0.0, "the mass after the refused values");
    expect(F.SetReal(c, &vr_c2, 1, &ok_damping) == fmi2OK, "a tunable parameter between steps: fmi2OK");
    REFUSED(F.SetReal(c, &vr_m1, 1, &v), fmi2Error, "a fixed parameter after initialization: fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.DoStep(c, 0.0, -0.01, fmi2True), fmi2Error, "a negative step: fmi2Error");
    expect(F.Reset(c) == fmi2OK, "reset");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.DoStep(c, 0.0, nan, fmi2True), fmi2Error, "a NaN step: fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.DoStep(c, 0.5, 0.01, fmi2True), fmi2Error, "a communication point that is not the FMU's time");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.GetReal(c, &vr_unknown, 1, &value), fmi2Error, "an unknown value reference: fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.EnterEventMode(c), fmi2Error, "a Model Exchange function on a Co-Simulation instance");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.SetRealInputDerivatives(c, &vr_road, 1, &order, &nan), fmi2Discard, "a NaN input slope: fmi2Discard");
    order = 2;
    REFUSED(F.SetRealInputDerivatives(c, &vr_road, 1, &order, &v), fmi2Error, "a second input derivative");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    REFUSED(F.GetInteger(c, &vr_m1, 1, &iv), fmi2Error, "an Integer variable (there are none): fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2CoSimulation);
    expect(F.GetInteger(c, NULL, 0, NULL) == fmi2OK, "no Integer variables asked for: fmi2OK");
    REFUSED(F.GetStatus(c, fmi2DoStepStatus, &status), fmi2Discard, "fmi2GetStatus: fmi2Discard");
    REFUSED(F.GetIntegerStatus(c, fmi2DoStepStatus, &iv), fmi2Discard, "fmi2GetIntegerStatus: fmi2Discard");
    REFUSED(F.GetStringStatus(c, fmi2PendingStatus, &sv), fmi2Discard, "fmi2GetStringStatus: fmi2Discard");
    /* a step that cannot be completed (a road so high that the tyre force overflows): fmi2Discard,
     * fmi2Terminated true, the last successful time reported */
    expect(F.SetReal(c, &vr_road, 1, &big) == fmi2OK, "a finite but absurd road height is a value");
    REFUSED(F.DoStep(c, 0.0, 0.01, fmi2True), fmi2Discard, "a step that cannot be completed: fmi2Discard");
    expect(F.GetBooleanStatus(c, fmi2Terminated, &flag) == fmi2OK && flag == fmi2True, "then fmi2Terminated");
    expect(F.GetRealStatus(c, fmi2LastSuccessfulTime, &value) == fmi2OK && value == 0.0, "and the last good time");
    REFUSED(F.DoStep(c, 0.0, 0.01, fmi2True), fmi2Error, "fmi2DoStep after a failed step: fmi2Error");
    F.FreeInstance(c);

    /* unsupported functions: exported, fmi2Error with a message */
#define UNSUPPORTED(call, what)                                                                      \
    do {                                                                                             \
        c = initialized(guid, fmi2CoSimulation);                                                     \
        REFUSED(call, fmi2Error, what);                                                              \
        expect(strstr(last_message, "not supported") || strstr(last_message, "no step"), what);     \
        F.FreeInstance(c);                                                                           \
    } while (0)
    UNSUPPORTED(F.GetFMUstate(c, &state), "fmi2GetFMUstate is unsupported");
    UNSUPPORTED(F.SetFMUstate(c, state), "fmi2SetFMUstate is unsupported");
    UNSUPPORTED(F.FreeFMUstate(c, &state), "fmi2FreeFMUstate is unsupported");
    UNSUPPORTED(F.SerializedFMUstateSize(c, state, &size), "fmi2SerializedFMUstateSize is unsupported");
    UNSUPPORTED(F.SerializeFMUstate(c, state, bytes, sizeof bytes), "fmi2SerializeFMUstate is unsupported");
    UNSUPPORTED(F.DeSerializeFMUstate(c, bytes, sizeof bytes, &state), "fmi2DeSerializeFMUstate is unsupported");
    UNSUPPORTED(F.GetDirectionalDerivative(c, &vr_roll, 1, &vr_road, 1, &v, &value),
                "fmi2GetDirectionalDerivative is unsupported");
    UNSUPPORTED(F.GetRealOutputDerivatives(c, &vr_roll, 1, &order, &value), "fmi2GetRealOutputDerivatives");
    UNSUPPORTED(F.CancelStep(c), "fmi2CancelStep (steps never pend)");

    /* Model Exchange */
    c = initialized(guid, fmi2ModelExchange);
    expect(c != NULL, "an initialized ME instance");
    if (!c) return;
    expect(F.NewDiscreteStates(c, &ev) == fmi2OK && F.EnterContinuousTimeMode(c) == fmi2OK, "into CT mode");
    expect(F.GetContinuousStates(c, x, NX) == fmi2OK, "states");
    x[0] = NAN;
    REFUSED(F.SetContinuousStates(c, x, NX), fmi2Discard, "a NaN state: fmi2Discard");
    REFUSED(F.DoStep(c, 0.0, 0.01, fmi2True), fmi2Error, "a Co-Simulation function on a ME instance");
    F.FreeInstance(c);
    c = initialized(guid, fmi2ModelExchange);
    REFUSED(F.GetEventIndicators(c, z, NZ + 1), fmi2Error, "the wrong number of event indicators: fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2ModelExchange);
    REFUSED(F.SetTime(c, nan), fmi2Error, "a NaN time: fmi2Error");
    F.FreeInstance(c);
    c = initialized(guid, fmi2ModelExchange);
    expect(F.NewDiscreteStates(c, &ev) == fmi2OK && F.EnterContinuousTimeMode(c) == fmi2OK, "into CT mode");
    REFUSED(F.NewDiscreteStates(c, &ev), fmi2Error, "fmi2NewDiscreteStates in Continuous-Time Mode: fmi2Error");
    expect(F.Reset(c) == fmi2OK, "reset from the Error state");
    REFUSED(F.SetContinuousStates(c, x, NX), fmi2Error, "fmi2SetContinuousStates before initialization");
    F.FreeInstance(c);
}

static int number(const char *text, double *v)
{
    char *end = NULL;
    *v = strtod(text, &end);
    return end != text && *end == '\0' && isfinite(*v) && *v > 0.0;
}

int main(int argc, char **argv)
{
    void *lib;
    if (argc != 7) {
        fprintf(stderr, "usage: %s LIBRARY GUID SPEED_KMH BUMP_HEIGHT BUMP_LENGTH T_END\n", argv[0]);
        return 2;
    }
    if (!number(argv[3], &V) || !number(argv[4], &H) || !number(argv[5], &L) || !number(argv[6], &T_END)) {
        fprintf(stderr, "%s: SPEED_KMH, BUMP_HEIGHT, BUMP_LENGTH and T_END must be positive numbers\n", argv[0]);
        return 2;
    }
    V /= 3.6;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    expect(load(lib), "dlsym: every function the driver calls");
    expect(strcmp(F.GetVersion(), "2.0") == 0 && strcmp(F.GetTypesPlatform(), "default") == 0, "version, platform");
    run_cs(argv[2]);
    run_me(argv[2]);
    bad_use(argv[2]);
    dlclose(lib);
    return expect_report(-1);
}
