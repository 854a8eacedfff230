/*
 * The cost in accuracy of GL_PERSPECTIVE_CORRECTION_HINT = GL_FASTEST and
 * of the default, GL_DONT_CARE.
 *
 * Both texture this scene (GL_REPLACE of a repeating RGBA texture of
 * power-of-two size) in single precision (src/raster/kern_ftex.h).  Other
 * states (GL_DECAL here) GL_FASTEST interpolates linearly over
 * screen-aligned 8-pixel spans whose ends are exact (src/raster/tri.c);
 * GL_DONT_CARE takes them on the exact path, so its image is GL_NICEST's.
 * Against GL_NICEST (exact at every pixel) on a receding, rolled floor (the
 * hard case for the spans: depth varies along them), this test measures and bounds the error in the
 * texture coordinates themselves, with a texture that encodes them: the
 * texel hgl fetched may differ from the exact one by at most MAX_TEXEL_ERR
 * texels in u and v, and the image's PSNR against GL_NICEST must stay
 * above MIN_PSNR.  The numbers are printed, for docs/accuracy.md.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 256
#define H 192
#define TEX 256
#define MAX_TEXEL_ERR 1
#define MIN_PSNR 50.0

/* filter GL_LINEAR_MIPMAP_LINEAR: mipmapped noise (below), GL_MODULATE
 * of smooth vertex colors; otherwise GL_REPLACE, or env if it is not 0. */
static void render_env(GLenum hint, GLenum filter, int facing, GLenum env, unsigned char *out)
{
    const int mip = filter == GL_LINEAR_MIPMAP_LINEAR;
    static unsigned char buf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    assert_non_null(c);
    assert_true(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H));
    /* texel (i, j) = (i, j, 128): the fetched texel names its coordinates */
    static unsigned char tex[TEX * TEX * 4];
    for (int j = 0; j < TEX; j++)
        for (int i = 0; i < TEX; i++) {
            unsigned char *p = tex + 4 * (j * TEX + i);
            p[0] = (unsigned char)i;
            p[1] = (unsigned char)j;
            p[2] = 128;
            p[3] = 255;
        }
    /* with mipmaps: noise in every level (so that any error in the
     * coordinates, the level of detail or the blend shows), each level
     * tinted differently */
    unsigned seed = 12345u;
    for (int lv = 0, size = TEX; mip && size >= 1; lv++, size /= 2) {
        for (int j = 0; j < size; j++)
            for (int i = 0; i < size; i++) {
                unsigned char *p = tex + 4 * (j * size + i);
                for (int k = 0; k < 4; k++) {
                    seed = seed * 1664525u + 1013904223u;
                    p[k] = (unsigned char)(seed >> 24);
                }
                p[2] = (unsigned char)(p[2] / 2 + 12 * lv);
            }
        glTexImage2D(GL_TEXTURE_2D, lv, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    }
    if (!mip)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mip ? GL_LINEAR : (GLint)filter);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env ? (GLint)env : mip ? GL_MODULATE : GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, hint);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1333, 0.1333, -0.1, 0.1, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Rolled 35 degrees: a level floor has constant depth along each screen
     * row, where the 8-pixel spans are exact, so the roll is what makes
     * this the hard case. */
    glRotatef(35.0f, 0.0f, 0.0f, 1.0f);
    if (facing) {
        /* Triangles facing the eye (each at one depth: w is the same at
         * its three vertices), minified a little more with distance, their
         * colors smooth: the float stage's no-divide case. */
        unsigned s = 777u;
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 60; i++) {
            s = s * 1664525u + 1013904223u;
            const float z = -0.5f - 4.0f * (float)(s >> 8) / 16777216.0f;
            for (int k = 0; k < 3; k++) {
                float r[5];
                for (int j = 0; j < 5; j++) {
                    s = s * 1664525u + 1013904223u;
                    r[j] = (float)(s >> 8) / 16777216.0f;
                }
                glColor3f(r[0], r[1], r[2]);
                glTexCoord2f(r[3] * 3.0f, r[4] * 3.0f);
                s = s * 1664525u + 1013904223u;
                const float x = ((float)(s >> 8) / 16777216.0f - 0.5f) * -z * 2.4f;
                s = s * 1664525u + 1013904223u;
                const float y = ((float)(s >> 8) / 16777216.0f - 0.5f) * -z * 1.8f;
                glVertex3f(x, y, z);
            }
        }
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
        assert_int_equal(glGetError(), GL_NO_ERROR);
        OSMesaDestroyContext(c);
        return;
    }
    /* A floor from z = -0.2 to z = -60: one texture across, so that texel
     * coordinates stay below 256 and decode without wrapping. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-4.0f, -1.0f, -0.2f);
    if (mip)
        glColor3f(1.0f, 0.3f, 0.6f);
    glTexCoord2f(0.999f, 0.0f); glVertex3f(4.0f, -1.0f, -0.2f);
    if (mip)
        glColor3f(0.2f, 0.9f, 0.5f);
    glTexCoord2f(0.999f, 0.999f); glVertex3f(4.0f, -1.0f, -60.0f);
    glTexCoord2f(0.0f, 0.999f); glVertex3f(-4.0f, -1.0f, -60.0f);
    glEnd();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    OSMesaDestroyContext(c);
}

static void render_scene(GLenum hint, GLenum filter, int facing, unsigned char *out)
{
    render_env(hint, filter, facing, 0, out);
}

static void render(GLenum hint, GLenum filter, unsigned char *out)
{
    render_scene(hint, filter, 0, out);
}

static const char *hint_name(GLenum hint)
{
    return hint == GL_FASTEST ? "GL_FASTEST" : hint == GL_DONT_CARE ? "GL_DONT_CARE" : "GL_NICEST";
}

/* The floor, GL_NEAREST, under hint and the texture environment env (whose
 * result is the texel: GL_REPLACE, or GL_DECAL of an opaque texture): the
 * texel fetched at most MAX_TEXEL_ERR from GL_NICEST's, the exact one. */
