/*
 * test_setup.c - triangle setup of the homogeneous rasterizer
 * (src/raster/setup.c) against identities and brute force computed here in
 * long double:
 *
 *  - the edge vectors are the columns of adj(M): M adj(M) = det I, within a
 *    rounding bound derived from the magnitudes of the products involved;
 *  - det against an independent (Sarrus) determinant;
 *  - facing: window-space winding for w > 0 triangles, and for triangles
 *    crossing w = 0 the sign of the area of the polygon clipped (by this
 *    test) to w > 0, which is what GL 1.1 2.13.1 defines facing from;
 *  - culling drops exactly the expected triangles;
 *  - hgl_cross3 antisymmetry bit for bit, and exact negation of shared edges
 *    at pixel centres (never both, never neither);
 *  - Blinn boxes are supersets of brute-force coverage, with trivial
 *    rejection, w <= 0 rejection and the x = 0, w = 0 vertex;
 *  - degenerate and non-finite input;
 *  - the boxes, edges and determinants of four triangles at once
 *    (hgl_blinn_quad) against hgl_setup_box one by one, bit for bit.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "raster/kernels.h"
#include "raster/raster.h"
#include "rt_common.h"
#include "rt_rvertex.h"

#define FW 64
#define FH 64
#define U (DBL_EPSILON / 2) /* unit roundoff of double */

typedef long double ld;

static struct hgl_raster_state make_state(int vx, int vy, int vw, int vh)
{
    return rt_viewport_state(vx, vy, vw, vh, FW, FH); /* (cull HGL_CULL_NONE: 0) */
}

/* The test's own fold, in long double. */
static void fold_ld(const struct hgl_raster_state *st, const float c[4], ld out[3])
{
    out[0] = (ld)c[0] * st->sx + (ld)c[3] * st->ox;
    out[1] = (ld)c[1] * st->sy + (ld)c[3] * st->oy;
    out[2] = c[3];
}

static void cross_ld(const ld a[3], const ld b[3], ld o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Sarrus, a different expansion from hgl's v0 . (v1 x v2). */
static ld det_sarrus(const ld m[3][3], ld *absum)
{
    ld t[6] = {m[0][0] * m[1][1] * m[2][2], m[0][1] * m[1][2] * m[2][0],
               m[0][2] * m[1][0] * m[2][1], -m[0][2] * m[1][1] * m[2][0],
               -m[0][0] * m[1][2] * m[2][1], -m[0][1] * m[1][0] * m[2][2]};
    ld s = 0, a = 0;
    for (int i = 0; i < 6; i++) {
        s += t[i];
        a += fabsl(t[i]);
    }
    if (absum)
        *absum = a;
    return s;
}

/* Random triangles.  kind 0: all w > 0 (NDC within [-1.5, 1.5]); kind 1:
 * crossing w = 0; kind 2: all w > 0, tiny or huge w scales. */
static void random_tri(struct rt_rng *rng, int kind, struct hgl_rvertex v[3])
{
    for (;;) {
        int npos = 0;
        for (int i = 0; i < 3; i++) {
            double w, x, y, z;
            if (kind == 1) {
                w = rt_range(rng, -2, 2);
                x = rt_range(rng, -3, 3);
                y = rt_range(rng, -3, 3);
                z = rt_range(rng, -3, 3);
            } else {
                w = kind == 0 ? rt_range(rng, 0.05, 5) : pow(10.0, rt_range(rng, -6, 6));
                x = rt_range(rng, -1.5, 1.5) * w;
                y = rt_range(rng, -1.5, 1.5) * w;
                z = rt_range(rng, -1, 1) * w;
            }
            rt_rvertex(&v[i], x, y, z, w);
            npos += v[i].clip[3] > 0;
        }
        if (kind != 1 || (npos > 0 && npos < 3))
            return;
    }
}

/* ---- M adj(M) = det I, det ----------------------------------------------- */

static void test_adjugate_identity(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70001};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    int checked = 0, bad_id = 0, bad_det = 0, bad_fold = 0;
    ld worst = 0;
    for (int iter = 0; iter < 6000; iter++) {
        struct hgl_rvertex v[3];
        random_tri(&rng, iter % 3, v);
        struct hgl_tri_setup tri;
        if (!hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri))
            continue;
        checked++;
        double V[3][3];
        ld VL[3][3];
        for (int i = 0; i < 3; i++) {
            hgl_fold_vertex(&st, v[i].clip, V[i]);
            fold_ld(&st, v[i].clip, VL[i]);
            for (int k = 0; k < 3; k++)
                if (fabsl((ld)V[i][k] - VL[i][k]) > U * fabsl(VL[i][k]))
                    bad_fold++;
        }
        double s = tri.det > 0 ? 1.0 : -1.0;
        /* e_j (unadjusted) and the magnitude of its products. */
        ld e[3][3], T[3][3];
        for (int j = 0; j < 3; j++) {
            const double *a = V[(j + 1) % 3], *b = V[(j + 2) % 3];
            T[j][0] = fabsl((ld)a[1] * b[2]) + fabsl((ld)a[2] * b[1]);
            T[j][1] = fabsl((ld)a[2] * b[0]) + fabsl((ld)a[0] * b[2]);
            T[j][2] = fabsl((ld)a[0] * b[1]) + fabsl((ld)a[1] * b[0]);
            for (int k = 0; k < 3; k++)
                e[j][k] = (ld)tri.e[j][k] * s;
        }
        ld detl = det_sarrus(VL, NULL);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                ld sum = 0, S = 0;
                for (int k = 0; k < 3; k++) {
                    sum += (ld)V[i][k] * e[j][k];
                    S += fabsl((ld)V[i][k]) * T[j][k];
                }
                ld want = i == j ? detl : 0;
                ld err = fabsl(sum - want);
                ld tol = 8 * U * S;
                if (S > 0 && err / S > worst)
                    worst = err / S;
                if (!(err <= tol)) {
                    if (bad_id < 5)
                        print_error("iter %d: (M adj M)[%d][%d] = %.6Lg, want %.6Lg, tol %.3Lg\n",
                                    iter, i, j, sum, want, tol);
                    bad_id++;
                }
            }
        ld S00 = 0;
        for (int k = 0; k < 3; k++)
            S00 += fabsl((ld)V[0][k]) * T[0][k];
        if (!(fabsl((ld)tri.det - detl) <= 8 * U * S00)) {
            if (bad_det < 5)
                print_error("iter %d: det %.17g vs %.17Lg\n", iter, tri.det, detl);
            bad_det++;
        }
    }
    print_message("adjugate: %d triangles checked, worst |err|/bound-scale %.3Lg\n", checked,
                  worst);
    assert_true(checked > 4000);
    if (bad_id || bad_det || bad_fold)
        fail_msg("M adj(M) off in %d entries, det off in %d, fold off in %d", bad_id, bad_det,
                 bad_fold);
}

