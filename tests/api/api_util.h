/*
 * api_util.h -- helpers shared by the public-API tests in tests/api.
 *
 * Everything here uses only the public headers.  The helpers never compute
 * an expected value by asking hgl: they create contexts, set up a
 * projection under which object coordinates are window coordinates, draw
 * rectangles, read pixels back, and decide coverage with the test's own
 * geometry (with a margin, so that a pixel whose centre lies on an edge is
 * reported as "ambiguous" rather than guessed).
 *
 * All functions are static inline so that each test file uses what it
 * needs without unused-function warnings.
 */
#ifndef HGL_TESTS_API_UTIL_H
#define HGL_TESTS_API_UTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

/* A uniform value in [0, 1) from the linear congruential step of *s (its
 * top 24 bits). */
static inline double unit_rand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 16777216.0;
}

/* A context bound to a client buffer of its own. */
struct tctx {
    OSMesaContext ctx;
    GLenum format;
    int w, h, bpp;
    unsigned char *buf;
};

static inline int fmt_bpp(GLenum format)
{
    return format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
}

/* Create a context (format, depth bits) and make it current on a zeroed
 * w x h buffer. */
static inline struct tctx *tctx_new(GLenum format, GLint depth_bits, int w, int h)
{
    struct tctx *t = calloc(1, sizeof *t);
    assert_non_null(t);
    t->format = format;
    t->w = w;
    t->h = h;
    t->bpp = fmt_bpp(format);
    t->ctx = OSMesaCreateContextExt(format, depth_bits, 0, 0, NULL);
    assert_non_null(t->ctx);
    t->buf = calloc((size_t)w * (size_t)h, (size_t)t->bpp);
    assert_non_null(t->buf);
    assert_int_equal(OSMesaMakeCurrent(t->ctx, t->buf, GL_UNSIGNED_BYTE, w, h), GL_TRUE);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    return t;
}

static inline void tctx_free(struct tctx *t)
{
    if (!t)
        return;
    if (t->ctx)
        OSMesaDestroyContext(t->ctx);
    free(t->buf);
    free(t);
}

static inline void tctx_bind(struct tctx *t)
{
    assert_int_equal(OSMesaMakeCurrent(t->ctx, t->buf, GL_UNSIGNED_BYTE, t->w, t->h), GL_TRUE);
}

/* Projection under which object (x, y, z) is window (x, y) and z_ndc = z:
 * glOrtho(0, w, 0, h, 1, -1) has M22 = -2/(f-n) = 1 and M23 = 0. */
static inline void ortho_window(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The pack state every test expects for its own helper reads. */
static inline void pack_defaults(void)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
}

/* An axis-aligned rectangle [x0, x1] x [y0, y1] at depth z, CCW. */
static inline void rect(double x0, double y0, double x1, double y1, double z)
{
    glBegin(GL_QUADS);
    glVertex3d(x0, y0, z);
    glVertex3d(x1, y0, z);
    glVertex3d(x1, y1, z);
    glVertex3d(x0, y1, z);
    glEnd();
}

/* Read the whole w x h color buffer as RGBA bytes (pack state must be the
 * defaults; rows of 4w bytes are aligned for any alignment <= 4). */
static inline void read_rgba(int w, int h, unsigned char *out)
{
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

/* The RGBA bytes of one pixel. */
static inline void read_pixel(int x, int y, unsigned char out[4])
{
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

/* Classify point (px, py) against the convex polygon v[0..n-1] (either
 * winding): +1 when strictly inside (farther than eps from every edge
 * line, on the inner side), -1 when strictly outside (farther than eps on
 * the outer side of some edge), 0 when within eps of the boundary. */
static inline int poly_classify(const double (*v)[2], int n, double px, double py, double eps)
{
    double area = 0.0;
    for (int i = 0; i < n; i++) {
        const double *a = v[i], *b = v[(i + 1) % n];
        area += a[0] * b[1] - a[1] * b[0];
    }
    if (area == 0.0)
        return -1;
    double s = area > 0.0 ? 1.0 : -1.0;
    bool all_in = true;
    for (int i = 0; i < n; i++) {
        const double *a = v[i], *b = v[(i + 1) % n];
        double ex = b[0] - a[0], ey = b[1] - a[1];
        double len = sqrt(ex * ex + ey * ey);
        if (len == 0.0)
            continue;
        double d = s * (ex * (py - a[1]) - ey * (px - a[0])) / len;
        if (d < -eps)
            return -1;
        if (d <= eps)
            all_in = false;
    }
    return all_in ? 1 : 0;
}

/* The 8-bit values GL may store for a color component f after clamping to
 * [0, 1]: round(f * 255); both neighbours when f * 255 is within `tie` of a
 * half-integer (where the float arithmetic in between decides). */
static inline void unorm8_range(double f, double tie, int *lo, int *hi)
{
    double c = f > 0.0 ? (f < 1.0 ? f : 1.0) : 0.0;
    double v = c * 255.0;
    double fl = floor(v);
    double frac = v - fl;
    if (fabs(frac - 0.5) < tie) {
        *lo = (int)fl;
        *hi = (int)fl + 1;
    } else {
        *lo = *hi = (int)floor(v + 0.5);
    }
    if (*hi > 255)
        *hi = 255;
    if (*lo < 0)
        *lo = 0;
}

/* Exact round(f * 255) for f = k / 255 style inputs, clamped. */
static inline int unorm8(double f)
{
    int lo, hi;
    unorm8_range(f, 0.0, &lo, &hi);
    return lo;
}

/* A deterministic scene of n smooth-shaded, depth-tested triangles over a
 * w x h window (ortho_window must be in effect): big enough to be set up
 * and rasterized by hgl's worker threads. */
static inline void draw_random_scene(int w, int h, unsigned seed, int n)
{
    unsigned s = seed;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3 * n; i++) {
        float v[6];
        for (int k = 0; k < 6; k++) {
            s = s * 1664525u + 1013904223u;
            v[k] = (float)((s >> 8) & 0xFFFF) / 65535.0f;
        }
        glColor4f(v[3], v[4], v[5], 1.0f);
        /* Triangles of up to a third of the window, some crossing its edge. */
        float cx = (float)(((i / 3) * 2654435761u) % 1000u) / 1000.0f;
        float cy = (float)(((i / 3) * 40503u) % 1000u) / 1000.0f;
        glVertex3f((cx + (v[0] - 0.5f) / 3.0f) * (float)w * 1.1f - 0.05f * (float)w,
                   (cy + (v[1] - 0.5f) / 3.0f) * (float)h * 1.1f - 0.05f * (float)h,
                   v[2] * 1.8f - 0.9f);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

/* Report a mismatch with enough context to see what went wrong. */
#define CHECK_MSG(cond, ...)                                                                       \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            print_error(__VA_ARGS__);                                                              \
            print_error("\n");                                                                     \
            fail_msg("check failed: %s", #cond);                                                   \
        }                                                                                          \
    } while (0)

#define ASSERT_GL_OK() assert_int_equal(glGetError(), GL_NO_ERROR)

#endif
