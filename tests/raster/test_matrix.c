/*
 * test_matrix.c - hgl_mat_* (src/math/matrix.c) against values computed
 * here: hand-written matrices, the GL 1.1 spec formulas (2.10.2) typed in
 * row-major form, Rodrigues' rotation formula in long double, and exact
 * integer products.
 *
 * Matrices in hgl are column-major: element (row r, col c) is m[c*4 + r].
 * Expected values below are written row-major (as on paper) and read
 * through RM() so that a transposition bug in hgl cannot hide behind the
 * same mistake in the test.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "math/matrix.h"
#include "raster/kernels.h"
#include "vertex/transform.h"
#include "rt_common.h"

#include <stdbool.h>

/* hgl's element (row r, column c). */
#define CM(m, r, c) ((m)[(c)*4 + (r)])

/* Compare hgl's column-major m with a row-major expectation, exactly. */
static void expect_exact_rm(const double m[16], const double rm[4][4], const char *what)
{
    int bad = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            if (!(CM(m, r, c) == rm[r][c])) {
                if (bad < 4)
                    print_error("%s: (%d,%d) = %.17g, expected %.17g\n", what, r, c,
                                CM(m, r, c), rm[r][c]);
                bad++;
            }
    if (bad)
        fail_msg("%s: %d entries differ", what, bad);
}

static void expect_close_rm(const double m[16], const long double rm[4][4], double tol,
                            const char *what)
{
    int bad = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            long double d = fabsl((long double)CM(m, r, c) - rm[r][c]);
            if (!(d <= tol)) {
                if (bad < 4)
                    print_error("%s: (%d,%d) = %.17g, expected %.17Lg (diff %.3Lg)\n", what, r, c,
                                CM(m, r, c), rm[r][c], d);
                bad++;
            }
        }
    if (bad)
        fail_msg("%s: %d entries outside %.3g", what, bad, tol);
}

static void rm_to_cm(const double rm[4][4], double m[16])
{
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            CM(m, r, c) = rm[r][c];
}

/* ---- identity, multiplication ------------------------------------------ */

