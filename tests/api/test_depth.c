/*
 * test_depth.c -- the depth buffer test and writes, glDepthMask,
 * glColorMask, glDepthRange and the near/far clip planes (GL 1.1 spec
 * 2.10.1, 2.11, 4.1.5, 4.2.2, 4.2.3).
 *
 * The projection glOrtho(0, W, 0, H, 1, -1) makes object (x, y) the window
 * position and object z the normalized device z exactly, so the window z
 * of a fragment is n + (f - n)(z + 1)/2 and its stored value
 * round(z_w * (2^m - 1)) (spec 2.10.1).  The test computes those values
 * itself and checks every pixel against a per-pixel model; raw depth
 * values come from OSMesaGetDepthBuffer (2^m - 1 scale, documented in
 * osmesa.h) and from glReadPixels.
 *
 * Tolerances: constant-depth primitives must give exactly the rounded
 * value.  For a tilted plane the stored value may differ from the exact
 * z_w * (2^m - 1), computed in double at the pixel centre, by at most one
 * unit in the last place (0.5 for rounding, 0.5 for arithmetic) in ortho;
 * with a perspective projection the vertices pass through float clip
 * coordinates, so 1 unit plus 2e-6 of the range is allowed.
 */
#include "api_util.h"

#define W 32
#define H 32

static uint32_t depth_max(int bits)
{
    return bits >= 32 ? 4294967295u : (1u << bits) - 1u;
}

/* round(zw * (2^m - 1)); the test only uses values that are not ties. */
static uint32_t depth_of(double zw, int bits)
{
    double v = zw * (double)depth_max(bits);
    double fl = floor(v);
    assert_true(fabs(v - fl - 0.5) > 1e-3); /* the model needs no tie-break */
    return (uint32_t)floor(v + 0.5);
}

static const uint32_t *raw_depth(void)
{
    GLint w, h, bpv;
    void *p = NULL;
    assert_int_equal(OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &w, &h, &bpv, &p),
                     GL_TRUE);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    assert_int_equal(bpv, 4);
    return p;
}

static bool depth_pass(GLenum f, uint32_t z, uint32_t s)
{
    switch (f) {
    case GL_NEVER: return false;
    case GL_LESS: return z < s;
    case GL_EQUAL: return z == s;
    case GL_LEQUAL: return z <= s;
    case GL_GREATER: return z > s;
    case GL_NOTEQUAL: return z != s;
    case GL_GEQUAL: return z >= s;
    default: return true; /* GL_ALWAYS */
    }
}

