/*
 * test_osmesa.c -- the OSMesa interface (include/GL/osmesa.h) as Mesa's
 * OSMesa defines it: context creation for every format and the refused
 * ones, depth buffer sizes, OSMesaMakeCurrent's checks, the client buffer's
 * byte order, row order (OSMESA_Y_UP) and row length, OSMesaGetIntegerv,
 * OSMesaGetColorBuffer / OSMesaGetDepthBuffer, the current context per
 * thread, destruction, and OSMesaGetProcAddress for every public entry
 * point (listed here by hand, not parsed from the headers).
 *
 * Images are checked against what the test drew: a clear color plus a
 * flat quad over the left half, so each pixel's color is known.
 */
#include "api_util.h"

#include <hgl/hgl.h>
#include <pthread.h>

#define W 12
#define H 9

struct fmtinfo {
    GLenum format;
    const char *order; /* byte order of one pixel in the client buffer */
};

static const struct fmtinfo formats[] = {
    {OSMESA_RGBA, "RGBA"}, {OSMESA_BGRA, "BGRA"}, {OSMESA_ARGB, "ARGB"},
    {OSMESA_RGB, "RGB"},   {OSMESA_BGR, "BGR"},
};

/* Byte offset of channel c ('R', 'G', 'B', 'A') in a pixel, or -1. */
static int channel_offset(const char *order, char c)
{
    const char *p = strchr(order, c);
    return p ? (int)(p - order) : -1;
}

/* The frame: clear to `bg`, a flat quad of `fg` over x < w/2. */
static const uint8_t bg[4] = {51, 102, 153, 204};
static const uint8_t fg[4] = {10, 200, 30, 99};

static void draw_frame(int w, int h)
{
    ortho_window(w, h);
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, bg[3] / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4ub(fg[0], fg[1], fg[2], fg[3]);
    rect(0, 0, w / 2, h, 0.0);
    ASSERT_GL_OK();
}

static const uint8_t *frame_color(int x, int w)
{
    return x < w / 2 ? fg : bg;
}

/* Check a client buffer holding the frame; row_len in pixels; y_up as in
 * OSMESA_Y_UP.  The alpha channel is not stored by 3-byte formats. */
static void check_client_frame(const struct fmtinfo *fi, const unsigned char *buf, int w, int h,
                               int row_len, bool y_up)
{
    int bpp = (int)strlen(fi->order);
    for (int y = 0; y < h; y++) {
        int row = y_up ? y : h - 1 - y;
        for (int x = 0; x < w; x++) {
            const unsigned char *px = buf + ((size_t)row * (size_t)row_len + (size_t)x) * (size_t)bpp;
            const uint8_t *want = frame_color(x, w);
            for (int c = 0; c < 4; c++) {
                int off = channel_offset(fi->order, "RGBA"[c]);
                if (off < 0)
                    continue;
                CHECK_MSG(px[off] == want[c],
                          "format %s y_up %d: pixel (%d,%d) channel %c = %d, want %d", fi->order,
                          y_up, x, y, "RGBA"[c], px[off], want[c]);
            }
        }
    }
}

/* ---- creation ----------------------------------------------------------- */

static void test_create_every_format(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        OSMesaContext a = OSMesaCreateContext(formats[i].format, NULL);
        OSMesaContext b = OSMesaCreateContextExt(formats[i].format, 16, 0, 0, NULL);
        const int attribs[] = {OSMESA_FORMAT, (int)formats[i].format, 0};
        OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
        assert_non_null(a);
        assert_non_null(b);
        assert_non_null(c);
        assert_true(a != b && b != c && a != c);
        unsigned char buf[W * H * 4];
        assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
        GLint f = -1;
        OSMesaGetIntegerv(OSMESA_FORMAT, &f);
        assert_int_equal(f, (GLint)formats[i].format);
        OSMesaDestroyContext(a);
        OSMesaDestroyContext(b);
        OSMesaDestroyContext(c);
        assert_null(OSMesaGetCurrentContext());
    }
}

static void test_create_refused_formats(void **state)
{
    (void)state;
    static const GLenum bad[] = {OSMESA_COLOR_INDEX, OSMESA_RGB_565, 0, 3, 6, 0x9999,
                                 GL_LUMINANCE, GL_ALPHA, 0xFFFFFFFFu};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_null(OSMesaCreateContext(bad[i], NULL));
        assert_null(OSMesaCreateContextExt(bad[i], 24, 8, 0, NULL));
        const int attribs[] = {OSMESA_FORMAT, (int)bad[i], OSMESA_DEPTH_BITS, 16, 0};
        assert_null(OSMesaCreateContextAttribs(attribs, NULL));
    }
}