/* ---- facing -------------------------------------------------------------- */

/* Sutherland-Hodgman of the homogeneous triangle against w >= eps; returns
 * the window-space polygon's signed area (twice), or 0 if empty. */
static ld clipped_area(const ld V[3][3], ld eps)
{
    ld in[3][3], out[8][3];
    memcpy(in, V, sizeof in);
    int n = 0;
    for (int i = 0; i < 3; i++) {
        const ld *a = in[i], *b = in[(i + 1) % 3];
        ld da = a[2] - eps, db = b[2] - eps;
        if (da >= 0) {
            memcpy(out[n++], a, sizeof out[0]);
        }
        if ((da >= 0) != (db >= 0)) {
            ld t = da / (da - db);
            for (int k = 0; k < 3; k++)
                out[n][k] = a[k] + t * (b[k] - a[k]);
            n++;
        }
    }
    if (n < 3)
        return 0;
    ld area = 0;
    for (int i = 0; i < n; i++) {
        const ld *a = out[i], *b = out[(i + 1) % n];
        area += (a[0] / a[2]) * (b[1] / b[2]) - (b[0] / b[2]) * (a[1] / a[2]);
    }
    return area;
}

static void test_facing(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70002};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    int bad = 0, n = 0, next = 0;
    for (int iter = 0; iter < 4000; iter++) {
        /* Window-space points, CCW (y up), area >= 1 pixel. */
        double p[3][2];
        ld area;
        do {
            for (int i = 0; i < 3; i++) {
                p[i][0] = rt_range(&rng, -20, FW + 20);
                p[i][1] = rt_range(&rng, -20, FH + 20);
            }
            area = ((ld)p[1][0] - p[0][0]) * ((ld)p[2][1] - p[0][1]) -
                   ((ld)p[2][0] - p[0][0]) * ((ld)p[1][1] - p[0][1]);
        } while (fabsl(area) < 2);
        if (area < 0) { /* make it CCW */
            double t[2] = {p[1][0], p[1][1]};
            p[1][0] = p[2][0];
            p[1][1] = p[2][1];
            p[2][0] = t[0];
            p[2][1] = t[1];
        }
        struct hgl_rvertex v[3];
        for (int i = 0; i < 3; i++) {
            double w = pow(10.0, rt_range(&rng, -3, 3));
            rt_rvertex(&v[i], (p[i][0] - st.ox) / st.sx * w, (p[i][1] - st.oy) / st.sy * w,
                       0, w);
        }
        struct hgl_tri_setup tri;
        for (int ccw = 0; ccw < 2; ccw++) {
            st.front_is_ccw = ccw;
            if (hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri)) {
                n++;
                bad += tri.front != (bool)ccw;
            }
            if (hgl_setup_triangle(&st, &v[0], &v[2], &v[1], &tri)) {
                n++;
                bad += tri.front != !ccw;
            }
            if (hgl_setup_triangle(&st, &v[1], &v[2], &v[0], &tri)) { /* rotation keeps it */
                n++;
                bad += tri.front != (bool)ccw;
            }
        }
        st.front_is_ccw = true;

        /* Crossing w = 0: facing of the part with w > 0. */
        struct hgl_rvertex x[3];
        random_tri(&rng, 1, x);
        ld VL[3][3];
        for (int i = 0; i < 3; i++)
            fold_ld(&st, x[i].clip, VL[i]);
        ld wmax = 0;
        for (int i = 0; i < 3; i++)
            wmax = fabsl(VL[i][2]) > wmax ? fabsl(VL[i][2]) : wmax;
        ld a = clipped_area(VL, wmax * 1e-3L);
        if (fabsl(a) < 1e-3L)
            continue;
        if (hgl_setup_triangle(&st, &x[0], &x[1], &x[2], &tri)) {
            next++;
            if (tri.front != (a > 0)) {
                if (bad < 5)
                    print_error("external triangle %d: clipped area %Lg, front %d\n", iter, a,
                                tri.front);
                bad++;
            }
        }
    }
    print_message("facing: %d w>0 setups, %d external\n", n, next);
    assert_true(n > 10000 && next > 1000);
    if (bad)
        fail_msg("%d facing mismatches", bad);
}

/* ---- culling ------------------------------------------------------------- */

static void test_culling(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70003};
    int bad = 0, dropped = 0, kept = 0;
    for (int iter = 0; iter < 3000; iter++) {
        struct hgl_raster_state st = make_state(0, 0, FW, FH);
        struct hgl_rvertex v[3];
        random_tri(&rng, iter % 2, v);
        ld VL[3][3], absum;
        for (int i = 0; i < 3; i++)
            fold_ld(&st, v[i].clip, VL[i]);
        ld d = det_sarrus(VL, &absum);
        if (fabsl(d) < 1e-9L * absum)
            continue;
        struct hgl_tri_setup tri;
        bool visible = hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri);
        for (int ccw = 0; ccw < 2; ccw++)
            for (unsigned cull = 0; cull < 4; cull++) {
                st.front_is_ccw = ccw;
                st.cull = cull;
                bool front = (d > 0) == (bool)ccw;
                bool culled = ((cull & HGL_CULL_FRONT) && front) ||
                              ((cull & HGL_CULL_BACK) && !front);
                bool want = visible && !culled;
                bool got = hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri);
                if (got != want) {
                    if (bad < 5)
                        print_error("iter %d cull %u ccw %d: setup %d, expected %d\n", iter, cull,
                                    ccw, got, want);
                    bad++;
                }
                if (visible)
                    *(culled ? &dropped : &kept) += 1;
            }
    }
    print_message("culling: %d kept, %d dropped\n", kept, dropped);
    assert_true(kept > 1000 && dropped > 1000);
    if (bad)
        fail_msg("%d culling mismatches", bad);
}

/* ---- antisymmetry and exact negation at pixels ------------------------------ */

static double rand_mag(struct rt_rng *rng)
{
    double m = pow(2.0, (double)rt_int(rng, -60, 60)) * rt_range(rng, -1, 1);
    if (rt_int(rng, 0, 9) == 0)
        m = (double)rt_int(rng, -3, 3); /* small integers: exact zeros */
    return m;
}

