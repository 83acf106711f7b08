/*
 * generated — do not edit.  Written by `make derive` (python -m derive generate)
 * from template c/twst.h.jinja; source hash 576f38c2d5a4a2f1
 * (SHA-256 of derive/ and the pinned generator versions).
 * Operation counts per kernel, before CSE (every temporary expanded) -> after CSE (as emitted):
 *   twst6_mck                  81 ->     56
 *   twst6_mck_dp               46 ->     51
 *   twst6_ss                  220 ->    132
 *   twst6_frf             2200959 ->    459
 *   twst6_frf_out         6913812 ->    540
 *   twst6_frf_dp        258984285 ->   2873
 *   twst2_mck                   5 ->      5
 *   twst2_mck_dp                0 ->      4
 *   twst2_ss                   27 ->     17
 *   twst2_frf                7314 ->     63
 *   twst2_frf_out            9815 ->     68
 *   twst2_frf_dp           186364 ->    153
 *   twst2_tf                   18 ->     14
 *   twst2_ratios              432 ->    180

 */
/**
 * twst: vibration models of the three-wheeled scooter taxi, as plain C99.
 *
 * Every function
 *   - takes a parameter vector p in SI units (layout: the TWSTn_P_* macros),
 *   - writes row-major arrays the caller provides (sizes in each comment),
 *   - allocates nothing, keeps no state, and is safe to call from many threads,
 *   - returns TWST_OK (0), or an error code below, in which case it has
 *     written nothing to any output.
 * Link with -lm only.  Frequencies are angular, rad/s.  Complex responses are
 * split into re and im arrays, per unit road displacement.
 *
 * Models
 *   twst6: TWST 6-DOF: body heave, roll, pitch and three wheel hops
 *   twst2: TWST rear corner, 2-DOF: sprung-mass heave and rear wheel hop
 */
#ifndef TWST_H
#define TWST_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TWST_SOURCE_HASH "576f38c2d5a4a2f1"

/* ---- error codes ------------------------------------------------------ */
#define TWST_OK                  0  /* success */
#define TWST_ERR_NULL            1  /* a required pointer argument is NULL */
#define TWST_ERR_NONFINITE       2  /* a parameter or frequency is NaN or infinite */
#define TWST_ERR_NONPOSITIVE     3  /* a mass, inertia or stiffness is not positive */
#define TWST_ERR_NEGATIVE        4  /* a damping coefficient or length is negative */
#define TWST_ERR_NEGATIVE_OMEGA  5  /* a frequency is negative */

/** A static, human-readable description of an error code. */
const char *twst_strerror(int code);

/* ==== twst6: TWST 6-DOF: body heave, roll, pitch and three wheel hops ==== */
#define TWST6_NP   12  /* p = {m1, m2, Ixx, Iyy, k1, k2, k3, c1, c2, L1, L2, b}, SI units */
#define TWST6_NQ   6  /* coordinates q */
#define TWST6_NY   3  /* road inputs y */
#define TWST6_NX   12  /* states x = (q, q') */
#define TWST6_NOUT 12  /* outputs of twst6_ss and twst6_frf_out */
#define TWST6_NFRF 6  /* outputs of twst6_frf */