static void test_create_attribs(void **state)
{
    (void)state;
    /* Unknown attribute, core profile, versions above 1.1: NULL. */
    const int unknown[] = {OSMESA_FORMAT, OSMESA_RGBA, 0x9999, 1, 0};
    assert_null(OSMesaCreateContextAttribs(unknown, NULL));
    const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
    assert_null(OSMesaCreateContextAttribs(core, NULL));
    const int v30[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
    assert_null(OSMesaCreateContextAttribs(v30, NULL));
    const int v20[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, 0};
    assert_null(OSMesaCreateContextAttribs(v20, NULL));
    const int v12[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    assert_null(OSMesaCreateContextAttribs(v12, NULL));

    /* Accepted: compatibility 1.0 / 1.1, depth from the list. */
    const int ok[] = {OSMESA_FORMAT,         OSMESA_BGRA, OSMESA_DEPTH_BITS, 16,
                      OSMESA_STENCIL_BITS,   8,           OSMESA_ACCUM_BITS, 0,
                      OSMESA_PROFILE,        OSMESA_COMPAT_PROFILE,
                      OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    OSMesaContext c = OSMesaCreateContextAttribs(ok, NULL);
    assert_non_null(c);
    unsigned char buf[4 * 4 * 4];
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
    GLint bits = -1, f = -1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    assert_int_equal(bits, 16);
    OSMesaGetIntegerv(OSMESA_FORMAT, &f);
    assert_int_equal(f, OSMESA_BGRA);
    OSMesaDestroyContext(c);
    const int v10[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
    c = OSMesaCreateContextAttribs(v10, NULL);
    assert_non_null(c);
    OSMesaDestroyContext(c);
    /* An empty list: defaults (RGBA). */
    const int empty[] = {0};
    c = OSMesaCreateContextAttribs(empty, NULL);
    assert_non_null(c);
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
    OSMesaGetIntegerv(OSMESA_FORMAT, &f);
    assert_int_equal(f, OSMESA_RGBA);
    OSMesaDestroyContext(c);
}

static void check_depth_bits(OSMesaContext c, int want_bits)
{
    unsigned char buf[6 * 5 * 4];
    assert_non_null(c);
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 6, 5), GL_TRUE);
    GLint bits = -1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    assert_int_equal(bits, want_bits);
    GLint dw = -1, dh = -1, bpv = -1;
    void *db = (void *)1;
    GLboolean r = OSMesaGetDepthBuffer(c, &dw, &dh, &bpv, &db);
    if (want_bits == 0) {
        assert_int_equal(r, GL_FALSE);
        assert_int_equal(dw, 0);
        assert_int_equal(dh, 0);
        assert_int_equal(bpv, 0);
        assert_null(db);
    } else {
        assert_int_equal(r, GL_TRUE);
        assert_int_equal(dw, 6);
        assert_int_equal(dh, 5);
        assert_int_equal(bpv, 4);
        assert_non_null(db);
        /* "depth scaled to 2^bits - 1": clear to 0.25 and look. */
        glClearDepth(0.25);
        glClear(GL_DEPTH_BUFFER_BIT);
        double exact = 0.25 * (ldexp(1.0, want_bits) - 1.0);
        const uint32_t *d = db;
        for (int i = 0; i < 30; i++)
            CHECK_MSG(fabs((double)d[i] - exact) <= 0.5, "%d bits: depth %u, want %.2f",
                      want_bits, d[i], exact);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        for (int i = 0; i < 30; i++)
            assert_int_equal(d[i], want_bits == 32 ? 4294967295u : (1u << want_bits) - 1u);
    }
    ASSERT_GL_OK();
    OSMesaDestroyContext(c);
}

static void test_depth_bits(void **state)
{
    (void)state;
    check_depth_bits(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL), 0);
    check_depth_bits(OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL), 16);
    check_depth_bits(OSMesaCreateContextExt(OSMESA_BGR, 24, 0, 0, NULL), 24);
    check_depth_bits(OSMesaCreateContextExt(OSMESA_ARGB, 32, 8, 16, NULL), 32);
    /* Other values up to 32 round up (osmesa.h). */
    check_depth_bits(OSMesaCreateContextExt(OSMESA_RGBA, 1, 0, 0, NULL), 16);
    check_depth_bits(OSMesaCreateContextExt(OSMESA_RGBA, 17, 0, 0, NULL), 24);
    check_depth_bits(OSMesaCreateContextExt(OSMESA_RGBA, 25, 0, 0, NULL), 32);
    /* OSMesaCreateContext: 24 bits. */
    check_depth_bits(OSMesaCreateContext(OSMESA_RGB, NULL), 24);
    /* Attribs without OSMESA_DEPTH_BITS: none. */
    const int a[] = {OSMESA_FORMAT, OSMESA_RGBA, 0};
    check_depth_bits(OSMesaCreateContextAttribs(a, NULL), 0);
    const int b[] = {OSMESA_DEPTH_BITS, 32, 0};
    check_depth_bits(OSMesaCreateContextAttribs(b, NULL), 32);
}

/* ---- OSMesaMakeCurrent -------------------------------------------------- */

static void test_make_current_failures(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 16, W, H);
    OSMesaContext other = OSMesaCreateContext(OSMESA_RGBA, NULL);
    assert_non_null(other);
    unsigned char small[64 * 4];
    memset(small, 0x33, sizeof small);
    GLint maxw = 0, maxh = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxh);
    assert_true(maxw >= 1024 && maxh >= 1024);

    struct {
        OSMesaContext c;
        void *buf;
        GLenum type;
        GLsizei w, h;
    } bad[] = {
        {NULL, small, GL_UNSIGNED_BYTE, 4, 4},
        {other, NULL, GL_UNSIGNED_BYTE, 4, 4},
        {other, small, GL_FLOAT, 4, 4},
        {other, small, GL_UNSIGNED_SHORT, 4, 4},
        {other, small, GL_BYTE, 4, 4},
        {other, small, 0, 4, 4},
        {other, small, GL_UNSIGNED_BYTE, 0, 4},
        {other, small, GL_UNSIGNED_BYTE, 4, 0},
        {other, small, GL_UNSIGNED_BYTE, -1, 4},
        {other, small, GL_UNSIGNED_BYTE, 4, -7},
        {other, small, GL_UNSIGNED_BYTE, maxw + 1, 1},
        {other, small, GL_UNSIGNED_BYTE, 1, maxh + 1},
        {t->ctx, small, GL_UNSIGNED_BYTE, 0, 0},
        {t->ctx, small, GL_UNSIGNED_BYTE, maxw + 1, 1},
        {t->ctx, small, GL_FLOAT, 4, 4},
    };
    draw_frame(W, H);
    glFinish();
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK_MSG(OSMesaMakeCurrent(bad[i].c, bad[i].buf, bad[i].type, bad[i].w, bad[i].h) ==
                      GL_FALSE,
                  "bad OSMesaMakeCurrent %zu accepted", i);
        /* Nothing changed: same context, same buffer and size. */
        CHECK_MSG(OSMesaGetCurrentContext() == t->ctx, "case %zu changed the context", i);
        GLint w = 0, h = 0;
        OSMesaGetIntegerv(OSMESA_WIDTH, &w);
        OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        assert_int_equal(vp[2], W);
        assert_int_equal(vp[3], H);
        void *cb = NULL;
        GLint cw, ch, cf;
        assert_int_equal(OSMesaGetColorBuffer(t->ctx, &cw, &ch, &cf, &cb), GL_TRUE);
        assert_ptr_equal(cb, t->buf);
    }
    for (size_t i = 0; i < sizeof small; i++)
        assert_int_equal(small[i], 0x33);
    /* The context still renders into its buffer. */
    check_client_frame(&formats[0], t->buf, W, H, W, true);
    /* The largest size is accepted (one row). */
    unsigned char *wide = calloc((size_t)maxw, 4);
    assert_non_null(wide);
    assert_int_equal(OSMesaMakeCurrent(other, wide, GL_UNSIGNED_BYTE, maxw, 1), GL_TRUE);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_int_equal(wide[0], 0);
    assert_int_equal(wide[1], 255);
    assert_int_equal(wide[(size_t)(maxw - 1) * 4 + 1], 255);
    OSMesaDestroyContext(other);
    free(wide);
    tctx_free(t);
}