static void test_cross_antisymmetry(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70004};
    int bad = 0, zeros = 0;
    for (int iter = 0; iter < 200000; iter++) {
        double a[3], b[3], ab[3], ba[3];
        for (int k = 0; k < 3; k++) {
            a[k] = rand_mag(&rng);
            b[k] = rt_int(&rng, 0, 7) == 0 ? a[k] : rand_mag(&rng);
        }
        hgl_cross3(a, b, ab);
        hgl_cross3(b, a, ba);
        for (int k = 0; k < 3; k++) {
            if (ab[k] == 0.0) {
                zeros++;
                bad += ba[k] != 0.0; /* +0 and -0 are both fine */
                continue;
            }
            double neg = -ab[k];
            bad += memcmp(&neg, &ba[k], sizeof neg) != 0;
        }
    }
    /* And the definition: a x b against long double for moderate inputs. */
    for (int iter = 0; iter < 10000; iter++) {
        double a[3], b[3], o[3];
        for (int k = 0; k < 3; k++) {
            a[k] = (double)rt_int(&rng, -(1 << 20), 1 << 20);
            b[k] = (double)rt_int(&rng, -(1 << 20), 1 << 20);
        }
        hgl_cross3(a, b, o);
        ld w[3] = {(ld)a[1] * b[2] - (ld)a[2] * b[1], (ld)a[2] * b[0] - (ld)a[0] * b[2],
                   (ld)a[0] * b[1] - (ld)a[1] * b[0]};
        for (int k = 0; k < 3; k++)
            bad += (ld)o[k] != w[k]; /* 41-bit integers: exact */
    }
    print_message("cross3: %d zero components seen\n", zeros);
    if (bad)
        fail_msg("%d cross product components not exactly antisymmetric/correct", bad);
}

/* Two triangles sharing an edge, (a, b, c) and (b, a, d) with c and d on
 * opposite sides: at every pixel centre, exactly one of the two shared-edge
 * functions (after setup's sign adjustment) owns the pixel, including the
 * many centres exactly on the edge (coordinates on a grid). */
static void test_shared_edge_negation(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70005};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    int bad = 0, ties = 0, pairs = 0;
    for (int iter = 0; iter < 1500; iter++) {
        /* Vertices in window space on a 1/2-pixel grid, various w. */
        double P[4][2];
        for (int i = 0; i < 4; i++) {
            P[i][0] = rt_int(&rng, -10, 2 * FW + 10) * 0.5;
            P[i][1] = rt_int(&rng, -10, 2 * FH + 10) * 0.5;
            if (i < 2 && iter % 2 == 0) { /* shared edge through pixel centres */
                P[i][0] = floor(P[i][0]) + 0.5;
                P[i][1] = floor(P[i][1]) + 0.5;
            }
        }
        ld o1 = ((ld)P[1][0] - P[0][0]) * ((ld)P[2][1] - P[0][1]) -
                ((ld)P[2][0] - P[0][0]) * ((ld)P[1][1] - P[0][1]);
        ld o2 = ((ld)P[1][0] - P[0][0]) * ((ld)P[3][1] - P[0][1]) -
                ((ld)P[3][0] - P[0][0]) * ((ld)P[1][1] - P[0][1]);
        if (o1 == 0 || o2 == 0 || (o1 > 0) == (o2 > 0))
            continue;
        struct hgl_rvertex v[4];
        for (int i = 0; i < 4; i++) {
            /* w = powers of two keep the window position exact in float. */
            double w = iter % 2 ? 1.0 : ldexp(1.0, (int)rt_int(&rng, -4, 4));
            rt_rvertex(&v[i], (P[i][0] - st.ox) / st.sx * w, (P[i][1] - st.oy) / st.sy * w, 0,
                       w);
        }
        struct hgl_tri_setup t1, t2;
        if (!hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &t1) ||
            !hgl_setup_triangle(&st, &v[1], &v[0], &v[3], &t2))
            continue;
        pairs++;
        /* Edge a-b is e[2] of (a, b, c) and e[2] of (b, a, d). */
        for (int y = 0; y < FH; y++)
            for (int x = 0; x < FW; x++) {
                double px = x + 0.5, py = y + 0.5;
                bool i1 = hgl_edge_inside(t1.e[2], px, py), i2 = hgl_edge_inside(t2.e[2], px, py);
                double E = t1.e[2][0] * px + (t1.e[2][1] * py + t1.e[2][2]);
                ties += E == 0.0;
                if (i1 == i2) {
                    if (bad < 5)
                        print_error("pair %d pixel (%d,%d): both %s (E=%g)\n", iter, x, y,
                                    i1 ? "own" : "leave", E);
                    bad++;
                }
            }
    }
    print_message("shared edges: %d pairs, %d exact ties\n", pairs, ties);
    assert_true(pairs > 500 && ties > 1000);
    if (bad)
        fail_msg("%d pixels owned by both or neither of two triangles sharing an edge", bad);
}

/* ---- Blinn boxes ----------------------------------------------------------- */

static bool in_rect(struct hgl_rect r, int x, int y)
{
    return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

/* Brute-force coverage of the pixel centre (px, py) in long double:
 * 1 if all E_i/det > 0 with margin, 0 if within the margin of an edge
 * (ambiguous), -1 if outside. */
static int cover_ld(const ld V[3][3], ld px, ld py)
{
    ld e[3][3];
    cross_ld(V[1], V[2], e[0]);
    cross_ld(V[2], V[0], e[1]);
    cross_ld(V[0], V[1], e[2]);
    ld det = V[0][0] * e[0][0] + V[0][1] * e[0][1] + V[0][2] * e[0][2];
    if (det == 0)
        return -1;
    int res = 1;
    for (int i = 0; i < 3; i++) {
        ld E = e[i][0] * px + e[i][1] * py + e[i][2];
        ld S = fabsl(e[i][0] * px) + fabsl(e[i][1] * py) + fabsl(e[i][2]);
        ld l = E / det;
        ld m = 1e-9L * S / fabsl(det);
        if (l < -m)
            return -1;
        if (l <= m)
            res = 0;
    }
    return res;
}

/* For w > 0 everywhere: the projected triangle, point-in-triangle in double. */
static int cover_proj(const ld V[3][3], double px, double py)
{
    double q[3][2];
    for (int i = 0; i < 3; i++) {
        q[i][0] = (double)(V[i][0] / V[i][2]);
        q[i][1] = (double)(V[i][1] / V[i][2]);
    }
    double area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
    if (area == 0)
        return -1;
    double s = area > 0 ? 1 : -1;
    int res = 1;
    for (int i = 0; i < 3; i++) {
        const double *a = q[i], *b = q[(i + 1) % 3];
        double E = s * ((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]));
        double len = hypot(b[0] - a[0], b[1] - a[1]);
        if (E < -1e-7 * len)
            return -1;
        if (E <= 1e-7 * len)
            res = 0;
    }
    return res;
}

/* Check the box of (v0, v1, v2) under st: inside st->clip, contains every
 * brute-force covered (or ambiguous) pixel, and contains every pixel that
 * the setup's own edge and depth-plane tests accept.  Returns the number of
 * covered pixels; counts failures in *bad. */