static void set_clear_color(const uint8_t c[4])
{
    glClearColor(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
}

/* ---- all eight functions, against a per-pixel model ---------------------- */

static void check_depth_funcs(int bits)
{
    struct tctx *t = tctx_new(OSMESA_RGBA, bits, W, H);
    ortho_window(W, H);
    static const uint8_t cc[4] = {5, 6, 7, 8}, ca[4] = {200, 10, 10, 255},
                         ca2[4] = {10, 200, 10, 255}, cb[4] = {10, 10, 200, 128};
    /* Stored depths: A (x < 12) below, the clear value (12..19) equal to,
     * A2 (x >= 20) above the incoming fragment. */
    const double z_a = -0.75, z_a2 = 0.5, z_b = -0.25, clear = 0.375;
    const uint32_t d_a = depth_of((z_a + 1) / 2, bits), d_a2 = depth_of((z_a2 + 1) / 2, bits),
                   d_b = depth_of((z_b + 1) / 2, bits), d_c = depth_of(clear, bits);
    assert_true(d_a < d_b && d_b == d_c && d_c < d_a2);

    static const GLenum funcs[] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                   GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static unsigned char fb[W * H * 4];
    for (int mask = 0; mask < 2; mask++)
        for (size_t fi = 0; fi < 8; fi++) {
            GLenum func = funcs[fi];
            glEnable(GL_DEPTH_TEST);
            glDepthMask(GL_TRUE);
            glDepthFunc(GL_ALWAYS);
            set_clear_color(cc);
            glClearDepth(clear);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glColor4ubv(ca);
            rect(0, 0, 12, H, z_a);
            glColor4ubv(ca2);
            rect(20, 0, W, H, z_a2);
            ASSERT_GL_OK();
            /* The prepared buffer is the model's. */
            const uint32_t *d = raw_depth();
            uint32_t stored[W * H];
            const uint8_t *prior[W * H];
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    uint32_t s = x < 12 ? d_a : x < 20 ? d_c : d_a2;
                    CHECK_MSG(d[y * W + x] == s, "%d bits: prepared depth (%d,%d) = %u, want %u",
                              bits, x, y, d[y * W + x], s);
                    stored[y * W + x] = s;
                    prior[y * W + x] = x < 12 ? ca : x < 20 ? cc : ca2;
                }

            glDepthFunc(func);
            glDepthMask(mask ? GL_TRUE : GL_FALSE);
            glColor4ubv(cb);
            rect(4, 8, 28, 24, z_b);
            ASSERT_GL_OK();

            read_rgba(W, H, fb);
            d = raw_depth();
            int passed = 0;
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    int i = y * W + x;
                    bool in_b = x >= 4 && x < 28 && y >= 8 && y < 24;
                    bool pass = in_b && depth_pass(func, d_b, stored[i]);
                    passed += pass;
                    const uint8_t *wc = pass ? cb : prior[i];
                    uint32_t wd = pass && mask ? d_b : stored[i];
                    CHECK_MSG(memcmp(fb + 4 * i, wc, 4) == 0,
                              "%d bits func 0x%x mask %d: color (%d,%d) = %d,%d,%d,%d", bits, func,
                              mask, x, y, fb[4 * i], fb[4 * i + 1], fb[4 * i + 2], fb[4 * i + 3]);
                    CHECK_MSG(d[i] == wd, "%d bits func 0x%x mask %d: depth (%d,%d) = %u, want %u",
                              bits, func, mask, x, y, d[i], wd);
                }
            /* The cases are not vacuous: LESS passes over A only, etc. */
            if (func == GL_NEVER)
                assert_int_equal(passed, 0);
            if (func == GL_ALWAYS)
                assert_int_equal(passed, 24 * 16);
            if (func == GL_EQUAL)
                assert_int_equal(passed, 8 * 16);
        }
    /* glReadPixels sees the same depth values (unsigned int, exact scale). */
    GLuint ui[W];
    glReadPixels(0, 16, W, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    const uint32_t *d = raw_depth();
    for (int x = 0; x < W; x++) {
        if (bits == 32)
            assert_int_equal(ui[x], d[16 * W + x]);
        if (bits == 16)
            assert_int_equal(ui[x], d[16 * W + x] * 65537u);
    }
    ASSERT_GL_OK();
    tctx_free(t);
}

static void test_depth_funcs_16(void **state)
{
    (void)state;
    check_depth_funcs(16);
}

static void test_depth_funcs_24(void **state)
{
    (void)state;
    check_depth_funcs(24);
}

static void test_depth_funcs_32(void **state)
{
    (void)state;
    check_depth_funcs(32);
}

/* ---- masks -------------------------------------------------------------- */

static void test_depth_mask_and_clear(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, W, H);
    ortho_window(W, H);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    const uint32_t d25 = depth_of(0.25, 24);
    /* The depth writemask applies to glClear too (spec 4.2.3). */
    glDepthMask(GL_FALSE);
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    const uint32_t *d = raw_depth();
    for (int i = 0; i < W * H; i++)
        assert_int_equal(d[i], d25);
    /* A passing fragment with the mask off writes color only. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor4ub(1, 2, 3, 4);
    rect(0, 0, W, H, -0.9); /* z_w 0.05 < 0.25: passes */
    unsigned char p[4];
    read_pixel(5, 5, p);
    assert_int_equal(p[0], 1);
    d = raw_depth();
    for (int i = 0; i < W * H; i++)
        assert_int_equal(d[i], d25);
    /* Mask on again: the same quad writes its depth. */
    glDepthMask(GL_TRUE);
    rect(0, 0, W, H, -0.9);
    d = raw_depth();
    const uint32_t d05 = depth_of(0.05, 24);
    for (int i = 0; i < W * H; i++)
        assert_int_equal(d[i], d05);
    ASSERT_GL_OK();
    tctx_free(t);
}

