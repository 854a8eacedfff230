/*
 * Vertex arrays big enough for hgl's worker threads (README:
 * HGL_NUM_THREADS) to gather the elements and bin the triangles: every
 * draw must give the same color and depth buffers with 1, 2 and 3 threads
 * (spec appendix A, repeatability), and the same as the elements given one
 * by one with glArrayElement between glBegin and glEnd (spec 2.8 defines
 * glDrawArrays and glDrawElements so; filled GL_TRIANGLES there as one
 * three-vertex fan each, which hgl assembles, where it draws independent
 * triangles in batches straight from the vertex sequence).  The current
 * attributes after the draw are checked against what was set before it;
 * the current index, which the index array sets element by element, is
 * the last element's.  Draws longer than 12288 elements of independent
 * primitives go through in pieces (src/api/arrays.c): the arrays scenes
 * here are longer.
 */
#include "api_util.h"

#define S 128
#define NTRI 10000 /* more than one batch of triangles */
#define NV (3 * NTRI)
#define G 48 /* grid vertices a side, for glDrawElements */

static GLfloat pos[NV][3], tex[NV][2], nrm[NV][3];
static GLubyte col[NV][4];
static GLboolean edge[NV];
static GLshort cindex[NV];
static GLuint grid_idx[(G - 1) * (G - 1) * 6];
static GLushort grid_idx16[(G - 1) * (G - 1) * 6];

static unsigned rng = 12345u;
static double frand(void)
{
    return unit_rand(&rng);
}

/* Triangles all over the window at random depths, mostly small (inside a
 * band of rows) and some tall (over several threads' bands). */
static void make_triangles(void)
{
    for (int t = 0; t < NTRI; t++) {
        double cx = frand() * S, cy = frand() * S, z = -frand() * 0.9;
        double size = t % 7 == 0 ? 60.0 : 5.0;
        for (int k = 0; k < 3; k++) {
            int v = 3 * t + k;
            pos[v][0] = (GLfloat)(cx + (frand() - 0.5) * size);
            pos[v][1] = (GLfloat)(cy + (frand() - 0.5) * size);
            pos[v][2] = (GLfloat)z;
            tex[v][0] = (GLfloat)(frand() * 2.0);
            tex[v][1] = (GLfloat)(frand() * 2.0);
            nrm[v][0] = (GLfloat)(frand() - 0.5);
            nrm[v][1] = (GLfloat)(frand() - 0.5);
            nrm[v][2] = 1.0f;
            for (int c = 0; c < 4; c++)
                col[v][c] = (GLubyte)(40 + frand() * 215);
            edge[v] = frand() < 0.6 ? GL_TRUE : GL_FALSE;
            cindex[v] = (GLshort)(frand() * 1000);
        }
    }
    int n = 0;
    for (int j = 0; j + 1 < G; j++)
        for (int i = 0; i + 1 < G; i++) {
            GLuint a = (GLuint)(j * G + i), b = a + 1, c = a + G, d = c + 1;
            grid_idx[n++] = a; grid_idx[n++] = b; grid_idx[n++] = d;
            grid_idx[n++] = a; grid_idx[n++] = d; grid_idx[n++] = c;
        }
    for (int k = 0; k < n; k++)
        grid_idx16[k] = (GLushort)grid_idx[k];
}

enum scene {
    ARRAYS,         /* glDrawArrays: color, texture coordinate and normal arrays */
    ELEMENTS,       /* glDrawElements of a grid, flat: each vertex named up to six times */
    OUTLINES,       /* glPolygonMode GL_LINE: the edge flag array picks the edges */
    INDEX,          /* the index and edge flag arrays, filled */
    LIT_ELEMENTS,   /* lighting with color material (lit by every thread) */
    INDEX_ELEMENTS, /* the index array with glDrawElements (GLushort): no vertex sharing */
    LIT_ARRAYS,     /* lighting with color material, glDrawArrays */
    STRIP,          /* one long GL_TRIANGLE_STRIP (not cut into pieces) */
    NSCENES
};