static int check_box(const struct hgl_raster_state *st, const struct hgl_rvertex v[3], int *bad,
                     const char *what, int iter)
{
    ld VL[3][3];
    double V[3][3];
    bool allpos = true;
    for (int i = 0; i < 3; i++) {
        fold_ld(st, v[i].clip, VL[i]);
        hgl_fold_vertex(st, v[i].clip, V[i]);
        allpos = allpos && v[i].clip[3] > 0;
    }
    struct hgl_rect box = {-999, -999, -999, -999};
    bool ok = hgl_blinn_box(V, st->clip, &box);
    struct hgl_tri_setup tri;
    bool setup = hgl_setup_triangle(st, &v[0], &v[1], &v[2], &tri);
    if (ok && !(box.x0 >= st->clip.x0 && box.x1 <= st->clip.x1 && box.y0 >= st->clip.y0 &&
                box.y1 <= st->clip.y1 && box.x0 < box.x1 && box.y0 < box.y1)) {
        if (*bad < 5)
            print_error("%s %d: box [%d,%d)x[%d,%d) not inside clip\n", what, iter, box.x0,
                        box.x1, box.y0, box.y1);
        (*bad)++;
    }
    int covered = 0;
    for (int y = st->clip.y0; y < st->clip.y1; y++)
        for (int x = st->clip.x0; x < st->clip.x1; x++) {
            int c = allpos ? cover_proj(VL, x + 0.5, y + 0.5) : cover_ld(VL, x + 0.5L, y + 0.5L);
            bool drawn = false;
            if (setup) {
                drawn = hgl_edge_inside(tri.e[0], x + 0.5, y + 0.5) &&
                        hgl_edge_inside(tri.e[1], x + 0.5, y + 0.5) &&
                        hgl_edge_inside(tri.e[2], x + 0.5, y + 0.5);
            }
            covered += c > 0;
            if ((c >= 0 || drawn) && !(ok && in_rect(box, x, y))) {
                if (*bad < 5)
                    print_error("%s %d: pixel (%d,%d) %s but box %s [%d,%d)x[%d,%d)\n", what,
                                iter, x, y, c > 0 ? "covered" : c == 0 ? "on an edge" : "drawn",
                                ok ? "is" : "rejected", box.x0, box.x1, box.y0, box.y1);
                (*bad)++;
            }
        }
    /* Setup's box is the same box. */
    if (setup && memcmp(&tri.box, &box, sizeof box) != 0) {
        if (*bad < 5)
            print_error("%s %d: setup box differs from hgl_blinn_box\n", what, iter);
        (*bad)++;
    }
    return covered;
}

static void random_viewport(struct rt_rng *rng, struct hgl_raster_state *st, int iter)
{
    if (iter % 3 == 0) {
        *st = make_state(0, 0, FW, FH);
        return;
    }
    int vx = (int)rt_int(rng, -20, 40), vy = (int)rt_int(rng, -20, 40);
    int vw = (int)rt_int(rng, 4, 80), vh = (int)rt_int(rng, 4, 80);
    *st = make_state(vx, vy, vw, vh);
    if (st->clip.x0 >= st->clip.x1 || st->clip.y0 >= st->clip.y1)
        *st = make_state(0, 0, FW, FH);
}

static void test_blinn_box_superset(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70006};
    int bad = 0, tris[3] = {0, 0, 0}, covered[3] = {0, 0, 0};
    for (int iter = 0; iter < 1800; iter++) {
        struct hgl_raster_state st;
        random_viewport(&rng, &st, iter);
        struct hgl_rvertex v[3];
        int kind = iter % 3;
        random_tri(&rng, kind, v);
        int c = check_box(&st, v, &bad, kind == 1 ? "external" : "w>0", iter);
        tris[kind]++;
        covered[kind] += c > 0;
    }
    print_message("blinn: triangles with coverage: w>0 %d/%d, external %d/%d, scaled %d/%d\n",
                  covered[0], tris[0], covered[1], tris[1], covered[2], tris[2]);
    assert_true(covered[0] > 300 && covered[1] > 120 && covered[2] > 200);
    if (bad)
        fail_msg("%d Blinn box failures", bad);
}

/* Boxes must not be larger than the triangle needs when it is all w > 0
 * and inside the clip: within the pixel bounding box widened by 1, holding
 * every pixel centre of the vertices' bounding box; and a triangle is
 * rejected only when no pixel centre lies in that bounding box (one
 * between the centres draws nothing). */
