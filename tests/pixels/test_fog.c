/*
 * test_fog.c -- fog (GL 1.1 spec 3.9).
 *
 * Each fragment's color becomes f C + (1 - f) C_fog (alpha untouched),
 * with f from the eye-space distance z of the fragment: (end - z) /
 * (end - start) for GL_LINEAR, exp(-density z) for GL_EXP, exp(-(density
 * z)^2) for GL_EXP2, clamped to [0, 1].  The distance is |z_eye| by
 * default (the approximation the spec allows, and what hgl does for
 * GL_FASTEST and GL_DONT_CARE) and the true distance under glHint(GL_FOG_HINT,
 * GL_NICEST).  The test computes each pixel's eye position from the
 * geometry it drew (ortho: linear in the window; perspective: the view ray
 * meeting the primitive's plane).
 */
#include "pix_util.h"

#define W 64
#define H 64

static int setup(void **state)
{
    *state = pctx_new(W, H, 24, 8);
    win_ortho(W, H);
    return 0;
}

static int teardown(void **state)
{
    pctx_free(*state);
    return 0;
}

static const double CR[4] = {0.9, 0.2, 0.4, 0.6};  /* the primitive's color */
static const double CF[4] = {0.1, 0.7, 0.3, 0.0};  /* the fog color */

struct fogp {
    GLenum mode;
    double density, start, end;
};

static double fog_factor(const struct fogp *p, double z)
{
    double f;
    switch (p->mode) {
    case GL_LINEAR: f = (p->end - z) / (p->end - p->start); break;
    case GL_EXP: f = exp(-p->density * z); break;
    default: f = exp(-(p->density * z) * (p->density * z)); break;
    }
    return clamp01(f);
}

static void set_fog(const struct fogp *p)
{
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)p->mode);
    glFogf(GL_FOG_DENSITY, (float)p->density);
    glFogf(GL_FOG_START, (float)p->start);
    glFogf(GL_FOG_END, (float)p->end);
    GLfloat c[4] = {(float)CF[0], (float)CF[1], (float)CF[2], (float)CF[3]};
    glFogfv(GL_FOG_COLOR, c);
}

/* Compare the window against f(z(x, y)) where dist() gives each pixel's
 * fog distance (or < 0: not covered / not checked). */
static int check_fog(const struct fogp *p, double (*dist)(int x, int y, const void *u),
                     const void *u, const double base[4], int min_checked, const char *what)
{
    uint8_t *fb = read_fb(W, H);
    int bad = 0, checked = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double z = dist(x, y, u);
            if (z < 0)
                continue;
            double f = fog_factor(p, z);
            for (int k = 0; k < 4; k++) {
                double want = k < 3 ? f * base[k] + (1 - f) * CF[k] : base[k];
                if (!byte_ok(fb[(y * W + x) * 4 + k], want, 1)) {
                    if (bad < 6)
                        print_error("%s: pixel (%d, %d) channel %d: got %d expected %.2f "
                                    "(z %.4f f %.4f)\n",
                                    what, x, y, k, fb[(y * W + x) * 4 + k], want * 255, z, f);
                    bad++;
                }
            }
            checked++;
        }
    free(fb);
    assert_true(checked >= min_checked);
    return bad;
}

static const struct fogp fog_cases[] = {
    {GL_LINEAR, 1.0, 4.0, 26.0}, {GL_LINEAR, 1.0, -3.0, 40.0}, {GL_EXP, 0.08, 0, 1},
    {GL_EXP, 0.25, 0, 1},        {GL_EXP2, 0.05, 0, 1},        {GL_EXP2, 0.11, 0, 1},
};

/* ---- a tilted quad under glOrtho: z_eye linear in x ---------------------------- */

static double ortho_tilt_dist(int x, int y, const void *u)
{
    (void)y;
    (void)u;
    return 2.0 + 28.0 * (x + 0.5) / 64.0; /* z_eye = -2 at x = 0, -30 at x = 64 */
}

static void draw_tilted_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, 0.5, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4dv(CR);
    glBegin(GL_QUADS);
    glVertex3d(0, 0, -2);
    glVertex3d(64, 0, -30);
    glVertex3d(64, 64, -30);
    glVertex3d(0, 64, -2);
    glEnd();
}