static void test_release_and_current(void **state)
{
    (void)state;
    assert_null(OSMesaGetCurrentContext());
    struct tctx *a = tctx_new(OSMESA_RGBA, 0, 4, 4);
    assert_ptr_equal(OSMesaGetCurrentContext(), a->ctx);
    struct tctx *b = tctx_new(OSMESA_BGR, 0, 5, 3);
    assert_ptr_equal(OSMesaGetCurrentContext(), b->ctx);
    tctx_bind(a);
    assert_ptr_equal(OSMesaGetCurrentContext(), a->ctx);
    assert_int_equal(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0), GL_TRUE);
    assert_null(OSMesaGetCurrentContext());
    tctx_free(a);
    tctx_free(b);
}

/* ---- the client buffer -------------------------------------------------- */

static void test_client_buffer_every_format(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        struct tctx *t = tctx_new(formats[i].format, 0, W, H);
        draw_frame(W, H);
        glFinish();
        check_client_frame(&formats[i], t->buf, W, H, W, true);
        /* glFlush also delivers. */
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glFlush();
        for (int k = 0; k < W * H * t->bpp; k++)
            assert_int_equal(t->buf[k], 0);
        draw_frame(W, H);
        glFlush();
        check_client_frame(&formats[i], t->buf, W, H, W, true);
        /* glReadPixels of alpha: the stored alpha if the context has alpha
         * bits, else 1.0 (spec 4.3.2). */
        GLint abits = -1;
        glGetIntegerv(GL_ALPHA_BITS, &abits);
        unsigned char a[2];
        glReadPixels(W - 1, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, a);
        if (abits == 0)
            assert_int_equal(a[0], 255);
        else
            assert_int_equal(a[0], bg[3]);
        ASSERT_GL_OK();
        tctx_free(t);
    }
}

/* A context of format and depth bits bound to a new w x h buffer (*buf)
 * of rows rl pixels long, every byte 0xEE. */
static OSMesaContext bind_padded(GLenum format, GLint depth_bits, int w, int h, int rl,
                                 unsigned char **buf)
{
    const size_t size = (size_t)rl * (size_t)h * (size_t)fmt_bpp(format);
    *buf = malloc(size);
    assert_non_null(*buf);
    memset(*buf, 0xEE, size);
    OSMesaContext c = OSMesaCreateContextExt(format, depth_bits, 0, 0, NULL);
    assert_non_null(c);
    assert_int_equal(OSMesaMakeCurrent(c, *buf, GL_UNSIGNED_BYTE, w, h), GL_TRUE);
    return c;
}

static void test_y_up_and_row_length(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        const int rl = W + 3;
        int bpp = (int)strlen(formats[i].order);
        unsigned char *buf;
        OSMesaContext c = bind_padded(formats[i].format, 0, W, H, rl, &buf);
        GLint v = -1;
        OSMesaGetIntegerv(OSMESA_Y_UP, &v);
        assert_int_equal(v, 1);
        OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
        assert_int_equal(v, 0);
        OSMesaPixelStore(OSMESA_ROW_LENGTH, rl);
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        ASSERT_GL_OK();
        OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
        assert_int_equal(v, rl);
        OSMesaGetIntegerv(OSMESA_Y_UP, &v);
        assert_int_equal(v, 0);

        /* The quad now covers the bottom half, so the row order shows. */
        ortho_window(W, H);
        glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, bg[3] / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4ub(fg[0], fg[1], fg[2], fg[3]);
        rect(0, 0, W, 3, 0.0);
        glFinish();
        for (int row = 0; row < H; row++) {
            int y = H - 1 - row; /* Y_UP = 0: row 0 is the top */
            for (int x = 0; x < rl; x++) {
                const unsigned char *px = buf + ((size_t)row * rl + (size_t)x) * (size_t)bpp;
                if (x >= W) { /* padding pixels: untouched */
                    for (int k = 0; k < bpp; k++)
                        CHECK_MSG(px[k] == 0xEE, "%s: padding (%d, row %d) written",
                                  formats[i].order, x, row);
                    continue;
                }
                const uint8_t *want = y < 3 ? fg : bg;
                for (int ch = 0; ch < 4; ch++) {
                    int off = channel_offset(formats[i].order, "RGBA"[ch]);
                    if (off >= 0)
                        CHECK_MSG(px[off] == want[ch], "%s: (%d, %d) channel %c = %d, want %d",
                                  formats[i].order, x, y, "RGBA"[ch], px[off], want[ch]);
                }
            }
        }
        /* Back to Y_UP = 1: row 0 is the bottom. */
        OSMesaPixelStore(OSMESA_Y_UP, 1);
        glFinish();
        for (int row = 0; row < H; row++)
            for (int x = 0; x < W; x++) {
                const unsigned char *px = buf + ((size_t)row * rl + (size_t)x) * (size_t)bpp;
                const uint8_t *want = row < 3 ? fg : bg;
                int off = channel_offset(formats[i].order, 'G');
                assert_int_equal(px[off], want[1]);
            }
        /* Bad pname / value: GL errors, nothing changed. */
        OSMesaPixelStore(0x9999, 1);
        assert_int_equal(glGetError(), GL_INVALID_ENUM);
        OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
        assert_int_equal(glGetError(), GL_INVALID_VALUE);
        OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
        assert_int_equal(v, rl);
        OSMesaDestroyContext(c);
        free(buf);
    }
}