static void test_blinn_box_tight(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70007};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    int bad = 0, empty = 0;
    for (int iter = 0; iter < 10000; iter++) {
        /* the second half in a clip rectangle of negative coordinates (as
         * the setup of a polygon's depth offset has), the same shapes moved
         * into it */
        const double off = iter < 5000 ? 0.0 : -(double)FW;
        st.clip = iter < 5000 ? (struct hgl_rect){0, 0, FW, FH}
                              : (struct hgl_rect){-FW, -FW, FW - FW, FH - FW};
        double V[3][3], lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
        /* every other triangle within 1.5 pixels, sometimes on centres */
        const double cx = rt_range(&rng, 2, FW - 2), cy = rt_range(&rng, 2, FH - 2);
        const double span = iter % 2 ? 0.0 : iter % 4 ? 1.5 : 0.2;
        for (int i = 0; i < 3; i++) {
            double w = pow(10.0, rt_range(&rng, -2, 2));
            double p[2] = {rt_range(&rng, 1, FW - 1), rt_range(&rng, 1, FH - 1)};
            if (span > 0.0) {
                p[0] = cx + rt_range(&rng, -span / 2, span / 2);
                p[1] = cy + rt_range(&rng, -span / 2, span / 2);
                if (iter % 8 == 0)
                    p[0] = floor(p[0]) + 0.5; /* a vertex on a column of centres */
            }
            V[i][0] = (p[0] + off) * w;
            V[i][1] = (p[1] + off) * w;
            V[i][2] = w;
            for (int k = 0; k < 2; k++) {
                double q = V[i][k] / w;
                lo[k] = q < lo[k] ? q : lo[k];
                hi[k] = q > hi[k] ? q : hi[k];
            }
        }
        /* the pixel centres c + 1/2 in [lo, hi], per axis (margin 1e-9) */
        int c0[2], c1[2];
        for (int k = 0; k < 2; k++) {
            c0[k] = (int)ceil(lo[k] - 0.5 - 1e-9);
            c1[k] = (int)floor(hi[k] - 0.5 + 1e-9) + 1;
        }
        const bool centres = c0[0] < c1[0] && c0[1] < c1[1];
        struct hgl_rect box;
        if (!hgl_blinn_box(V, st.clip, &box)) {
            if (centres)
                bad++;
            else
                empty++;
            continue;
        }
        if (box.x0 > c0[0] || box.x1 < c1[0] || box.y0 > c0[1] || box.y1 < c1[1])
            bad++; /* a centre of the bounding box left out */
        /* exactly the centres within raster.h's margins of 1e-12 |value| +
         * 1e-9, found with the C library's ceil and floor */
        int m0[2], m1[2];
        const int cmin[2] = {st.clip.x0, st.clip.y0}, cmax[2] = {st.clip.x1, st.clip.y1};
        for (int k = 0; k < 2; k++) {
            double a = ceil(lo[k] - 0.5 - (1e-12 * fabs(lo[k]) + 1e-9));
            double b = floor(hi[k] - 0.5 + (1e-12 * fabs(hi[k]) + 1e-9)) + 1.0;
            m0[k] = (int)(a < cmin[k] ? cmin[k] : a > cmax[k] ? cmax[k] : a);
            m1[k] = (int)(b < cmin[k] ? cmin[k] : b > cmax[k] ? cmax[k] : b);
        }
        if (box.x0 != m0[0] || box.x1 != m1[0] || box.y0 != m0[1] || box.y1 != m1[1]) {
            if (bad < 5)
                print_error("box [%d,%d)x[%d,%d), the margins give [%d,%d)x[%d,%d)\n", box.x0,
                            box.x1, box.y0, box.y1, m0[0], m1[0], m0[1], m1[1]);
            bad++;
        }
        if (box.x0 < floor(lo[0]) - 1 || box.x1 > ceil(hi[0]) + 1 || box.y0 < floor(lo[1]) - 1 ||
            box.y1 > ceil(hi[1]) + 1) {
            if (bad < 5)
                print_error("loose box [%d,%d)x[%d,%d) for [%g,%g]x[%g,%g]\n", box.x0, box.x1,
                            box.y0, box.y1, lo[0], hi[0], lo[1], hi[1]);
            bad++;
        }
    }
    if (bad)
        fail_msg("%d boxes wrongly rejected, short or larger than the triangle", bad);
    print_message("blinn: %d of 10000 triangles hold no pixel centre and were rejected\n", empty);
    assert_true(empty > 1000);
}

static void test_blinn_trivial_reject(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70008};
    int bad = 0, n = 0;
    for (int iter = 0; iter < 1000; iter++) {
        struct hgl_raster_state st;
        random_viewport(&rng, &st, iter);
        int plane = iter % 4; /* 0: x < x0, 1: x > x1, 2: y < y0, 3: y > y1 */
        int axis = plane / 2;
        double bound = plane == 0 ? st.clip.x0 : plane == 1 ? st.clip.x1 : plane == 2 ? st.clip.y0
                                                                                      : st.clip.y1;
        double V[3][3];
        int npos = 0;
        for (int i = 0; i < 3; i++) {
            double w = rt_range(&rng, -2, 2);
            if (i == 0 && w <= 0)
                w = -w + 0.01; /* at least one vertex in front of the eye */
            double r = rt_range(&rng, 0.01, 40) * (fabs(w) + 0.1);
            double P = bound * w + ((plane & 1) ? r : -r);
            V[i][axis] = P;
            V[i][1 - axis] = rt_range(&rng, -100, 100);
            V[i][2] = w;
            npos += w > 0;
        }
        struct hgl_rect box;
        if (hgl_blinn_box(V, st.clip, &box)) {
            if (bad < 5)
                print_error("iter %d plane %d: not rejected (box [%d,%d)x[%d,%d))\n", iter, plane,
                            box.x0, box.x1, box.y0, box.y1);
            bad++;
        }
        /* Sanity of the construction: brute force finds nothing inside. */
        ld VL[3][3];
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 3; k++)
                VL[i][k] = V[i][k];
        for (int y = st.clip.y0; y < st.clip.y1; y++)
            for (int x = st.clip.x0; x < st.clip.x1; x++)
                if (cover_ld(VL, x + 0.5L, y + 0.5L) > 0)
                    fail_msg("test construction: iter %d covers (%d,%d)", iter, x, y);
        n += npos < 3;
    }
    assert_true(n > 250); /* many of them had vertices with w <= 0 */
    if (bad)
        fail_msg("%d trivially invisible triangles not rejected", bad);
}

static void test_blinn_all_behind(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e70009};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    int bad = 0;
    for (int iter = 0; iter < 3000; iter++) {
        double V[3][3];
        for (int i = 0; i < 3; i++) {
            double w = iter % 5 == 0 ? 0.0 : -rt_range(&rng, 0, 3);
            if (iter % 7 == 0 && i == 0)
                w = 0.0; /* mix exact zeros with negatives */
            /* Projections that would cover the whole viewport. */
            double q[3][2] = {{-1000, -1000}, {3000, -1000}, {-1000, 3000}};
            V[i][0] = q[i][0] * w + rt_range(&rng, -1, 1);
            V[i][1] = q[i][1] * w + rt_range(&rng, -1, 1);
            V[i][2] = w;
        }
        struct hgl_rect box;
        bad += hgl_blinn_box(V, st.clip, &box);
    }
    /* The same through setup: a screen-covering triangle negated (all w < 0). */
    struct hgl_rvertex v[3];
    rt_rvertex(&v[0], 10, 10, 0, -1);
    rt_rvertex(&v[1], -30, 10, 0, -1);
    rt_rvertex(&v[2], 10, -30, 0, -1);
    struct hgl_tri_setup tri;
    bad += hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri);
    bad += hgl_setup_triangle(&st, &v[0], &v[2], &v[1], &tri);
    if (bad)
        fail_msg("%d triangles with all w <= 0 not rejected", bad);
}

/* The vertex (x, w) = (0, 0): a point at infinity along y (or (y, w) = (0, 0)
 * along x).  The box must still be a superset of coverage, nothing crashes. */
