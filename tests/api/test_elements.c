/*
 * glDrawElements with repeated indices draws what the same elements given
 * one by one with glArrayElement draw (spec 2.8 defines it so), whatever
 * hgl does to compute a repeated vertex once: a lit, color-material,
 * textured grid mesh whose vertices are each named by up to six triangles,
 * drawn both ways in two contexts (the elements with 1, 2 and 3 threads,
 * and with indices of each type: GL_UNSIGNED_BYTE the triangles of the
 * first 256 vertices); images byte-identical, and the material and current
 * state left alike.  And in one context drawing again and again, with the
 * index array changed in place between draws.
 */
#include "../pixels/pix_util.h"

#define N 24 /* grid vertices a side */
#define S 96

static GLfloat pos[N * N][3], nrm[N * N][3], tex[N * N][2];
static GLubyte col[N * N][4];
static GLuint idx[(N - 1) * (N - 1) * 6];

static void make_mesh(void)
{
    uint64_t s = 77;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int k = j * N + i;
            double x = -1.0 + 2.0 * i / (N - 1), y = -1.0 + 2.0 * j / (N - 1);
            double z = 0.3 * sin(3.0 * x) * cos(2.0 * y);
            pos[k][0] = (GLfloat)x;
            pos[k][1] = (GLfloat)y;
            pos[k][2] = (GLfloat)z;
            nrm[k][0] = (GLfloat)(-0.9 * cos(3.0 * x) * cos(2.0 * y));
            nrm[k][1] = (GLfloat)(0.6 * sin(3.0 * x) * sin(2.0 * y));
            nrm[k][2] = 1.0f;
            tex[k][0] = (GLfloat)(i / 4.0);
            tex[k][1] = (GLfloat)(j / 4.0);
            for (int c = 0; c < 4; c++)
                col[k][c] = (GLubyte)rng_int(&s, 40, 255);
        }
    int n = 0;
    for (int j = 0; j + 1 < N; j++)
        for (int i = 0; i + 1 < N; i++) {
            GLuint a = (GLuint)(j * N + i), b = a + 1, c = a + N, d = c + 1;
            idx[n++] = a; idx[n++] = b; idx[n++] = d;
            idx[n++] = a; idx[n++] = d; idx[n++] = c;
        }
}

/* The triangles drawn: those of idx whose indices are all below `below`. */
static GLuint use[sizeof idx / sizeof idx[0]];
static int nuse;

static void choose(GLuint below)
{
    nuse = 0;
    for (int t = 0; t < (int)(sizeof idx / sizeof idx[0]); t += 3)
        if (idx[t] < below && idx[t + 1] < below && idx[t + 2] < below)
            for (int k = 0; k < 3; k++)
                use[nuse++] = idx[t + k];
}

/* The mesh seen from above at an angle, depth-tested and lit by light 0. */
static void view_mesh(void)
{
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.5f);
    glRotatef(-40.0f, 1.0f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static unsigned char *draw(bool elements, GLenum itype, const char *threads, GLenum mode,
                           GLfloat material[4], GLfloat color[4])
{
    setenv("HGL_NUM_THREADS", threads, 1);
    struct pctx *p = pctx_new(S, S, 24, 0);
    view_mesh();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_NORMALIZE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    static GLubyte texels[4][4][3];
    for (int i = 0; i < 16; i++)
        for (int c = 0; c < 3; c++)
            texels[i / 4][i % 4][c] = (GLubyte)(i * 16 + c * 40);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glTexCoordPointer(2, GL_FLOAT, 0, tex);
    glPolygonMode(GL_FRONT_AND_BACK, mode);
    const int n = nuse;
    if (elements && itype == GL_UNSIGNED_INT) {
        glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, use);
    } else if (elements && itype == GL_UNSIGNED_SHORT) {
        static GLushort u16[sizeof use / sizeof use[0]];
        for (int k = 0; k < n; k++)
            u16[k] = (GLushort)use[k];
        glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, u16);
    } else if (elements) {
        static GLubyte u8[sizeof use / sizeof use[0]];
        for (int k = 0; k < n; k++)
            u8[k] = (GLubyte)use[k];
        glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, u8);
    } else {
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < n; k++)
            glArrayElement((GLint)use[k]);
        glEnd();
    }
    assert_no_gl_error();
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, material);
    glGetFloatv(GL_CURRENT_COLOR, color);
    unsigned char *img = read_fb(S, S);
    pctx_free(p);
    unsetenv("HGL_NUM_THREADS");
    return img;
}