static void test_identity(void **state)
{
    (void)state;
    double m[16];
    for (int i = 0; i < 16; i++)
        m[i] = 12345.0 + i; /* garbage that must be overwritten */
    hgl_mat_identity(m);
    const double I[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    expect_exact_rm(m, I, "identity");
}

static void test_mul_hand(void **state)
{
    (void)state;
    /* Row-major, by hand:
     * A = [1 2 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1], B = [1 0 0 0; 3 1 0 0; 0 0 1 0; 0 0 0 1]
     * A*B = [7 2 0 0; 3 1 0 0; ...], B*A = [1 2 0 0; 3 7 0 0; ...]. */
    const double A[4][4] = {{1, 2, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const double B[4][4] = {{1, 0, 0, 0}, {3, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const double AB[4][4] = {{7, 2, 0, 0}, {3, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const double BA[4][4] = {{1, 2, 0, 0}, {3, 7, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    double a[16], b[16], o[16];
    rm_to_cm(A, a);
    rm_to_cm(B, b);
    hgl_mat_mul(o, a, b);
    expect_exact_rm(o, AB, "A*B");
    hgl_mat_mul(o, b, a);
    expect_exact_rm(o, BA, "B*A");

    /* A full 4x4 example, by hand (rows of C times columns of D).
     * C = [1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16]
     * D = [2 0 0 1; 0 1 0 0; 1 0 3 0; 0 0 0 -1]
     * C*D row 0: [1*2+3*1, 2, 9, 1-4] = [5 2 9 -3]
     *     row 1: [10+7, 6, 21, 5-8] = [17 6 21 -3]
     *     row 2: [18+11, 10, 33, 9-12] = [29 10 33 -3]
     *     row 3: [26+15, 14, 45, 13-16] = [41 14 45 -3] */
    const double C[4][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}};
    const double D[4][4] = {{2, 0, 0, 1}, {0, 1, 0, 0}, {1, 0, 3, 0}, {0, 0, 0, -1}};
    const double CD[4][4] = {{5, 2, 9, -3}, {17, 6, 21, -3}, {29, 10, 33, -3}, {41, 14, 45, -3}};
    double c[16], d[16];
    rm_to_cm(C, c);
    rm_to_cm(D, d);
    hgl_mat_mul(o, c, d);
    expect_exact_rm(o, CD, "C*D");
    /* Aliasing: out == a, then out == b. */
    double t[16];
    memcpy(t, c, sizeof t);
    hgl_mat_mul(t, t, d);
    expect_exact_rm(t, CD, "C*D, out aliases a");
    memcpy(t, d, sizeof t);
    hgl_mat_mul(t, c, t);
    expect_exact_rm(t, CD, "C*D, out aliases b");
}

/* Random small-integer matrices: every product is exact in double, so the
 * result must equal the int64 product exactly; also out == a == b. */
static void test_mul_random_exact(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5eed0001};
    for (int iter = 0; iter < 500; iter++) {
        int64_t A[4][4], B[4][4];
        double a[16], b[16], o[16];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                A[r][c] = rt_int(&rng, -1000, 1000);
                B[r][c] = rt_int(&rng, -1000, 1000);
                CM(a, r, c) = (double)A[r][c];
                CM(b, r, c) = (double)B[r][c];
            }
        double P[4][4], S[4][4];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                int64_t s = 0, q = 0;
                for (int k = 0; k < 4; k++) {
                    s += A[r][k] * B[k][c];
                    q += A[r][k] * A[k][c];
                }
                P[r][c] = (double)s;
                S[r][c] = (double)q;
            }
        hgl_mat_mul(o, a, b);
        expect_exact_rm(o, P, "random A*B");
        double t[16];
        memcpy(t, a, sizeof t);
        hgl_mat_mul(t, t, t);
        expect_exact_rm(t, S, "random A*A in place");
    }
}

/* ---- translate, scale -------------------------------------------------- */

static void test_translate_scale(void **state)
{
    (void)state;
    double m[16];
    hgl_mat_translate(m, 2.5, -3.0, 0.125);
    const double T[4][4] = {{1, 0, 0, 2.5}, {0, 1, 0, -3.0}, {0, 0, 1, 0.125}, {0, 0, 0, 1}};
    expect_exact_rm(m, T, "translate");
    hgl_mat_scale(m, 2.0, -0.5, 7.0);
    const double S[4][4] = {{2, 0, 0, 0}, {0, -0.5, 0, 0}, {0, 0, 7, 0}, {0, 0, 0, 1}};
    expect_exact_rm(m, S, "scale");

    /* T * S applied to a point: scale first, then translate. */
    double t[16], s[16], ts[16], st[16];
    hgl_mat_translate(t, 1, 2, 3);
    hgl_mat_scale(s, 10, 100, 1000);
    hgl_mat_mul(ts, t, s);
    hgl_mat_mul(st, s, t);
    const double TS[4][4] = {{10, 0, 0, 1}, {0, 100, 0, 2}, {0, 0, 1000, 3}, {0, 0, 0, 1}};
    const double ST[4][4] = {{10, 0, 0, 10}, {0, 100, 0, 200}, {0, 0, 1000, 3000}, {0, 0, 0, 1}};
    expect_exact_rm(ts, TS, "T*S");
    expect_exact_rm(st, ST, "S*T");
}

/* ---- rotation ------------------------------------------------------------ */

static void test_rotate_quarter_turns_exact(void **state)
{
    (void)state;
    double m[16];
    /* 90 degrees counter-clockwise (right hand) about each axis. */
    const double RX[4][4] = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
    const double RY[4][4] = {{0, 0, 1, 0}, {0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}};
    const double RZ[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    hgl_mat_rotate(m, 90, 1, 0, 0);
    expect_exact_rm(m, RX, "rotate 90 x");
    hgl_mat_rotate(m, 90, 0, 1, 0);
    expect_exact_rm(m, RY, "rotate 90 y");
    hgl_mat_rotate(m, 90, 0, 0, 1);
    expect_exact_rm(m, RZ, "rotate 90 z");
    /* A non-unit axis is normalised. */
    hgl_mat_rotate(m, 90, 0, 0, 5);
    expect_exact_rm(m, RZ, "rotate 90 about (0,0,5)");
    /* Equivalent angles. */
    hgl_mat_rotate(m, 450, 0, 0, 1);
    expect_exact_rm(m, RZ, "rotate 450 z");
    hgl_mat_rotate(m, -270, 0, 0, 1);
    expect_exact_rm(m, RZ, "rotate -270 z");
    /* A negative axis turns the other way: -90 about z. */
    const double RZm[4][4] = {{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    hgl_mat_rotate(m, 90, 0, 0, -1);
    expect_exact_rm(m, RZm, "rotate 90 about -z");
    hgl_mat_rotate(m, -90, 0, 0, 1);
    expect_exact_rm(m, RZm, "rotate -90 z");
    const double RZ180[4][4] = {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    hgl_mat_rotate(m, 180, 0, 0, 1);
    expect_exact_rm(m, RZ180, "rotate 180 z");
    const double I[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    hgl_mat_rotate(m, 360, 0, 1, 0);
    expect_exact_rm(m, I, "rotate 360 y");
    hgl_mat_rotate(m, 0, 1, 0, 0);
    expect_exact_rm(m, I, "rotate 0 x");

    /* Four quarter turns compose to the identity exactly. */
    double acc[16], r[16];
    hgl_mat_identity(acc);
    hgl_mat_rotate(r, 90, 1, 0, 0);
    for (int i = 0; i < 4; i++)
        hgl_mat_mul(acc, acc, r);
    expect_exact_rm(acc, I, "(Rx 90)^4");
}

/* Rodrigues: R v = v cos t + (k x v) sin t + k (k . v)(1 - cos t). */
static void rodrigues(long double ang_deg, long double ax, long double ay, long double az,
                      long double R[4][4])
{
    long double len = sqrtl(ax * ax + ay * ay + az * az);
    long double k[3] = {ax / len, ay / len, az / len};
    long double t = ang_deg * 3.14159265358979323846264338327950288L / 180.0L;
    long double c = cosl(t), s = sinl(t);
    memset(R, 0, sizeof(long double) * 16);
    R[3][3] = 1;
    for (int col = 0; col < 3; col++) {
        long double v[3] = {0, 0, 0};
        v[col] = 1;
        long double kxv[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2],
                              k[0] * v[1] - k[1] * v[0]};
        long double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
        for (int r = 0; r < 3; r++)
            R[r][col] = v[r] * c + kxv[r] * s + k[r] * kv * (1 - c);
    }
}

static void test_rotate_arbitrary(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5eed0002};
    for (int iter = 0; iter < 2000; iter++) {
        double ang = rt_range(&rng, -720, 720);
        double ax = rt_range(&rng, -3, 3), ay = rt_range(&rng, -3, 3), az = rt_range(&rng, -3, 3);
        if (iter % 7 == 0)
            ax *= 1e-6; /* nearly axis-aligned axes */
        if (iter % 11 == 0) {
            ax *= 1e150; /* huge axis: normalisation must not overflow */
            ay *= 1e150;
            az *= 1e150;
        }
        long double R[4][4];
        rodrigues(ang, ax, ay, az, R);
        double m[16];
        hgl_mat_rotate(m, ang, ax, ay, az);
        char what[96];
        snprintf(what, sizeof what, "rotate(%g; %g,%g,%g) vs Rodrigues", ang, ax, ay, az);
        expect_close_rm(m, R, 4e-15, what);

        /* R R^T = I and det R = 1, computed from hgl's matrix. */
        long double maxdev = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                long double s = 0;
                for (int k = 0; k < 3; k++)
                    s += (long double)CM(m, i, k) * CM(m, j, k);
                long double d = fabsl(s - (i == j ? 1.0L : 0.0L));
                maxdev = d > maxdev ? d : maxdev;
            }
        if (!(maxdev < 1e-14L))
            fail_msg("%s: |R R^T - I| = %Lg", what, maxdev);
        long double det =
            (long double)CM(m, 0, 0) * ((long double)CM(m, 1, 1) * CM(m, 2, 2) -
                                        (long double)CM(m, 1, 2) * CM(m, 2, 1)) -
            (long double)CM(m, 0, 1) * ((long double)CM(m, 1, 0) * CM(m, 2, 2) -
                                        (long double)CM(m, 1, 2) * CM(m, 2, 0)) +
            (long double)CM(m, 0, 2) * ((long double)CM(m, 1, 0) * CM(m, 2, 1) -
                                        (long double)CM(m, 1, 1) * CM(m, 2, 0));
        if (!(fabsl(det - 1) < 1e-14L))
            fail_msg("%s: det = %.20Lg", what, det);
        /* The axis is fixed, and the last row/column are those of the identity. */
        long double len = sqrtl((long double)ax * ax + (long double)ay * ay + (long double)az * az);
        long double k[3] = {ax / len, ay / len, az / len};
        for (int r = 0; r < 3; r++) {
            long double s = 0;
            for (int c = 0; c < 3; c++)
                s += CM(m, r, c) * k[c];
            if (!(fabsl(s - k[r]) < 1e-14L))
                fail_msg("%s: axis not fixed (row %d: %Lg vs %Lg)", what, r, s, k[r]);
        }
        for (int i = 0; i < 3; i++)
            if (CM(m, 3, i) != 0.0 || CM(m, i, 3) != 0.0)
                fail_msg("%s: last row/column not (0,0,0,1)", what);
        if (CM(m, 3, 3) != 1.0)
            fail_msg("%s: m33 != 1", what);
    }
}

static void test_rotate_zero_axis(void **state)
{
    (void)state;
    const double I[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    double m[16];
    for (int i = 0; i < 16; i++)
        m[i] = -7.0;
    hgl_mat_rotate(m, 37.0, 0, 0, 0);
    expect_exact_rm(m, I, "rotate about zero axis");
    hgl_mat_rotate(m, 90.0, 0, 0, 0);
    expect_exact_rm(m, I, "rotate 90 about zero axis");
}

/* ---- ortho, frustum (GL 1.1 spec 2.10.2, typed in row-major) ----------- */

static void ortho_ref(double l, double r, double b, double t, double n, double f, double R[4][4])
{
    double M[4][4] = {
        {2 / (r - l), 0, 0, -(r + l) / (r - l)},
        {0, 2 / (t - b), 0, -(t + b) / (t - b)},
        {0, 0, -2 / (f - n), -(f + n) / (f - n)},
        {0, 0, 0, 1},
    };
    memcpy(R, M, sizeof M);
}

static void frustum_ref(double l, double r, double b, double t, double n, double f, double R[4][4])
{
    double M[4][4] = {
        {2 * n / (r - l), 0, (r + l) / (r - l), 0},
        {0, 2 * n / (t - b), (t + b) / (t - b), 0},
        {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)},
        {0, 0, -1, 0},
    };
    memcpy(R, M, sizeof M);
}

static void expect_close_d(const double m[16], const double R[4][4], double rel, const char *what)
{
    long double L[4][4];
    double tol = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            L[r][c] = R[r][c];
            tol = fabs(R[r][c]) > tol ? fabs(R[r][c]) : tol;
        }
    expect_close_rm(m, L, rel * tol, what);
}

static void test_ortho_frustum(void **state)
{
    (void)state;
    double m[16], R[4][4];
    /* Hand values: glOrtho(0, 64, 0, 32, -1, 1) = [1/32 0 0 -1; 0 1/16 0 -1; 0 0 -1 0; 0 0 0 1]. */
    const double O[4][4] = {
        {1.0 / 32, 0, 0, -1}, {0, 1.0 / 16, 0, -1}, {0, 0, -1, 0}, {0, 0, 0, 1}};
    hgl_mat_ortho(m, 0, 64, 0, 32, -1, 1);
    expect_exact_rm(m, O, "ortho(0,64,0,32,-1,1)");
    /* glFrustum(-1, 1, -1, 1, 1, 3) = [1 0 0 0; 0 1 0 0; 0 0 -2 -3; 0 0 -1 0]. */
    const double F[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -2, -3}, {0, 0, -1, 0}};
    hgl_mat_frustum(m, -1, 1, -1, 1, 1, 3);
    expect_exact_rm(m, F, "frustum(-1,1,-1,1,1,3)");

    struct rt_rng rng = {0x5eed0003};
    for (int iter = 0; iter < 500; iter++) {
        double l = rt_range(&rng, -10, 10), r = rt_range(&rng, -10, 10);
        double b = rt_range(&rng, -10, 10), t = rt_range(&rng, -10, 10);
        double n = rt_range(&rng, 0.01, 5), f = n + rt_range(&rng, 0.01, 100);
        if (r == l || t == b)
            continue;
        char what[128];
        snprintf(what, sizeof what, "ortho(%g,%g,%g,%g,%g,%g)", l, r, b, t, n, f);
        ortho_ref(l, r, b, t, n, f, R);
        hgl_mat_ortho(m, l, r, b, t, n, f);
        expect_close_d(m, R, 1e-15, what);
        snprintf(what, sizeof what, "frustum(%g,%g,%g,%g,%g,%g)", l, r, b, t, n, f);
        frustum_ref(l, r, b, t, n, f, R);
        hgl_mat_frustum(m, l, r, b, t, n, f);
        expect_close_d(m, R, 1e-15, what);

        /* Semantic check, independent of the formula: the frustum maps the
         * eye-space corners (l, b, -n) and (r*f/n, t*f/n, -f) to NDC
         * (-1, -1, -1) and (1, 1, 1); the ortho box likewise. */
        double in[4] = {l, b, -n, 1}, out[4];
        hgl_mat_transform(m, in, out);
        const double want0[3] = {-1, -1, -1};
        for (int k = 0; k < 3; k++)
            if (!(fabs(out[k] / out[3] - want0[k]) < 1e-12))
                fail_msg("%s: near corner -> %g (axis %d)", what, out[k] / out[3], k);
        double in2[4] = {r * f / n, t * f / n, -f, 1};
        hgl_mat_transform(m, in2, out);
        for (int k = 0; k < 3; k++)
            if (!(fabs(out[k] / out[3] - 1.0) < 1e-9))
                fail_msg("%s: far corner -> %g (axis %d)", what, out[k] / out[3], k);
        hgl_mat_ortho(m, l, r, b, t, n, f);
        double in3[4] = {r, b, -f, 1};
        hgl_mat_transform(m, in3, out);
        const double want3[3] = {1, -1, 1};
        for (int k = 0; k < 3; k++)
            if (!(fabs(out[k] - want3[k]) < 1e-12) || out[3] != 1.0)
                fail_msg("ortho(%g..): corner -> %g (axis %d)", l, out[k], k);
    }
}

/* ---- transform ----------------------------------------------------------- */

static void test_transform(void **state)
{
    (void)state;
    /* Row-major C from test_mul_hand times (1, -1, 2, 0.5), by hand:
     * row 0: 1 - 2 + 6 + 2 = 7; row 1: 5 - 6 + 14 + 4 = 17;
     * row 2: 9 - 10 + 22 + 6 = 27; row 3: 13 - 14 + 30 + 8 = 37. */
    const double C[4][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}};
    double c[16];
    rm_to_cm(C, c);
    double in[4] = {1, -1, 2, 0.5}, out[4];
    hgl_mat_transform(c, in, out);
    const double want[4] = {7, 17, 27, 37};
    for (int k = 0; k < 4; k++)
        assert_true(out[k] == want[k]);
    /* in and out may alias (the header does not forbid it; hgl uses a temporary). */
    hgl_mat_transform(c, in, in);
    for (int k = 0; k < 4; k++)
        assert_true(in[k] == want[k]);

    /* Random integer matrices and vectors: exact against int64. */
    struct rt_rng rng = {0x5eed0004};
    for (int iter = 0; iter < 500; iter++) {
        int64_t A[4][4], v[4];
        double a[16], dv[4], o[4];
        for (int r = 0; r < 4; r++) {
            v[r] = rt_int(&rng, -100000, 100000);
            dv[r] = (double)v[r];
            for (int k = 0; k < 4; k++) {
                A[r][k] = rt_int(&rng, -100000, 100000);
                CM(a, r, k) = (double)A[r][k];
            }
        }
        hgl_mat_transform(a, dv, o);
        for (int r = 0; r < 4; r++) {
            int64_t s = 0;
            for (int k = 0; k < 4; k++)
                s += A[r][k] * v[k];
            if (o[r] != (double)s)
                fail_msg("transform row %d: %.17g vs %lld", r, o[r], (long long)s);
        }
    }
    /* Translate and rotate act on points as expected (w = 1) and leave
     * directions (w = 0) untranslated. */
    double t[16];
    hgl_mat_translate(t, 1, 2, 3);
    double p[4] = {10, 20, 30, 1}, d[4] = {10, 20, 30, 0}, q[4];
    hgl_mat_transform(t, p, q);
    assert_true(q[0] == 11 && q[1] == 22 && q[2] == 33 && q[3] == 1);
    hgl_mat_transform(t, d, q);
    assert_true(q[0] == 10 && q[1] == 20 && q[2] == 30 && q[3] == 0);
    double r[16];
    hgl_mat_rotate(r, 90, 0, 0, 1);
    hgl_mat_transform(r, p, q); /* (x, y) -> (-y, x) */
    assert_true(q[0] == -20 && q[1] == 10 && q[2] == 30 && q[3] == 1);
}

/* ---- inverse ------------------------------------------------------------------ */

static void expect_inverse_close(const double inv[16], const long double want[4][4], double rel,
                                 const char *what)
{
    double scale = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            scale = fabsl(want[r][c]) > scale ? (double)fabsl(want[r][c]) : scale;
    expect_close_rm(inv, want, rel * scale, what);
}

static void test_invert_known(void **state)
{
    (void)state;
    double m[16], inv[16];
    long double W[4][4];
    /* translate, scale: exact inverses */
    hgl_mat_translate(m, 2.5, -3, 0.125);
    assert_true(hgl_mat_invert(inv, m));
    const double Ti[4][4] = {{1, 0, 0, -2.5}, {0, 1, 0, 3}, {0, 0, 1, -0.125}, {0, 0, 0, 1}};
    expect_exact_rm(inv, Ti, "inverse of translate");
    hgl_mat_scale(m, 2, 4, 0.5);
    assert_true(hgl_mat_invert(inv, m));
    const double Si[4][4] = {{0.5, 0, 0, 0}, {0, 0.25, 0, 0}, {0, 0, 2, 0}, {0, 0, 0, 1}};
    expect_exact_rm(inv, Si, "inverse of scale");
    /* rotation: the transpose */
    hgl_mat_rotate(m, 37, 1, -2, 0.5);
    assert_true(hgl_mat_invert(inv, m));
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            W[r][c] = CM(m, c, r);
    expect_inverse_close(inv, W, 4e-16, "inverse of rotate = transpose");
    /* frustum: [1/A 0 0 C/A; 0 1/B 0 D/B; 0 0 0 -1; 0 0 1/G E/G] (by hand from
     * F = [A 0 C 0; 0 B D 0; 0 0 E G; 0 0 -1 0]) */
    const double l = -0.3, r = 0.7, b = -0.2, t = 0.45, n = 0.5, f = 40;
    hgl_mat_frustum(m, l, r, b, t, n, f);
    assert_true(hgl_mat_invert(inv, m));
    long double A = 2.0L * n / (r - l), B = 2.0L * n / (t - b), C = ((long double)r + l) / (r - l),
                D = ((long double)t + b) / (t - b), E = -((long double)f + n) / (f - n),
                G = -2.0L * f * n / (f - n);
    const long double Fi[4][4] = {
        {1 / A, 0, 0, C / A}, {0, 1 / B, 0, D / B}, {0, 0, 0, -1}, {0, 0, 1 / G, E / G}};
    expect_inverse_close(inv, Fi, 1e-15, "inverse of frustum");
    /* ortho: [ (r-l)/2 0 0 (r+l)/2; 0 (t-b)/2 0 (t+b)/2; 0 0 -(f-n)/2 -(f+n)/2; 0 0 0 1 ] */
    hgl_mat_ortho(m, l, r, b, t, n, f);
    assert_true(hgl_mat_invert(inv, m));
    const long double Oi[4][4] = {{((long double)r - l) / 2, 0, 0, ((long double)r + l) / 2},
                                  {0, ((long double)t - b) / 2, 0, ((long double)t + b) / 2},
                                  {0, 0, -((long double)f - n) / 2, -((long double)f + n) / 2},
                                  {0, 0, 0, 1}};
    expect_inverse_close(inv, Oi, 1e-15, "inverse of ortho");
    /* badly scaled but perfectly invertible */
    hgl_mat_scale(m, 0x1p-70, 0x1p70, 3);
    assert_true(hgl_mat_invert(inv, m));
    const long double Bi[4][4] = {{0x1p70L, 0, 0, 0}, {0, 0x1p-70L, 0, 0}, {0, 0, 1 / 3.0L, 0},
                                  {0, 0, 0, 1}};
    for (int rr = 0; rr < 4; rr++)
        for (int cc = 0; cc < 4; cc++)
            if (!(fabsl(CM(inv, rr, cc) - Bi[rr][cc]) <= 1e-16L * fabsl(Bi[rr][cc])))
                fail_msg("inverse of scale(2^-70, 2^70, 3): (%d,%d) = %g", rr, cc, CM(inv, rr, cc));
    /* out may alias m */
    hgl_mat_scale(m, 2, 4, 0.5);
    assert_true(hgl_mat_invert(m, m));
    expect_exact_rm(m, Si, "inverse in place");
}

/* Integer matrices with determinant +-1 built from elementary operations,
 * whose inverse (the inverse operations in reverse order) is an exact
 * integer matrix; and M * inv(M) = I for random well-conditioned M. */
static void test_invert_random(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5eed0005};
    int bad = 0;
    for (int iter = 0; iter < 400; iter++) {
        int64_t U[4][4], V[4][4]; /* U = E_k ... E_1, V = U^-1 */
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                U[r][c] = V[r][c] = r == c;
        for (int k = 0; k < 6; k++) {
            int i = (int)rt_int(&rng, 0, 3), j = (int)rt_int(&rng, 0, 3);
            if (i == j)
                continue;
            int64_t q = rt_int(&rng, -3, 3);
            /* row_i += q row_j on U; column_j -= q column_i on V */
            for (int c = 0; c < 4; c++)
                U[i][c] += q * U[j][c];
            for (int r = 0; r < 4; r++)
                V[r][j] -= q * V[r][i];
        }
        double m[16], inv[16];
        long double want[4][4];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                CM(m, r, c) = (double)U[r][c];
                want[r][c] = (long double)V[r][c];
            }
        if (!hgl_mat_invert(inv, m)) {
            bad++;
            continue;
        }
        char what[64];
        snprintf(what, sizeof what, "unimodular %d", iter);
        expect_inverse_close(inv, want, 1e-10, what);
    }
    for (int iter = 0; iter < 400; iter++) {
        double m[16], inv[16];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                CM(m, r, c) = rt_range(&rng, -1, 1) + (r == c ? 5 : 0);
        if (!hgl_mat_invert(inv, m)) {
            bad++;
            continue;
        }
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                long double sum = 0;
                for (int k = 0; k < 4; k++)
                    sum += (long double)CM(m, r, k) * CM(inv, k, c);
                if (!(fabsl(sum - (r == c)) < 1e-14L))
                    fail_msg("random %d: (M inv(M))[%d][%d] = %.17Lg", iter, r, c, sum);
            }
    }
    if (bad)
        fail_msg("%d invertible matrices reported singular", bad);
}

/* The header's contract: false, out untouched, when m is singular.  Every
 * matrix below is exactly singular (integer entries, dependent rows or
 * columns) or not finite. */
static void test_invert_singular(void **state)
{
    (void)state;
    static const struct {
        const char *what;
        double rm[4][4];
    } cases[] = {
        {"zero matrix", {{0}}},
        {"zero row", {{1, 2, 3, 4}, {0, 0, 0, 0}, {5, 6, 7, 8}, {1, 0, 0, 1}}},
        {"zero column", {{1, 0, 3, 4}, {2, 0, 5, 1}, {5, 0, 7, 8}, {1, 0, 0, 1}}},
        {"two equal rows", {{1, 2, 3, 4}, {5, 6, 7, 8}, {1, 2, 3, 4}, {0, 0, 0, 1}}},
        {"glScale(1, 1, 0)", {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}}},
        {"[1 2 3; 4 5 6; 7 8 9] block", {{1, 2, 3, 0}, {4, 5, 6, 0}, {7, 8, 9, 0}, {0, 0, 0, 1}}},
        {"its transpose", {{1, 4, 7, 0}, {2, 5, 8, 0}, {3, 6, 9, 0}, {0, 0, 0, 1}}},
        {"row 3 = row 1 + row 2",
         {{2, 3, 5, 7}, {11, 13, 17, 19}, {13, 16, 22, 26}, {1, 1, 1, 1}}},
        {"projection 3I - n n^T, n = (1, 1, 1)",
         {{2, -1, -1, 0}, {-1, 2, -1, 0}, {-1, -1, 2, 0}, {0, 0, 0, 1}}},
        {"rank 2: u v^T + w z^T",
         {{3, 5, 7, 9}, {1, 3, 5, 7}, {4, 6, 8, 10}, {2, 4, 6, 8}}},
        {"planar shadow matrix, light (1, 2, 3, 1), plane y = 0",
         /* the classic: (plane . light) I - light plane^T with plane (0, 1, 0, 0) */
         {{2, -1, 0, 0}, {0, 0, 0, 0}, {0, -3, 2, 0}, {0, -1, 0, 2}}},
    };
    int bad = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double m[16], out[16], mark[16];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                CM(m, r, c) = cases[k].rm[r][c];
        for (int i = 0; i < 16; i++)
            out[i] = mark[i] = -12345.0 - i;
        bool ok = hgl_mat_invert(out, m);
        if (ok || memcmp(out, mark, sizeof out) != 0) {
            double mx = 0;
            for (int i = 0; i < 16; i++)
                mx = fabs(out[i]) > mx ? fabs(out[i]) : mx;
            print_error("singular matrix \"%s\": hgl_mat_invert returned %s, largest entry of "
                        "out %.3g\n",
                        cases[k].what, ok ? "true" : "false", mx);
            bad++;
        }
    }
    /* not finite */
    const double vals[3] = {NAN, INFINITY, -INFINITY};
    for (int v = 0; v < 3; v++)
        for (int i = 0; i < 16; i += 5) {
            double m[16], out[16];
            hgl_mat_identity(m);
            m[i] = vals[v];
            if (hgl_mat_invert(out, m)) {
                print_error("matrix with entry %d = %g: inverted\n", i, vals[v]);
                bad++;
            }
        }
    if (bad)
        fail_msg("%d singular or non-finite matrices reported invertible (or out written)", bad);
}