static void test_blinn_point_at_infinity(void **state)
{
    (void)state;
    struct rt_rng rng = {0x5e7000a};
    int bad = 0, covered = 0, total = 0;
    struct hgl_framebuffer fb;
    hgl_fb_init(&fb, 24);
    assert_true(hgl_fb_resize(&fb, FW, FH));
    for (int iter = 0; iter < 1000; iter++) {
        struct hgl_raster_state st;
        random_viewport(&rng, &st, iter);
        struct hgl_rvertex v[3];
        random_tri(&rng, iter % 2, v);
        int k = (int)rt_int(&rng, 0, 2);
        int axis = iter % 4 < 2 ? 0 : 1; /* which of x, y is zero */
        v[k].clip[axis] = 0.0f;
        v[k].clip[3] = 0.0f;
        if (iter % 4 == 1 || iter % 4 == 3)
            v[k].clip[1 - axis] = rt_int(&rng, 0, 1) ? 1.0f : -1.0f;
        total++;
        covered += check_box(&st, v, &bad, "x=w=0", iter) > 0;
        hgl_draw_triangle(&st, &fb, &v[0], &v[1], &v[2], &v[2]);
    }
    /* Two vertices at infinity along opposite directions. */
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    struct hgl_rvertex v[3];
    rt_rvertex(&v[0], 0, 1, 0, 0);
    rt_rvertex(&v[1], 0, -1, 0, 0);
    rt_rvertex(&v[2], 0.25, 0, 0, 1);
    covered += check_box(&st, v, &bad, "two at infinity", 0) > 0;
    rt_rvertex(&v[0], 1, 0, 0, 0);
    rt_rvertex(&v[1], 0, 1, 0, 0);
    rt_rvertex(&v[2], 0, 0, 0, 1);
    covered += check_box(&st, v, &bad, "quadrant", 0) > 0;
    hgl_draw_triangle(&st, &fb, &v[0], &v[1], &v[2], &v[2]);
    hgl_fb_free(&fb);
    print_message("point at infinity: %d/%d with coverage\n", covered, total + 2);
    assert_true(covered > 200);
    if (bad)
        fail_msg("%d Blinn box failures with a vertex at infinity", bad);
}

/* ---- degenerate and non-finite ------------------------------------------- */

static void test_degenerate_nonfinite(void **state)
{
    (void)state;
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    struct hgl_rvertex v[3];
    struct hgl_tri_setup tri;
    /* Collinear in clip space (exact det 0): three points on a line. */
    rt_rvertex(&v[0], -0.5, -0.5, 0, 1);
    rt_rvertex(&v[1], 0, 0, 0, 1);
    rt_rvertex(&v[2], 0.5, 0.5, 0, 1);
    assert_false(hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri));
    /* Collinear after projection: v2 = 2 * v1 (same window point). */
    rt_rvertex(&v[0], -0.5, 0.25, 0, 1);
    rt_rvertex(&v[1], 0.25, 0.5, 0, 1);
    rt_rvertex(&v[2], 0.5, 1, 0, 2);
    assert_false(hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri));
    /* Repeated vertex. */
    rt_rvertex(&v[2], -0.5, 0.25, 0, 1);
    assert_false(hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri));
    /* All three identical, all zero. */
    rt_rvertex(&v[0], 0, 0, 0, 0);
    rt_rvertex(&v[1], 0, 0, 0, 0);
    rt_rvertex(&v[2], 0, 0, 0, 0);
    assert_false(hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri));

    const float bads[3] = {NAN, INFINITY, -INFINITY};
    int bad = 0;
    for (int b = 0; b < 3; b++)
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 4; k++) {
                rt_rvertex(&v[0], -0.5, -0.5, 0, 1);
                rt_rvertex(&v[1], 0.5, -0.5, 0, 1);
                rt_rvertex(&v[2], 0, 0.5, 0, 1);
                assert_true(hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri));
                v[i].clip[k] = bads[b];
                if (hgl_setup_triangle(&st, &v[0], &v[1], &v[2], &tri)) {
                    print_error("vertex %d component %d = %g accepted\n", i, k, (double)bads[b]);
                    bad++;
                }
            }
    if (bad)
        fail_msg("%d non-finite inputs accepted", bad);
}

/* ---- four boxes at once ------------------------------------------------- */

/* A vertex for the quad test: mostly a small triangle's (around window
 * point (cx, cy), within `span` pixels, w from 1e-3 to 1e3), else one of
 * the cases the quad path must leave to hgl_setup_box or refuse as it
 * does: near or beyond the clip rectangle's edges, w <= 0, not finite. */
static void quad_vertex(struct rt_rng *rng, const struct hgl_raster_state *st, double cx, double cy,
                        double span, double w, struct hgl_rvertex *v)
{
    double X = cx + rt_range(rng, -span / 2, span / 2), Y = cy + rt_range(rng, -span / 2, span / 2);
    if (rt_int(rng, 0, 7) == 0) {
        /* on a column or row of centres, exactly (with a w of a power of
         * two, the clip coordinates of the first viewport are exact floats) */
        if (rt_int(rng, 0, 1))
            X = floor(X) + 0.5;
        else
            Y = floor(Y) + 0.5;
        w = exp2(round(log2(w)));
    }
    const int odd = (int)rt_int(rng, 0, 39);
    if (odd == 0)
        X = st->clip.x0 + rt_range(rng, -1.5, 1.5); /* at the clip's edges */
    else if (odd == 1)
        Y = st->clip.y1 + rt_range(rng, -1.5, 1.5);
    else if (odd == 2)
        X = st->clip.x1 - 1.0; /* exactly a pixel inside */
    else if (odd == 3)
        w = -w;
    else if (odd == 4)
        w = 0.0;
    /* window (X, Y) back to clip coordinates */
    /* (z beyond w at times: outside the near or far plane) */
    const double zr = rt_int(rng, 0, 9) == 0 ? 1.5 : 1.0;
    double c[4] = {(X - st->ox) / st->sx * w, (Y - st->oy) / st->sy * w,
                   rt_range(rng, -zr, zr) * w, w};
    if (w == 0.0) {
        c[0] = rt_range(rng, -1, 1);
        c[1] = rt_range(rng, -1, 1);
    }
    if (rt_int(rng, 0, 19) == 0)
        c[2] = rt_int(rng, 0, 1) ? w : -w; /* on the near or far plane */
    static const double odd_values[] = {INFINITY, -INFINITY, NAN, 3e38, 1e-40};
    if (odd >= 5 && odd < 8)
        c[rt_int(rng, 0, 3)] = odd_values[rt_int(rng, 0, 4)];
    rt_rvertex(v, c[0], c[1], c[2], c[3]);
}