/* A buffer of several screen tiles, most of them left with the clear
 * alone: the tiles no drawing touched reach the client as the clear's
 * color, in every format, row order and row length, with 1, 2 and 3
 * threads.  The expected pixels come from the rectangles drawn (flat,
 * pixel-aligned), and glReadPixels must agree with the client's buffer. */
static void test_client_buffer_over_cleared_tiles(void **state)
{
    (void)state;
    enum { BW = 611, BH = 120, RL = BW + 5 }; /* (more pixels than go to the client on one thread) */
    static const int rects[3][4] = {{3, 2, 40, 9}, {0, 40, BW, 43}, {500, 0, 503, BH}};
    static const char *threads[3] = {"1", "2", "3"};
    static uint8_t rgba[BW * BH * 4];
    for (int th = 0; th < 3; th++) {
        setenv("HGL_NUM_THREADS", threads[th], 1);
        for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
            for (int y_up = 0; y_up <= 1; y_up++) {
                const int bpp = (int)strlen(formats[i].order);
                unsigned char *buf;
                OSMesaContext c = bind_padded(formats[i].format, 16, BW, BH, RL, &buf);
                OSMesaPixelStore(OSMESA_ROW_LENGTH, RL);
                OSMesaPixelStore(OSMESA_Y_UP, y_up);
                ortho_window(BW, BH);
                for (int frame = 0; frame < 2; frame++) {
                    /* frame 1: another clear and nothing drawn */
                    const uint8_t *back = frame ? fg : bg;
                    glClearColor(back[0] / 255.0f, back[1] / 255.0f, back[2] / 255.0f,
                                 back[3] / 255.0f);
                    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                    glColor4ub(fg[0], fg[1], fg[2], fg[3]);
                    for (int k = 0; k < 3 && !frame; k++)
                        rect(rects[k][0], rects[k][1], rects[k][2], rects[k][3], 0.0);
                    glFinish();
                    read_rgba(BW, BH, rgba);
                    ASSERT_GL_OK();
                    for (int row = 0; row < BH; row++) {
                        const int y = y_up ? row : BH - 1 - row;
                        for (int x = 0; x < RL; x++) {
                            const unsigned char *px = buf + ((size_t)row * RL + (size_t)x) * (size_t)bpp;
                            if (x >= BW) {
                                for (int k = 0; k < bpp; k++)
                                    CHECK_MSG(px[k] == 0xEE, "%s: padding (%d, row %d) written",
                                              formats[i].order, x, row);
                                continue;
                            }
                            bool in = false;
                            for (int k = 0; k < 3 && !frame; k++)
                                in |= x >= rects[k][0] && x < rects[k][2] && y >= rects[k][1] &&
                                      y < rects[k][3];
                            const uint8_t *want = in ? fg : back;
                            for (int ch = 0; ch < 4; ch++) {
                                const int off = channel_offset(formats[i].order, "RGBA"[ch]);
                                if (off < 0)
                                    continue;
                                CHECK_MSG(px[off] == want[ch],
                                          "threads %s, %s, y_up %d, frame %d: (%d, %d) channel %c = "
                                          "%d, want %d",
                                          threads[th], formats[i].order, y_up, frame, x, y, "RGBA"[ch],
                                          px[off], want[ch]);
                                CHECK_MSG(rgba[4 * ((size_t)y * BW + (size_t)x) + (size_t)ch] == px[off],
                                          "%s: glReadPixels differs from the client's buffer at (%d, %d)",
                                          formats[i].order, x, y);
                            }
                        }
                    }
                }
                OSMesaDestroyContext(c);
                free(buf);
            }
    }
    unsetenv("HGL_NUM_THREADS");
}

static void test_get_integerv(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_ARGB, 16, 21, 17);
    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    assert_int_equal(v, 21);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    assert_int_equal(v, 17);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    assert_int_equal(v, OSMESA_ARGB);
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    assert_int_equal(v, GL_UNSIGNED_BYTE);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    assert_int_equal(v, 0);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    assert_int_equal(v, 1);
    GLint mw = 0, mh = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
    assert_true(mw >= 21 && mh >= 17);
    ASSERT_GL_OK();
    v = 12345;
    OSMesaGetIntegerv(0x7777, &v);
    assert_int_equal(glGetError(), GL_INVALID_ENUM);
    assert_int_equal(v, 12345);
    tctx_free(t);
}

static void test_get_color_buffer(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        struct tctx *t = tctx_new(formats[i].format, 24, W, H);
        draw_frame(W, H);
        /* No glFinish: OSMesaGetColorBuffer brings the buffer up to date. */
        GLint w = 0, h = 0, f = 0;
        void *p = NULL;
        assert_int_equal(OSMesaGetColorBuffer(t->ctx, &w, &h, &f, &p), GL_TRUE);
        assert_ptr_equal(p, t->buf);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        assert_int_equal(f, (GLint)formats[i].format);
        check_client_frame(&formats[i], p, W, H, W, true);
        tctx_free(t);
    }
    /* A context never bound has no color buffer. */
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    GLint w = 1, h = 1, f = 1;
    void *p = (void *)1;
    assert_int_equal(OSMesaGetColorBuffer(c, &w, &h, &f, &p), GL_FALSE);
    assert_null(p);
    OSMesaDestroyContext(c);
}

