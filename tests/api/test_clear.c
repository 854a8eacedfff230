/*
 * glClear (spec 4.2.3) of color, depth and stencil, within the scissor box,
 * under the color mask and the stencil writemask, with 1, 2 and 3 threads
 * (big clears are shared out by rows between hgl's threads): every buffer
 * must hold, pixel by pixel, what the sequence of clears puts there,
 * computed here one pixel at a time.
 */
#include "api_util.h"

#define W 320
#define H 240 /* 76800 pixels: a clear big enough for the threads */

struct clear_step {
    int scissor[4];           /* x, y, w, h; w = 0: no scissor test */
    GLboolean mask[4];        /* glColorMask */
    GLuint stencil_mask;      /* glStencilMask */
    GLbitfield bits;
    float color[4];
    double depth;
    GLint stencil;
};

static const struct clear_step steps[] = {
    {{0, 0, 0, 0}, {1, 1, 1, 1}, 0xff, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
     {0.2f, 0.4f, 0.6f, 0.8f}, 1.0, 0x33},
    /* a box at odd offsets, red and blue only, the low stencil bits */
    {{7, 5, 294, 228}, {1, 0, 1, 0}, 0x0f, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
     {1.0f, 1.0f, 0.0f, 1.0f}, 0.25, 0x5a},
    /* whole rows, starting inside a band of rows and ending in another */
    {{0, 17, W, 133}, {1, 1, 1, 1}, 0xff, GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
     {0.0f, 0.0f, 0.0f, 0.0f}, 0.0, 0xc3},
    /* depth alone, a box past the window's edges */
    {{-20, 200, 400, 100}, {1, 1, 1, 1}, 0xff, GL_DEPTH_BUFFER_BIT, {0, 0, 0, 0}, 0.5, 0},
    /* a thin box: too few pixels to share out */
    {{100, 3, 9, 11}, {0, 1, 0, 1}, 0xff, GL_COLOR_BUFFER_BIT, {0.0f, 0.5f, 0.0f, 0.3f}, 0.0, 0},
};
#define NSTEPS (sizeof steps / sizeof steps[0])

static bool in_box(const struct clear_step *c, int x, int y)
{
    if (c->scissor[2] == 0)
        return true;
    return x >= c->scissor[0] && x < c->scissor[0] + c->scissor[2] && y >= c->scissor[1] &&
           y < c->scissor[1] + c->scissor[3];
}

static void run(const char *threads, unsigned char *rgba, GLuint *depth, GLubyte *stencil)
{
    setenv("HGL_NUM_THREADS", threads, 1);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    assert_non_null(c);
    static unsigned char buf[W * H * 4];
    assert_true(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H));
    for (size_t k = 0; k < NSTEPS; k++) {
        const struct clear_step *s = &steps[k];
        if (s->scissor[2]) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(s->scissor[0], s->scissor[1], s->scissor[2], s->scissor[3]);
        } else {
            glDisable(GL_SCISSOR_TEST);
        }
        glColorMask(s->mask[0], s->mask[1], s->mask[2], s->mask[3]);
        glStencilMask(s->stencil_mask);
        glClearColor(s->color[0], s->color[1], s->color[2], s->color[3]);
        glClearDepth(s->depth);
        glClearStencil(s->stencil);
        glClear(s->bits);
    }
    glDisable(GL_SCISSOR_TEST);
    glColorMask(1, 1, 1, 1);
    pack_defaults();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    OSMesaDestroyContext(c);
    unsetenv("HGL_NUM_THREADS");
}

/* The 24-bit depth value of d read back as GL_UNSIGNED_INT: the stored
 * integer z = round(d (2^24 - 1)) as the fraction z / (2^24 - 1), scaled to
 * 2^32 - 1 (spec 4.3.2, table 4.6's conversion). */
static GLuint depth_uint(double d)
{
    const double z = floor(d * 16777215.0 + 0.5);
    return (GLuint)floor(z / 16777215.0 * 4294967295.0 + 0.5);
}

static void test_clear_sequence(void **state)
{
    (void)state;
    static unsigned char rgba[W * H * 4], want_rgba[W * H * 4];
    static GLuint depth[W * H], want_depth[W * H];
    static GLubyte stencil[W * H], want_stencil[W * H];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const int i = y * W + x;
            for (size_t k = 0; k < NSTEPS; k++) {
                const struct clear_step *s = &steps[k];
                if (!in_box(s, x, y))
                    continue;
                if (s->bits & GL_COLOR_BUFFER_BIT)
                    for (int ch = 0; ch < 4; ch++)
                        if (s->mask[ch])
                            want_rgba[4 * i + ch] = (unsigned char)floor(s->color[ch] * 255.0 + 0.5);
                if (s->bits & GL_DEPTH_BUFFER_BIT)
                    want_depth[i] = depth_uint(s->depth);
                if (s->bits & GL_STENCIL_BUFFER_BIT)
                    want_stencil[i] = (GLubyte)((want_stencil[i] & ~s->stencil_mask) |
                                                ((GLuint)s->stencil & s->stencil_mask));
            }
        }
    static const char *const threads[] = {"1", "2", "3"};
    for (int t = 0; t < 3; t++) {
        memset(depth, 0, sizeof depth);
        run(threads[t], rgba, depth, stencil);
        int bad = 0;
        for (int i = 0; i < W * H && bad < 5; i++) {
            const bool ok = !memcmp(rgba + 4 * i, want_rgba + 4 * i, 4) &&
                            depth[i] == want_depth[i] && stencil[i] == want_stencil[i];
            if (!ok && bad++ < 5)
                print_error("%s threads: pixel (%d, %d): rgba %d %d %d %d depth %u stencil %d, "
                            "want %d %d %d %d, %u, %d\n",
                            threads[t], i % W, i / W, rgba[4 * i], rgba[4 * i + 1],
                            rgba[4 * i + 2], rgba[4 * i + 3], depth[i], stencil[i],
                            want_rgba[4 * i], want_rgba[4 * i + 1], want_rgba[4 * i + 2],
                            want_rgba[4 * i + 3], want_depth[i], want_stencil[i]);
        }
        assert_int_equal(bad, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clear_sequence),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
