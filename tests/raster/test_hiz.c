/*
 * test_hiz.c - the screen tiles' depth bounds (fb/framebuffer.h, zmax):
 * the bound that lets a triangle's part in a tile be skipped whole when
 * the depth test would fail at every pixel.
 *
 *  - The bound holds: after every operation of a random sequence (clears
 *    with and without a scissor box, large triangles under every depth
 *    function, with and without depth writes, polygon offset, a reversed
 *    depth range, alpha and stencil tests, stipple, vertices behind the
 *    eye, lines, points and depth pixels drawn), each tile's bound is at
 *    least every depth value in the tile, read from the buffer.
 *  - The images are those without the bounds: the same sequence drawn in
 *    a second context whose bounds are off (OSMesaGetDepthBuffer hands its
 *    depth buffer to the application, which stops them) leaves the same
 *    color, depth and stencil buffers, with 1, 2 and 3 threads.
 *  - The bounds do skip parts, and are tight where a triangle covers a
 *    tile: after a quad covering the screen, each tile it covers whole has
 *    for bound exactly the greatest depth value in it; and a tile whose
 *    depth values are then raised behind the bound's back is skipped by a
 *    farther quad that the tile's pixels, tested one by one, would let
 *    through.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "rt_common.h"
#include "rt_view.h"

#define FW (2 * HGL_TILE_W + 61) /* three tiles across, the last one cut */
#define FH (6 * HGL_TILE_H + 5)


static struct rt_view make_view(bool bounds_off)
{
    struct rt_view v = rt_view_make(0, FW, FH);
    glEnable(GL_DEPTH_TEST);
    if (bounds_off) {
        GLint w, h, bpv;
        void *p;
        assert_true(OSMesaGetDepthBuffer(v.c, &w, &h, &bpv, &p));
        assert_true(hgl_current()->fb.hiz_off);
    } else {
        assert_false(hgl_current()->fb.hiz_off);
        assert_non_null(hgl_current()->fb.zmax);
    }
    return v;
}

/* Tiles whose bound is below the largest value, or -1 when some tile's
 * bound is below a depth value in it (printed). */
static int check_bounds(const char *what, int step)
{
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    hgl_fb_resolve(fb, HGL_PEND_ALL); /* (the buffers as drawn, deferred clears written) */
    int lowered = 0;
    for (int ty = 0; ty < fb->tiles_y; ty++)
        for (int tx = 0; tx < fb->tiles_x; tx++) {
            const uint32_t b = fb->zmax[ty * fb->tiles_x + tx];
            uint32_t mx = 0;
            for (int y = ty * HGL_TILE_H; y < (ty + 1) * HGL_TILE_H && y < fb->height; y++)
                for (int x = tx * HGL_TILE_W; x < (tx + 1) * HGL_TILE_W && x < fb->width; x++) {
                    const uint32_t z = fb->depth[(size_t)y * (size_t)fb->width + (size_t)x];
                    mx = z > mx ? z : mx;
                }
            if (b < mx) {
                print_error("%s, step %d: tile (%d, %d) has bound %u below its depth value %u\n",
                            what, step, tx, ty, b, mx);
                return -1;
            }
            lowered += b < fb->depth_max;
        }
    return lowered;
}

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