static void test_color_mask(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 0, W, H);
    ortho_window(W, H);
    static const uint8_t c0[4] = {11, 22, 33, 44}, c1[4] = {200, 150, 100, 50},
                         c2[4] = {1, 2, 3, 4};
    static unsigned char fb[W * H * 4];
    for (unsigned m = 0; m < 16; m++) {
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        set_clear_color(c0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(m & 1u ? GL_TRUE : GL_FALSE, m & 2u ? GL_TRUE : GL_FALSE,
                    m & 4u ? GL_TRUE : GL_FALSE, m & 8u ? GL_TRUE : GL_FALSE);
        /* A quad over the left half: drawn channels only. */
        glColor4ubv(c1);
        rect(0, 0, W / 2, H, 0);
        read_rgba(W, H, fb);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < 4; c++) {
                    int want = x < W / 2 && ((m >> c) & 1u) ? c1[c] : c0[c];
                    CHECK_MSG(fb[4 * (y * W + x) + c] == want,
                              "mask %u: (%d,%d) channel %d = %d, want %d", m, x, y, c,
                              fb[4 * (y * W + x) + c], want);
                }
        /* glClear honours the mask as well. */
        set_clear_color(c2);
        glClear(GL_COLOR_BUFFER_BIT);
        read_rgba(W, H, fb);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < 4; c++) {
                    int before = x < W / 2 && ((m >> c) & 1u) ? c1[c] : c0[c];
                    int want = ((m >> c) & 1u) ? c2[c] : before;
                    CHECK_MSG(fb[4 * (y * W + x) + c] == want,
                              "mask %u clear: (%d,%d) channel %d = %d, want %d", m, x, y, c,
                              fb[4 * (y * W + x) + c], want);
                }
    }
    ASSERT_GL_OK();
    tctx_free(t);
}

/* ---- glDepthRange ------------------------------------------------------- */

static void check_depth_range(int bits)
{
    struct tctx *t = tctx_new(OSMESA_RGBA, bits, W, H);
    ortho_window(W, H);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    static const double ranges[][2] = {{0, 1},   {0.25, 0.75}, {0.75, 0.25}, {1, 0},
                                       {0.5, 0.5}, {0.1, 0.9},  {0, 0.3}};
    static const double zs[4] = {-0.75, -0.25, 0.5, 0.875};
    const double maxv = (double)depth_max(bits);
    for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++) {
        const double n = ranges[r][0], f = ranges[r][1];
        glDepthRange(n, f);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        for (int c = 0; c < 4; c++)
            rect(c * 8, 0, c * 8 + 8, H, zs[c]);
        ASSERT_GL_OK();
        const uint32_t *d = raw_depth();
        GLfloat fl[W];
        glReadPixels(0, 7, W, 1, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
        for (int x = 0; x < W; x++) {
            double zw = n + (f - n) * (zs[x / 8] + 1.0) / 2.0;
            double exact = zw * maxv;
            for (int y = 0; y < H; y++)
                CHECK_MSG(fabs((double)d[y * W + x] - exact) <= 0.5 + 1e-6,
                          "%d bits range (%g,%g) z %g: stored %u, want %.4f", bits, n, f,
                          zs[x / 8], d[y * W + x], exact);
            CHECK_MSG(fabs((double)fl[x] - zw) <= 0.5 / maxv + 1.2e-7,
                      "%d bits range (%g,%g): float %.9g, want %.9g", bits, n, f, (double)fl[x],
                      zw);
        }
    }
    tctx_free(t);
}

static void test_depth_range(void **state)
{
    (void)state;
    check_depth_range(16);
    check_depth_range(24);
    check_depth_range(32);
}

/* ---- tilted planes ------------------------------------------------------- */

/* Barycentric interpolation of the vertices' z at (px, py), in double. */
static double interp_z(const double v[3][3], double px, double py)
{
    double det = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) -
                 (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
    double b1 = ((px - v[0][0]) * (v[2][1] - v[0][1]) - (v[2][0] - v[0][0]) * (py - v[0][1])) / det;
    double b2 = ((v[1][0] - v[0][0]) * (py - v[0][1]) - (px - v[0][0]) * (v[1][1] - v[0][1])) / det;
    return (1.0 - b1 - b2) * v[0][2] + b1 * v[1][2] + b2 * v[2][2];
}