static const char *const scene_names[NSCENES] = {"arrays", "elements", "outlines", "index",
                                                 "lit_elements", "index_elements", "lit_arrays", "strip"};

struct result {
    unsigned char color[S * S * 4];
    GLuint depth[S * S];
    GLfloat current_color[4], current_texcoord[4], current_normal[3], current_index;
    GLboolean current_edge_flag;
    GLfloat material[4];
};

static void set_threads(const char *v)
{
    if (v)
        setenv("HGL_NUM_THREADS", v, 1);
    else
        unsetenv("HGL_NUM_THREADS");
}

static const GLfloat before_color[4] = {0.25f, 0.5f, 0.75f, 1.0f};
static const GLfloat before_texcoord[4] = {0.125f, 0.375f, 0.0f, 1.0f};
static const GLfloat before_normal[3] = {0.0f, 0.6f, 0.8f};
static const GLfloat before_index = 7.0f;

/* The grid of the glDrawElements scenes reuses the first G * G elements of
 * the arrays, with positions of its own. */
static void set_grid_positions(void)
{
    for (int j = 0; j < G; j++)
        for (int i = 0; i < G; i++) {
            int k = j * G + i;
            pos[k][0] = (GLfloat)(4.0 + i * (S - 8.0) / (G - 1) + (frand() - 0.5));
            pos[k][1] = (GLfloat)(4.0 + j * (S - 8.0) / (G - 1) + (frand() - 0.5));
            pos[k][2] = (GLfloat)(-0.5 + 0.4 * sin(i * 0.3) * cos(j * 0.2));
        }
}

static void draw(enum scene sc, bool immediate, struct result *r)
{
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, S, S);
    ortho_window(S, S);
    glClearColor(0.1f, 0.0f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    static GLubyte texels[4 * 4 * 4];
    for (int i = 0; i < 16; i++)
        for (int c = 0; c < 4; c++)
            texels[4 * i + c] = (GLubyte)(((i + i / 4) & 1) ? 230 - 40 * c : 30 + 50 * c);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    if (sc != OUTLINES)
        glEnable(GL_TEXTURE_2D);

    glColor4fv(before_color);
    glTexCoord4fv(before_texcoord);
    glNormal3fv(before_normal);
    glIndexf(before_index);
    glEdgeFlag(GL_FALSE);

    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glTexCoordPointer(2, GL_FLOAT, 0, tex);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glEdgeFlagPointer(0, edge);
    glIndexPointer(GL_SHORT, 0, cindex);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    if (sc == OUTLINES || sc == INDEX)
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
    if (sc == INDEX || sc == INDEX_ELEMENTS)
        glEnableClientState(GL_INDEX_ARRAY);
    if (sc == OUTLINES)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (sc == ELEMENTS) /* (each triangle the color of its last vertex: the provoking one) */
        glShadeModel(GL_FLAT);
    if (sc == LIT_ELEMENTS || sc == LIT_ARRAYS) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }

    const bool elements = sc == ELEMENTS || sc == LIT_ELEMENTS || sc == INDEX_ELEMENTS;
    const GLsizei count = elements ? (GLsizei)(sizeof grid_idx / sizeof grid_idx[0]) : NV;
    const GLenum mode = sc == STRIP ? GL_TRIANGLE_STRIP : GL_TRIANGLES;
    if (!immediate) {
        if (sc == INDEX_ELEMENTS)
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, grid_idx16);
        else if (sc == ELEMENTS) { /* (in two: each half is one batch, over 1024 vertices) */
            const GLsizei h = count / 6 * 3;
            glDrawElements(GL_TRIANGLES, h, GL_UNSIGNED_INT, grid_idx);
            glDrawElements(GL_TRIANGLES, count - h, GL_UNSIGNED_INT, grid_idx + h);
        } else if (elements)
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, grid_idx);
        else if (sc == LIT_ARRAYS) { /* (in two: the second's first element is not 0) */
            glDrawArrays(mode, 0, 3 * 4001);
            glDrawArrays(mode, 3 * 4001, count - 3 * 4001);
        } else
            glDrawArrays(mode, 0, count);
    } else if (mode == GL_TRIANGLES && sc != OUTLINES) {
        /* each filled triangle a fan of its own, the same triangle with
         * the same provoking vertex (spec 2.6.1): through the assembler,
         * not the batches straight from the sequence that every
         * GL_TRIANGLES draw takes (src/api/draw.c) */
        for (GLsizei k = 0; k + 3 <= count; k += 3) {
            glBegin(GL_TRIANGLE_FAN);
            for (GLsizei v = k; v < k + 3; v++)
                glArrayElement(elements ? (GLint)grid_idx[v] : v);
            glEnd();
        }
    } else {
        glBegin(mode);
        for (GLsizei k = 0; k < count; k++)
            glArrayElement(elements ? (GLint)grid_idx[k] : k);
        glEnd();
    }
    assert_int_equal(glGetError(), GL_NO_ERROR);

    pack_defaults();
    glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, r->color);
    glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, r->depth);
    glGetFloatv(GL_CURRENT_COLOR, r->current_color);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, r->current_texcoord);
    glGetFloatv(GL_CURRENT_NORMAL, r->current_normal);
    glGetFloatv(GL_CURRENT_INDEX, &r->current_index);
    glGetBooleanv(GL_EDGE_FLAG, &r->current_edge_flag);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, r->material);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    tctx_free(t);
}