static void test_undrawn_pixels_keep_client_contents(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        int bpp = (int)strlen(formats[i].order);
        size_t size = (size_t)W * H * (size_t)bpp;
        unsigned char *buf = malloc(size), *orig = malloc(size);
        assert_non_null(buf);
        assert_non_null(orig);
        for (size_t k = 0; k < size; k++)
            orig[k] = (unsigned char)(k * 7 + 3);
        memcpy(buf, orig, size);
        OSMesaContext c = OSMesaCreateContextExt(formats[i].format, 16, 0, 0, NULL);
        assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
        ortho_window(W, H);
        glColor4ub(fg[0], fg[1], fg[2], fg[3]);
        rect(0, 0, W / 2, H, 0.0); /* no clear */
        glFinish();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                size_t o = ((size_t)y * W + (size_t)x) * (size_t)bpp;
                if (x >= W / 2) {
                    CHECK_MSG(memcmp(buf + o, orig + o, (size_t)bpp) == 0,
                              "%s: undrawn pixel (%d,%d) changed", formats[i].order, x, y);
                } else {
                    for (int ch = 0; ch < 4; ch++) {
                        int off = channel_offset(formats[i].order, "RGBA"[ch]);
                        if (off >= 0)
                            assert_int_equal(buf[o + (size_t)off], fg[ch]);
                    }
                }
            }
        OSMesaDestroyContext(c);
        free(buf);
        free(orig);
    }
}

static void test_rebind_resizes(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, 8, 6);
    draw_frame(8, 6);
    glFinish();
    /* A bigger buffer, with guard bytes after it. */
    const int w2 = 20, h2 = 15;
    size_t size2 = (size_t)w2 * h2 * 4;
    unsigned char *big = malloc(size2 + 64);
    assert_non_null(big);
    memset(big, 0x11, size2 + 64);
    assert_int_equal(OSMesaMakeCurrent(t->ctx, big, GL_UNSIGNED_BYTE, w2, h2), GL_TRUE);
    GLint v;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    assert_int_equal(v, w2);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    assert_int_equal(v, h2);
    /* Only the first binding sets the viewport (osmesa.h). */
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_int_equal(vp[2], 8);
    assert_int_equal(vp[3], 6);
    draw_frame(w2, h2);
    glFinish();
    check_client_frame(&formats[0], big, w2, h2, w2, true);
    for (size_t k = size2; k < size2 + 64; k++)
        assert_int_equal(big[k], 0x11);
    /* glReadPixels sees the new size: a pixel beyond the old one. */
    unsigned char px[4];
    read_pixel(w2 - 1, h2 - 1, px);
    assert_memory_equal(px, bg, 4);
    /* And depth was resized too: a depth read over the whole new size. */
    static GLuint depth[20 * 15];
    glReadPixels(0, 0, w2, h2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    ASSERT_GL_OK();
    /* Smaller again: the old buffer. */
    assert_int_equal(OSMesaMakeCurrent(t->ctx, t->buf, GL_UNSIGNED_BYTE, 8, 6), GL_TRUE);
    draw_frame(8, 6);
    glFinish();
    check_client_frame(&formats[0], t->buf, 8, 6, 8, true);
    free(big);
    tctx_free(t);
}

/* ---- threads ------------------------------------------------------------ */

#define NTHREADS 2
#define TW 33
#define TH 29

struct thread_job {
    int id;
    pthread_barrier_t *barrier;
    uint8_t color[4];
    unsigned char buf[TW * TH * 4];
    bool ok;
    char why[128];
};