static void check_tilted_plane(int bits, double n, double f)
{
    struct tctx *t = tctx_new(OSMESA_RGBA, bits, W, H);
    ortho_window(W, H);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthRange(n, f);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    /* The vertices as GL receives them from glVertex3f. */
    const float vf[3][3] = {{1, 2, -0.9f}, {31, 5, 0.3f}, {9, 30, 0.8f}};
    double v[3][3], v2[3][2];
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) {
            v[i][k] = vf[i][k];
            if (k < 2)
                v2[i][k] = vf[i][k];
        }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++)
        glVertex3fv(vf[i]);
    glEnd();
    ASSERT_GL_OK();
    const double maxv = (double)depth_max(bits);
    const uint32_t *d = raw_depth();
    static GLfloat fl[W * H];
    static GLuint ui[W * H];
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    int inside = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            int k = poly_classify((const double (*)[2])v2, 3, x + 0.5, y + 0.5, 1e-6);
            if (k < 0) {
                CHECK_MSG(d[i] == depth_max(bits), "outside pixel (%d,%d) written", x, y);
                continue;
            }
            if (k == 0)
                continue;
            inside++;
            double z = interp_z(v, x + 0.5, y + 0.5);
            double zw = n + (f - n) * (z + 1.0) / 2.0;
            double exact = zw * maxv;
            CHECK_MSG(fabs((double)d[i] - exact) <= 1.0,
                      "%d bits: depth (%d,%d) = %u, exact %.4f (error %.3f units)", bits, x, y,
                      d[i], exact, (double)d[i] - exact);
            CHECK_MSG(fabs((double)fl[i] - zw) <= 1.0 / maxv + 1.2e-7,
                      "%d bits: float depth (%d,%d) = %.9g, exact %.9g", bits, x, y,
                      (double)fl[i], zw);
            double ui_exact = zw * 4294967295.0;
            CHECK_MSG(fabs((double)ui[i] - ui_exact) <= 4294967295.0 / maxv + 1.0,
                      "%d bits: uint depth (%d,%d) = %u, exact %.1f", bits, x, y, ui[i],
                      ui_exact);
        }
    assert_true(inside > 300);
    tctx_free(t);
}

static void test_tilted_plane(void **state)
{
    (void)state;
    static const int bits[] = {16, 24, 32};
    for (int b = 0; b < 3; b++) {
        check_tilted_plane(bits[b], 0.0, 1.0);
        check_tilted_plane(bits[b], 0.2, 0.7);
        check_tilted_plane(bits[b], 0.9, 0.1);
    }
}

/* ---- near and far planes ------------------------------------------------- */

/* A triangle whose z_ndc runs from -1.6 to 1.6: only the part with
 * -1 <= z_ndc <= 1 is drawn, with or without the depth test. */
static void test_near_far_clip_ortho(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, W, H);
    ortho_window(W, H);
    const double v[3][3] = {{1, 1, -1.6}, {31, 3, 0.2}, {4, 31, 1.6}};
    const double v2[3][2] = {{1, 1}, {31, 3}, {4, 31}};
    static unsigned char fb[W * H * 4];
    for (int dt = 0; dt < 2; dt++) {
        if (dt)
            glEnable(GL_DEPTH_TEST);
        else
            glDisable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glClearColor(0, 0, 0, 0);
        glClearDepth(0.5);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glColor4ub(255, 255, 255, 255);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++)
            glVertex3dv(v[i]);
        glEnd();
        read_rgba(W, H, fb);
        const uint32_t *d = raw_depth();
        /* 0.5 * (2^24 - 1) is a tie: take the stored clear value from the
         * corner pixel, which is outside the triangle, and check it. */
        const uint32_t dclear = d[W * H - 1];
        assert_true(fabs((double)dclear - 0.5 * 16777215.0) <= 0.5);
        int drawn = 0, clipped = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int i = y * W + x;
                int k = poly_classify(v2, 3, x + 0.5, y + 0.5, 1e-6);
                double z = interp_z(v, x + 0.5, y + 0.5);
                bool draw;
                if (k < 0 || z < -1.0 - 1e-9 || z > 1.0 + 1e-9)
                    draw = false;
                else if (k > 0 && z > -1.0 + 1e-9 && z < 1.0 - 1e-9)
                    draw = true;
                else
                    continue;
                if (draw)
                    drawn++;
                else if (k > 0)
                    clipped++;
                CHECK_MSG(fb[4 * i] == (draw ? 255 : 0),
                          "depth test %d: (%d,%d) z_ndc %.4f drawn=%d, want %d", dt, x, y, z,
                          fb[4 * i] == 255, draw);
                if (dt && draw)
                    CHECK_MSG(fabs((double)d[i] - (z + 1) / 2 * 16777215.0) <= 1.0,
                              "depth (%d,%d) = %u, want %.2f", x, y, d[i],
                              (z + 1) / 2 * 16777215.0);
                else /* clipped, or no depth test: no depth write (spec 4.1.5) */
                    CHECK_MSG(d[i] == dclear, "depth test %d: depth (%d,%d) changed to %u", dt,
                              x, y, d[i]);
            }
        assert_true(drawn > 100 && clipped > 50);
        if (!dt)
            for (int i = 0; i < W * H; i++)
                assert_int_equal(d[i], dclear);
    }
    tctx_free(t);
}