/* ---- the true distance under GL_NICEST ------------------------------------------ */

struct flat {
    double z;      /* the quad's eye z */
    bool radial;
    bool persp;    /* glFrustum(-1, 1, -1, 1, 1, far) instead of glOrtho(-32..32) */
};

static double flat_dist(int x, int y, const void *u)
{
    const struct flat *q = u;
    double xe, ye;
    if (q->persp) {
        double xn = (x + 0.5) / W * 2 - 1, yn = (y + 0.5) / H * 2 - 1;
        xe = -q->z * xn;
        ye = -q->z * yn;
    } else {
        xe = x + 0.5 - 32;
        ye = y + 0.5 - 32;
    }
    return q->radial ? sqrt(xe * xe + ye * ye + q->z * q->z) : fabs(q->z);
}

static void draw_flat(const struct flat *q)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (q->persp)
        glFrustum(-1, 1, -1, 1, 1, 100);
    else
        glOrtho(-32, 32, -32, 32, 0.5, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    double e = q->persp ? -q->z * 1.01 : 33; /* beyond the window's edges */
    glColor4dv(CR);
    glBegin(GL_QUADS);
    glVertex3d(-e, -e, q->z);
    glVertex3d(e, -e, q->z);
    glVertex3d(e, e, q->z);
    glVertex3d(-e, e, q->z);
    glEnd();
}

/* Each fog case on the tilted quad under glOrtho, against the formula
 * pixel by pixel.  flat: drawn under GL_FLAT right after a smooth quad far
 * away (whose setup left its eye positions behind): the fog must still
 * follow each fragment's own eye position. */
static void ortho_cases(bool flat)
{
    int failures = 0;
    for (size_t i = 0; i < sizeof fog_cases / sizeof fog_cases[0]; i++) {
        set_fog(&fog_cases[i]);
        if (flat) {
            const struct flat far_quad = {-35.0, false, false};
            draw_flat(&far_quad);
            glShadeModel(GL_FLAT);
        }
        clear_all(0, 0, 0, 0);
        draw_tilted_ortho();
        glShadeModel(GL_SMOOTH);
        glDisable(GL_FOG);
        char what[48];
        snprintf(what, sizeof what, "%s fog case %zu", flat ? "flat" : "ortho", i);
        failures += check_fog(&fog_cases[i], ortho_tilt_dist, NULL, CR, W * H, what) != 0;
    }
    win_ortho(W, H);
    assert_int_equal(failures, 0);
}

static void test_modes_ortho(void **state)
{
    (void)state;
    ortho_cases(false);
}

static void test_flat_shading(void **state)
{
    (void)state;
    ortho_cases(true);
}

static void test_radial_distance(void **state)
{
    (void)state;
    const GLenum hints[3] = {GL_DONT_CARE, GL_FASTEST, GL_NICEST};
    const struct fogp p[2] = {{GL_LINEAR, 1, 5, 60}, {GL_EXP, 0.04, 0, 1}};
    int failures = 0;
    for (int persp = 0; persp < 2; persp++)
        for (int hi = 0; hi < 3; hi++)
            for (int pi = 0; pi < 2; pi++) {
                struct flat q = {persp ? -6.0 : -10.0, hints[hi] == GL_NICEST, persp != 0};
                glHint(GL_FOG_HINT, hints[hi]);
                clear_all(0, 0, 0, 0);
                set_fog(&p[pi]);
                draw_flat(&q);
                glDisable(GL_FOG);
                char what[64];
                snprintf(what, sizeof what, "%s hint %#x mode %#x",
                         persp ? "perspective" : "ortho", hints[hi], p[pi].mode);
                failures += check_fog(&p[pi], flat_dist, &q, CR, W * H, what) != 0;
            }
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    GLint h;
    glGetIntegerv(GL_FOG_HINT, &h);
    assert_int_equal(h, GL_DONT_CARE);
    win_ortho(W, H);
    assert_int_equal(failures, 0);
}

/* ---- perspective: z_eye along the view ray on a tilted plane -------------------- */

static double persp_tilt_dist(int x, int y, const void *u)
{
    (void)y;
    (void)u;
    double xn = (x + 0.5) / W * 2 - 1;
    /* plane z = -6 - 0.5 x (eye), ray x = -z xn */
    double z = -6.0 / (1 - 0.5 * xn);
    return fabs(z);
}

