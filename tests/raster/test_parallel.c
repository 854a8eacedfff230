/*
 * test_parallel.c - big draws, large enough for hgl to set up and rasterize
 * triangles on several threads (HGL_NUM_THREADS=3 here), checked against
 * references computed here:
 *
 *  - a 256x256 window tiled by ~32000 triangles (GL_TRIANGLES, alternating
 *    diagonals, vertices on pixel centres) and by GL_TRIANGLE_STRIP rows:
 *    the written pixels are exactly the footprint (exact integer test);
 *  - ~1500 overlapping triangles (some crossing w = 0) with the depth test
 *    in one glBegin/glEnd: at every pixel the visible color and depth are
 *    those of the nearest covering triangle, from the clipping reference of
 *    rt_clipref.h.  Pixels within 1e-6 pixel of an edge of a covering
 *    triangle, or where the two nearest depths are within 2^-20, are not
 *    judged; color tolerance 1 (8-bit), depth tolerance 2^-20;
 *  - 12000 overlapping triangles without the depth test from one vertex
 *    array: at every pixel the color of the last one covering it, so that
 *    the threads' parts of the batch are drawn in the array's order (also
 *    with each thread's chunks set up out of their order).
 * Each runs twice: with the threads' batches drawn in tiles after binning,
 * and in bands of rows (hgl_pool_bands).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "raster/pool.h"
#include "rt_clipref.h"
#include "rt_common.h"

#define W 256
#define H 256
#define EDGE_TOL 1e-6
#define DEPTH_TOL (1.0 / 1048576.0)

static OSMesaContext g_ctx;
static unsigned char *g_buf;

static int group_setup(void **state)
{
    (void)state;
    /* Read by hgl when the context first needs its thread pool. */
    setenv("HGL_NUM_THREADS", "3", 1);
    g_buf = calloc((size_t)W * H, 4);
    g_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!g_buf || !g_ctx || !OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, W, H))
        return -1;
    glViewport(0, 0, W, H);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    return 0;
}

static int group_teardown(void **state)
{
    (void)state;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(g_ctx);
    free(g_buf);
    return 0;
}

/* How the threads share the batches: the test's state. */
static enum hgl_bands in_tiles = HGL_BANDS_NEVER, in_bands = HGL_BANDS_ALWAYS;

static void use_bands(void **state)
{
    hgl_pool_bands = *(const enum hgl_bands *)*state;
    print_message("batches drawn in %s\n", hgl_pool_bands == HGL_BANDS_ALWAYS ? "bands" : "tiles");
}

/* ---- tiling ------------------------------------------------------------------- */

static void check_tiling(const unsigned char *alpha, int64_t lo, int64_t hi, const char *what)
{
    /* footprint: the square [lo, hi]^2 (1/256 units): strictly inside ->
     * drawn, strictly outside -> not, on the boundary -> not judged */
    long gaps = 0, extra = 0, inside = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            struct rt_ipt p = rt_centre(x, y);
            bool in = p.x > lo && p.x < hi && p.y > lo && p.y < hi;
            bool out = p.x < lo || p.x > hi || p.y < lo || p.y > hi;
            bool w = alpha[y * W + x] != 0;
            inside += in;
            if (in && !w) {
                if (gaps < 5)
                    print_error("%s: gap at (%d,%d)\n", what, x, y);
                gaps++;
            }
            if (out && w)
                extra++;
        }
    print_message("%s: %ld pixels inside\n", what, inside);
    if (gaps || extra)
        fail_msg("%s: %ld gaps, %ld pixels outside the footprint", what, gaps, extra);
}

