/*
 * test_deferred_clear.c - clears written when first needed
 * (fb/framebuffer.h, pending): a clear of a whole buffer marks the tiles
 * and writes nothing; the triangle rasterizer writes a tile's clear before
 * drawing in it (or never, for the color of a tile it overwrites whole),
 * and every other reader or writer writes them all first.
 *
 *  - What is deferred: a clear of the whole framebuffer, every channel or
 *    bit, leaves the buffers' memory as it was (the test fills it with a
 *    pattern first) and marks every tile; glReadPixels then reads the
 *    clear's values.  A clear cut by the scissor box or by a color, depth
 *    or stencil mask is written at once.  After OSMesaGetDepthBuffer, whose
 *    buffer the application reads itself, every clear is written at once.
 *  - The images are those of clears written at once: random sequences of
 *    clears (whole, scissored, masked), triangles under every state that
 *    decides whether a tile is overwritten whole (screen-covering quads in
 *    front of and behind the cleared depth, depth test on and off, depth
 *    functions, alpha, stencil and stipple tests, blending, logic ops,
 *    color masks), lines, points, pixel rectangles of color, depth and
 *    stencil, bitmaps, copies of pixels, the accumulation buffer, texture
 *    copies from the framebuffer, and reads of color, depth and stencil at
 *    random moments, drawn once with deferral and once in a context that
 *    writes every clear at once (fb.defer_off), give the same reads, with
 *    1, 2 and 3 threads.
 *  - The same, one case at a time (test_scenes), over memory holding a
 *    pattern: each condition that stops a triangle from overwriting a tile
 *    whole, among them a quad whose greatest depth value in a tile is
 *    exactly the cleared one, under LESS.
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
#define FH (7 * HGL_TILE_H + 3)
#define STEPS 80


static struct rt_view make_view(bool defer_off)
{
    struct rt_view v = rt_view_make(16, FW, FH);
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    assert_non_null(fb->pending);
    assert_false(fb->defer_off);
    fb->defer_off = defer_off;
    return v;
}

/* FNV-1a over n bytes (four at a time), folded into h. */
static uint64_t hash(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        uint32_t w;
        memcpy(&w, b + i, 4);
        h = (h ^ w) * 0x100000001b3ull;
    }
    for (; i < n; i++)
        h = (h ^ b[i]) * 0x100000001b3ull;
    return h;
}