static void test_perspective_tilt(void **state)
{
    (void)state;
    int failures = 0;
    for (size_t i = 0; i < sizeof fog_cases / sizeof fog_cases[0]; i++) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 100);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        clear_all(0, 0, 0, 0);
        set_fog(&fog_cases[i]);
        glColor4dv(CR);
        glBegin(GL_QUADS); /* x from -5 to 13 in eye space: beyond the window */
        const double xs[2] = {-5, 13};
        for (int k = 0; k < 4; k++) {
            double x = xs[(k == 1 || k == 2) ? 1 : 0], y = k < 2 ? -14 : 14;
            glVertex3d(x, y, -6 - 0.5 * x);
        }
        glEnd();
        glDisable(GL_FOG);
        char what[48];
        snprintf(what, sizeof what, "perspective tilt case %zu", i);
        failures += check_fog(&fog_cases[i], persp_tilt_dist, NULL, CR, W * H, what) != 0;
    }
    win_ortho(W, H);
    assert_int_equal(failures, 0);
}

/* Fog on lines and points too (any primitive's fragments). */
static double row_dist(int x, int y, const void *u)
{
    (void)x;
    const int *row = u;
    /* the last pixel holds the end point: not produced (diamond exit) */
    return y == *row && x < 63 ? 2.0 + 28.0 * (x + 0.5) / 64.0 : -1;
}

static void test_lines_points_fogged(void **state)
{
    (void)state;
    const struct fogp p = {GL_LINEAR, 1, 4, 26};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, 0.5, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    clear_all(0, 0, 0, 0);
    set_fog(&p);
    glColor4dv(CR);
    glBegin(GL_LINES); /* through row 20's centres, z_eye linear in x */
    glVertex3d(0, 20.5, -2);
    glVertex3d(64, 20.5, -30);
    glEnd();
    glDisable(GL_FOG);
    const int row = 20;
    uint8_t *fb = read_fb(W, H);
    int drawn = 0;
    for (int x = 0; x < W; x++)
        drawn += fb[(row * W + x) * 4 + 3] != 0;
    free(fb);
    assert_true(drawn >= 62);
    int bad = check_fog(&p, row_dist, &row, CR, 63, "fogged line");
    win_ortho(W, H);
    assert_int_equal(bad, 0);
}

/* Pixel rectangles are fogged with the raster position's distance. */
static double all_dist(int x, int y, const void *u)
{
    const double *z = u;
    return x >= 10 && x < 18 && y >= 12 && y < 16 ? *z : -1;
}

static void test_drawpixels_fogged(void **state)
{
    (void)state;
    const struct fogp p = {GL_EXP, 0.1, 0, 1};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    clear_all(0, 0, 0, 0);
    set_fog(&p);
    /* window (10, 12) at eye z -8: xn = 10/32 - 1, yn = 12/32 - 1 */
    double z = -8.0;
    glRasterPos3d(-z * (10.0 / 32 - 1), -z * (12.0 / 32 - 1), z);
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    assert_float_equal(rp[0], 10.0, 1e-4);
    assert_float_equal(rp[1], 12.0, 1e-4);
    uint8_t img[8 * 4 * 4];
    for (int i = 0; i < 32; i++) {
        img[i * 4 + 0] = (uint8_t)to_byte(CR[0]);
        img[i * 4 + 1] = (uint8_t)to_byte(CR[1]);
        img[i * 4 + 2] = (uint8_t)to_byte(CR[2]);
        img[i * 4 + 3] = (uint8_t)to_byte(CR[3]);
    }
    glDrawPixels(8, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_FOG);
    double d = 8.0, base[4];
    for (int k = 0; k < 4; k++)
        base[k] = to_byte(CR[k]) / 255.0;
    /* |z_eye| = 8; the raster distance (GL_NICEST) is larger */
    int bad = check_fog(&p, all_dist, &d, base, 32, "fogged pixels");
    win_ortho(W, H);
    assert_int_equal(bad, 0);
}

/* Defaults, clamping of the fog color, integer colors, and errors (state
 * unchanged by each). */