/* A perspective frustum: one vertex between the eye and the near plane,
 * one beyond the far plane, all with w > 0.  In window space z_ndc is
 * affine, so the test interpolates it from the projected vertices. */
static void test_near_far_clip_perspective(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 16, W, H);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double l = -1, r = 1, b = -1, tp = 1, n = 1, f = 10;
    glFrustum(l, r, b, tp, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const double eye[3][3] = {{-0.45, -0.45, -0.5}, {2.7, -0.6, -3.0}, {0.0, 10.8, -12.0}};
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++)
        glVertex3dv(eye[i]);
    glEnd();
    ASSERT_GL_OK();
    /* The frustum matrix of spec 2.10.2, applied by hand. */
    double win[3][3], win2[3][2];
    for (int i = 0; i < 3; i++) {
        const double *e = eye[i];
        double xc = 2 * n / (r - l) * e[0] + (r + l) / (r - l) * e[2];
        double yc = 2 * n / (tp - b) * e[1] + (tp + b) / (tp - b) * e[2];
        double zc = -(f + n) / (f - n) * e[2] - 2 * f * n / (f - n);
        double wc = -e[2];
        assert_true(wc > 0);
        win[i][0] = win2[i][0] = (xc / wc + 1) * W / 2.0;
        win[i][1] = win2[i][1] = (yc / wc + 1) * H / 2.0;
        win[i][2] = zc / wc;
    }
    assert_true(win[0][2] < -1.0 && win[2][2] > 1.0); /* the set-up crosses both planes */
    static unsigned char fb[W * H * 4];
    read_rgba(W, H, fb);
    const uint32_t *d = raw_depth();
    int drawn = 0, clipped = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            int k = poly_classify((const double (*)[2])win2, 3, x + 0.5, y + 0.5, 1e-3);
            double z = interp_z((const double (*)[3])win, x + 0.5, y + 0.5);
            bool draw;
            if (k < 0 || z < -1.0 - 1e-4 || z > 1.0 + 1e-4)
                draw = false;
            else if (k > 0 && z > -1.0 + 1e-4 && z < 1.0 - 1e-4)
                draw = true;
            else
                continue;
            drawn += draw;
            clipped += !draw && k > 0;
            CHECK_MSG(fb[4 * i] == (draw ? 255 : 0), "(%d,%d) z_ndc %.5f: drawn %d, want %d", x,
                      y, z, fb[4 * i] == 255, draw);
            double exact = (z + 1) / 2 * 65535.0;
            if (draw)
                CHECK_MSG(fabs((double)d[i] - exact) <= 1.0 + 2e-6 * 65535.0,
                          "(%d,%d) depth %u, want %.3f", x, y, d[i], exact);
            else
                assert_int_equal(d[i], 65535u);
        }
    assert_true(drawn > 30 && clipped > 20);
    tctx_free(t);
}