/* Every pixel of color, depth and stencil, read through GL. */
static uint64_t read_all(void)
{
    static GLuint z[FW * FH];
    static unsigned char c[FW * FH * 4], s[FW * FH];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, c);
    glReadPixels(0, 0, FW, FH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    glReadPixels(0, 0, FW, FH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    return hash(hash(hash(0xcbf29ce484222325ull, c, sizeof c), z, sizeof z), s, sizeof s);
}

/* A quad covering the viewport at clip depth z, in one color. */
static void screen_quad(double z, const float rgba[4])
{
    glColor4fv(rgba);
    glBegin(GL_TRIANGLES);
    glVertex3d(-1, -1, z);
    glVertex3d(1, -1, z);
    glVertex3d(1, 1, z);
    glVertex3d(-1, -1, z);
    glVertex3d(1, 1, z);
    glVertex3d(-1, 1, z);
    glEnd();
}

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

/* The state triangles are drawn under: mostly the states that let a
 * screen-covering quad overwrite a tile whole, each of the others now and
 * then. */
static void random_state(struct rt_rng *r)
{
    const bool plain = rt_int(r, 0, 2) == 0;
    (rt_int(r, 0, 7) == 0 ? glDisable : glEnable)(GL_DEPTH_TEST);
    const int f = (int)rt_int(r, 0, 9);
    glDepthFunc(f < 5 ? GL_LESS : f < 8 ? GL_LEQUAL : funcs[rt_int(r, 0, 7)]);
    glDepthMask(rt_int(r, 0, 6) ? GL_TRUE : GL_FALSE);
    (!plain && rt_int(r, 0, 4) == 0 ? glEnable : glDisable)(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    (!plain && rt_int(r, 0, 4) == 0 ? glEnable : glDisable)(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, (GLint)rt_int(r, 0, 2), 0xff);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    (!plain && rt_int(r, 0, 5) == 0 ? glEnable : glDisable)(GL_POLYGON_STIPPLE);
    (!plain && rt_int(r, 0, 4) == 0 ? glEnable : glDisable)(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    (!plain && rt_int(r, 0, 6) == 0 ? glEnable : glDisable)(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    const bool mask = !plain && rt_int(r, 0, 5) == 0;
    glColorMask(GL_TRUE, mask ? GL_FALSE : GL_TRUE, GL_TRUE, GL_TRUE);
    (rt_int(r, 0, 4) == 0 ? glEnable : glDisable)(GL_TEXTURE_2D);
}

static void random_clear(struct rt_rng *r)
{
    const bool scissor = rt_int(r, 0, 3) == 0;
    if (scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor((GLint)rt_int(r, -20, FW), (GLint)rt_int(r, -10, FH), (GLsizei)rt_int(r, 0, FW),
                  (GLsizei)rt_int(r, 0, FH));
    }
    /* masks now and then: a clear they cut is written at once */
    glColorMask(GL_TRUE, GL_TRUE, rt_int(r, 0, 6) ? GL_TRUE : GL_FALSE, GL_TRUE);
    glDepthMask(rt_int(r, 0, 6) ? GL_TRUE : GL_FALSE);
    glStencilMask(rt_int(r, 0, 6) ? 0xffu : 0x0fu);
    glClearDepth(rt_range(r, 0.3, 1.0));
    glClearColor((float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r));
    glClearStencil((GLint)rt_int(r, 0, 2));
    const int k = (int)rt_int(r, 0, 7);
    glClear((k & 1 ? GL_COLOR_BUFFER_BIT : 0u) | (k & 2 ? GL_DEPTH_BUFFER_BIT : 0u) |
            (k & 4 ? GL_STENCIL_BUFFER_BIT : 0u) | (k == 0 ? GL_COLOR_BUFFER_BIT : 0u));
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xffu);
}

static const unsigned char *g_buf; /* the current view's client buffer */

/* One random operation; what it reads back is folded into *h. */
static void random_op(struct rt_rng *r, uint64_t *h)
{
    const int kind = (int)rt_int(r, 0, 19);
    if (kind <= 4) {
        random_clear(r);
        return;
    }
    if (kind == 5) { /* a read of a random rectangle of one buffer */
        static unsigned char px[FW * FH * 4];
        const GLint x = (GLint)rt_int(r, 0, FW - 1), y = (GLint)rt_int(r, 0, FH - 1);
        const GLsizei w = (GLsizei)rt_int(r, 1, FW - x), hh = (GLsizei)rt_int(r, 1, FH - y);
        const int b = (int)rt_int(r, 0, 2);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(x, y, w, hh, b == 0 ? GL_RGBA : b == 1 ? GL_DEPTH_COMPONENT : GL_STENCIL_INDEX,
                     b == 1 ? GL_UNSIGNED_INT : GL_UNSIGNED_BYTE, px);
        *h = hash(*h, px, (size_t)w * (size_t)hh * (b == 0 || b == 1 ? 4u : 1u));
        return;
    }
    if (kind == 6) { /* the client's buffer after glFinish */
        glFinish();
        *h = hash(*h, g_buf, (size_t)FW * FH * 4);
        return;
    }
    random_state(r);
    glDisable(GL_SCISSOR_TEST);
    if (rt_int(r, 0, 5) == 0) {
        glEnable(GL_SCISSOR_TEST);
        glScissor((GLint)rt_int(r, 0, FW / 2), (GLint)rt_int(r, 0, FH / 2), FW, FH);
    }
    const float rgba[4] = {(float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r),
                           (float)rt_unit(r)};
    if (kind <= 11) { /* a screen-covering quad, in front of or behind the clear's depth */
        screen_quad(rt_range(r, -1.2, 1.2), rgba);
    } else if (kind <= 13) { /* random triangles */
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3 * (int)rt_int(r, 1, 6); i++) {
            glColor4f((float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r), (float)rt_unit(r));
            glTexCoord2d(rt_unit(r), rt_unit(r));
            glVertex3d(rt_range(r, -1.6, 1.6), rt_range(r, -1.6, 1.6), rt_range(r, -1.1, 1.1));
        }
        glEnd();
    } else if (kind == 14) { /* lines and points */
        glLineWidth((float)rt_int(r, 1, 3));
        glPointSize((float)rt_int(r, 1, 4));
        glBegin(rt_int(r, 0, 1) ? GL_LINES : GL_POINTS);
        for (int i = 0; i < 12; i++) {
            glColor4fv(rgba);
            glVertex3d(rt_range(r, -1, 1), rt_range(r, -1, 1), rt_range(r, -1, 1));
        }
        glEnd();
    } else if (kind == 15) { /* a pixel rectangle of color, depth or stencil */
        static GLfloat v[37 * 23 * 4];
        for (int i = 0; i < 37 * 23 * 4; i++)
            v[i] = (float)rt_unit(r);
        glRasterPos3d(rt_range(r, -1, 0.9), rt_range(r, -1, 0.9), rt_range(r, -1, 1));
        const int b = (int)rt_int(r, 0, 2);
        glDrawPixels(37, 23, b == 0 ? GL_RGBA : b == 1 ? GL_DEPTH_COMPONENT : GL_STENCIL_INDEX,
                     GL_FLOAT, v);
    } else if (kind == 16) { /* a bitmap, or a copy of pixels */
        glRasterPos2d(rt_range(r, -1, 0.9), rt_range(r, -1, 0.9));
        if (rt_int(r, 0, 1)) {
            static const GLubyte bits[8 * 4] = {0xf0, 0x0f, 0xaa, 0x55, 0xff, 0x00, 0x81, 0x7e};
            glBitmap(32, 8, 0, 0, 0, 0, bits);
        } else {
            const int b = (int)rt_int(r, 0, 2);
            glCopyPixels((GLint)rt_int(r, 0, FW - 40), (GLint)rt_int(r, 0, FH - 30), 40, 30,
                         b == 0 ? GL_COLOR : b == 1 ? GL_DEPTH : GL_STENCIL);
        }
    } else if (kind == 17) { /* the accumulation buffer */
        glAccum(rt_int(r, 0, 1) ? GL_ACCUM : GL_LOAD, 0.5f);
        glAccum(GL_RETURN, (float)rt_range(r, 0.5, 2.0));
    } else { /* the texture copied from the framebuffer (read back, and drawn with later) */
        static unsigned char t[64 * 32 * 4];
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, (GLint)rt_int(r, 0, FW - 64),
                         (GLint)rt_int(r, 0, FH - 32), 64, 32, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
        *h = hash(*h, t, sizeof t);
    }
    glDisable(GL_SCISSOR_TEST);
}

/* The whole sequence seq in view v: the hash of every read, and the
 * steps after which some tile of the view was pending.  Odd sequences read
 * every buffer after every step too (a wrong pixel is seen before a later
 * step covers it; a deferred clear then lasts one step), even ones only
 * where random_op reads (deferred clears last longer). */
static uint64_t run_sequence(const struct rt_view *v, uint64_t seq, int *pending_steps)
{
    assert_true(OSMesaMakeCurrent(v->c, v->buf, GL_UNSIGNED_BYTE, FW, FH));
    g_buf = v->buf;
    struct rt_rng r = {0xdef0c1ea0ull + seq};
    uint64_t h = 0xcbf29ce484222325ull;
    for (int step = 0; step < STEPS; step++) {
        random_op(&r, &h);
        const struct hgl_framebuffer *fb = &hgl_current()->fb;
        bool any = false;
        for (int b = 0; b < fb->tiles_x * fb->tiles_y; b++)
            any |= fb->pending[b] != 0;
        *pending_steps += any;
        if (seq & 1)
            h = hash(h, &(uint64_t){read_all()}, sizeof(uint64_t));
    }
    h = hash(h, &(uint64_t){read_all()}, sizeof(uint64_t));
    assert_int_equal(glGetError(), GL_NO_ERROR);
    return h;
}

static void test_random_sequences(void **state)
{
    (void)state;
    static const char *threads[3] = {"1", "2", "3"};
    int pending_steps = 0, unused = 0;
    for (int th = 0; th < 3; th++) {
        setenv("HGL_NUM_THREADS", threads[th], 1);
        for (uint64_t seq = 0; seq < 8; seq++) {
            struct rt_view a = make_view(false), b = make_view(true);
            const uint64_t ha = run_sequence(&a, seq, &pending_steps);
            const uint64_t hb = run_sequence(&b, seq, &unused);
            if (ha != hb)
                fail_msg("threads %s, sequence %u: the reads differ from those with every clear "
                         "written at once",
                         threads[th], (unsigned)seq);
            assert_int_equal(unused, 0); /* (nothing deferred there) */
            rt_view_free(&a);
            rt_view_free(&b);
        }
    }
    unsetenv("HGL_NUM_THREADS");
    print_message("deferred clears: %d of %d steps left some tile pending\n", pending_steps,
                  3 * 8 * STEPS);
    assert_true(pending_steps > 3 * 8 * STEPS / 5);
}

/* Fill the buffers' memory with a pattern that no clear below writes. */
static void fill_memory(struct hgl_framebuffer *fb)
{
    const size_t n = (size_t)fb->width * (size_t)fb->height;
    memset(fb->color, 0x5a, n * 4);
    for (size_t i = 0; i < n; i++)
        fb->depth[i] = 0x123456u;
    memset(fb->stencil, 0xa5, n);
}

static bool memory_is(const struct hgl_framebuffer *fb, uint32_t rgba, uint32_t z, uint8_t s,
                      unsigned which)
{
    const size_t n = (size_t)fb->width * (size_t)fb->height;
    for (size_t i = 0; i < n; i++) {
        uint32_t c;
        memcpy(&c, fb->color + 4 * i, 4);
        if (((which & 1u) && c != rgba) || ((which & 2u) && fb->depth[i] != z) ||
            ((which & 4u) && fb->stencil[i] != s))
            return false;
    }
    return true;
}

static void test_what_is_deferred(void **state)
{
    (void)state;
    struct rt_view v = make_view(false);
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    const int nt = fb->tiles_x * fb->tiles_y;
    uint32_t pattern;
    memset(&pattern, 0x5a, 4);
    const uint32_t red = 0xff0000ffu; /* R 255, G 0, B 0, A 255 in memory order, little-endian */
    glClearColor(1, 0, 0, 1);
    glClearDepth(0.5);
    glClearStencil(3);

    /* the whole framebuffer: nothing written, every tile pending */
    fill_memory(fb);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    assert_true(memory_is(fb, pattern, 0x123456u, 0xa5, 7u));
    for (int b = 0; b < nt; b++)
        assert_int_equal(fb->pending[b], HGL_PEND_ALL);
    /* and a read sees the clear */
    GLuint z;
    GLubyte c[4], s;
    glReadPixels(FW - 1, FH - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    glReadPixels(5, 7, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    assert_true(c[0] == 255 && c[1] == 0 && c[2] == 0 && c[3] == 255);
    assert_true(z >= 0x7fffff00u && z <= 0x80000100u); /* 0.5 of 2^32 - 1, from 24 bits */
    assert_int_equal(s, 3);
    assert_true(memory_is(fb, red, 0x800000u, 3, 7u)); /* 0.5 (2^24 - 1), rounded */

    /* cut by the scissor box, or by a mask: written at once */
    static const struct {
        bool scissor;
        GLboolean green, depth;
        GLuint stencil;
        unsigned written; /* at once: 1 color, 2 depth, 4 stencil; the others deferred */
    } cut[] = {
        {true, GL_TRUE, GL_TRUE, 0xff, 7u},
        {false, GL_FALSE, GL_TRUE, 0xff, 1u}, /* only the color is cut */
        {false, GL_TRUE, GL_FALSE, 0xff, 0u}, /* no depth cleared at all */
        {false, GL_TRUE, GL_TRUE, 0x7f, 4u},
    };
    for (size_t i = 0; i < sizeof cut / sizeof cut[0]; i++) {
        fill_memory(fb);
        (cut[i].scissor ? glEnable : glDisable)(GL_SCISSOR_TEST);
        glScissor(0, 0, FW, FH - 1);
        glColorMask(GL_TRUE, cut[i].green, GL_TRUE, GL_TRUE);
        glDepthMask(cut[i].depth);
        glStencilMask(cut[i].stencil);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        /* pixel (0, 0) is in the scissor box: written there if not deferred */
        uint32_t c0;
        memcpy(&c0, fb->color, 4);
        const bool color_now = c0 != pattern, depth_now = fb->depth[0] != 0x123456u,
                   stencil_now = fb->stencil[0] != 0xa5;
        const unsigned now = (color_now ? 1u : 0u) | (depth_now ? 2u : 0u) | (stencil_now ? 4u : 0u);
        assert_int_equal(now, cut[i].written);
        /* the deferred ones are pending in every tile */
        for (int b = 0; b < nt; b++)
            assert_int_equal(fb->pending[b], 7u & ~cut[i].written & ~(cut[i].depth ? 0u : 2u));
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glStencilMask(0xff);
        hgl_fb_resolve(fb, HGL_PEND_ALL);
    }

    /* a triangle writes a tile's clear before drawing there: a small one
     * in tile 0 leaves the others pending */
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 0);
    glVertex2d(-1, -1);
    glVertex2d(-0.95, -1);
    glVertex2d(-1, -0.95);
    glEnd();
    assert_int_equal(fb->pending[0] & (HGL_PEND_COLOR | HGL_PEND_DEPTH), 0);
    for (int b = 1; b < nt; b++)
        assert_int_equal(fb->pending[b] & (HGL_PEND_COLOR | HGL_PEND_DEPTH),
                         HGL_PEND_COLOR | HGL_PEND_DEPTH);
    assert_int_equal(fb->color[0], 0); /* (green, over the clear's red) */
    assert_int_equal(fb->color[4 * (HGL_TILE_W - 1)], 255); /* (the clear's, in tile 0) */
    rt_view_free(&v);
}

/* What a tile's deferred clear decides, one case at a time: after a clear
 * of every buffer (to red, depth 0.5, stencil 0) over memory holding a
 * pattern, scene k draws; the buffers must read as those of a context that
 * wrote the clear at once.  Most scenes draw a quad over the whole screen
 * that must not overwrite a tile whole (the clear's color must show), a few
 * one that does, and the rest read the buffers in other ways. */
#define SCENES 17
static void scene(int k)
{
    const float opaque[4] = {0, 1, 0, 1}, faint[4] = {0, 0, 1, 0.25f};
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    switch (k) {
    case 0: screen_quad(-0.5, opaque); break; /* in front: overwrites */
    case 1: screen_quad(0.5, opaque); break;  /* behind the clear's depth */
    case 2: screen_quad(0.0, opaque); break;  /* at it, under LESS */
    case 3: glDepthFunc(GL_LEQUAL); screen_quad(0.0, opaque); break; /* at it, LEQUAL: overwrites */
    case 4: glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f); screen_quad(-0.5, faint); break;
    case 5:
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        screen_quad(-0.5, faint);
        break;
    case 6: glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR); screen_quad(-0.5, opaque); break;
    case 7: glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE); screen_quad(-0.5, faint); break;
    case 8: glEnable(GL_STENCIL_TEST); glStencilFunc(GL_EQUAL, 1, 0xff); screen_quad(-0.5, opaque); break;
    case 9: {
        GLubyte pat[128];
        for (int i = 0; i < 128; i++)
            pat[i] = (i / 4) % 2 ? 0xaa : 0x55;
        glPolygonStipple(pat);
        glEnable(GL_POLYGON_STIPPLE);
        screen_quad(-0.5, opaque);
        break;
    }
    case 10: glDisable(GL_DEPTH_TEST); screen_quad(0.5, opaque); break; /* overwrites */
    case 11:
        /* the depth written, then a color clear alone over it: a quad in
         * front of the cleared depth but behind what was drawn overwrites
         * nothing */
        screen_quad(-0.6, opaque);
        glClear(GL_COLOR_BUFFER_BIT);
        screen_quad(-0.5, opaque);
        break;
    case 12:
        /* a small triangle under GREATER (the tiles' depth bounds reset),
         * then a quad under LESS, which every tile's depth (the clear's)
         * lets through, whatever the tiles' memory holds */
        glDepthFunc(GL_GREATER);
        glBegin(GL_TRIANGLES);
        glVertex3d(-1, -1, 0.9);
        glVertex3d(-0.98, -1, 0.9);
        glVertex3d(-1, -0.98, 0.9);
        glEnd();
        glDepthFunc(GL_LESS);
        screen_quad(-0.5, opaque);
        break;
    case 13: { /* copies of the framebuffer into a texture, drawn */
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 64, 32, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_TRIANGLES);
        glTexCoord2d(0.5, 0.5);
        glVertex3d(-1, -1, -0.5);
        glVertex3d(1, -1, -0.5);
        glVertex3d(1, 1, -0.5);
        glEnd();
        break;
    }
    case 14: /* depth and color copied, side by side (every fragment passing and
              * written: a depth copy's take the raster color, a color copy's
              * the raster position's depth) */
        glDepthFunc(GL_ALWAYS);
        glRasterPos2d(-0.9, -0.9);
        glCopyPixels(FW / 2, FH / 2, FW / 3, FH / 3, GL_DEPTH);
        glRasterPos2d(-0.9, 0.2);
        glCopyPixels(FW / 2, FH / 2, FW / 3, FH / 3, GL_COLOR);
        break;
    case 16:
        /* Nearly level, from 3 steps of the depth buffer in front of the
         * clear's depth (0.5, stored as 2^23) on the left to a quarter step
         * behind it on the right, so that the right-hand tiles, which the
         * quad's first triangle covers whole, hold pixels at exactly the
         * clear's value, which fail LESS, and pixels in front of it. */
        glColor4fv(opaque);
        glBegin(GL_QUADS);
        glVertex3d(-1, -1, -6.0 / 16777216);
        glVertex3d(1, -1, 0.5 / 16777216);
        glVertex3d(1, 1, 0.5 / 16777216);
        glVertex3d(-1, 1, -6.0 / 16777216);
        glEnd();
        break;
    default: { /* stencil drawn as pixels, then a stencil test */
        static GLubyte s[40 * 20];
        memset(s, 1, sizeof s);
        glRasterPos2i(0, 0);
        glDrawPixels(40, 20, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 0, 0xff);
        screen_quad(-0.5, opaque);
        break;
    }
    }
}