static void test_blinn_quad_matches(void **state)
{
    (void)state;
    static const char *const impls[4] = {"c", "sse2", "avx2", "avx512"};
    struct rt_rng rng = {0x5e7000b};
    int ran[4] = {0}, decided = 0, drawn = 0, edges = 0, undecided = 0, refused = 0, checked = 0;
    int finished = 0, planes = 0, offsets = 0;
    for (int im = 0; im < 4; im++) {
        if (!hgl_kernels_force(impls[im]))
            continue;
        ran[im]++;
        for (int iter = 0; iter < 6000; iter++) {
            /* the viewport, clip rectangle (negative, as the depth offset's
             * setup of outlines has, or empty) and culling vary */
            struct hgl_raster_state st = make_state(0, 0, FW, FH);
            if (iter % 5 == 1)
                st = make_state(-FW, -20, FW, FH + 7);
            if (iter % 5 == 1)
                st.clip = (struct hgl_rect){-FW, -20, 0, FH - 13};
            if (iter % 97 == 0)
                st.clip.x1 = st.clip.x0; /* empty */
            st.cull = (unsigned)(iter % 7 == 0 ? HGL_CULL_BACK : iter % 7 == 1 ? HGL_CULL_FRONT : 0);
            /* a user clip plane (the whole setup is then left to
             * hgl_setup_finish), a polygon offset */
            if (iter % 11 == 3) {
                st.nclip = 1;
                const double pl[4] = {0.3, -0.2, 0.1, 0.05};
                memcpy(st.clip_plane[0], pl, sizeof pl);
            }
            if (iter % 13 == 5) {
                st.offset_fill = true;
                st.offset_factor = 1.5;
                st.offset_units_z = 3e-7;
            }
            const int n = 1 + (int)rt_int(&rng, 0, 3);
            struct hgl_rvertex v[4][3];
            const struct hgl_rvertex *tri[4][3];
            for (int k = 0; k < n; k++) {
                const double cx = rt_range(&rng, st.clip.x0 + 2, st.clip.x1 - 2);
                const double cy = rt_range(&rng, st.clip.y0 + 2, st.clip.y1 - 2);
                const double span = k % 2 ? 0.7 : rt_range(&rng, 0.5, 6);
                const double w = pow(10.0, rt_range(&rng, -3, 3));
                const bool same_w = rt_int(&rng, 0, 1) == 0;
                for (int i = 0; i < 3; i++) {
                    quad_vertex(&rng, &st, cx, cy, span,
                                same_w ? w : pow(10.0, rt_range(&rng, -3, 3)), &v[k][i]);
                    tri[k][i] = &v[k][i];
                }
                if (rt_int(&rng, 0, 11) == 0) {
                    /* a determinant of doubtful sign: the third vertex the
                     * first again, or on the line of the first two */
                    v[k][2] = v[k][0];
                    if (rt_int(&rng, 0, 1))
                        for (int c = 0; c < 4; c++)
                            v[k][2].clip[c] = 2.0f * v[k][1].clip[c] - v[k][0].clip[c];
                }
            }
            struct hgl_box_quad q;
            memset(&q, 0xa5, sizeof q);
            hgl_blinn_quad(&st, tri, n, &q);
            assert_true((q.drawn & ~q.decided) == 0u && (q.edges & ~q.drawn) == 0u &&
                        (q.decided >> n) == 0u);
            if (im < 2)
                assert_int_equal(q.decided, 0u); /* (the quad path is AVX2's) */
            assert_true((q.finished & ~q.edges) == 0u && (st.nclip == 0 || q.finished == 0u));
            for (int k = 0; k < n; k++) {
                struct hgl_tri_setup want, got;
                memset(&want, 0, sizeof want);
                memset(&got, 0, sizeof got);
                const bool w_ok = hgl_setup_box(&st, tri[k][0], tri[k][1], tri[k][2], &want);
                bool g_ok;
                /* (hgl_setup_box_quad is for the drawn lanes not finished;
                 * a finished lane is checked whole, below) */
                const bool fin = q.finished >> k & 1u;
                if (q.decided >> k & 1u) {
                    decided++;
                    drawn += (int)(q.drawn >> k & 1u);
                    edges += (int)(q.edges >> k & 1u);
                    g_ok = fin ? w_ok : (q.drawn >> k & 1u) && hgl_setup_box_quad(&st, &q, k, &got);
                } else {
                    undecided++;
                    g_ok = hgl_setup_box(&st, tri[k][0], tri[k][1], tri[k][2], &got);
                }
                refused += !w_ok;
                checked++;
                if (g_ok != w_ok)
                    fail_msg("%s, group %d, triangle %d: quad says %d, hgl_setup_box %d",
                             impls[im], iter, k, g_ok, w_ok);
                if (w_ok && !fin && memcmp(&got, &want, sizeof got) != 0)
                    fail_msg("%s, group %d, triangle %d: the setups differ (box [%d,%d)x[%d,%d) "
                             "and [%d,%d)x[%d,%d))",
                             impls[im], iter, k, got.box.x0, got.box.x1, got.box.y0, got.box.y1,
                             want.box.x0, want.box.x1, want.box.y0, want.box.y1);
                /* and the whole setup: hgl_setup_quad where the lane is
                 * finished, hgl_setup_finish after the box otherwise */
                if (!w_ok && !fin)
                    continue;
                const bool wf = w_ok && hgl_setup_finish(&st, tri[k][0], tri[k][1], tri[k][2], &want);
                bool gf;
                memset(&got, 0, sizeof got);
                if (fin) {
                    finished++;
                    planes += want.test_depth_planes;
                    offsets += st.offset_fill;
                    gf = hgl_setup_quad(&st, &q, k, &got);
                } else {
                    gf = hgl_setup_box(&st, tri[k][0], tri[k][1], tri[k][2], &got) &&
                         hgl_setup_finish(&st, tri[k][0], tri[k][1], tri[k][2], &got);
                }
                if (gf != wf)
                    fail_msg("%s, group %d, triangle %d: the finished quad says %d, "
                             "hgl_setup_finish %d",
                             impls[im], iter, k, gf, wf);
                if (wf && memcmp(&got, &want, sizeof got) != 0)
                    fail_msg("%s, group %d, triangle %d: the finished setups differ", impls[im],
                             iter, k);
            }
        }
    }
    if (!hgl_kernels_force("avx512") && !hgl_kernels_force("avx2") && !hgl_kernels_force("sse2"))
        hgl_kernels_force("c");
    print_message("quad boxes: %d triangles (%d decided, %d of them drawn, %d with their "
                  "edges, %d finished: %d with the depth planes, %d with an offset; %d left to "
                  "hgl_setup_box; %d refused), c %d sse2 %d avx2 %d avx512 %d\n",
                  checked, decided, drawn, edges, finished, planes, offsets, undecided, refused,
                  ran[0], ran[1], ran[2], ran[3]);
    assert_int_equal(ran[0], 1);
    if (ran[2]) { /* each outcome reached */
        assert_true(decided > 3000 && drawn > 1000 && decided - drawn > 1000);
        assert_true(edges > 1000 && drawn - edges > 20); /* (the exact sign's) */
        assert_true(finished > 800 && edges - finished > 50 && planes > 50 && offsets > 30);
        assert_true(undecided > 3000 && refused > decided - drawn);
    }
}

/* hgl_band_keep: each path keeps the same triangles, in order; none it
 * leaves out has a box in the band (hgl_setup_box, the path that would draw
 * it, finds none there or refuses it) or a vertex behind the eye; and it
 * does leave out those whose window rows, in long double, are all more
 * than three rows beyond the band with every w > 0. */