static void test_big_tilings(void **state)
{
    use_bands(state);
    static unsigned char alpha[W * H];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const int64_t S = RT_SUB, cell = 2 * S, lo = S / 2, n = 127;
    for (int variant = 0; variant < 4; variant++) {
        bool strip = variant & 1;
        if (variant & 2) {
            glEnable(GL_DEPTH_TEST);
            glShadeModel(GL_FLAT);
        } else {
            glDisable(GL_DEPTH_TEST);
            glShadeModel(GL_SMOOTH);
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (!strip) {
            glBegin(GL_TRIANGLES);
            for (int64_t j = 0; j < n; j++)
                for (int64_t i = 0; i < n; i++) {
                    double x0 = (double)(lo + i * cell) / S, y0 = (double)(lo + j * cell) / S;
                    double x1 = x0 + 2, y1 = y0 + 2;
                    glColor4f((float)((i * 7) % 13) / 13 + 0.05f, 0.5f, 0.5f, 1);
                    if ((i + j) & 1) {
                        glVertex2d(x0, y0); glVertex2d(x1, y0); glVertex2d(x1, y1);
                        glVertex2d(x0, y0); glVertex2d(x1, y1); glVertex2d(x0, y1);
                    } else {
                        glVertex2d(x0, y0); glVertex2d(x1, y0); glVertex2d(x0, y1);
                        glVertex2d(x1, y0); glVertex2d(x1, y1); glVertex2d(x0, y1);
                    }
                }
            glEnd();
        } else {
            for (int64_t j = 0; j < n; j++) {
                glBegin(GL_TRIANGLE_STRIP);
                for (int64_t i = 0; i <= n; i++) {
                    double x = (double)(lo + i * cell) / S, y = (double)(lo + j * cell) / S;
                    glColor4f(0.3f, (float)((i * 5) % 11) / 11 + 0.05f, 0.5f, 1);
                    glVertex2d(x, y);
                    glVertex2d(x, y + 2);
                }
                glEnd();
            }
        }
        glReadPixels(0, 0, W, H, GL_ALPHA, GL_UNSIGNED_BYTE, alpha);
        assert_int_equal(glGetError(), GL_NO_ERROR);
        char what[96];
        snprintf(what, sizeof what, "%s, %s, depth %s", strip ? "127 strips" : "32258 triangles",
                 variant & 2 ? "flat" : "smooth", variant & 2 ? "on" : "off");
        check_tiling(alpha, lo, lo + n * cell, what);
    }
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

/* ---- many overlapping triangles under the depth test ---------------------------- */

#define NTRI 1500

static void test_depth_scene(void **state)
{
    use_bands(state);
    static struct cv tris[NTRI][3];
    static struct poly polys[NTRI];
    static float best[W * H], second[W * H];
    static int who[W * H];
    static unsigned char ambiguous[W * H];
    static unsigned char rgba[W * H * 4];
    static float depth[W * H];
    struct rt_rng rng = {0x9a7a0001};
    /* Eye-space triangles under glFrustum(-1, 1, -1, 1, 1, 30), computed
     * here, given to GL as clip coordinates with identity matrices. */
    const double l = -1, r = 1, b = -1, t = 1, nn = 1, ff = 30;
    for (int k = 0; k < NTRI; k++) {
        double cx = rt_range(&rng, -1.1, 1.1), cy = rt_range(&rng, -1.1, 1.1);
        double cz = -rt_range(&rng, 1.5, 25);
        double size = rt_range(&rng, 0.02, 0.25) * -cz;
        bool cross = k % 10 == 0; /* one vertex behind the eye */
        for (int i = 0; i < 3; i++) {
            double e[3] = {cx * -cz + rt_range(&rng, -size, size),
                           cy * -cz + rt_range(&rng, -size, size), cz + rt_range(&rng, -size, size)};
            if (cross && i == 0)
                e[2] = rt_range(&rng, 0.1, 3);
            double c[4] = {2 * nn / (r - l) * e[0] + (r + l) / (r - l) * e[2],
                           2 * nn / (t - b) * e[1] + (t + b) / (t - b) * e[2],
                           -(ff + nn) / (ff - nn) * e[2] - 2 * ff * nn / (ff - nn), -e[2]};
            for (int q = 0; q < 4; q++)
                tris[k][i].c[q] = (double)(float)c[q];
            for (int q = 0; q < 3; q++)
                tris[k][i].a[q] = (double)(float)rt_unit(&rng);
            tris[k][i].a[3] = (double)(float)rt_range(&rng, 0.2, 1);
        }
        rt_reference_polygon(tris[k], 0, 1, &polys[k], true, W, H);
    }
    /* The reference depth buffer: nearest and second nearest per pixel. */
    for (int i = 0; i < W * H; i++) {
        best[i] = second[i] = INFINITY;
        who[i] = -1;
        ambiguous[i] = 0;
    }
    for (int k = 0; k < NTRI; k++) {
        const struct poly *P = &polys[k];
        if (P->n < 3)
            continue;
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (int i = 0; i < P->n; i++) {
            x0 = fmin(x0, P->x[i]), x1 = fmax(x1, P->x[i]);
            y0 = fmin(y0, P->y[i]), y1 = fmax(y1, P->y[i]);
        }
        int ix0 = (int)fmax(0, floor(x0) - 1), ix1 = (int)fmin(W - 1, ceil(x1) + 1);
        int iy0 = (int)fmax(0, floor(y0) - 1), iy1 = (int)fmin(H - 1, ceil(y1) + 1);
        for (int y = iy0; y <= iy1; y++)
            for (int x = ix0; x <= ix1; x++) {
                int c = rt_poly_classify(P, x + 0.5, y + 0.5, EDGE_TOL);
                if (c < 0)
                    continue;
                int i = y * W + x;
                if (c == 0) {
                    ambiguous[i] = 1;
                    continue;
                }
                double a4[4], z;
                rt_poly_interp(P, x + 0.5, y + 0.5, a4, &z);
                if (z < best[i]) {
                    second[i] = best[i];
                    best[i] = (float)z;
                    who[i] = k;
                } else if (z < second[i]) {
                    second[i] = (float)z;
                }
            }
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < NTRI; k++)
        for (int i = 0; i < 3; i++) {
            const struct cv *v = &tris[k][i];
            glColor4f((float)v->a[0], (float)v->a[1], (float)v->a[2], (float)v->a[3]);
            glVertex4f((float)v->c[0], (float)v->c[1], (float)v->c[2], (float)v->c[3]);
        }
    glEnd();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(glGetError(), GL_NO_ERROR);

    long judged = 0, empty = 0, bad_cov = 0, bad_col = 0, bad_z = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            if (ambiguous[i])
                continue;
            const unsigned char *p = rgba + 4 * i;
            if (who[i] < 0) {
                empty++;
                bad_cov += p[3] != 0;
                continue;
            }
            if (second[i] - best[i] <= DEPTH_TOL)
                continue;
            judged++;
            double a4[4], z;
            rt_poly_interp(&polys[who[i]], x + 0.5, y + 0.5, a4, &z);
            for (int c = 0; c < 4; c++) {
                double want = floor(fmin(fmax(a4[c], 0), 1) * 255 + 0.5);
                if (fabs(p[c] - want) > 1) {
                    if (bad_col < 5)
                        print_error("pixel (%d,%d) channel %d: %d, expected %.0f (triangle %d)\n",
                                    x, y, c, p[c], want, who[i]);
                    bad_col++;
                }
            }
            if (fabs(depth[i] - z) > DEPTH_TOL) {
                if (bad_z < 5)
                    print_error("pixel (%d,%d): depth %.8f, expected %.8f\n", x, y, depth[i], z);
                bad_z++;
            }
        }
    print_message("depth scene: %ld covered pixels judged, %ld empty\n", judged, empty);
    assert_true(judged > 30000 && empty > 1000);
    if (bad_cov || bad_col || bad_z)
        fail_msg("depth scene: %ld empty pixels drawn, %ld color channels and %ld depths wrong",
                 bad_cov, bad_col, bad_z);
}

/* ---- draw order ------------------------------------------------------------ */

/* 12000 overlapping triangles without the depth test, from a vertex array
 * (two batches, each set up in chunks on the three threads and drawn tile by
 * tile): at every pixel the color must be that of the last triangle in
 * the array covering it, each triangle's color its own number.  Pixels
 * whose last deciding triangle has an edge within 1e-6 pixel are not
 * judged. */
#define NORDER 12000
static void test_draw_order(void **state)
{
    use_bands(state);
    static struct cv tris[NORDER][3];
    static struct poly polys[NORDER];
    static GLfloat pos[NORDER * 3][4];
    static GLubyte col[NORDER * 3][4];
    static int who[W * H];
    static unsigned char amb[W * H], rgba[W * H * 4];
    struct rt_rng rng = {0x0bde0001};
    for (int k = 0; k < NORDER; k++) {
        double cx = rt_range(&rng, -1.1, 1.1), cy = rt_range(&rng, -1.1, 1.1);
        double size = rt_range(&rng, 0.05, 0.5);
        for (int i = 0; i < 3; i++) {
            struct cv *v = &tris[k][i];
            v->c[0] = (double)(float)(cx + rt_range(&rng, -size, size));
            v->c[1] = (double)(float)(cy + rt_range(&rng, -size, size));
            v->c[2] = (double)(float)rt_range(&rng, -0.9, 0.9);
            v->c[3] = 1.0;
            for (int q = 0; q < 4; q++)
                pos[3 * k + i][q] = (GLfloat)v->c[q];
            col[3 * k + i][0] = (GLubyte)(k & 255);
            col[3 * k + i][1] = (GLubyte)(k >> 8);
            col[3 * k + i][2] = 200;
            col[3 * k + i][3] = 255;
        }
        rt_reference_polygon(tris[k], 0, 1, &polys[k], true, W, H);
    }
    for (int i = 0; i < W * H; i++) {
        who[i] = -1;
        amb[i] = 0;
    }
    for (int k = 0; k < NORDER; k++) {
        const struct poly *P = &polys[k];
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (int i = 0; i < P->n; i++) {
            x0 = fmin(x0, P->x[i]), x1 = fmax(x1, P->x[i]);
            y0 = fmin(y0, P->y[i]), y1 = fmax(y1, P->y[i]);
        }
        const int ix0 = (int)fmax(0, floor(x0) - 1), ix1 = (int)fmin(W - 1, ceil(x1) + 1);
        const int iy0 = (int)fmax(0, floor(y0) - 1), iy1 = (int)fmin(H - 1, ceil(y1) + 1);
        for (int y = iy0; y <= iy1; y++)
            for (int x = ix0; x <= ix1; x++) {
                const int c = rt_poly_classify(&polys[k], x + 0.5, y + 0.5, EDGE_TOL);
                if (c > 0) {
                    who[y * W + x] = k;
                    amb[y * W + x] = 0;
                } else if (c == 0) {
                    amb[y * W + x] = 1;
                }
            }
    }
    /* the threads' shares of the chunks and tiles taken in order, and
     * backward (each thread's chunks then come to it out of order) */
    for (int backward = 0; backward < 2; backward++) {
        hgl_pool_claim_backward = backward;
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glDisable(GL_DEPTH_TEST);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, pos);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
        glDrawArrays(GL_TRIANGLES, 0, NORDER * 3);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        assert_int_equal(glGetError(), GL_NO_ERROR);
        long judged = 0, bad = 0, layered = 0;
        for (int i = 0; i < W * H; i++) {
            if (amb[i])
                continue;
            const unsigned char *p = rgba + 4 * i;
            const int k = who[i];
            const unsigned char want[4] = {k < 0 ? 0 : (unsigned char)(k & 255),
                                           k < 0 ? 0 : (unsigned char)(k >> 8), k < 0 ? 0 : 200,
                                           k < 0 ? 0 : 255};
            judged++;
            layered += k >= NORDER / 2;
            if (memcmp(p, want, 4) != 0 && bad++ < 5)
                print_error("draw order: pixel (%d,%d) is %d,%d,%d, the last triangle there is %d\n",
                            i % W, i / W, p[0], p[1], p[2], k);
        }
        print_message("draw order (%s): %ld pixels judged\n", backward ? "backward" : "forward",
                      judged);
        assert_true(judged > W * H * 9 / 10 && layered > W * H / 2);
        if (bad)
            fail_msg("draw order: %ld pixels not the last triangle's", bad);
    }
    hgl_pool_claim_backward = false;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        {"test_big_tilings in tiles", test_big_tilings, NULL, NULL, &in_tiles},
        {"test_big_tilings in bands", test_big_tilings, NULL, NULL, &in_bands},
        {"test_depth_scene in tiles", test_depth_scene, NULL, NULL, &in_tiles},
        {"test_depth_scene in bands", test_depth_scene, NULL, NULL, &in_bands},
        {"test_draw_order in tiles", test_draw_order, NULL, NULL, &in_tiles},
        {"test_draw_order in bands", test_draw_order, NULL, NULL, &in_bands},
    };
    return cmocka_run_group_tests_name("raster_parallel", tests, group_setup, group_teardown);
}