static int pixels_differing(const struct result *a, const struct result *b)
{
    int diff = 0;
    for (int i = 0; i < S * S; i++)
        diff += memcmp(a->color + 4 * i, b->color + 4 * i, 4) != 0 || a->depth[i] != b->depth[i];
    return diff;
}

static struct result res[NSCENES][4]; /* 1, 2, 3 threads; immediate at 1 */

static int setup(void **state)
{
    (void)state;
    make_triangles();
    return 0;
}

static void run_scene(enum scene sc)
{
    const char *old = getenv("HGL_NUM_THREADS");
    char saved[32] = "";
    if (old)
        snprintf(saved, sizeof saved, "%s", old);
    static const char *const counts[3] = {"1", "2", "3"};
    for (int k = 0; k < 4; k++) {
        set_threads(counts[k < 3 ? k : 0]);
        draw(sc, k == 3, &res[sc][k]);
    }
    set_threads(old ? saved : NULL);

    const struct result *one = &res[sc][0];
    for (int k = 1; k < 4; k++) {
        int diff = pixels_differing(one, &res[sc][k]);
        if (diff)
            fail_msg("%s: %d pixels differ between 1 thread and %s", scene_names[sc], diff,
                     k == 3 ? "glArrayElement" : counts[k]);
    }
    int drawn = 0;
    for (int i = 0; i < S * S; i++)
        drawn += one->depth[i] != 0xFFFFFFFFu;
    assert_true(drawn > S * S / (sc == OUTLINES ? 4 : 2));

    /* The draws leave the current attributes as they were (the index array
     * aside), whatever the thread count. */
    for (int k = 0; k < 3; k++) {
        const struct result *r = &res[sc][k];
        assert_memory_equal(r->current_color, before_color, sizeof before_color);
        assert_memory_equal(r->current_texcoord, before_texcoord, sizeof before_texcoord);
        assert_memory_equal(r->current_normal, before_normal, sizeof before_normal);
        assert_int_equal(r->current_edge_flag, GL_FALSE);
        const GLuint last = grid_idx[sizeof grid_idx / sizeof grid_idx[0] - 1];
        assert_true(r->current_index == (sc == INDEX            ? (GLfloat)cindex[NV - 1]
                                         : sc == INDEX_ELEMENTS ? (GLfloat)cindex[last]
                                                                : before_index));
        assert_memory_equal(r->material, one->material, sizeof r->material);
    }
    /* color material: the material is the last element's color */
    if (sc == LIT_ELEMENTS || sc == LIT_ARRAYS) {
        GLuint last = sc == LIT_ARRAYS ? NV - 1 : grid_idx[sizeof grid_idx / sizeof grid_idx[0] - 1];
        for (int c = 0; c < 4; c++)
            assert_true(fabsf(one->material[c] - col[last][c] / 255.0f) < 1e-6f);
    }
}