static uint64_t run_scene(int k, bool defer_off)
{
    struct rt_view v = make_view(defer_off);
    glClearColor(0.5f, 0.25f, 0.75f, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* (the memory: not this, but a pattern below) */
    glFinish();
    struct hgl_framebuffer *fb = &hgl_current()->fb;
    hgl_fb_resolve(fb, HGL_PEND_ALL);
    fill_memory(fb);
    glClearColor(1, 0, 0, 1);
    glClearDepth(0.5);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    scene(k);
    const uint64_t h = read_all();
    assert_int_equal(glGetError(), GL_NO_ERROR);
    rt_view_free(&v);
    return h;
}

static void test_scenes(void **state)
{
    (void)state;
    static const char *threads[3] = {"1", "2", "3"};
    for (int th = 0; th < 3; th++) {
        setenv("HGL_NUM_THREADS", threads[th], 1);
        for (int k = 0; k < SCENES; k++)
            if (run_scene(k, false) != run_scene(k, true))
                fail_msg("threads %s, scene %d: the buffers differ from those with the clear "
                         "written at once",
                         threads[th], k);
    }
    unsetenv("HGL_NUM_THREADS");
}

/* OSMesaGetDepthBuffer hands the depth buffer to the application, which
 * reads it without GL: clears are written at once from then on. */
static void test_depth_buffer_handed_out(void **state)
{
    (void)state;
    struct rt_view v = make_view(false);
    GLint w, hh, bpv;
    void *p;
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT); /* deferred: written by OSMesaGetDepthBuffer */
    assert_true(OSMesaGetDepthBuffer(v.c, &w, &hh, &bpv, &p));
    const uint32_t *d = p;
    assert_int_equal(d[0], 0x400000u); /* 0.25 (2^24 - 1), rounded */
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < w * hh; i++)
        if (d[i] != 0xbfffffu) /* 0.75 (2^24 - 1), rounded */
            fail_msg("depth value %d is %u after a clear to 0.75", i, d[i]);
    rt_view_free(&v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_what_is_deferred),
        cmocka_unit_test(test_depth_buffer_handed_out),
        cmocka_unit_test(test_scenes),
        cmocka_unit_test(test_random_sequences),
    };
    return cmocka_run_group_tests_name("raster_deferred_clear", tests, NULL, NULL);
}