/* Perspective clipping against an exact model: for each pixel centre the
 * test casts the eye ray through it (frustum l = b = -1, r = t = 1, n = 1:
 * the ray through NDC (x, y) is t * (x, y, -1), eye z = -t), intersects the
 * triangle's plane, and the pixel is drawn iff the hit lies inside the
 * triangle at n <= t <= f.  That is GL's clipping to the view volume (spec
 * 2.11): the parts behind the eye, before the near plane and beyond the
 * far plane are removed, whatever the vertices' w (some are negative or
 * zero here).  The depth written is z_ndc of the hit,
 * ((f + n) t - 2 f n) / ((f - n) t). */
static int g_ray_drawn, g_ray_clipped;

static void check_ray_model(const double tri[3][3], const char *what)
{
    const double n = 1.0, f = 10.0;
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++)
        glVertex3dv(tri[i]);
    glEnd();
    ASSERT_GL_OK();
    static unsigned char fb[W * H * 4];
    read_rgba(W, H, fb);
    const uint32_t *d = raw_depth();
    double e1[3], e2[3], N[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = tri[1][k] - tri[0][k];
        e2[k] = tri[2][k] - tri[0][k];
    }
    N[0] = e1[1] * e2[2] - e1[2] * e2[1];
    N[1] = e1[2] * e2[0] - e1[0] * e2[2];
    N[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double nn = N[0] * N[0] + N[1] * N[1] + N[2] * N[2];
    if (nn == 0.0)
        return;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            double dir[3] = {2.0 * (x + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0, -1.0};
            double nd = N[0] * dir[0] + N[1] * dir[1] + N[2] * dir[2];
            double dlen = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
            int state; /* 1 drawn, -1 not drawn, 0 too close to call */
            double t = 0.0;
            if (fabs(nd) < 1e-6 * sqrt(nn) * dlen) {
                state = 0;
            } else {
                t = (N[0] * tri[0][0] + N[1] * tri[0][1] + N[2] * tri[0][2]) / nd;
                double P[3] = {t * dir[0], t * dir[1], t * dir[2]};
                /* Barycentrics of P from sub-triangle areas along N. */
                double bc[3];
                for (int k = 0; k < 3; k++) {
                    const double *a = tri[(k + 1) % 3], *b = tri[(k + 2) % 3];
                    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
                    double v[3] = {P[0] - a[0], P[1] - a[1], P[2] - a[2]};
                    double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                   u[0] * v[1] - u[1] * v[0]};
                    bc[k] = (c[0] * N[0] + c[1] * N[1] + c[2] * N[2]) / nn;
                }
                const double m = 1e-4;
                bool in = bc[0] > m && bc[1] > m && bc[2] > m;
                bool out = bc[0] < -m || bc[1] < -m || bc[2] < -m;
                bool range_in = t > n + 1e-4 && t < f - 1e-4;
                bool range_out = t < n - 1e-4 || t > f + 1e-4;
                if (out || (in && range_out) || (!in && !out && range_out))
                    state = -1;
                else if (in && range_in)
                    state = 1;
                else
                    state = 0;
            }
            if (state == 0)
                continue;
            bool got = fb[4 * i] == 255;
            CHECK_MSG(got == (state > 0), "%s: pixel (%d,%d) drawn %d, want %d (t %.5f)", what,
                      x, y, got, state > 0, t);
            if (state > 0) {
                g_ray_drawn++;
                double zndc = ((f + n) * t - 2 * f * n) / ((f - n) * t);
                double zw = (zndc + 1) / 2;
                CHECK_MSG(fabs((double)d[i] / 16777215.0 - zw) <= 1e-5,
                          "%s: depth (%d,%d) %.7f, want %.7f", what, x, y,
                          (double)d[i] / 16777215.0, zw);
            } else {
                g_ray_clipped++;
                CHECK_MSG(d[i] == 16777215u, "%s: clipped pixel (%d,%d) wrote depth", what, x,
                          y);
            }
        }
}