static void *render_thread(void *arg)
{
    struct thread_job *j = arg;
    j->ok = false;
    if (OSMesaGetCurrentContext() != NULL) {
        snprintf(j->why, sizeof j->why, "a new thread has a current context");
        pthread_barrier_wait(j->barrier);
        pthread_barrier_wait(j->barrier);
        return NULL;
    }
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    bool bound = c && OSMesaMakeCurrent(c, j->buf, GL_UNSIGNED_BYTE, TW, TH);
    pthread_barrier_wait(j->barrier); /* both are current now */
    bool good = bound;
    for (int frame = 0; good && frame < 20; frame++) {
        ortho_window(TW, TH);
        glClearColor(j->color[0] / 255.0f, j->color[1] / 255.0f, j->color[2] / 255.0f,
                     j->color[3] / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4ub(j->color[3], j->color[2], j->color[1], j->color[0]);
        for (int q = 0; q < 10; q++) {
            glBegin(GL_TRIANGLES);
            glVertex2i(0, 0);
            glVertex2i(TW / 2, 0);
            glVertex2i(0, TH / 2);
            glEnd();
        }
        glFinish();
        if (OSMesaGetCurrentContext() != c) {
            snprintf(j->why, sizeof j->why, "current context changed under thread %d", j->id);
            good = false;
        }
        if (glGetError() != GL_NO_ERROR) {
            snprintf(j->why, sizeof j->why, "GL error in thread %d", j->id);
            good = false;
        }
    }
    /* Check the image: background everywhere but the triangle's corner. */
    for (int y = 0; good && y < TH; y++)
        for (int x = 0; good && x < TW; x++) {
            const unsigned char *p = j->buf + 4 * (y * TW + x);
            double tri[3][2] = {{0, 0}, {TW / 2, 0}, {0, TH / 2}};
            int k = poly_classify((const double (*)[2])tri, 3, x + 0.5, y + 0.5, 1e-6);
            if (k == 0)
                continue;
            uint8_t want[4];
            for (int ch = 0; ch < 4; ch++)
                want[ch] = k > 0 ? j->color[3 - ch] : j->color[ch];
            if (memcmp(p, want, 4) != 0) {
                snprintf(j->why, sizeof j->why, "thread %d: pixel (%d,%d) wrong", j->id, x, y);
                good = false;
            }
        }
    pthread_barrier_wait(j->barrier); /* both done before either destroys */
    if (c)
        OSMesaDestroyContext(c);
    if (good && OSMesaGetCurrentContext() != NULL) {
        snprintf(j->why, sizeof j->why, "destroyed context still current");
        good = false;
    }
    if (!bound)
        snprintf(j->why, sizeof j->why, "thread %d could not create/bind", j->id);
    j->ok = good;
    return NULL;
}

static void *probe_thread(void *arg)
{
    bool *none = arg;
    *none = OSMesaGetCurrentContext() == NULL && glGetString(GL_VENDOR) == NULL;
    return NULL;
}

static void test_current_context_per_thread(void **state)
{
    (void)state;
    /* The main thread has a context; a new thread sees none. */
    struct tctx *t = tctx_new(OSMESA_RGBA, 0, 4, 4);
    bool none = false;
    pthread_t p;
    assert_int_equal(pthread_create(&p, NULL, probe_thread, &none), 0);
    assert_int_equal(pthread_join(p, NULL), 0);
    assert_true(none);
    assert_ptr_equal(OSMesaGetCurrentContext(), t->ctx);

    pthread_barrier_t barrier;
    assert_int_equal(pthread_barrier_init(&barrier, NULL, NTHREADS), 0);
    static struct thread_job jobs[NTHREADS];
    static const uint8_t colors[NTHREADS][4] = {{255, 0, 64, 128}, {3, 250, 7, 200}};
    pthread_t th[NTHREADS];
    for (int i = 0; i < NTHREADS; i++) {
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].id = i;
        jobs[i].barrier = &barrier;
        memcpy(jobs[i].color, colors[i], 4);
        assert_int_equal(pthread_create(&th[i], NULL, render_thread, &jobs[i]), 0);
    }
    for (int i = 0; i < NTHREADS; i++)
        assert_int_equal(pthread_join(th[i], NULL), 0);
    pthread_barrier_destroy(&barrier);
    for (int i = 0; i < NTHREADS; i++)
        CHECK_MSG(jobs[i].ok, "thread %d: %s", i, jobs[i].why);
    /* The main thread's binding was not disturbed. */
    assert_ptr_equal(OSMesaGetCurrentContext(), t->ctx);
    GLint w = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    assert_int_equal(w, 4);
    tctx_free(t);
}

/* Two threads drawing big scenes at the same time, each through its own
 * context (and so its own worker threads): each image equals the one the
 * same scene gives when drawn alone. */
#define BIGW 160
#define BIGH 120

struct big_job {
    unsigned seed;
    pthread_barrier_t *barrier;
    unsigned char buf[BIGW * BIGH * 4];
    bool ok;
};

static void render_big(unsigned seed)
{
    ortho_window(BIGW, BIGH);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_random_scene(BIGW, BIGH, seed, 1500);
    glFinish();
}

static void *big_thread(void *arg)
{
    struct big_job *j = arg;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    bool bound = c && OSMesaMakeCurrent(c, j->buf, GL_UNSIGNED_BYTE, BIGW, BIGH);
    pthread_barrier_wait(j->barrier);
    if (bound)
        for (int frame = 0; frame < 3; frame++)
            render_big(j->seed);
    j->ok = bound && glGetError() == GL_NO_ERROR && OSMesaGetCurrentContext() == c;
    if (c)
        OSMesaDestroyContext(c);
    return NULL;
}

static void test_concurrent_big_scenes(void **state)
{
    (void)state;
    static unsigned char ref[2][BIGW * BIGH * 4];
    static const unsigned seeds[2] = {7u, 1234567u};
    for (int i = 0; i < 2; i++) {
        struct tctx *t = tctx_new(OSMESA_RGBA, 24, BIGW, BIGH);
        render_big(seeds[i]);
        memcpy(ref[i], t->buf, sizeof ref[i]);
        tctx_free(t);
    }
    assert_true(memcmp(ref[0], ref[1], sizeof ref[0]) != 0);
    pthread_barrier_t barrier;
    assert_int_equal(pthread_barrier_init(&barrier, NULL, 2), 0);
    static struct big_job jobs[2];
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        jobs[i].seed = seeds[i];
        jobs[i].barrier = &barrier;
        jobs[i].ok = false;
        assert_int_equal(pthread_create(&th[i], NULL, big_thread, &jobs[i]), 0);
    }
    for (int i = 0; i < 2; i++)
        assert_int_equal(pthread_join(th[i], NULL), 0);
    pthread_barrier_destroy(&barrier);
    for (int i = 0; i < 2; i++) {
        assert_true(jobs[i].ok);
        int diff = 0;
        for (int k = 0; k < BIGW * BIGH; k++)
            diff += memcmp(jobs[i].buf + 4 * k, ref[i] + 4 * k, 4) != 0;
        CHECK_MSG(diff == 0, "thread %d: %d pixels differ from the image drawn alone", i, diff);
    }
}

/* ---- destruction -------------------------------------------------------- */

static void test_destroy_current_context(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, 6, 6);
    OSMesaContext keep = OSMesaCreateContext(OSMESA_RGBA, NULL);
    OSMesaDestroyContext(t->ctx);
    t->ctx = NULL;
    assert_null(OSMesaGetCurrentContext());
    /* GL calls now do nothing (and must not touch the freed context). */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glEnd();
    glFinish();
    assert_int_equal(glGetError(), GL_NO_ERROR);
    /* Destroying a context that is not current leaves the current one. */
    struct tctx *u = tctx_new(OSMESA_RGBA, 0, 3, 3);
    OSMesaDestroyContext(keep);
    assert_ptr_equal(OSMesaGetCurrentContext(), u->ctx);
    OSMesaDestroyContext(NULL); /* harmless */
    assert_ptr_equal(OSMesaGetCurrentContext(), u->ctx);
    tctx_free(u);
    tctx_free(t);
}