static void test_index_elements(void **state)
{
    (void)state;
    run_scene(INDEX_ELEMENTS);
}

static void test_lit_arrays(void **state)
{
    (void)state;
    run_scene(LIT_ARRAYS);
}

/* The strip's positions: two layers of NV / 2 vertices, the second nearer,
 * each a serpentine of triangles in rows 2 pixels high over the window,
 * side by side, each pair of them over a column of pixel centres: a
 * triangle lost or drawn twice shows. */
static void set_strip_positions(void)
{
    const int per_layer = NV / 2, pairs_per_row = 118;
    for (int k = 0; k < NV; k++) {
        const int layer = k / per_layer, j = k % per_layer, p = j / 2;
        const int row = p / pairs_per_row, column = p % pairs_per_row;
        pos[k][0] = (GLfloat)(column * (double)S / (pairs_per_row - 1));
        pos[k][1] = (GLfloat)(row * 2 + (j % 2 ? 2 : 0) + 0.3 * layer);
        pos[k][2] = layer ? -0.6f : -0.2f;
    }
}

static void test_strip(void **state)
{
    (void)state;
    static GLfloat saved[NV][3];
    memcpy(saved, pos, sizeof pos);
    set_strip_positions();
    run_scene(STRIP);
    memcpy(pos, saved, sizeof pos);
}

static void test_draw_arrays(void **state)
{
    (void)state;
    run_scene(ARRAYS);
}

static void test_draw_elements(void **state)
{
    (void)state;
    set_grid_positions();
    run_scene(ELEMENTS);
}

static void test_outlines_edge_flags(void **state)
{
    (void)state;
    run_scene(OUTLINES);
}

static void test_index_array(void **state)
{
    (void)state;
    run_scene(INDEX);
}

static void test_lit_elements(void **state)
{
    (void)state;
    set_grid_positions();
    run_scene(LIT_ELEMENTS);
}

/* Feedback (spec 5.3) of a big glDrawArrays: the same buffer whatever the
 * thread count, and the same as glArrayElement's. */
static void test_feedback(void **state)
{
    (void)state;
    enum { NF = 1200, CAP = NF / 3 * (2 + 9 * 7) + 16 }; /* clipped: up to 9 vertices */
    static GLfloat fb[4][CAP];
    GLint used[4];
    const char *old = getenv("HGL_NUM_THREADS");
    char saved[32] = "";
    if (old)
        snprintf(saved, sizeof saved, "%s", old);
    static const char *const counts[3] = {"1", "2", "3"};
    for (int k = 0; k < 4; k++) {
        set_threads(counts[k < 3 ? k : 0]);
        struct tctx *t = tctx_new(OSMESA_RGBA, 24, S, S);
        ortho_window(S, S);
        glFeedbackBuffer(CAP, GL_3D_COLOR, fb[k]);
        glRenderMode(GL_FEEDBACK);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        if (k < 3) {
            glDrawArrays(GL_TRIANGLES, 0, NF);
        } else {
            glBegin(GL_TRIANGLES);
            for (int i = 0; i < NF; i++)
                glArrayElement(i);
            glEnd();
        }
        used[k] = glRenderMode(GL_RENDER);
        assert_int_equal(glGetError(), GL_NO_ERROR);
        tctx_free(t);
    }
    set_threads(old ? saved : NULL);
    assert_true(used[0] > NF); /* most triangles are in the window */
    for (int k = 1; k < 4; k++) {
        assert_int_equal(used[k], used[0]);
        assert_memory_equal(fb[k], fb[0], (size_t)used[0] * sizeof fb[0][0]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_draw_arrays),
        cmocka_unit_test(test_draw_elements),
        cmocka_unit_test(test_outlines_edge_flags),
        cmocka_unit_test(test_index_array),
        cmocka_unit_test(test_lit_elements),
        cmocka_unit_test(test_index_elements),
        cmocka_unit_test(test_lit_arrays),
        cmocka_unit_test(test_strip),
        cmocka_unit_test(test_feedback),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