static void test_perspective_clipping_ray_model(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, W, H);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    g_ray_drawn = g_ray_clipped = 0;
    /* Hand-made cases: fully inside; crossing the near plane; one vertex
     * behind the eye; one vertex at w = 0 (and at x = 0, w = 0); two
     * vertices behind the eye; crossing the far plane; all behind. */
    static const double cases[][3][3] = {
        {{-2, -2, -4}, {3, -1, -5}, {0, 3, -6}},
        {{-1, -1, -0.5}, {2, -1, -4}, {0, 2, -3}},
        {{-1, -1, 2}, {3, -2, -4}, {-1, 3, -5}},
        {{0.5, 0.2, 0}, {3, -2, -4}, {-2, 3, -5}},
        {{0, 0.3, 0}, {-3, -3, -4}, {3, -1, -3}},
        {{-1, -1, 1}, {2, -1, 3}, {0, 1, -4}},
        {{-3, -3, -6}, {6, -2, -15}, {0, 12, -14}},
        {{-1, -1, 1}, {1, -1, 2}, {0, 1, 3}},
        {{-0.2, -0.2, -8}, {9, 0, -9}, {0, 9, -20}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char what[32];
        snprintf(what, sizeof what, "case %zu", c);
        check_ray_model(cases[c], what);
    }
    /* Random triangles around the eye. */
    unsigned s = 12345u;
    for (int r = 0; r < 60; r++) {
        double tri[3][3];
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 3; k++) {
                double u = unit_rand(&s);
                tri[i][k] = k < 2 ? -6.0 + 12.0 * u : -14.0 + 16.0 * u;
            }
        char what[32];
        snprintf(what, sizeof what, "random %d", r);
        check_ray_model((const double (*)[3])tri, what);
    }
    assert_true(g_ray_drawn > 5000 && g_ray_clipped > 5000);
    tctx_free(t);
}

/* A vertex at infinity: glVertex4(D, 0) with A and B finite makes the
 * half-strip { A + a (B - A) + s D : 0 <= a <= 1, s >= 0 } (the w > 0 part
 * of the homogeneous triangle).  Under the frustum its clip w is -D_z, so
 * it may be positive, zero (with x = 0 too), or negative.  The same ray
 * model decides each pixel. */