/* parameter indices */
#define TWST6_P_M1            0  /* m1: body (sprung) mass [kg], positive */
#define TWST6_P_M2            1  /* m2: mass of each wheel [kg], positive */
#define TWST6_P_IXX           2  /* Ixx: body roll moment of inertia about the CG [kg m^2], positive */
#define TWST6_P_IYY           3  /* Iyy: body pitch moment of inertia about the CG [kg m^2], positive */
#define TWST6_P_K1            4  /* k1: front suspension stiffness [N/m], positive */
#define TWST6_P_K2            5  /* k2: rear suspension stiffness (each side) [N/m], positive */
#define TWST6_P_K3            6  /* k3: tyre stiffness (every tyre) [N/m], positive */
#define TWST6_P_C1            7  /* c1: front damping coefficient [N s/m], nonnegative */
#define TWST6_P_C2            8  /* c2: rear damping coefficient (each side) [N s/m], nonnegative */
#define TWST6_P_L1            9  /* L1: CG to front axle, longitudinal [m], nonnegative */
#define TWST6_P_L2           10  /* L2: CG to rear axle, longitudinal [m], nonnegative */
#define TWST6_P_B            11  /* b: half rear track (CG to each rear strut, lateral) [m], nonnegative */
/* coordinate indices (rows of M, C, K, B; the first NQ states) */
#define TWST6_Q_X1            0  /* x1: body heave at the CG (up) [m] */
#define TWST6_Q_THETA         1  /* theta: body roll [rad] */
#define TWST6_Q_ALPHA         2  /* alpha: body pitch (nose up) [rad] */
#define TWST6_Q_X2            3  /* x2: front wheel hop (up) [m] */
#define TWST6_Q_X3            4  /* x3: rear-left wheel hop (up) [m] */
#define TWST6_Q_X4            5  /* x4: rear-right wheel hop (up) [m] */
/* road input indices */
#define TWST6_Y_Y1            0  /* y1: road displacement under the front tyre [m] */
#define TWST6_Y_Y2            1  /* y2: road displacement under the rear-left tyre [m] */
#define TWST6_Y_Y3            2  /* y3: road displacement under the rear-right tyre [m] */
/* output indices of twst6_ss and twst6_frf_out */
#define TWST6_OUT_X1                  0  /* body heave at the CG (up) [m] */
#define TWST6_OUT_THETA               1  /* body roll [rad] */
#define TWST6_OUT_ALPHA               2  /* body pitch (nose up) [rad] */
#define TWST6_OUT_X2                  3  /* front wheel hop (up) [m] */
#define TWST6_OUT_X3                  4  /* rear-left wheel hop (up) [m] */
#define TWST6_OUT_X4                  5  /* rear-right wheel hop (up) [m] */
#define TWST6_OUT_DEFL_FRONT          6  /* suspension deflection, front (extension +) [m] */
#define TWST6_OUT_DEFL_REAR_LEFT      7  /* suspension deflection, rear_left (extension +) [m] */
#define TWST6_OUT_DEFL_REAR_RIGHT     8  /* suspension deflection, rear_right (extension +) [m] */
#define TWST6_OUT_TYRE_FRONT          9  /* dynamic tyre force, front (compression +) [N] */
#define TWST6_OUT_TYRE_REAR_LEFT     10  /* dynamic tyre force, rear_left (compression +) [N] */
#define TWST6_OUT_TYRE_REAR_RIGHT    11  /* dynamic tyre force, rear_right (compression +) [N] */

/** M, C, K [NQ][NQ] and B [NQ][NY] of  M q'' + C q' + K q = B y. */
int twst6_mck(const double *p, double *M, double *C, double *K, double *B);

/** Exact dM, dC, dK [NQ][NQ][NP] and dB [NQ][NY][NP]: d/dp of twst6_mck, parameter index last. */
int twst6_mck_dp(const double *p, double *dM, double *dC, double *dK, double *dB);

/** State space x' = A x + B y, out = C x + D y with x = (q, q'):
 *  A [NX][NX], B [NX][NY], C [NOUT][NX], D [NOUT][NY]. */
int twst6_ss(const double *p, double *A, double *B, double *C, double *D);

/** Frequency response of x1, theta, alpha, x2, x3, x4 to each road input
 *  at n frequencies omega[n] >= 0: re, im [n][NFRF][NY]. */
int twst6_frf(const double *p, size_t n, const double *omega, double *re, double *im);

/** twst6_frf for m parameter sets p[m][NP] and the same n frequencies:
 *  re, im [m][n][NFRF][NY].  All inputs are checked before anything is written. */
int twst6_frf_batch(size_t m, const double *p, size_t n, const double *omega, double *re, double *im);

/** Frequency response of every output (TWSTn_OUT_*) to each road input:
 *  re, im [n][NOUT][NY]. */
int twst6_frf_out(const double *p, size_t n, const double *omega, double *re, double *im);

/** twst6_frf_out for m parameter sets p[m][NP]: re, im [m][n][NOUT][NY]. */
int twst6_frf_out_batch(size_t m, const double *p, size_t n, const double *omega, double *re, double *im);

/** Exact parameter sensitivities of twst6_frf at one frequency:
 *  dre, dim [NFRF][NY][NP], parameter index last. */
int twst6_frf_dp(const double *p, double omega, double *dre, double *dim);

/** twst6_frf_dp at n frequencies: dre, dim [n][NFRF][NY][NP]. */
int twst6_frf_dp_n(const double *p, size_t n, const double *omega, double *dre, double *dim);

/* ==== twst2: TWST rear corner, 2-DOF: sprung-mass heave and rear wheel hop ==== */
#define TWST2_NP   5  /* p = {m1, m2, k1, k2, c}, SI units */
#define TWST2_NQ   2  /* coordinates q */
#define TWST2_NY   1  /* road inputs y */
#define TWST2_NX   4  /* states x = (q, q') */
#define TWST2_NOUT 4  /* outputs of twst2_ss and twst2_frf_out */
#define TWST2_NFRF 3  /* outputs of twst2_frf */