/* hgl_transform_vertex's shortcut for an identity texture matrix without
 * texgen must give, bit for bit, what the full product gives (the same
 * state with texture_identity false): zeros of either sign among negative
 * and positive coordinates, infinities and NaN included. */
static void test_texture_identity_shortcut(void **state)
{
    (void)state;
    struct hgl_vertex_state vs;
    memset(&vs, 0, sizeof vs);
    hgl_mat_identity(vs.mvp);
    hgl_mat_identity(vs.modelview);
    hgl_mat_identity(vs.texture_matrix);
    vs.texturing = true;
    static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -3.25f, 1e-40f, -1e-40f,
                                    3.4e38f, -3.4e38f, INFINITY, -INFINITY, NAN};
    const int ns = (int)(sizeof special / sizeof special[0]);
    unsigned seed = 0x7e5707u;
    int tried = 0;
    for (int it = 0; it < 60000; it++) {
        float tc[4];
        for (int k = 0; k < 4; k++) {
            seed = seed * 1664525u + 1013904223u;
            tc[k] = special[(seed >> 8) % (unsigned)ns];
        }
        const double obj[4] = {0.25, -0.5, 0.75, 1.0};
        const float color[4] = {0.1f, 0.2f, 0.3f, 0.4f}, normal[3] = {0, 0, 1};
        struct hgl_vertex_in in = {obj, color, tc, normal, color};
        struct hgl_rvertex fast, full;
        memset(&fast, 0, sizeof fast);
        memset(&full, 0, sizeof full);
        vs.texture_identity = true;
        hgl_transform_vertex(&vs, &in, &fast);
        vs.texture_identity = false;
        hgl_transform_vertex(&vs, &in, &full);
        for (int k = 0; k < 4; k++) {
            uint32_t a, b;
            memcpy(&a, &fast.attr[4 + k], 4);
            memcpy(&b, &full.attr[4 + k], 4);
            if (a != b)
                fail_msg("tc (%g %g %g %g): component %d is %08x, the product gives %08x", tc[0],
                         tc[1], tc[2], tc[3], k, a, b);
        }
        tried++;
    }
    assert_int_equal(tried, 60000);
}

