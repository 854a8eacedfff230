/*
 * Float arrays of the usual shapes (x, y, z positions; RGB or RGBA colors;
 * s, t or s, t, r, q texture coordinates; or the array disabled) are read
 * and transformed in one step, without the vertex record the other arrays
 * are gathered into (src/api/arrays.c, element_plain).  The same values
 * given as GL_DOUBLE arrays take the general path, and a float converts
 * to double exactly, so spec 2.8 asks for the same image: every draw here
 * is made both ways and the color and depth buffers compared byte for
 * byte, for glDrawArrays (from element 0 and not), glDrawElements with and
 * without the post-transform cache, interleaved strides, with and without
 * texturing, and under states that the one-step path leaves to the general
 * one (fog, a texture matrix, positions of two or four components).  Some colors are outside [0, 1] and some
 * texture coordinates are negative, large, or not finite.
 */
#include "api_util.h"

#define S 96
#define NTRI 1200 /* enough for the worker threads (src/api/draw.c) */
#define NV (3 * NTRI)

/* one interleaved vertex: position, color, texture coordinates */
struct fvert {
    GLfloat p[4], c[4], t[4];
};
struct dvert {
    GLdouble p[4], c[4], t[4];
};
static struct fvert fv[NV];
static struct dvert dv[NV];
static GLuint idx[NV];
static GLushort idx16[60];

static unsigned rng = 0x51a7u;
static double frand(void)
{
    return unit_rand(&rng);
}

static void make_vertices(void)
{
    for (int t = 0; t < NTRI; t++) {
        const double cx = frand() * S, cy = frand() * S, z = frand() * 1.8 - 0.9;
        const double size = t % 9 == 0 ? 40.0 : 6.0;
        for (int k = 0; k < 3; k++) {
            struct fvert *v = &fv[3 * t + k];
            v->p[0] = (GLfloat)(cx + (frand() - 0.5) * size);
            v->p[1] = (GLfloat)(cy + (frand() - 0.5) * size);
            v->p[2] = (GLfloat)(z + (frand() - 0.5) * 0.1);
            v->p[3] = (GLfloat)(0.8 + frand() * 0.4); /* (w, read by 4-component arrays) */
            for (int c = 0; c < 4; c++)
                v->c[c] = (GLfloat)(frand() * 1.4 - 0.2); /* (some clamped) */
            for (int c = 0; c < 4; c++)
                v->t[c] = (GLfloat)(frand() * 6.0 - 3.0);
            v->t[3] = (GLfloat)(0.5 + frand()); /* q */
        }
    }
    /* a few special texture coordinates (the full product of the identity
     * texture matrix where one is not finite) */
    fv[5].t[0] = INFINITY;
    fv[17].t[1] = NAN;
    fv[31].t[0] = -0.0f;
    fv[31].t[1] = -0.0f;
    fv[44].t[0] = 3e38f;
    for (int i = 0; i < NV; i++) {
        for (int c = 0; c < 4; c++) {
            dv[i].p[c] = fv[i].p[c];
            dv[i].c[c] = fv[i].c[c];
            dv[i].t[c] = fv[i].t[c];
        }
    }
    /* a shuffled order that names most vertices twice */
    for (int i = 0; i < NV; i++)
        idx[i] = (GLuint)((i * 7 + (i % 3)) % (NV / 2) * 2 % NV);
    for (int i = 0; i < 60; i++)
        idx16[i] = (GLushort)(i * 37 % NV);
}

static GLuint texture(void)
{
    static GLubyte img[16 * 16 * 4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            GLubyte *p = img + 4 * (y * 16 + x);
            p[0] = (GLubyte)(x * 16);
            p[1] = (GLubyte)(y * 16);
            p[2] = (GLubyte)((x ^ y) & 1 ? 230 : 40);
            p[3] = 255;
        }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return name;
}

enum draw { ARRAYS, ARRAYS_FROM, ELEMENTS, ELEMENTS_SHORT };

struct setup {
    int pos_size;    /* 3 (the one-step path's), or 2 or 4 (the general one's) */
    int color_size;  /* 0: the array disabled (the current color) */
    int tex_size;    /* 0: disabled (the current coordinates) */
    bool texturing, fog, tex_matrix, smooth;
    enum draw draw;
};

/* Draw the scene with the float arrays (dbl false) or the double ones
 * into the buffers of t; depth: the depth buffer's copy. */