/* parameter indices */
#define TWST2_P_M1            0  /* m1: rear-corner sprung mass (half the rear axle load less one wheel, Table 1) [kg], positive */
#define TWST2_P_M2            1  /* m2: rear wheel mass [kg], positive */
#define TWST2_P_K1            2  /* k1: rear suspension stiffness [N/m], positive */
#define TWST2_P_K2            3  /* k2: rear tyre stiffness [N/m], positive */
#define TWST2_P_C             4  /* c: rear damping coefficient (c1 in eqs. (7)-(9), c in eq. (22) and Table 1) [N s/m], nonnegative */
/* coordinate indices (rows of M, C, K, B; the first NQ states) */
#define TWST2_Q_X1            0  /* x1: rear-corner body heave (up) [m] */
#define TWST2_Q_X2            1  /* x2: rear wheel hop (up) [m] */
/* road input indices */
#define TWST2_Y_X3            0  /* x3: road (bump) displacement under the rear tyre [m] */
/* output indices of twst2_ss and twst2_frf_out */
#define TWST2_OUT_X1                  0  /* rear-corner body heave (up) [m] */
#define TWST2_OUT_X2                  1  /* rear wheel hop (up) [m] */
#define TWST2_OUT_DEFL_REAR           2  /* suspension deflection, rear (extension +) [m] */
#define TWST2_OUT_TYRE_REAR           3  /* dynamic tyre force, rear (compression +) [N] */

/** M, C, K [NQ][NQ] and B [NQ][NY] of  M q'' + C q' + K q = B y. */
int twst2_mck(const double *p, double *M, double *C, double *K, double *B);

/** Exact dM, dC, dK [NQ][NQ][NP] and dB [NQ][NY][NP]: d/dp of twst2_mck, parameter index last. */
int twst2_mck_dp(const double *p, double *dM, double *dC, double *dK, double *dB);

/** State space x' = A x + B y, out = C x + D y with x = (q, q'):
 *  A [NX][NX], B [NX][NY], C [NOUT][NX], D [NOUT][NY]. */
int twst2_ss(const double *p, double *A, double *B, double *C, double *D);

/** Frequency response of x1, x2, defl_rear to each road input
 *  at n frequencies omega[n] >= 0: re, im [n][NFRF][NY]. */
int twst2_frf(const double *p, size_t n, const double *omega, double *re, double *im);

/** twst2_frf for m parameter sets p[m][NP] and the same n frequencies:
 *  re, im [m][n][NFRF][NY].  All inputs are checked before anything is written. */
int twst2_frf_batch(size_t m, const double *p, size_t n, const double *omega, double *re, double *im);

/** Frequency response of every output (TWSTn_OUT_*) to each road input:
 *  re, im [n][NOUT][NY]. */
int twst2_frf_out(const double *p, size_t n, const double *omega, double *re, double *im);

/** twst2_frf_out for m parameter sets p[m][NP]: re, im [m][n][NOUT][NY]. */
int twst2_frf_out_batch(size_t m, const double *p, size_t n, const double *omega, double *re, double *im);

/** Exact parameter sensitivities of twst2_frf at one frequency:
 *  dre, dim [NFRF][NY][NP], parameter index last. */
int twst2_frf_dp(const double *p, double omega, double *dre, double *dim);

/** twst2_frf_dp at n frequencies: dre, dim [n][NFRF][NY][NP]. */
int twst2_frf_dp_n(const double *p, size_t n, const double *omega, double *dre, double *dim);

#define TWST2_TF_NUM 3  /* numerator coefficients per transfer function */
#define TWST2_TF_DEN 5  /* denominator coefficients */
/** Transfer functions X1/X3, X2/X3, (X1-X2)/X3 in s: num [3][TWST2_TF_NUM]
 *  and the common den [TWST2_TF_DEN], highest power of s first. */
int twst2_tf(const double *p, double *num, double *den);

/** Amplitude ratios of eqs. (25)-(27) at n frequencies: ratio [n][3] =
 *  (mu, tau, eta) = (|X1/X3|, |X2/X3|, |(X1-X2)/X3|). */
int twst2_ratios(const double *p, size_t n, const double *omega, double *ratio);

#ifdef __cplusplus
}
#endif

#endif /* TWST_H */