static void check_texel_error(GLenum hint, GLenum env)
{
    static unsigned char nicest[W * H * 4], fastest[W * H * 4];
    render_env(GL_NICEST, GL_NEAREST, 0, env, nicest);
    render_env(hint, GL_NEAREST, 0, env, fastest);
    int covered = 0, exact = 0, worst = 0;
    for (int p = 0; p < W * H; p++) {
        if (nicest[4 * p + 2] != 128)
            continue; /* not on the floor */
        assert_int_equal(fastest[4 * p + 2], 128);
        covered++;
        /* distances on the repeating texture: 255 and 0 are neighbours */
        int du = abs(nicest[4 * p] - fastest[4 * p]), dv = abs(nicest[4 * p + 1] - fastest[4 * p + 1]);
        du = du > TEX / 2 ? TEX - du : du;
        dv = dv > TEX / 2 ? TEX - dv : dv;
        int d = du > dv ? du : dv;
        exact += d == 0;
        worst = d > worst ? d : worst;
    }
    printf("%s, NEAREST, %s: %d floor pixels, %d fetch the exact texel (%.2f%%), "
           "worst texel error %d\n",
           hint_name(hint), env == GL_DECAL ? "DECAL" : "REPLACE", covered, exact,
           100.0 * exact / covered, worst);
    assert_true(covered > W * H / 3);
    assert_true(worst <= MAX_TEXEL_ERR);
}

static void test_fastest_texel_error(void **state)
{
    (void)state;
    check_texel_error(GL_FASTEST, GL_REPLACE); /* the float stage */
    check_texel_error(GL_FASTEST, GL_DECAL);   /* the 8-pixel spans */
}

/* The two images' difference: PSNR, channels off by more than 1, the
 * largest difference, channels drawn (nonzero in a). */
struct diff {
    double psnr;
    int off, worst, drawn;
};
static struct diff compare(const unsigned char *a, const unsigned char *b)
{
    double se = 0.0;
    struct diff r = {0.0, 0, 0, 0};
    for (int i = 0; i < W * H * 4; i++) {
        const int d = abs((int)a[i] - (int)b[i]);
        se += (double)d * d;
        r.off += d > 1;
        r.worst = d > r.worst ? d : r.worst;
        r.drawn += a[i] != 0;
    }
    const double mse = se / (W * H * 4);
    r.psnr = mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : INFINITY;
    return r;
}