/* One random operation (the same for both views: the same rng state). */
static void random_op(struct rt_rng *r)
{
    const int kind = (int)rt_int(r, 0, 9);
    if (kind == 0) { /* a clear, sometimes of a scissor box */
        if (rt_int(r, 0, 2) == 0) {
            glEnable(GL_SCISSOR_TEST);
            glScissor((GLint)rt_int(r, -20, FW), (GLint)rt_int(r, -10, FH), (GLsizei)rt_int(r, 0, FW),
                      (GLsizei)rt_int(r, 0, FH));
        }
        glClearDepth(rt_range(r, 0.0, 1.0));
        glClearColor((float)rt_unit(r), (float)rt_unit(r), 0.2f, 1.0f);
        glClear(GL_DEPTH_BUFFER_BIT | (rt_int(r, 0, 1) ? GL_COLOR_BUFFER_BIT : 0u) |
                (rt_int(r, 0, 3) == 0 ? GL_STENCIL_BUFFER_BIT : 0u));
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    /* state for what follows: mostly LESS and LEQUAL, the others too */
    (rt_int(r, 0, 9) == 0 ? glDisable : glEnable)(GL_DEPTH_TEST);
    const int f = (int)rt_int(r, 0, 11);
    glDepthFunc(f < 5 ? GL_LESS : f < 8 ? GL_LEQUAL : funcs[rt_int(r, 0, 7)]);
    glDepthMask(rt_int(r, 0, 5) ? GL_TRUE : GL_FALSE);
    if (rt_int(r, 0, 5) == 0)
        glDepthRange(rt_unit(r), rt_unit(r)); /* reversed half the time */
    else
        glDepthRange(0.0, 1.0);
    (rt_int(r, 0, 4) == 0 ? glEnable : glDisable)(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset((float)rt_range(r, -2, 2), (float)rt_range(r, -50, 50));
    (rt_int(r, 0, 5) == 0 ? glEnable : glDisable)(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    (rt_int(r, 0, 6) == 0 ? glEnable : glDisable)(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    (rt_int(r, 0, 8) == 0 ? glEnable : glDisable)(GL_POLYGON_STIPPLE);
    if (rt_int(r, 0, 4) == 0)
        glViewport((GLint)rt_int(r, -50, 50), (GLint)rt_int(r, -20, 20), (GLsizei)rt_int(r, FW / 2, FW + 60),
                   (GLsizei)rt_int(r, FH / 2, FH + 30));
    else
        glViewport(0, 0, FW, FH);
    if (kind <= 6) { /* large triangles, a few in one draw */
        const int n = (int)rt_int(r, 1, 4);
        const bool persp = rt_int(r, 0, 2) == 0;
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3 * n; i++) {
            glColor4f((float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r));
            const double w = persp ? rt_range(r, -0.3, 2.0) : 1.0;
            glVertex4d(rt_range(r, -1.6, 1.6) * w, rt_range(r, -1.6, 1.6) * w,
                       rt_range(r, -1.1, 1.1) * w, w);
        }
        glEnd();
    } else if (kind == 7) { /* lines and points */
        glLineWidth((float)rt_int(r, 1, 4));
        glPointSize((float)rt_int(r, 1, 5));
        glBegin(rt_int(r, 0, 1) ? GL_LINES : GL_POINTS);
        for (int i = 0; i < 16; i++) {
            glColor3f((float)rt_unit(r), 0.5f, 0.5f);
            glVertex3d(rt_range(r, -1, 1), rt_range(r, -1, 1), rt_range(r, -1, 1));
        }
        glEnd();
    } else { /* a block of depth pixels */
        static GLfloat z[40 * 30];
        for (int i = 0; i < 40 * 30; i++)
            z[i] = (float)rt_unit(r);
        glRasterPos3d(rt_range(r, -1, 0.9), rt_range(r, -1, 0.9), 0.0);
        glDrawPixels(40, 30, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    }
}

static void compare(const struct rt_view *a, const struct rt_view *b, const char *what, int step)
{
    OSMesaMakeCurrent(a->c, a->buf, GL_UNSIGNED_BYTE, FW, FH);
    glFinish();
    struct hgl_framebuffer *fa = &hgl_current()->fb;
    hgl_fb_resolve(fa, HGL_PEND_ALL);
    OSMesaMakeCurrent(b->c, b->buf, GL_UNSIGNED_BYTE, FW, FH);
    glFinish();
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    hgl_fb_resolve(fb, HGL_PEND_ALL);
    const size_t n = (size_t)FW * FH;
    for (size_t i = 0; i < n; i++)
        if (fa->depth[i] != fb->depth[i] || memcmp(fa->color + 4 * i, fb->color + 4 * i, 4) != 0 ||
            fa->stencil[i] != fb->stencil[i])
            fail_msg("%s, step %d: pixel (%d, %d) differs from the one drawn without the bounds: "
                     "depth %u and %u, stencil %u and %u, red %u and %u",
                     what, step, (int)(i % FW), (int)(i / FW), fa->depth[i], fb->depth[i],
                     fa->stencil[i], fb->stencil[i], fa->color[4 * i], fb->color[4 * i]);
}

static void test_random_sequences(void **state)
{
    (void)state;
    int lowered = 0, checked = 0;
    static const char *threads[3] = {"1", "2", "3"};
    for (int th = 0; th < 3; th++) {
        setenv("HGL_NUM_THREADS", threads[th], 1);
        for (int seq = 0; seq < 6; seq++) {
            char what[64];
            snprintf(what, sizeof what, "threads %s, sequence %d", threads[th], seq);
            struct rt_view a = make_view(false), b = make_view(true);
            struct rt_rng ra = {0x412a0u + (uint64_t)seq}, rb = ra;
            for (int step = 0; step < 60; step++) {
                /* (each view is finished before the other is bound: a
                 * binding reads the client's buffer in) */
                OSMesaMakeCurrent(a.c, a.buf, GL_UNSIGNED_BYTE, FW, FH);
                random_op(&ra);
                glFinish();
                const int l = check_bounds(what, step);
                if (l < 0)
                    fail_msg("%s: a bound below a depth value", what);
                lowered += l;
                OSMesaMakeCurrent(b.c, b.buf, GL_UNSIGNED_BYTE, FW, FH);
                random_op(&rb);
                glFinish();
                if (step % 10 == 9)
                    compare(&a, &b, what, step);
                checked++;
            }
            assert_int_equal(glGetError(), GL_NO_ERROR);
            rt_view_free(&a);
            rt_view_free(&b);
        }
    }
    unsetenv("HGL_NUM_THREADS");
    print_message("bounds: %d steps checked, %d tile bounds below the largest value\n", checked,
                  lowered);
    assert_int_equal(checked, 3 * 6 * 60);
    assert_true(lowered > 1000); /* (the sequences did lower bounds) */
}

/* Two triangles covering the viewport at clip depth z0 on the left edge
 * and z1 on the right. */
static void quad(double z0, double z1, float red)
{
    glColor3f(red, 1.0f - red, 0.0f);
    glBegin(GL_QUADS);
    glVertex3d(-1, -1, z0);
    glVertex3d(1, -1, z1);
    glVertex3d(1, 1, z1);
    glVertex3d(-1, 1, z0);
    glEnd();
    glFinish();
}

static void test_tight_and_skipping(void **state)
{
    (void)state;
    struct rt_view v = make_view(false);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    for (int i = 0; i < fb->tiles_x * fb->tiles_y; i++)
        assert_int_equal(fb->zmax[i], fb->depth_max); /* the clear's value */
    quad(-0.6, 0.2, 0.0f); /* sloped across the screen */
    /* a tile covered whole by one of the two triangles has for bound its
     * greatest value; the others (on the diagonal) keep the clear's */
    int tight = 0;
    for (int ty = 0; ty < fb->tiles_y; ty++)
        for (int tx = 0; tx < fb->tiles_x; tx++) {
            uint32_t mx = 0;
            for (int y = ty * HGL_TILE_H; y < (ty + 1) * HGL_TILE_H && y < FH; y++)
                for (int x = tx * HGL_TILE_W; x < (tx + 1) * HGL_TILE_W && x < FW; x++) {
                    const uint32_t z = fb->depth[(size_t)y * FW + (size_t)x];
                    mx = z > mx ? z : mx;
                }
            const uint32_t b = fb->zmax[ty * fb->tiles_x + tx];
            if (b != mx && b != fb->depth_max)
                fail_msg("tile (%d, %d): bound %u, greatest depth value %u", tx, ty, b, mx);
            tight += b == mx;
        }
    /* (the diagonal from (0, 0) to (FW, FH) misses tiles (0, 5) and (2, 0)) */
    assert_true(tight >= 8);
    assert_int_equal(fb->zmax[5 * fb->tiles_x + 0], fb->depth[(size_t)(5 * HGL_TILE_H) * FW + HGL_TILE_W - 1]);
    assert_true(fb->zmax[5 * fb->tiles_x + 0] < fb->depth_max);
    /* raise tile (0, 5)'s values behind its bound's back: a farther quad
     * would pass there pixel by pixel, but the tile is skipped whole */
    const int rx0 = 0, ry0 = 5 * HGL_TILE_H;
    for (int y = ry0; y < ry0 + HGL_TILE_H; y++)
        for (int x = rx0; x < rx0 + HGL_TILE_W; x++)
            fb->depth[(size_t)y * FW + (size_t)x] = fb->depth_max;
    quad(0.5, 0.6, 1.0f);
    int kept = 0, drawn = 0;
    for (int y = 0; y < FH; y++)
        for (int x = 0; x < FW; x++) {
            const unsigned char *p = fb->color + 4 * ((size_t)y * FW + (size_t)x);
            const bool in = x >= rx0 && x < rx0 + HGL_TILE_W && y >= ry0 && y < ry0 + HGL_TILE_H;
            /* (every pixel stays the first quad's green: the farther one is
             * hidden everywhere, and skipped in the raised tile) */
            if (p[0] != 0 || p[1] != 255)
                fail_msg("pixel (%d, %d) is %u %u %u, not the first quad's", x, y, p[0], p[1], p[2]);
            kept += in;
        }
    assert_int_equal(kept, HGL_TILE_W * HGL_TILE_H);
    /* and without the bound the raised tile is drawn: the test above can
     * tell a skipped tile from one tested pixel by pixel */
    fb->hiz_off = true;
    quad(0.5, 0.6, 1.0f);
    for (int y = ry0; y < ry0 + HGL_TILE_H; y++)
        for (int x = rx0; x < rx0 + HGL_TILE_W; x++)
            drawn += fb->color[4 * ((size_t)y * FW + (size_t)x)] == 255;
    assert_int_equal(drawn, HGL_TILE_W * HGL_TILE_H);
    rt_view_free(&v);
}

/* A second pass over the same constant depth (multipass rendering): under
 * LEQUAL every pixel passes again, though each tile's bound is exactly
 * that depth; under LESS none does. */
static void test_equal_depth_second_pass(void **state)
{
    (void)state;
    struct rt_view v = make_view(false);
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    quad(0.25, 0.25, 0.0f);
    int at_depth = 0;
    for (int i = 0; i < fb->tiles_x * fb->tiles_y; i++)
        at_depth += fb->zmax[i] == fb->depth[0];
    assert_true(at_depth >= 8); /* (the tiles off the diagonal) */
    glDepthFunc(GL_LESS);
    quad(0.25, 0.25, 1.0f);
    for (size_t i = 0; i < (size_t)FW * FH; i++)
        if (fb->color[4 * i] != 0)
            fail_msg("pixel %zu passed LESS against its own depth", i);
    glDepthFunc(GL_LEQUAL);
    quad(0.25, 0.25, 1.0f);
    for (size_t i = 0; i < (size_t)FW * FH; i++)
        if (fb->color[4 * i] != 255)
            fail_msg("pixel (%d, %d) failed LEQUAL against its own depth", (int)(i % FW),
                     (int)(i / FW));
    rt_view_free(&v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tight_and_skipping),
        cmocka_unit_test(test_equal_depth_second_pass),
        cmocka_unit_test(test_random_sequences),
    };
    return cmocka_run_group_tests_name("raster_hiz", tests, NULL, NULL);
}