static void check_ray_model_infinite(const double A[3], const double B[3], const double Din[3],
                                     const char *what)
{
    const double n = 1.0, f = 10.0;
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    glVertex4d(A[0], A[1], A[2], 1.0);
    glVertex4d(B[0], B[1], B[2], 1.0);
    glVertex4d(Din[0], Din[1], Din[2], 0.0);
    glEnd();
    ASSERT_GL_OK();
    static unsigned char fb[W * H * 4];
    read_rgba(W, H, fb);
    const uint32_t *d = raw_depth();
    double dl = sqrt(Din[0] * Din[0] + Din[1] * Din[1] + Din[2] * Din[2]);
    const double D[3] = {Din[0] / dl, Din[1] / dl, Din[2] / dl};
    const double E[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
    const double el = sqrt(E[0] * E[0] + E[1] * E[1] + E[2] * E[2]);
    double N[3] = {E[1] * D[2] - E[2] * D[1], E[2] * D[0] - E[0] * D[2],
                   E[0] * D[1] - E[1] * D[0]};
    double nn = N[0] * N[0] + N[1] * N[1] + N[2] * N[2];
    assert_true(nn > 0);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            double dir[3] = {2.0 * (x + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0, -1.0};
            double nd = N[0] * dir[0] + N[1] * dir[1] + N[2] * dir[2];
            double dlen = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
            int state;
            double t = 0.0;
            if (fabs(nd) < 1e-6 * sqrt(nn) * dlen) {
                state = 0;
            } else {
                t = (N[0] * A[0] + N[1] * A[1] + N[2] * A[2]) / nd;
                double Q[3] = {t * dir[0] - A[0], t * dir[1] - A[1], t * dir[2] - A[2]};
                double qd[3] = {Q[1] * D[2] - Q[2] * D[1], Q[2] * D[0] - Q[0] * D[2],
                                Q[0] * D[1] - Q[1] * D[0]};
                double eq[3] = {E[1] * Q[2] - E[2] * Q[1], E[2] * Q[0] - E[0] * Q[2],
                                E[0] * Q[1] - E[1] * Q[0]};
                double a = (qd[0] * N[0] + qd[1] * N[1] + qd[2] * N[2]) / nn;
                double sv = (eq[0] * N[0] + eq[1] * N[1] + eq[2] * N[2]) / nn;
                const double m = 1e-4;
                bool in = a > m && a < 1 - m && sv > m * el;
                bool out = a < -m || a > 1 + m || sv < -m * el;
                bool range_in = t > n + 1e-4 && t < f - 1e-4;
                bool range_out = t < n - 1e-4 || t > f + 1e-4;
                if (out || range_out)
                    state = -1;
                else if (in && range_in)
                    state = 1;
                else
                    state = 0;
            }
            if (state == 0)
                continue;
            bool got = fb[4 * i] == 255;
            CHECK_MSG(got == (state > 0), "%s: pixel (%d,%d) drawn %d, want %d (t %.5f)", what,
                      x, y, got, state > 0, t);
            if (state > 0) {
                g_ray_drawn++;
                double zw = (((f + n) * t - 2 * f * n) / ((f - n) * t) + 1) / 2;
                CHECK_MSG(fabs((double)d[i] / 16777215.0 - zw) <= 1e-5,
                          "%s: depth (%d,%d) %.7f, want %.7f", what, x, y,
                          (double)d[i] / 16777215.0, zw);
            } else {
                g_ray_clipped++;
            }
        }
}

static void test_vertices_at_infinity(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, W, H);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    g_ray_drawn = g_ray_clipped = 0;
    static const double cases[][3][3] = {
        /* A, B, direction D */
        {{-1, -1, -3}, {1, -1, -3}, {0, 0.5, -1}},   /* w > 0: vanishing point in view */
        {{-1, -1, -3}, {1, -1, -3}, {0, 1, 0}},      /* w = 0 and x = 0 */
        {{-1, -1, -3}, {1, -0.5, -4}, {1, 0, 0}},    /* w = 0, x != 0 */
        {{-1, -1, -3}, {1, -1, -3}, {0, 0.3, 1}},    /* w < 0: goes behind the eye */
        {{-2, 0.5, -2}, {2, 0.7, -6}, {-0.2, -1, -0.5}},
        {{0.5, -2, -1.5}, {0.7, 2, -2.5}, {-1, 0.1, 0}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char what[40];
        snprintf(what, sizeof what, "infinite case %zu", c);
        check_ray_model_infinite(cases[c][0], cases[c][1], cases[c][2], what);
    }
    assert_true(g_ray_drawn > 1000 && g_ray_clipped > 1000);
    tctx_free(t);
}

/* With GL_DEPTH_TEST disabled there is no test and no depth write, even
 * with a function that would reject everything. */
static void test_depth_test_disabled(void **state)
{
    (void)state;
    struct tctx *t = tctx_new(OSMESA_RGBA, 32, W, H);
    ortho_window(W, H);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    const uint32_t d25 = depth_of(0.25, 32);
    glDepthFunc(GL_NEVER);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glColor4ub(9, 99, 199, 255);
    rect(0, 0, W, H, 0.75); /* behind the stored depth, and NEVER */
    unsigned char p[4];
    read_pixel(W / 2, H / 2, p);
    assert_int_equal(p[0], 9);
    assert_int_equal(p[2], 199);
    const uint32_t *d = raw_depth();
    for (int i = 0; i < W * H; i++)
        assert_int_equal(d[i], d25);
    /* Enabled, NEVER rejects everything. */
    glEnable(GL_DEPTH_TEST);
    glColor4ub(1, 1, 1, 1);
    rect(0, 0, W, H, -0.75);
    read_pixel(W / 2, H / 2, p);
    assert_int_equal(p[0], 9);
    ASSERT_GL_OK();
    tctx_free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_depth_funcs_16),
        cmocka_unit_test(test_depth_funcs_24),
        cmocka_unit_test(test_depth_funcs_32),
        cmocka_unit_test(test_depth_mask_and_clear),
        cmocka_unit_test(test_color_mask),
        cmocka_unit_test(test_depth_range),
        cmocka_unit_test(test_tilted_plane),
        cmocka_unit_test(test_near_far_clip_ortho),
        cmocka_unit_test(test_near_far_clip_perspective),
        cmocka_unit_test(test_perspective_clipping_ray_model),
        cmocka_unit_test(test_vertices_at_infinity),
        cmocka_unit_test(test_depth_test_disabled),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