static void check_psnr(GLenum hint)
{
    static unsigned char nicest[W * H * 4], fastest[W * H * 4];
    render(GL_NICEST, GL_LINEAR, nicest);
    render(hint, GL_LINEAR, fastest);
    const struct diff d = compare(nicest, fastest);
    printf("%s, LINEAR: PSNR %.1f dB against GL_NICEST, %.2f%% of channels off by more "
           "than 1\n",
           hint_name(hint), d.psnr, 100.0 * d.off / (W * H * 4));
    assert_true(d.drawn > W * H);
    assert_true(d.psnr > MIN_PSNR);
}

static void test_fastest_psnr(void **state)
{
    (void)state;
    check_psnr(GL_FASTEST);
}

/* Trilinear filtering of a mipmapped texture, modulated by smooth colors
 * (the benchmark's textured scenes): level of detail and level blending
 * in float too.  Continuous in every quantity, so the float stage may be
 * off by a step here and there, never by more than MAX_TRILINEAR_ERR. */
#define MAX_TRILINEAR_ERR 2
#define MIN_TRILINEAR_PSNR 55.0
/* GL_NICEST against GL_FASTEST of a trilinear scene (render_scene), held
 * to MIN_TRILINEAR_PSNR and MAX_TRILINEAR_ERR; what is printed names it. */
static void check_trilinear(GLenum hint, int facing, const char *what)
{
    static unsigned char nicest[W * H * 4], fastest[W * H * 4];
    render_scene(GL_NICEST, GL_LINEAR_MIPMAP_LINEAR, facing, nicest);
    render_scene(hint, GL_LINEAR_MIPMAP_LINEAR, facing, fastest);
    const struct diff d = compare(nicest, fastest);
    printf("%s, %sLINEAR_MIPMAP_LINEAR, MODULATE: PSNR %.1f dB against GL_NICEST, "
           "%.3f%% of channels off by more than 1, worst %d\n",
           hint_name(hint), what, d.psnr, 100.0 * d.off / (W * H * 4), d.worst);
    assert_true(d.drawn > W * H);
    assert_true(d.psnr > MIN_TRILINEAR_PSNR);
    assert_true(d.worst <= MAX_TRILINEAR_ERR);
}

static void test_fastest_trilinear(void **state)
{
    (void)state;
    check_trilinear(GL_FASTEST, 0, "");
}

/* The same for triangles of constant w, where the float stage takes s/q,
 * t/q and the colors' barycentrics as affine (no division per pixel) and
 * one level of detail per triangle: held to the same bounds. */
static void test_fastest_facing(void **state)
{
    (void)state;
    check_trilinear(GL_FASTEST, 1, "facing triangles (constant w), ");
}

/* The default, GL_DONT_CARE: the float stage where it applies, held to the
 * bounds GL_FASTEST is held to, and the exact path elsewhere (no spans), so
 * GL_DECAL's image is GL_NICEST's byte for byte.  That it is the float
 * stage that ran shows in its image differing from GL_NICEST's. */
static void test_dont_care(void **state)
{
    (void)state;
    check_texel_error(GL_DONT_CARE, GL_REPLACE);
    check_psnr(GL_DONT_CARE);
    check_trilinear(GL_DONT_CARE, 0, "");
    check_trilinear(GL_DONT_CARE, 1, "facing triangles (constant w), ");

    static unsigned char nicest[W * H * 4], dont_care[W * H * 4];
    render_scene(GL_NICEST, GL_LINEAR_MIPMAP_LINEAR, 0, nicest);
    render_scene(GL_DONT_CARE, GL_LINEAR_MIPMAP_LINEAR, 0, dont_care);
    assert_true(memcmp(nicest, dont_care, sizeof nicest) != 0);
    for (int k = 0; k < 2; k++) {
        const GLenum filter = k ? GL_LINEAR : GL_NEAREST;
        render_env(GL_NICEST, filter, 0, GL_DECAL, nicest);
        render_env(GL_DONT_CARE, filter, 0, GL_DECAL, dont_care);
        assert_memory_equal(nicest, dont_care, sizeof nicest);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fastest_texel_error),
        cmocka_unit_test(test_fastest_psnr),
        cmocka_unit_test(test_fastest_trilinear),
        cmocka_unit_test(test_fastest_facing),
        cmocka_unit_test(test_dont_care),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