static void draw(struct tctx *t, const struct setup *s, bool dbl, unsigned char *color,
                 unsigned char *depth)
{
    tctx_bind(t);
    ortho_window(S, S);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(s->smooth ? GL_SMOOTH : GL_FLAT);
    glColor4f(0.8f, 0.6f, 0.4f, 0.5f);
    glTexCoord4f(0.3f, 0.7f, 0.2f, 2.0f);
    if (s->texturing)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
    if (s->fog) {
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, -1.0f);
        glFogf(GL_FOG_END, 1.0f);
    } else {
        glDisable(GL_FOG);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (s->tex_matrix)
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);

    const GLenum type = dbl ? GL_DOUBLE : GL_FLOAT;
    const GLsizei stride = dbl ? (GLsizei)sizeof(struct dvert) : (GLsizei)sizeof(struct fvert);
    const void *p = dbl ? (const void *)dv[0].p : (const void *)fv[0].p;
    const void *c = dbl ? (const void *)dv[0].c : (const void *)fv[0].c;
    const void *tc = dbl ? (const void *)dv[0].t : (const void *)fv[0].t;
    glVertexPointer(s->pos_size, type, stride, p);
    glEnableClientState(GL_VERTEX_ARRAY);
    /* (a disabled array keeps a size other than the current value's four,
     * which must not be read) */
    glColorPointer(s->color_size ? s->color_size : 3, type, stride, c);
    glTexCoordPointer(s->tex_size ? s->tex_size : 2, type, stride, tc);
    if (s->color_size)
        glEnableClientState(GL_COLOR_ARRAY);
    else
        glDisableClientState(GL_COLOR_ARRAY);
    if (s->tex_size)
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    else
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    switch (s->draw) {
    case ARRAYS: glDrawArrays(GL_TRIANGLES, 0, NV); break;
    case ARRAYS_FROM: glDrawArrays(GL_TRIANGLES, 300, NV - 300); break;
    case ELEMENTS: glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_INT, idx); break;
    case ELEMENTS_SHORT: glDrawElements(GL_TRIANGLES, 60, GL_UNSIGNED_SHORT, idx16); break;
    }
    assert_int_equal(glGetError(), GL_NO_ERROR);
    glFinish();
    read_rgba(S, S, color);
    GLint w, h, bpv;
    void *zb;
    assert_int_equal(OSMesaGetDepthBuffer(t->ctx, &w, &h, &bpv, &zb), GL_TRUE);
    memcpy(depth, zb, (size_t)w * (size_t)h * (size_t)bpv);
}

static void compare(const struct setup *s, const char *what)
{
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, S, S);
    pack_defaults();
    const GLuint tex = texture();
    static unsigned char c0[S * S * 4], c1[S * S * 4], z0[S * S * 4], z1[S * S * 4];
    draw(t, s, false, c0, z0);
    draw(t, s, true, c1, z1);
    size_t drawn = 0;
    for (size_t i = 0; i < sizeof c0; i += 4)
        drawn += c0[i] != 26 || c0[i + 1] != 51 || c0[i + 2] != 77; /* (not the clear color) */
    int bad = 0;
    for (size_t i = 0; i < sizeof c0; i++)
        bad += c0[i] != c1[i];
    if (bad)
        fail_msg("%s: %d color bytes differ between float and double arrays", what, bad);
    if (memcmp(z0, z1, sizeof z0) != 0)
        fail_msg("%s: the depth buffers differ between float and double arrays", what);
    /* the draw drew something (a failed draw on both sides is not a pass) */
    assert_true(drawn > (s->draw == ELEMENTS_SHORT ? 20u : 1000u));
    glDeleteTextures(1, &tex);
    tctx_free(t);
}

static void test_shapes(void **state)
{
    (void)state;
    static const int csize[] = {0, 3, 4}, tsize[] = {0, 2, 4};
    char what[96];
    for (int ci = 0; ci < 3; ci++)
        for (int ti = 0; ti < 3; ti++)
            for (int tx = 0; tx < 2; tx++) {
                const struct setup s = {3, csize[ci], tsize[ti], tx, false, false, true, ARRAYS};
                snprintf(what, sizeof what, "color %d, texcoord %d, texturing %d", csize[ci],
                         tsize[ti], tx);
                compare(&s, what);
            }
}

static void test_draws(void **state)
{
    (void)state;
    static const enum draw d[] = {ARRAYS_FROM, ELEMENTS, ELEMENTS_SHORT};
    static const char *name[] = {"glDrawArrays from 300", "glDrawElements",
                                 "glDrawElements of 60 (no cache)"};
    for (int i = 0; i < 3; i++) {
        const struct setup s = {3, 4, 2, true, false, false, true, d[i]};
        compare(&s, name[i]);
        const struct setup f = {3, 3, 4, true, false, false, false, d[i]};
        compare(&f, name[i]);
    }
}

/* states under which the vertex stage needs more than the one step */
static void test_general_states(void **state)
{
    (void)state;
    const struct setup fog = {3, 3, 2, true, true, false, true, ARRAYS};
    compare(&fog, "fog");
    const struct setup tm = {3, 4, 4, true, false, true, true, ELEMENTS};
    compare(&tm, "texture matrix");
    const struct setup xy = {2, 4, 2, true, false, false, true, ARRAYS};
    compare(&xy, "positions x, y");
    const struct setup xyzw = {4, 4, 2, true, false, false, true, ELEMENTS};
    compare(&xyzw, "positions x, y, z, w");
}

int main(void)
{
    make_vertices();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shapes),
        cmocka_unit_test(test_draws),
        cmocka_unit_test(test_general_states),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