static void test_state_and_errors(void **state)
{
    (void)state;
    GLint mode;
    GLfloat v, c[4];
    glGetIntegerv(GL_FOG_MODE, &mode);
    assert_int_equal(mode, GL_EXP);
    glGetFloatv(GL_FOG_DENSITY, &v);
    assert_true(v == 1.0f);
    glGetFloatv(GL_FOG_START, &v);
    assert_true(v == 0.0f);
    glGetFloatv(GL_FOG_END, &v);
    assert_true(v == 1.0f);
    glGetFloatv(GL_FOG_COLOR, c);
    assert_true(c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0);
    assert_false(glIsEnabled(GL_FOG));

    const GLfloat cc[4] = {1.5f, -0.5f, 0.25f, 0.5f};
    glFogfv(GL_FOG_COLOR, cc);
    glGetFloatv(GL_FOG_COLOR, c);
    assert_true(c[0] == 1.0f && c[1] == 0.0f && c[2] == 0.25f && c[3] == 0.5f);
    const GLint ic[4] = {2147483647, 0, 1073741823, -2147483647 - 1};
    glFogiv(GL_FOG_COLOR, ic);
    glGetFloatv(GL_FOG_COLOR, c);
    assert_float_equal(c[0], 1.0, 1e-6);
    assert_float_equal(c[1], 0.0, 1e-6);
    assert_float_equal(c[2], 0.5, 1e-6);
    assert_float_equal(c[3], 0.0, 1e-6); /* -1 clamped */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -5.0f);
    glFogf(GL_FOG_END, 7.5f);
    glFogf(GL_FOG_DENSITY, 0.0f); /* zero is allowed */
    assert_no_gl_error();

    glFogi(GL_FOG_MODE, GL_FILL);
    assert_gl_error(GL_INVALID_ENUM);
    glFogf(GL_FOG_MODE, 9729.5f); /* not an enum value */
    assert_gl_error(GL_INVALID_ENUM);
    glFogf(GL_FOG_DENSITY, -0.5f);
    assert_gl_error(GL_INVALID_VALUE);
    glFogf(GL_FOG_COLOR, 0.5f); /* a vector parameter through the scalar call */
    assert_gl_error(GL_INVALID_ENUM);
    glFogf(GL_FOG_HINT, 1.0f);
    assert_gl_error(GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glFogf(GL_FOG_START, 99.0f);
    glEnd();
    assert_gl_error(GL_INVALID_OPERATION);
    glGetIntegerv(GL_FOG_MODE, &mode);
    assert_int_equal(mode, GL_LINEAR);
    glGetFloatv(GL_FOG_DENSITY, &v);
    assert_true(v == 0.0f);
    glGetFloatv(GL_FOG_START, &v);
    assert_true(v == -5.0f);
    glGetFloatv(GL_FOG_END, &v);
    assert_true(v == 7.5f);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glGetIntegerv(GL_FOG_MODE, &mode);
    assert_int_equal(mode, GL_EXP2);
    assert_no_gl_error();
}

/* Fog disabled: no effect. */
static void test_disabled(void **state)
{
    (void)state;
    const struct fogp p = {GL_LINEAR, 1, 0, 1};
    set_fog(&p); /* everything beyond z = 1 fully fogged, if it were on */
    glDisable(GL_FOG);
    clear_all(0, 0, 0, 0);
    draw_tilted_ortho();
    uint8_t *fb = read_fb(W, H);
    for (int i = 0; i < W * H; i++)
        for (int k = 0; k < 4; k++)
            assert_true(byte_ok(fb[i * 4 + k], CR[k], 0));
    free(fb);
    win_ortho(W, H);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_modes_ortho, setup, teardown),
        cmocka_unit_test_setup_teardown(test_radial_distance, setup, teardown),
        cmocka_unit_test_setup_teardown(test_flat_shading, setup, teardown),
        cmocka_unit_test_setup_teardown(test_perspective_tilt, setup, teardown),
        cmocka_unit_test_setup_teardown(test_lines_points_fogged, setup, teardown),
        cmocka_unit_test_setup_teardown(test_drawpixels_fogged, setup, teardown),
        cmocka_unit_test_setup_teardown(test_state_and_errors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_disabled, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