/* Bits of a float, with every NaN the same (a NaN's payload is not a
 * value). */
static uint32_t float_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, 4);
    return f != f ? 0x7fc00000u : b;
}

/* The values of the vertex stage's tests: matrix entries and positions
 * (zeros of either sign, subnormals, products beyond the float range, some
 * just past FLT_MAX, which a plain conversion would round back to FLT_MAX,
 * infinities and NaN), and the same for colors and texture coordinates
 * (and values just either side of 1). */
static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 3.0e38, -3.0e38,
                                 3.4028235e38, -3.4028235e38,
                                 1e-310, 1e300, INFINITY, -INFINITY, NAN};
static const float cspecial[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.25f, 1.5f, 1e-40f, -1e-40f, 3.4e38f,
                                 1.0000001f, 0.99999994f, INFINITY, -INFINITY, NAN};
static const unsigned nspecial = sizeof special / sizeof special[0];
static const unsigned ncspecial = sizeof cspecial / sizeof cspecial[0];
#define NEXT() (seed = seed * 1664525u + 1013904223u, seed >> 8)

/* hgl_transform_vertex's clip coordinates and clamped colors, bit for bit
 * what the scalar definition gives: each row ((m0 x + m1 y) + m2 z) + m3 w
 * in double, rounded to float with everything beyond the float range
 * (FLT_MAX included, up to its rounding) infinite; each color component
 * c > 0 ? c : 0, then below 1 or 1.  Matrices and positions mix ordinary
 * values with zeros of either sign, subnormals, values whose products
 * leave the float range (and some just past FLT_MAX, which a plain
 * conversion would round back to FLT_MAX), infinities and NaN. */