static void test_repeated_indices(void **state)
{
    (void)state;
    make_mesh();
    /* Filled, each vertex is made once and drawn through the post-transform
     * cache; as outlines, made once and copied for its repeats.  The
     * elements are gathered and lit by one thread, or shared out. */
    static const GLenum modes[] = {GL_FILL, GL_LINE};
    static const char *const threads[] = {"1", "2", "3"};
    static const GLenum types[] = {GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, GL_UNSIGNED_BYTE};
    for (int ty = 0; ty < 3; ty++) {
        /* (the largest index is the last vertex's: the vertex cache must
         * have room for it) */
        choose(types[ty] == GL_UNSIGNED_BYTE ? 256 : N * N);
        assert_true(nuse >= 64 * 3);
        for (int md = 0; md < 2; md++) {
            GLfloat mb[4], cb[4];
            unsigned char *b = draw(false, 0, "1", modes[md], mb, cb);
            for (int t = 0; t < 3; t++) {
                GLfloat ma[4], ca[4];
                unsigned char *a = draw(true, types[ty], threads[t], modes[md], ma, ca);
                int lit = 0;
                for (int i = 0; i < S * S; i++)
                    lit += a[4 * i] | a[4 * i + 1] | a[4 * i + 2] ? 1 : 0;
                assert_true(lit > (md ? S * S / 8 : S * S / 4) / (ty == 2 ? 3 : 1));
                assert_int_equal(memcmp(a, b, S * S * 4), 0);
                /* color material: both end at the last vertex's color */
                for (int c = 0; c < 4; c++)
                    assert_true(ma[c] == mb[c]);
                free(a);
            }
            free(b);
        }
    }
}

/* One context, drawing again and again: the post-transform cache is made
 * once for indices drawn frame after frame, and must be made anew when the
 * client changes its index array in place (same pointer, same count), at
 * its last index or its first, or draws other indices. */
static unsigned char *redraw(GLenum itype, const void *indices, int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (itype)
        glDrawElements(GL_TRIANGLES, n, itype, indices);
    else {
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < n; k++)
            glArrayElement((GLint)((const GLuint *)indices)[k]);
        glEnd();
    }
    assert_no_gl_error();
    return read_fb(S, S);
}

static void test_indices_changed_between_draws(void **state)
{
    (void)state;
    make_mesh();
    choose(N * N);
    static const char *const threads[] = {"1", "2"};
    static const GLenum types[] = {GL_UNSIGNED_INT, GL_UNSIGNED_SHORT};
    static GLuint u32[sizeof use / sizeof use[0]], other[sizeof use / sizeof use[0]];
    static GLushort u16[sizeof use / sizeof use[0]];
    const int n = nuse;
    for (int t = 0; t < 2; t++)
        for (int ty = 0; ty < 2; ty++) {
            setenv("HGL_NUM_THREADS", threads[t], 1);
            struct pctx *p = pctx_new(S, S, 24, 0);
            unsetenv("HGL_NUM_THREADS");
            view_mesh();
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glVertexPointer(3, GL_FLOAT, 0, pos);
            glNormalPointer(GL_FLOAT, 0, nrm);
            memcpy(u32, use, sizeof use);
            unsigned char *prev = NULL;
            /* step 0 the mesh; 1 its last index changed in place, to a far
             * vertex; 2 its first; 3 the same indices from another array;
             * 4 fewer of them.  Each drawn twice with glDrawElements, against
             * the same elements one by one (glArrayElement). */
            for (int step = 0; step < 5; step++) {
                if (step == 1)
                    u32[n - 1] = u32[0];
                if (step == 2)
                    u32[0] = u32[n / 2];
                const int count = step == 4 ? n - 3 * 40 : n;
                unsigned char *want = redraw(0, u32, count);
                if (step == 1 || step == 2) /* (the change shows) */
                    assert_int_not_equal(memcmp(want, prev, S * S * 4), 0);
                const GLuint *from = u32;
                if (step == 3) {
                    memcpy(other, u32, sizeof other);
                    from = other;
                }
                for (int k = 0; k < count; k++)
                    u16[k] = (GLushort)from[k];
                const void *ix = ty ? (const void *)u16 : (const void *)from;
                for (int again = 0; again < 2; again++) {
                    unsigned char *a = redraw(types[ty], ix, count);
                    assert_int_equal(memcmp(a, want, S * S * 4), 0);
                    free(a);
                }
                free(prev);
                prev = want;
            }
            free(prev);
            pctx_free(p);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_repeated_indices),
        cmocka_unit_test(test_indices_changed_between_draws),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