/* Drawing in one context, then in another, then binding the first again
 * (to its own buffer) and finishing: what the first drew before the switch
 * reaches its buffer, as with Mesa, whose contexts draw into the client's
 * buffer.  And a buffer the client changed after a glFinish keeps those
 * changes where the context draws nothing after it is bound again. */
static void test_unflushed_drawing_survives_rebinding(void **state)
{
    (void)state;
    OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL),
                  b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *ba = calloc(W * H, 4), *bb = calloc(W * H, 4);
    assert_non_null(ba);
    assert_non_null(bb);
    assert_int_equal(OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    ortho_window(W, H);
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, bg[3] / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT); /* (not flushed) */
    assert_int_equal(OSMesaMakeCurrent(b, bb, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    draw_frame(W, H);
    glFinish();
    check_client_frame(&formats[0], bb, W, H, W, true);
    assert_int_equal(OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    assert_int_equal(OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H), GL_TRUE); /* (again) */
    glColor4ub(fg[0], fg[1], fg[2], fg[3]);
    rect(0, 0, W / 2, H, 0.0);
    glFinish();
    check_client_frame(&formats[0], ba, W, H, W, true); /* the clear and the rectangle */
    /* flushed: the client's own change to its buffer is read in again */
    ba[0] = (unsigned char)(bg[0] ^ 0x5a);
    assert_int_equal(OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    glFinish();
    assert_int_equal(ba[0], (bg[0] ^ 0x5a) & 0xff);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
    free(ba);
    free(bb);
}

static void test_free_client_buffer_before_destroy(void **state)
{
    (void)state;
    /* Under ASan a write to the freed buffer would be reported. */
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    unsigned char *buf = malloc(W * H * 4);
    assert_non_null(buf);
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    draw_frame(W, H);
    glFinish();
    free(buf);
    OSMesaDestroyContext(c);
    assert_null(OSMesaGetCurrentContext());

    /* Freed while current, then released and destroyed. */
    c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    buf = malloc(W * H * 3);
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    draw_frame(W, H);
    free(buf);
    assert_int_equal(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0), GL_TRUE);
    OSMesaDestroyContext(c);

    /* Freed, then the context is bound to a new buffer of the same size. */
    c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    buf = malloc(W * H * 4);
    assert_int_equal(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    draw_frame(W, H);
    free(buf);
    unsigned char *buf2 = calloc(W * H, 4);
    assert_int_equal(OSMesaMakeCurrent(c, buf2, GL_UNSIGNED_BYTE, W, H), GL_TRUE);
    draw_frame(W, H);
    glFinish();
    check_client_frame(&formats[0], buf2, W, H, W, true);
    OSMesaDestroyContext(c);
    free(buf2);
}

/* ---- OSMesaGetProcAddress ----------------------------------------------- */

#define P(name) {#name, (OSMESAproc)name}

static const struct {
    const char *name;
    OSMESAproc fn;
} procs[] = {
    P(glGetError), P(glGetString), P(glFlush), P(glFinish), P(glHint), P(glEnable),
    P(glDisable), P(glIsEnabled), P(glGetBooleanv), P(glGetIntegerv), P(glGetFloatv),
    P(glGetDoublev), P(glClearColor), P(glClearDepth), P(glClear), P(glColorMask),
    P(glDepthMask), P(glDepthFunc), P(glDepthRange), P(glViewport), P(glCullFace),
    P(glFrontFace), P(glShadeModel), P(glPixelStorei), P(glPixelStoref), P(glReadPixels),
    P(glMatrixMode), P(glLoadIdentity), P(glLoadMatrixf), P(glLoadMatrixd), P(glMultMatrixf),
    P(glMultMatrixd), P(glPushMatrix), P(glPopMatrix), P(glTranslatef), P(glTranslated),
    P(glRotatef), P(glRotated), P(glScalef), P(glScaled), P(glOrtho), P(glFrustum),
    P(glBegin), P(glEnd),
    P(glVertex2d), P(glVertex2f), P(glVertex2i), P(glVertex2s), P(glVertex3d), P(glVertex3f),
    P(glVertex3i), P(glVertex3s), P(glVertex4d), P(glVertex4f), P(glVertex4i), P(glVertex4s),
    P(glVertex2dv), P(glVertex2fv), P(glVertex2iv), P(glVertex2sv), P(glVertex3dv),
    P(glVertex3fv), P(glVertex3iv), P(glVertex3sv), P(glVertex4dv), P(glVertex4fv),
    P(glVertex4iv), P(glVertex4sv),
    P(glColor3b), P(glColor3d), P(glColor3f), P(glColor3i), P(glColor3s), P(glColor3ub),
    P(glColor3ui), P(glColor3us), P(glColor4b), P(glColor4d), P(glColor4f), P(glColor4i),
    P(glColor4s), P(glColor4ub), P(glColor4ui), P(glColor4us), P(glColor3bv), P(glColor3dv),
    P(glColor3fv), P(glColor3iv), P(glColor3sv), P(glColor3ubv), P(glColor3uiv),
    P(glColor3usv), P(glColor4bv), P(glColor4dv), P(glColor4fv), P(glColor4iv), P(glColor4sv),
    P(glColor4ubv), P(glColor4uiv), P(glColor4usv),
    P(glVertexPointer), P(glColorPointer), P(glEnableClientState), P(glDisableClientState),
    P(glArrayElement), P(glDrawArrays), P(glDrawElements),
    P(OSMesaCreateContext), P(OSMesaCreateContextExt), P(OSMesaCreateContextAttribs),
    P(OSMesaDestroyContext), P(OSMesaMakeCurrent), P(OSMesaGetCurrentContext),
    P(OSMesaPixelStore), P(OSMesaGetIntegerv), P(OSMesaGetDepthBuffer),
    P(OSMesaGetColorBuffer), P(OSMesaGetProcAddress),
    P(hglWriteColorBuffer), P(hglWriteDepthBuffer), P(hglGetErrorString),
    /* Added with lighting and fog. */
    P(glLightf), P(glLighti), P(glLightfv), P(glLightiv), P(glGetLightfv), P(glGetLightiv),
    P(glLightModelf), P(glLightModeli), P(glLightModelfv), P(glLightModeliv), P(glMaterialf),
    P(glMateriali), P(glMaterialfv), P(glMaterialiv), P(glGetMaterialfv), P(glGetMaterialiv),
    P(glColorMaterial), P(glFogf), P(glFogi), P(glFogfv), P(glFogiv),
    /* Added with the per-fragment operations. */
    P(glScissor), P(glAlphaFunc), P(glStencilFunc), P(glStencilOp), P(glStencilMask),
    P(glClearStencil), P(glBlendFunc), P(glBlendEquation), P(glBlendColor), P(glLogicOp),
    /* Added with texturing. */
    P(glNormal3b), P(glNormal3d), P(glNormal3f), P(glNormal3i), P(glNormal3s), P(glNormal3bv),
    P(glNormal3dv), P(glNormal3fv), P(glNormal3iv), P(glNormal3sv), P(glTexCoord1d),
    P(glTexCoord1f), P(glTexCoord1i), P(glTexCoord1s), P(glTexCoord2d), P(glTexCoord2f),
    P(glTexCoord2i), P(glTexCoord2s), P(glTexCoord3d), P(glTexCoord3f), P(glTexCoord3i),
    P(glTexCoord3s), P(glTexCoord4d), P(glTexCoord4f), P(glTexCoord4i), P(glTexCoord4s),
    P(glTexCoord1dv), P(glTexCoord1fv), P(glTexCoord1iv), P(glTexCoord1sv), P(glTexCoord2dv),
    P(glTexCoord2fv), P(glTexCoord2iv), P(glTexCoord2sv), P(glTexCoord3dv), P(glTexCoord3fv),
    P(glTexCoord3iv), P(glTexCoord3sv), P(glTexCoord4dv), P(glTexCoord4fv), P(glTexCoord4iv),
    P(glTexCoord4sv), P(glNormalPointer), P(glTexCoordPointer), P(glGenTextures),
    P(glDeleteTextures), P(glBindTexture), P(glIsTexture), P(glAreTexturesResident),
    P(glPrioritizeTextures), P(glTexImage1D), P(glTexImage2D), P(glTexSubImage1D),
    P(glTexSubImage2D), P(glCopyTexImage1D), P(glCopyTexImage2D), P(glCopyTexSubImage1D),
    P(glCopyTexSubImage2D), P(glGetTexImage), P(glTexParameterf), P(glTexParameteri),
    P(glTexParameterfv), P(glTexParameteriv), P(glGetTexParameterfv), P(glGetTexParameteriv),
    P(glGetTexLevelParameterfv), P(glGetTexLevelParameteriv), P(glTexEnvf), P(glTexEnvi),
    P(glTexEnvfv), P(glTexEnviv), P(glGetTexEnvfv), P(glGetTexEnviv), P(glTexGend),
    P(glTexGenf), P(glTexGeni), P(glTexGendv), P(glTexGenfv), P(glTexGeniv), P(glGetTexGendv),
    P(glGetTexGenfv), P(glGetTexGeniv), P(hglTexImage2DFromFile),
};

static void test_get_proc_address(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof procs / sizeof procs[0]; i++) {
        OSMESAproc p = OSMesaGetProcAddress(procs[i].name);
        CHECK_MSG(p != NULL, "OSMesaGetProcAddress(\"%s\") is NULL", procs[i].name);
        CHECK_MSG(p == procs[i].fn, "OSMesaGetProcAddress(\"%s\") is not %s", procs[i].name,
                  procs[i].name);
    }
    /* Works without a current context, and a looked-up pointer is usable. */
    assert_null(OSMesaGetCurrentContext());
    typedef GLenum (*get_error_fn)(void);
    get_error_fn ge = (get_error_fn)OSMesaGetProcAddress("glGetError");
    assert_non_null(ge);
    assert_int_equal(ge(), GL_NO_ERROR);

    static const char *unknown[] = {"",           "gl",           "glclear",      "GLCLEAR",
                                    "glClear ",   " glClear",     "glClearX",     "glBogus",
                                    "glXGetProcAddress", "OSMesaBogus", "osmesaMakeCurrent",
                                    "glClearColorx", "glVertex5f", "zzzz", "\x01"};
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++)
        CHECK_MSG(OSMesaGetProcAddress(unknown[i]) == NULL,
                  "OSMesaGetProcAddress(\"%s\") not NULL", unknown[i]);
    assert_null(OSMesaGetProcAddress(NULL));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_create_every_format),
        cmocka_unit_test(test_create_refused_formats),
        cmocka_unit_test(test_create_attribs),
        cmocka_unit_test(test_depth_bits),
        cmocka_unit_test(test_make_current_failures),
        cmocka_unit_test(test_release_and_current),
        cmocka_unit_test(test_client_buffer_every_format),
        cmocka_unit_test(test_y_up_and_row_length),
        cmocka_unit_test(test_client_buffer_over_cleared_tiles),
        cmocka_unit_test(test_get_integerv),
        cmocka_unit_test(test_get_color_buffer),
        cmocka_unit_test(test_undrawn_pixels_keep_client_contents),
        cmocka_unit_test(test_rebind_resizes),
        cmocka_unit_test(test_current_context_per_thread),
        cmocka_unit_test(test_concurrent_big_scenes),
        cmocka_unit_test(test_destroy_current_context),
        cmocka_unit_test(test_unflushed_drawing_survives_rebinding),
        cmocka_unit_test(test_free_client_buffer_before_destroy),
        cmocka_unit_test(test_get_proc_address),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