static void test_band_keep(void **state)
{
    (void)state;
    static const char *const impls[4] = {"c", "sse2", "avx2", "avx512"};
    struct rt_rng rng = {0x5e7000c};
    int ran[4] = {0}, left = 0, kept = 0, crossing = 0;
    enum { MAXN = 61 };
    for (int iter = 0; iter < 3000; iter++) {
        struct hgl_raster_state st = make_state(0, 0, FW, FH);
        if (iter % 4 == 1)
            st = make_state(-FW, -20, 2 * FW, FH + 37);
        const size_t n = 1 + (size_t)rt_int(&rng, 0, MAXN - 1);
        struct hgl_rvertex v[3 * MAXN];
        for (size_t t = 0; t < n; t++) {
            const double cx = rt_range(&rng, -8, FW + 8), cy = rt_range(&rng, -8, FH + 8);
            const double span = rt_range(&rng, 0.5, t % 3 ? 8 : 40);
            const double w = pow(10.0, rt_range(&rng, -3, 3));
            for (int i = 0; i < 3; i++)
                quad_vertex(&rng, &st, cx, cy, span, rt_int(&rng, 0, 1) ? w : pow(10.0, rt_range(&rng, -3, 3)),
                            &v[3 * t + i]);
        }
        int b0 = (int)rt_int(&rng, 0, FH - 1), b1 = b0 + 1 + (int)rt_int(&rng, 0, 30);
        if (iter % 9 == 2)
            b0 = INT_MIN; /* (the first band's and the last's open ends) */
        if (iter % 9 == 4)
            b1 = INT_MAX;
        uint8_t first[MAXN];
        size_t nfirst = 0;
        bool have = false;
        for (int im = 0; im < 4; im++) {
            if (!hgl_kernels_force(impls[im]))
                continue;
            ran[im]++;
            uint8_t keep[MAXN];
            memset(keep, 0xee, sizeof keep);
            const size_t nk = hgl_band_keep(&st, v, n, b0, b1, keep);
            assert_true(nk <= n);
            for (size_t k = 0; k < nk; k++)
                assert_true(keep[k] < n && (k == 0 || keep[k] > keep[k - 1]));
            if (!have) {
                memcpy(first, keep, nk);
                nfirst = nk;
                have = true;
            } else if (nk != nfirst || memcmp(keep, first, nk) != 0) {
                fail_msg("%s, iteration %d: %zu kept, where %s keeps %zu (or others)", impls[im], iter,
                         nk, impls[0], nfirst);
            }
            /* the same from the clip y and w alone, vertex i of triangle t
             * at y[i][t] and w[i][t] */
            float y[3][MAXN], w[3][MAXN];
            for (size_t t = 0; t < n; t++)
                for (int i = 0; i < 3; i++) {
                    y[i][t] = v[3 * t + i].clip[1];
                    w[i][t] = v[3 * t + i].clip[3];
                }
            const float *const yv[3] = {y[0], y[1], y[2]}, *const wv[3] = {w[0], w[1], w[2]};
            uint8_t keep_yw[MAXN];
            memset(keep_yw, 0xee, sizeof keep_yw);
            const size_t nyw = hgl_band_keep_yw(&st, yv, wv, n, b0, b1, keep_yw);
            if (nyw != nfirst || memcmp(keep_yw, first, nyw) != 0)
                fail_msg("%s, iteration %d: %zu kept from y and w, where %s keeps %zu (or others)",
                         impls[im], iter, nyw, impls[0], nfirst);
        }
        for (size_t t = 0, k = 0; t < n; t++) {
            const bool is_kept = k < nfirst && first[k] == t;
            k += is_kept;
            const struct hgl_rvertex *tv = v + 3 * t;
            bool front = true, finite = true, far_below = true, far_above = true;
            for (int i = 0; i < 3; i++) {
                ld f[3];
                fold_ld(&st, tv[i].clip, f);
                front = front && tv[i].clip[3] > 0.0f;
                finite = finite && isfinite(tv[i].clip[1]) && isfinite(tv[i].clip[3]);
                const ld y = f[1] / f[2];
                far_below = far_below && y < (ld)b0 - 3;
                far_above = far_above && y > (ld)b1 + 3;
            }
            if (is_kept) {
                kept++;
                if (front && finite && (far_below || far_above))
                    fail_msg("iteration %d, triangle %zu: kept, its rows all beyond the band [%d, %d)",
                             iter, t, b0, b1);
                continue;
            }
            left++;
            if (!front)
                fail_msg("iteration %d, triangle %zu: left out with a vertex not in front", iter, t);
            struct hgl_tri_setup ts;
            if (hgl_setup_box(&st, &tv[0], &tv[1], &tv[2], &ts) && ts.box.y1 > b0 && ts.box.y0 < b1)
                fail_msg("iteration %d, triangle %zu: left out, its box rows [%d, %d) meet the band [%d, %d)",
                         iter, t, ts.box.y0, ts.box.y1, b0, b1);
        }
        for (size_t t = 0; t < nfirst; t++) { /* (kept ones whose box meets the band) */
            struct hgl_tri_setup ts;
            const struct hgl_rvertex *tv = v + 3 * first[t];
            crossing += hgl_setup_box(&st, &tv[0], &tv[1], &tv[2], &ts) && ts.box.y1 > b0 && ts.box.y0 < b1;
        }
    }
    if (!hgl_kernels_force("avx512") && !hgl_kernels_force("avx2") && !hgl_kernels_force("sse2"))
        hgl_kernels_force("c");
    print_message("band keep: %d kept (%d with a box in the band), %d left out; c %d sse2 %d avx2 %d "
                  "avx512 %d\n",
                  kept, crossing, left, ran[0], ran[1], ran[2], ran[3]);
    assert_int_equal(ran[0], 3000);
    assert_true(left > 10000 && kept > 5000 && crossing > 2000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_adjugate_identity),
        cmocka_unit_test(test_facing),
        cmocka_unit_test(test_culling),
        cmocka_unit_test(test_cross_antisymmetry),
        cmocka_unit_test(test_shared_edge_negation),
        cmocka_unit_test(test_blinn_box_superset),
        cmocka_unit_test(test_blinn_box_tight),
        cmocka_unit_test(test_blinn_trivial_reject),
        cmocka_unit_test(test_blinn_all_behind),
        cmocka_unit_test(test_blinn_point_at_infinity),
        cmocka_unit_test(test_degenerate_nonfinite),
        cmocka_unit_test(test_blinn_quad_matches),
        cmocka_unit_test(test_band_keep),
    };
    return cmocka_run_group_tests_name("raster_setup", tests, NULL, NULL);
}