static void test_transform_clip_colors(void **state)
{
    (void)state;
    unsigned seed = 0xc11bu;
    struct hgl_vertex_state vs;
    memset(&vs, 0, sizeof vs);
    int checked = 0;
    for (int it = 0; it < 40000; it++) {
        for (int i = 0; i < 16; i++) {
            const unsigned r = NEXT();
            vs.mvp[i] = r % 4 ? ((double)(r % 2001) - 1000.0) / 7.0 : special[(r >> 2) % nspecial];
        }
        double obj[4];
        float color[4], back[4];
        for (int k = 0; k < 4; k++) {
            const unsigned r = NEXT(), q = NEXT();
            obj[k] = r % 3 ? ((double)(r % 100001) - 50000.0) / 3.0 : special[(r >> 2) % nspecial];
            color[k] = q % 2 ? (float)(q % 1000) / 500.0f - 0.5f : cspecial[(q >> 1) % ncspecial];
            back[k] = cspecial[(q >> 5) % ncspecial];
        }
        if (it % 5 == 0)
            obj[3] = 1.0;
        const float tc[4] = {0, 0, 0, 1}, normal[3] = {0, 0, 1};
        struct hgl_vertex_in in = {obj, color, tc, normal, back};
        struct hgl_rvertex out;
        memset(&out, 0, sizeof out);
        hgl_transform_vertex(&vs, &in, &out);
        for (int r = 0; r < 4; r++) {
            const double *m = vs.mvp;
            double d = m[r] * obj[0];
            d = d + m[4 + r] * obj[1];
            d = d + m[8 + r] * obj[2];
            d = d + m[12 + r] * obj[3];
            const float want = d > FLT_MAX ? INFINITY : d < -FLT_MAX ? -INFINITY : (float)d;
            if (float_bits(out.clip[r]) != float_bits(want))
                fail_msg("iteration %d: clip[%d] is %.9g, the definition gives %.9g (%.17g)", it, r,
                         (double)out.clip[r], (double)want, d);
            for (int b = 0; b < 2; b++) {
                float c = (b ? back : color)[r];
                c = c > 0.0f ? c : 0.0f;
                c = c < 1.0f ? c : 1.0f;
                const float got = out.attr[(b ? 8 : 0) + r];
                if (float_bits(got) != float_bits(c))
                    fail_msg("iteration %d: %s color %d is %.9g, clamped %.9g", it, b ? "back" : "front",
                             r, (double)got, (double)c);
            }
            checked++;
        }
    }
    assert_int_equal(checked, 4 * 40000);
}

/* hgl_transform_plain must give, field for field and bit for bit, what
 * hgl_transform_vertex gives for the vertex its inputs stand for: (x, y, z,
 * 1); the color with alpha 1 unless four components are read, as back
 * color too; the texture coordinates (s, t, 0, 1) unless four are read.
 * Runs of up to 32 vertices at random byte offsets (no alignment), with
 * texturing on and off (the texture fields are then left as they were),
 * and the values of test_transform_clip_colors and
 * test_texture_identity_shortcut: zeros of both signs, subnormals,
 * products beyond the float range, infinities and NaN (a texture
 * coordinate that is not finite takes the full product). */
/* A vertex state for hgl_transform_plain: identity modelview and texture
 * matrices, the rest 0 (mvp set by the test). */
static void plain_state(struct hgl_vertex_state *vs)
{
    memset(vs, 0, sizeof *vs);
    hgl_mat_identity(vs->modelview);
    hgl_mat_identity(vs->texture_matrix);
    vs->texture_identity = true;
}

static void test_transform_plain(void **state)
{
    (void)state;
    unsigned seed = 0x9a1eu;
    struct hgl_vertex_state vs;
    plain_state(&vs);
    unsigned char mem[32 * 48 + 64];
    int checked = 0, full_products = 0, ran[4] = {0, 0, 0, 0};
    static const char *const impls[4] = {"c", "sse2", "avx2", "avx512"};
    for (int it = 0; it < 4000; it++) {
        for (int i = 0; i < 16; i++) {
            const unsigned r = NEXT();
            vs.mvp[i] = r % 5 ? ((double)(r % 2001) - 1000.0) / 9.0 : special[(r >> 3) % nspecial];
        }
        vs.texturing = it % 3 != 0;
        const bool color4 = it % 2, tex4 = it % 4 >= 2;
        const size_t n = 1 + NEXT() % 32;
        const void *pos[32], *col[32], *tex[32];
        float fv[32][11];
        for (size_t k = 0; k < n; k++) {
            for (int c = 0; c < 11; c++) {
                const unsigned r = NEXT();
                fv[k][c] = r % 3 ? (float)((double)(r % 4001) / 1000.0 - 2.0) : cspecial[(r >> 2) % ncspecial];
            }
            /* each vertex's 44 bytes at an odd place of its own */
            unsigned char *at = mem + 48 * k + 1 + NEXT() % 3;
            memcpy(at, fv[k], sizeof fv[k]);
            pos[k] = at;
            col[k] = at + 12;
            tex[k] = at + 28;
        }
        /* each implementation the machine has (raster/simd.c chooses the
         * vertex stage's with the pixel loop's) */
        for (int im = 0; im < 4; im++) {
            if (!hgl_kernels_force(impls[im]))
                continue;
            ran[im]++;
            struct hgl_rvertex got[32], want[32];
            memset(got, 0x5a, sizeof got);
            memset(want, 0x5a, sizeof want);
            hgl_transform_plain(&vs, n, pos, col, color4, tex, tex4, got);
            for (size_t k = 0; k < n; k++) {
                const float *f = fv[k];
                const double obj[4] = {f[0], f[1], f[2], 1.0};
                const float color[4] = {f[3], f[4], f[5], color4 ? f[6] : 1.0f};
                const float tc[4] = {f[7], f[8], tex4 ? f[9] : 0.0f, tex4 ? f[10] : 1.0f};
                const float normal[3] = {0.0f, 0.0f, 1.0f};
                const struct hgl_vertex_in in = {obj, color, tc, normal, color};
                hgl_transform_vertex(&vs, &in, &want[k]);
                if (vs.texturing && !(tc[0] - tc[0] == 0.0f && tc[1] - tc[1] == 0.0f &&
                                      tc[2] - tc[2] == 0.0f && tc[3] - tc[3] == 0.0f))
                    full_products++;
                for (int c = 0; c < 4 + HGL_MAX_VARYINGS; c++) {
                    const float a = c < 4 ? got[k].clip[c] : got[k].attr[c - 4];
                    const float b = c < 4 ? want[k].clip[c] : want[k].attr[c - 4];
                    uint32_t ab, bb;
                    memcpy(&ab, &a, 4);
                    memcpy(&bb, &b, 4);
                    if (a != a && b != b)
                        continue; /* (a NaN's payload is not a value) */
                    if (ab != bb)
                        fail_msg("%s, iteration %d, vertex %zu (color4 %d, tex4 %d, texturing %d): "
                                 "field %d is %08x, hgl_transform_vertex gives %08x",
                                 impls[im], it, k, color4, tex4, vs.texturing, c, ab, bb);
                    checked++;
                }
            }
        }
    }
    /* (the best implementation again, for the tests after this one) */
    if (!hgl_kernels_force("avx512") && !hgl_kernels_force("avx2") && !hgl_kernels_force("sse2"))
        hgl_kernels_force("c");
    print_message("plain transform: c %d, sse2 %d, avx2 %d, avx512 %d runs\n", ran[0], ran[1], ran[2],
                  ran[3]);
    assert_int_equal(ran[0], 4000);
    assert_true(checked > 4000 * 20);
    assert_true(full_products > 100); /* (the fallback was reached) */
}

/* hgl_transform_plain_yw must give the clip y and w that
 * hgl_transform_plain gives (which test_transform_plain holds to
 * hgl_transform_vertex), bit for bit, in every implementation: positions
 * a stride apart from 12 to 64 bytes at an odd place, runs of 1 to 40
 * vertices (the vector loop's four and the rest), with the special values
 * of test_transform_plain in the matrix and the positions (products beyond
 * the float range, which become infinities, and NaN). */
static void test_transform_plain_yw(void **state)
{
    (void)state;
    unsigned seed = 0x7e11u;
    struct hgl_vertex_state vs;
    plain_state(&vs);
    static const char *const impls[4] = {"c", "sse2", "avx2", "avx512"};
    enum { MAXV = 40 };
    unsigned char mem[MAXV * 64 + 16];
    int ran[4] = {0, 0, 0, 0}, checked = 0, beyond = 0;
    for (int it = 0; it < 3000; it++) {
        for (int i = 0; i < 16; i++) {
            const unsigned r = NEXT();
            vs.mvp[i] = r % 5 ? ((double)(r % 2001) - 1000.0) / 9.0 : special[(r >> 3) % nspecial];
        }
        const size_t n = 1 + NEXT() % MAXV, stride = 12 + NEXT() % 53;
        unsigned char *base = mem + 1 + NEXT() % 7;
        const void *pos[MAXV], *col[MAXV], *tex[MAXV];
        static const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f}, st[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        for (size_t k = 0; k < n; k++) {
            float f[3];
            for (int c = 0; c < 3; c++) {
                const unsigned r = NEXT();
                f[c] = r % 3 ? (float)((double)(r % 4001) / 1000.0 - 2.0) : cspecial[(r >> 2) % ncspecial];
            }
            memcpy(base + k * stride, f, sizeof f);
            pos[k] = base + k * stride;
            col[k] = white;
            tex[k] = st;
        }
        for (int im = 0; im < 4; im++) {
            if (!hgl_kernels_force(impls[im]))
                continue;
            ran[im]++;
            struct hgl_rvertex want[MAXV];
            float y[MAXV + 1], w[MAXV + 1];
            y[n] = w[n] = 12345.0f; /* (nothing past the n-th is written) */
            hgl_transform_plain(&vs, n, pos, col, true, tex, true, want);
            hgl_transform_plain_yw(&vs, n, base, stride, y, w);
            assert_true(y[n] == 12345.0f && w[n] == 12345.0f);
            for (size_t k = 0; k < n; k++) {
                const float got[2] = {y[k], w[k]}, ref[2] = {want[k].clip[1], want[k].clip[3]};
                for (int c = 0; c < 2; c++) {
                    uint32_t a, b;
                    memcpy(&a, &got[c], 4);
                    memcpy(&b, &ref[c], 4);
                    if (got[c] != got[c] && ref[c] != ref[c])
                        continue; /* (a NaN's payload is not a value) */
                    if (a != b)
                        fail_msg("%s, iteration %d, vertex %zu: clip %s is %08x, hgl_transform_plain gives %08x",
                                 impls[im], it, k, c ? "w" : "y", a, b);
                    beyond += isinf(ref[c]) != 0;
                    checked++;
                }
            }
        }
    }
    if (!hgl_kernels_force("avx512") && !hgl_kernels_force("avx2") && !hgl_kernels_force("sse2"))
        hgl_kernels_force("c");
    print_message("plain y and w: c %d, sse2 %d, avx2 %d, avx512 %d runs; %d values, %d beyond the "
                  "float range\n",
                  ran[0], ran[1], ran[2], ran[3], checked, beyond);
    assert_int_equal(ran[0], 3000);
    assert_true(checked > 3000 * 20);
    assert_true(beyond > 100); /* (the vector loop's scalar conversion was reached) */
}
#undef NEXT

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identity),
        cmocka_unit_test(test_mul_hand),
        cmocka_unit_test(test_mul_random_exact),
        cmocka_unit_test(test_translate_scale),
        cmocka_unit_test(test_rotate_quarter_turns_exact),
        cmocka_unit_test(test_rotate_arbitrary),
        cmocka_unit_test(test_rotate_zero_axis),
        cmocka_unit_test(test_ortho_frustum),
        cmocka_unit_test(test_transform),
        cmocka_unit_test(test_texture_identity_shortcut),
        cmocka_unit_test(test_transform_clip_colors),
        cmocka_unit_test(test_transform_plain),
        cmocka_unit_test(test_transform_plain_yw),
        cmocka_unit_test(test_invert_known),
        cmocka_unit_test(test_invert_random),
        cmocka_unit_test(test_invert_singular),
    };
    return cmocka_run_group_tests_name("raster_matrix", tests, NULL, NULL);
}
