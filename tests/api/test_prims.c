/*
 * test_prims.c -- primitive assembly, flat shading and vertex arrays
 * (GL 1.1 spec 2.6.1, 2.8, 2.13.7 and table 2.7 of provoking vertices).
 *
 * An orthographic projection maps object (x, y) to window (x, y) exactly.
 * The test keeps its own model of every primitive as convex polygons with
 * the color flat shading gives them: the provoking vertex per the spec's
 * table (one-based: independent triangle i -> 3i, strip and fan -> i+2,
 * independent quad -> 4i, quad strip -> 2i+2, polygon -> 1), each vertex
 * with its own color.  A pixel is checked when its centre is clearly
 * inside one polygon or clearly outside all of them (1e-6 from every edge);
 * centres on an edge are left to the rasterization rules.
 *
 * Vertex arrays: glDrawArrays, glDrawElements (three index types) and
 * glArrayElement must draw exactly what the equivalent immediate-mode
 * sequence draws (the spec defines them by that sequence), so whole
 * framebuffers (color and depth) are compared byte for byte; every vertex
 * and color type and strided arrays are covered; colors from arrays
 * follow the conversions of table 2.6, computed here.
 */
#include "api_util.h"

#define W 64
#define H 64

static int setup(void **state)
{
    *state = tctx_new(OSMESA_RGBA, 24, W, H);
    ortho_window(W, H);
    return 0;
}

static int teardown(void **state)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    tctx_free(*state);
    return 0;
}

/* ---- the model ---------------------------------------------------------- */

#define MAX_SHAPES 32

struct shape {
    double v[8][2];
    int n;
    uint8_t color[4];
    bool drawn; /* false: culled, or incomplete -- must not appear */
};

static struct shape g_shapes[MAX_SHAPES];
static int g_nshapes;
static const uint8_t bgc[4] = {0, 0, 0, 0};

static void model_reset(void)
{
    g_nshapes = 0;
}

static void model_add(const double (*v)[2], int n, const uint8_t color[4], bool drawn)
{
    assert_true(g_nshapes < MAX_SHAPES);
    struct shape *s = &g_shapes[g_nshapes++];
    for (int i = 0; i < n; i++) {
        s->v[i][0] = v[i][0];
        s->v[i][1] = v[i][1];
    }
    s->n = n;
    memcpy(s->color, color, 4);
    s->drawn = drawn;
    /* The model is only meaningful for convex shapes: check that. */
    double sign = 0;
    for (int i = 0; i < n; i++) {
        const double *a = v[i], *b = v[(i + 1) % n], *c = v[(i + 2) % n];
        double cr = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
        assert_true(cr != 0.0);
        if (sign == 0)
            sign = cr;
        assert_true((cr > 0) == (sign > 0));
    }
}

/* Compare the color buffer with the model; returns the number of pixels
 * checked (so a test can insist that it checked something). */
static int model_check(const char *what)
{
    static unsigned char fb[W * H * 4];
    pack_defaults();
    read_rgba(W, H, fb);
    int checked = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *want = bgc;
            bool ambiguous = false;
            for (int s = 0; s < g_nshapes && !ambiguous; s++) {
                int k = poly_classify((const double (*)[2])g_shapes[s].v, g_shapes[s].n,
                                      x + 0.5, y + 0.5, 1e-6);
                if (k == 0)
                    ambiguous = true;
                else if (k > 0 && g_shapes[s].drawn)
                    want = g_shapes[s].color;
            }
            if (ambiguous)
                continue;
            const unsigned char *got = fb + 4 * (y * W + x);
            CHECK_MSG(memcmp(got, want, 4) == 0,
                      "%s: pixel (%d,%d) = (%d,%d,%d,%d), want (%d,%d,%d,%d)", what, x, y,
                      got[0], got[1], got[2], got[3], want[0], want[1], want[2], want[3]);
            checked++;
        }
    return checked;
}

/* Distinct colors per vertex index. */
static void vcolor(int i, uint8_t c[4])
{
    c[0] = (uint8_t)(17 + 41 * i);
    c[1] = (uint8_t)(250 - 29 * i);
    c[2] = (uint8_t)(60 + 83 * i);
    c[3] = (uint8_t)(255 - 7 * i);
}

static void clear_bg(void)
{
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Submit n vertices of mode with per-vertex colors vcolor(i). */
static void submit(GLenum mode, const double (*v)[2], int n)
{
    glBegin(mode);
    for (int i = 0; i < n; i++) {
        uint8_t c[4];
        vcolor(i, c);
        glColor4ub(c[0], c[1], c[2], c[3]);
        glVertex2d(v[i][0], v[i][1]);
    }
    glEnd();
    ASSERT_GL_OK();
}

/* ---- layouts ------------------------------------------------------------ */

static const double tri_v[][2] = {
    {4, 4},   {28, 6},  {10, 30}, /* T0 */
    {34, 4},  {60, 10}, {40, 28}, /* T1 */
    {6, 36},  {30, 40}, {14, 60}, /* T2 */
    {40, 40}, {60, 60},           /* incomplete: ignored */
};

/* Zig-zag strip; the first triangle is counter-clockwise. */
static const double strip_v[][2] = {{4, 40}, {8, 8},  {18, 44}, {24, 6},
                                    {34, 42}, {40, 10}, {50, 46}, {58, 4}};

static const double fan_v[][2] = {{32, 32}, {56, 32}, {47, 50}, {28, 56},
                                  {9, 40},  {14, 14}, {38, 9}};

static const double quad_v[][2] = {
    {4, 4},   {28, 4},  {28, 28}, {4, 28},  /* Q0 */
    {36, 6},  {60, 4},  {58, 30}, {38, 26}, /* Q1 */
    {8, 36},  {30, 38}, {26, 60}, {6, 56},  /* Q2 */
    {40, 40}, {60, 40}, {50, 60},           /* incomplete */
};

/* Quad strip: top, bottom pairs, so that each quad is counter-clockwise. */
static const double qstrip_v[][2] = {{6, 30},  {4, 6},  {18, 34}, {20, 4}, {38, 28},
                                     {36, 8},  {60, 32}, {58, 4}, {40, 60}};

static const double poly_v[][2] = {{12, 20}, {40, 8}, {56, 24}, {54, 44}, {30, 58}, {10, 42}};

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* Model of one primitive of n vertices with flat shading; `drawn` applies
 * to every complete polygon (culling tests pass false). */
static void model_prim(GLenum mode, const double (*v)[2], int n, bool drawn)
{
    uint8_t c[4];
    double t[8][2];
    switch (mode) {
    case GL_TRIANGLES:
        for (int i = 0; i + 3 <= n; i += 3) {
            vcolor(i + 2, c);
            model_add(v + i, 3, c, drawn);
        }
        break;
    case GL_TRIANGLE_STRIP:
        for (int i = 0; i + 3 <= n; i++) {
            vcolor(i + 2, c);
            model_add(v + i, 3, c, drawn);
        }
        break;
    case GL_TRIANGLE_FAN:
        for (int i = 1; i + 2 <= n; i++) {
            memcpy(t[0], v[0], sizeof t[0]);
            memcpy(t[1], v[i], sizeof t[1]);
            memcpy(t[2], v[i + 1], sizeof t[2]);
            vcolor(i + 1, c);
            model_add((const double (*)[2])t, 3, c, drawn);
        }
        break;
    case GL_QUADS:
        for (int i = 0; i + 4 <= n; i += 4) {
            vcolor(i + 3, c);
            model_add(v + i, 4, c, drawn);
        }
        break;
    case GL_QUAD_STRIP:
        for (int i = 0; i + 4 <= n; i += 2) {
            memcpy(t[0], v[i], sizeof t[0]);
            memcpy(t[1], v[i + 1], sizeof t[1]);
            memcpy(t[2], v[i + 3], sizeof t[2]);
            memcpy(t[3], v[i + 2], sizeof t[3]);
            vcolor(i + 3, c);
            model_add((const double (*)[2])t, 4, c, drawn);
        }
        break;
    default: /* GL_POLYGON */
        if (n >= 3) {
            vcolor(0, c);
            model_add(v, n, c, drawn);
        }
        break;
    }
}

struct layout {
    GLenum mode;
    const double (*v)[2];
    int n;
    const char *name;
};

static const struct layout layouts[] = {
    {GL_TRIANGLES, tri_v, N_OF(tri_v), "GL_TRIANGLES"},
    {GL_TRIANGLE_STRIP, strip_v, N_OF(strip_v), "GL_TRIANGLE_STRIP"},
    {GL_TRIANGLE_FAN, fan_v, N_OF(fan_v), "GL_TRIANGLE_FAN"},
    {GL_QUADS, quad_v, N_OF(quad_v), "GL_QUADS"},
    {GL_QUAD_STRIP, qstrip_v, N_OF(qstrip_v), "GL_QUAD_STRIP"},
    {GL_POLYGON, poly_v, N_OF(poly_v), "GL_POLYGON"},
};

/* ---- flat shading and assembly ------------------------------------------ */

static void test_flat_provoking_vertex(void **state)
{
    (void)state;
    glShadeModel(GL_FLAT);
    for (size_t l = 0; l < sizeof layouts / sizeof layouts[0]; l++) {
        clear_bg();
        submit(layouts[l].mode, layouts[l].v, layouts[l].n);
        model_reset();
        model_prim(layouts[l].mode, layouts[l].v, layouts[l].n, true);
        int checked = model_check(layouts[l].name);
        assert_true(checked > W * H / 2);
    }
}

/* Every triangle of a counter-clockwise strip, fan, quad, quad strip and
 * polygon is front-facing: culling keeps or removes all of them. */
static void test_culling_and_strip_winding(void **state)
{
    (void)state;
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    struct {
        GLenum front, cull;
        bool drawn;
    } cases[] = {
        {GL_CCW, GL_BACK, true},           {GL_CCW, GL_FRONT, false},
        {GL_CCW, GL_FRONT_AND_BACK, false}, {GL_CW, GL_BACK, false},
        {GL_CW, GL_FRONT, true},           {GL_CW, GL_FRONT_AND_BACK, false},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
        for (size_t l = 0; l < sizeof layouts / sizeof layouts[0]; l++) {
            glFrontFace(cases[c].front);
            glCullFace(cases[c].cull);
            clear_bg();
            submit(layouts[l].mode, layouts[l].v, layouts[l].n);
            model_reset();
            model_prim(layouts[l].mode, layouts[l].v, layouts[l].n, cases[c].drawn);
            model_check(layouts[l].name);
        }
    /* A strip that starts clockwise is all back-facing. */
    double rev[N_OF(strip_v)][2];
    for (int i = 0; i < N_OF(strip_v); i++) {
        int j = i ^ 1; /* swap each pair */
        rev[i][0] = strip_v[j][0];
        rev[i][1] = strip_v[j][1];
    }
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    clear_bg();
    submit(GL_TRIANGLE_STRIP, (const double (*)[2])rev, N_OF(rev));
    model_reset();
    model_prim(GL_TRIANGLE_STRIP, (const double (*)[2])rev, N_OF(rev), false);
    model_check("clockwise strip, back culled");
    glCullFace(GL_FRONT);
    clear_bg();
    submit(GL_TRIANGLE_STRIP, (const double (*)[2])rev, N_OF(rev));
    model_reset();
    model_prim(GL_TRIANGLE_STRIP, (const double (*)[2])rev, N_OF(rev), true);
    model_check("clockwise strip, front culled");
    glDisable(GL_CULL_FACE);
}

static void test_incomplete_primitives(void **state)
{
    (void)state;
    glShadeModel(GL_FLAT);
    struct {
        GLenum mode;
        const double (*v)[2];
        int n;
    } cases[] = {
        {GL_TRIANGLES, tri_v, 1},       {GL_TRIANGLES, tri_v, 2},
        {GL_TRIANGLES, tri_v, 4},       {GL_TRIANGLES, tri_v, 5},
        {GL_TRIANGLES, tri_v, 8},       {GL_TRIANGLE_STRIP, strip_v, 2},
        {GL_TRIANGLE_STRIP, strip_v, 1}, {GL_TRIANGLE_FAN, fan_v, 2},
        {GL_QUADS, quad_v, 3},          {GL_QUADS, quad_v, 5},
        {GL_QUADS, quad_v, 7},          {GL_QUADS, quad_v, 11},
        {GL_QUAD_STRIP, qstrip_v, 3},   {GL_QUAD_STRIP, qstrip_v, 5},
        {GL_QUAD_STRIP, qstrip_v, 2},   {GL_POLYGON, poly_v, 2},
        {GL_POLYGON, poly_v, 1},        {GL_TRIANGLES, tri_v, 0},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        clear_bg();
        /* A complete primitive first, so that left-over vertices of it
         * would show if they leaked into the incomplete one. */
        glColor4ub(1, 2, 3, 4);
        glBegin(GL_TRIANGLES);
        glVertex2i(-10, -10);
        glVertex2i(-5, -10);
        glVertex2i(-10, -5);
        glVertex2i(30, 30);
        glVertex2i(34, 30);
        glVertex2i(32, 34);
        glEnd();
        clear_bg();
        submit(cases[c].mode, cases[c].v, cases[c].n);
        model_reset();
        /* Complete primitives are drawn; the model also lists the shape the
         * left-over vertices would make, as not drawn. */
        model_prim(cases[c].mode, cases[c].v, cases[c].n, true);
        char what[64];
        snprintf(what, sizeof what, "mode 0x%x with %d vertices", cases[c].mode, cases[c].n);
        model_check(what);
        /* The same through glDrawArrays. */
        float va[16 * 2];
        uint8_t ca[16 * 4];
        for (int i = 0; i < cases[c].n; i++) {
            va[2 * i] = (float)cases[c].v[i][0];
            va[2 * i + 1] = (float)cases[c].v[i][1];
            vcolor(i, ca + 4 * i);
        }
        glVertexPointer(2, GL_FLOAT, 0, va);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, ca);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        clear_bg();
        glDrawArrays(cases[c].mode, 0, cases[c].n);
        ASSERT_GL_OK();
        model_check(what);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    }
}

/* Triangle v in colors c, smooth, against the barycentric combination of
 * the colors at each pixel centre it covers. */
static void check_smooth_triangle(const double v[3][2], const uint8_t c[3][4], const char *what)
{
    clear_bg();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) {
        glColor4ubv(c[i]);
        glVertex2dv(v[i]);
    }
    glEnd();
    static unsigned char fb[W * H * 4];
    read_rgba(W, H, fb);
    double det = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) -
                 (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
    int checked = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double px = x + 0.5, py = y + 0.5;
            int k = poly_classify(v, 3, px, py, 1e-6);
            if (k <= 0)
                continue;
            double b1 = ((px - v[0][0]) * (v[2][1] - v[0][1]) - (v[2][0] - v[0][0]) * (py - v[0][1])) / det;
            double b2 = ((v[1][0] - v[0][0]) * (py - v[0][1]) - (px - v[0][0]) * (v[1][1] - v[0][1])) / det;
            double b0 = 1.0 - b1 - b2;
            for (int ch = 0; ch < 4; ch++) {
                double f = (b0 * c[0][ch] + b1 * c[1][ch] + b2 * c[2][ch]) / 255.0;
                int lo, hi;
                unorm8_range(f, 0.01, &lo, &hi);
                int got = fb[4 * (y * W + x) + ch];
                /* One unit of slack for the float arithmetic in between. */
                CHECK_MSG(got >= lo - 1 && got <= hi + 1,
                          "%s: smooth (%d,%d) channel %d = %d, want [%d, %d]", what, x, y, ch, got, lo, hi);
            }
            checked++;
        }
    assert_true(checked > 500);
}

static void test_smooth_shading(void **state)
{
    (void)state;
    glShadeModel(GL_SMOOTH);
    const double v[3][2] = {{3, 5}, {61, 12}, {20, 60}};
    const uint8_t c[3][4] = {{255, 0, 0, 255}, {0, 255, 0, 128}, {0, 0, 255, 0}};
    check_smooth_triangle(v, c, "three colors");
    /* At the vertices' own pixels the color is nearly the vertex color. */
    unsigned char p[4];
    read_pixel(4, 6, p);
    assert_true(p[0] > 230 && p[1] < 25 && p[2] < 25);
    /* two of the three colors equal, the odd one at each vertex (three
     * equal colors take the flat path: these must not), and all three */
    for (int odd = 0; odd < 4; odd++) {
        uint8_t e[3][4];
        for (int i = 0; i < 3; i++)
            memcpy(e[i], i == odd ? c[2] : c[0], sizeof e[i]);
        char what[32];
        snprintf(what, sizeof what, odd < 3 ? "odd color at vertex %d" : "three equal colors", odd);
        check_smooth_triangle(v, (const uint8_t(*)[4])e, what);
    }
}

/* ---- vertex arrays versus immediate mode ---------------------------------- */

#define NV 60

static float g_pos[NV][3];
static float g_col[NV][4];

static void make_geometry(unsigned seed)
{
    unsigned s = seed;
    for (int i = 0; i < NV; i++) {
        for (int k = 0; k < 3; k++) {
            s = s * 1103515245u + 12345u;
            double r = (double)((s >> 8) & 0xFFFF) / 65535.0;
            g_pos[i][k] = k < 2 ? (float)(-8.0 + 80.0 * r) : (float)(-0.9 + 1.8 * r);
        }
        for (int k = 0; k < 4; k++) {
            s = s * 1103515245u + 12345u;
            g_col[i][k] = (float)((double)((s >> 8) & 0xFFFF) / 65535.0);
        }
    }
}

static unsigned char g_ref_color[W * H * 4], g_got_color[W * H * 4];
static GLuint g_ref_depth[W * H], g_got_depth[W * H];

static void grab(unsigned char *color, GLuint *depth)
{
    pack_defaults();
    read_rgba(W, H, color);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    ASSERT_GL_OK();
}

static void compare_with_ref(const char *what)
{
    grab(g_got_color, g_got_depth);
    int diff = 0, first = -1;
    for (int i = 0; i < W * H; i++)
        if (memcmp(g_ref_color + 4 * i, g_got_color + 4 * i, 4) != 0 ||
            g_ref_depth[i] != g_got_depth[i]) {
            if (first < 0)
                first = i;
            diff++;
        }
    CHECK_MSG(diff == 0, "%s: %d pixels differ from immediate mode, first at (%d,%d)", what,
              diff, first % W, first / W);
}

/* The framebuffer must show a real picture, not just the clear color. */
static void assert_ref_nontrivial(void)
{
    int drawn = 0;
    static const unsigned char zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < W * H; i++)
        if (g_ref_depth[i] != 0xFFFFFFFFu || memcmp(g_ref_color + 4 * i, zero, 4) != 0)
            drawn++;
    assert_true(drawn > 100);
}

static const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                               GL_QUADS,     GL_QUAD_STRIP,     GL_POLYGON};

static void test_arrays_match_immediate(void **state)
{
    (void)state;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    make_geometry(42);
    /* Storage for glDrawArrays with a nonzero first, and a shuffled copy
     * for glDrawElements. */
    enum { OFF = 5 };
    static float pos_off[NV + OFF][3], col_off[NV + OFF][4];
    static float pos_sh[NV][3], col_sh[NV][4];
    static GLubyte idx_ub[NV];
    static GLushort idx_us[NV];
    static GLuint idx_ui[NV];
    memset(pos_off, 0, sizeof pos_off);
    memset(col_off, 0, sizeof col_off);
    memcpy(pos_off + OFF, g_pos, sizeof g_pos);
    memcpy(col_off + OFF, g_col, sizeof g_col);
    for (int i = 0; i < NV; i++) {
        int j = (i * 37 + 11) % NV; /* 37 is prime to 60: a permutation */
        memcpy(pos_sh[j], g_pos[i], sizeof pos_sh[j]);
        memcpy(col_sh[j], g_col[i], sizeof col_sh[j]);
        idx_ub[i] = (GLubyte)j;
        idx_us[i] = (GLushort)j;
        idx_ui[i] = (GLuint)j;
    }
    for (int sm = 0; sm < 2; sm++) {
        glShadeModel(sm ? GL_SMOOTH : GL_FLAT);
        for (size_t m = 0; m < sizeof modes / sizeof modes[0]; m++) {
            GLenum mode = modes[m];
            char what[96];
            /* Reference: immediate mode. */
            clear_bg();
            glBegin(mode);
            for (int i = 0; i < NV; i++) {
                glColor4fv(g_col[i]);
                glVertex3fv(g_pos[i]);
            }
            glEnd();
            grab(g_ref_color, g_ref_depth);
            assert_ref_nontrivial();

            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);

            glVertexPointer(3, GL_FLOAT, 0, g_pos);
            glColorPointer(4, GL_FLOAT, 0, g_col);
            clear_bg();
            glDrawArrays(mode, 0, NV);
            snprintf(what, sizeof what, "glDrawArrays mode 0x%x %s", mode, sm ? "smooth" : "flat");
            compare_with_ref(what);

            glVertexPointer(3, GL_FLOAT, 0, pos_off);
            glColorPointer(4, GL_FLOAT, 0, col_off);
            clear_bg();
            glDrawArrays(mode, OFF, NV);
            snprintf(what, sizeof what, "glDrawArrays(first %d) mode 0x%x", OFF, mode);
            compare_with_ref(what);

            glVertexPointer(3, GL_FLOAT, 0, pos_sh);
            glColorPointer(4, GL_FLOAT, 0, col_sh);
            clear_bg();
            glDrawElements(mode, NV, GL_UNSIGNED_BYTE, idx_ub);
            snprintf(what, sizeof what, "glDrawElements(ubyte) mode 0x%x", mode);
            compare_with_ref(what);
            clear_bg();
            glDrawElements(mode, NV, GL_UNSIGNED_SHORT, idx_us);
            snprintf(what, sizeof what, "glDrawElements(ushort) mode 0x%x", mode);
            compare_with_ref(what);
            clear_bg();
            glDrawElements(mode, NV, GL_UNSIGNED_INT, idx_ui);
            snprintf(what, sizeof what, "glDrawElements(uint) mode 0x%x", mode);
            compare_with_ref(what);

            clear_bg();
            glBegin(mode);
            for (int i = 0; i < NV; i++)
                glArrayElement((GLint)idx_ui[i]);
            glEnd();
            snprintf(what, sizeof what, "glArrayElement mode 0x%x", mode);
            compare_with_ref(what);

            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
        }
    }
    glDisable(GL_DEPTH_TEST);
}

/* Integer grid positions in every vertex type and size, against glVertex
 * of the same type. */
static void test_vertex_types_and_sizes(void **state)
{
    (void)state;
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    enum { N = 24 };
    static int pi[N][4];
    static float colors[N][4];
    for (int i = 0; i < N; i++) {
        pi[i][0] = (i * 23 + 5) % 70 - 3;
        pi[i][1] = (i * 41 + 9) % 68 - 2;
        pi[i][2] = 0; /* z in {-1, 0}: integer too */
        if (i % 3 == 1)
            pi[i][2] = -1 + (i % 2);
        pi[i][3] = 1;
        for (int k = 0; k < 4; k++)
            colors[i][k] = (float)(((i * 7 + k * 13) % 16) / 15.0);
    }
    static GLshort ps[N * 4];
    static GLint pn[N * 4];
    static GLfloat pf[N * 4];
    static GLdouble pd[N * 4];
    for (int size = 2; size <= 4; size++) {
        for (int i = 0; i < N; i++)
            for (int k = 0; k < size; k++) {
                ps[i * size + k] = (GLshort)pi[i][k];
                pn[i * size + k] = pi[i][k];
                pf[i * size + k] = (GLfloat)pi[i][k];
                pd[i * size + k] = pi[i][k];
            }
        /* Reference: glVertex{2,3,4}f. */
        clear_bg();
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N; i++) {
            glColor4fv(colors[i]);
            if (size == 2)
                glVertex2f((float)pi[i][0], (float)pi[i][1]);
            else if (size == 3)
                glVertex3f((float)pi[i][0], (float)pi[i][1], (float)pi[i][2]);
            else
                glVertex4f((float)pi[i][0], (float)pi[i][1], (float)pi[i][2], 1.0f);
        }
        glEnd();
        grab(g_ref_color, g_ref_depth);
        assert_ref_nontrivial();

        /* Immediate mode in the other types, scalar and vector forms. */
        for (int form = 0; form < 6; form++) {
            clear_bg();
            glBegin(GL_TRIANGLES);
            for (int i = 0; i < N; i++) {
                glColor4fv(colors[i]);
                const GLshort *s = ps + i * size;
                const GLint *n = pn + i * size;
                const GLdouble *d = pd + i * size;
                switch (form * 3 + size - 2) {
                case 0: glVertex2s(s[0], s[1]); break;
                case 1: glVertex3s(s[0], s[1], s[2]); break;
                case 2: glVertex4s(s[0], s[1], s[2], s[3]); break;
                case 3: glVertex2sv(s); break;
                case 4: glVertex3sv(s); break;
                case 5: glVertex4sv(s); break;
                case 6: glVertex2i(n[0], n[1]); break;
                case 7: glVertex3i(n[0], n[1], n[2]); break;
                case 8: glVertex4i(n[0], n[1], n[2], n[3]); break;
                case 9: glVertex2iv(n); break;
                case 10: glVertex3iv(n); break;
                case 11: glVertex4iv(n); break;
                case 12: glVertex2d(d[0], d[1]); break;
                case 13: glVertex3d(d[0], d[1], d[2]); break;
                case 14: glVertex4d(d[0], d[1], d[2], d[3]); break;
                case 15: glVertex2dv(d); break;
                case 16: glVertex3dv(d); break;
                default: glVertex4dv(d); break;
                }
            }
            glEnd();
            char what[64];
            snprintf(what, sizeof what, "glVertex form %d size %d", form, size);
            compare_with_ref(what);
        }
        /* And the float vector forms. */
        clear_bg();
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N; i++) {
            glColor4fv(colors[i]);
            if (size == 2)
                glVertex2fv(pf + i * 2);
            else if (size == 3)
                glVertex3fv(pf + i * 3);
            else
                glVertex4fv(pf + i * 4);
        }
        glEnd();
        compare_with_ref("glVertex*fv");

        /* Arrays of every vertex type. */
        struct {
            GLenum type;
            const void *p;
        } arrs[] = {{GL_SHORT, ps}, {GL_INT, pn}, {GL_FLOAT, pf}, {GL_DOUBLE, pd}};
        glColorPointer(4, GL_FLOAT, 0, colors);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        for (int a = 0; a < 4; a++) {
            glVertexPointer(size, arrs[a].type, 0, arrs[a].p);
            clear_bg();
            glDrawArrays(GL_TRIANGLES, 0, N);
            char what[64];
            snprintf(what, sizeof what, "vertex array type 0x%x size %d", arrs[a].type, size);
            compare_with_ref(what);
        }
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    }
    glDisable(GL_DEPTH_TEST);
}

static void test_strides(void **state)
{
    (void)state;
    glShadeModel(GL_SMOOTH);
    make_geometry(7);
    enum { N = 30 };
    /* Interleaved records: float position, a pad byte, ubyte color. */
    struct rec {
        GLfloat pos[3];
        GLubyte pad;
        GLubyte col[4];
        GLubyte pad2[3];
    };
    static struct rec recs[N];
    static GLubyte colub[N][4];
    for (int i = 0; i < N; i++) {
        memcpy(recs[i].pos, g_pos[i], sizeof recs[i].pos);
        recs[i].pad = 0xEE;
        for (int k = 0; k < 4; k++)
            colub[i][k] = recs[i].col[k] = (GLubyte)(g_col[i][k] * 255.0f);
        memset(recs[i].pad2, 0xDD, sizeof recs[i].pad2);
    }
    clear_bg();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < N; i++) {
        glColor4ubv(colub[i]);
        glVertex3fv(g_pos[i]);
    }
    glEnd();
    grab(g_ref_color, g_ref_depth);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, (GLsizei)sizeof(struct rec), recs[0].pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, (GLsizei)sizeof(struct rec), recs[0].col);
    clear_bg();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, N);
    compare_with_ref("interleaved records");
    /* Explicit strides on separate arrays: every third short, doubles with
     * gaps, colors as 3-component ushort with padding. */
    static GLshort sp[N * 6];
    static GLushort uc[N * 5];
    static GLubyte colub3[N][3];
    for (int i = 0; i < N; i++) {
        sp[i * 6] = (GLshort)((i * 13) % 64);
        sp[i * 6 + 1] = (GLshort)((i * 29 + 3) % 64);
        sp[i * 6 + 2] = 0x7777;
        for (int k = 0; k < 3; k++) {
            colub3[i][k] = (GLubyte)((i * 31 + k * 70) & 255);
            uc[i * 5 + k] = (GLushort)(colub3[i][k] * 257); /* the same color exactly */
        }
        uc[i * 5 + 3] = uc[i * 5 + 4] = 0x1234;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    clear_bg();
    glBegin(GL_TRIANGLE_FAN);
    for (int i = 0; i < N; i++) {
        glColor3usv(uc + i * 5);
        glVertex2s(sp[i * 6], sp[i * 6 + 1]);
    }
    glEnd();
    grab(g_ref_color, g_ref_depth);
    assert_ref_nontrivial();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_SHORT, 6 * (GLsizei)sizeof(GLshort), sp);
    glColorPointer(3, GL_UNSIGNED_SHORT, 5 * (GLsizei)sizeof(GLushort), uc);
    clear_bg();
    glDrawArrays(GL_TRIANGLE_FAN, 0, N);
    compare_with_ref("strided short positions, ushort colors");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* ---- color types -------------------------------------------------------- */

/* Table 2.6: c / (2^b - 1) for unsigned, (2c + 1) / (2^b - 1) for signed. */
static double conv(GLenum type, double c)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: return c / 255.0;
    case GL_BYTE: return (2.0 * c + 1.0) / 255.0;
    case GL_UNSIGNED_SHORT: return c / 65535.0;
    case GL_SHORT: return (2.0 * c + 1.0) / 65535.0;
    case GL_UNSIGNED_INT: return c / 4294967295.0;
    case GL_INT: return (2.0 * c + 1.0) / 4294967295.0;
    default: return c;
    }
}

/* One value per 8x8 cell: 64 cells of 4 components, 8 x 8 cells. */
#define NCELL 64

static void fill_cells_values(GLenum type, double vals[NCELL][4])
{
    static const double ub[] = {0, 1, 2, 127, 128, 129, 200, 254, 255, 64, 191, 3};
    static const double b[] = {-128, -127, -1, 0, 1, 63, 64, 126, 127, -64, 32, 100};
    static const double us[] = {0, 1, 128, 129, 385, 32767, 32768, 65535, 65534, 257, 12345,
                                40000};
    static const double s[] = {-32768, -1, 0, 1, 128, 16383, 16384, 32767, 32766, 12345, -5,
                               20000};
    static const double ui[] = {0, 1, 4294967295.0, 2147483648.0, 2147483647.0, 16843009.0,
                                1692722404.0 /* 100.49999997 * 16843009 */, 3000000000.0,
                                123456789.0,
                                4000000000.0, 65536.0, 1e9};
    static const double in[] = {-2147483648.0, -1, 0, 1, 2147483647.0, 1 << 24, 123456789.0,
                                -123456789.0, 1073741824.0, 2000000000.0, 5e8, 1e9};
    static const double fl[] = {0.0, 1.0, 0.5, 0.25, 0.2, -0.5, 1.5, 0.999, 0.001, 0.75,
                                1e-9, 0.33};
    const double *src;
    switch (type) {
    case GL_UNSIGNED_BYTE: src = ub; break;
    case GL_BYTE: src = b; break;
    case GL_UNSIGNED_SHORT: src = us; break;
    case GL_SHORT: src = s; break;
    case GL_UNSIGNED_INT: src = ui; break;
    case GL_INT: src = in; break;
    default: src = fl; break;
    }
    for (int i = 0; i < NCELL; i++)
        for (int k = 0; k < 4; k++)
            vals[i][k] = src[(i * 5 + k * 7 + i / 12) % 12];
}

static void store_value(GLenum type, void *base, int idx, double v)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: ((GLubyte *)base)[idx] = (GLubyte)v; break;
    case GL_BYTE: ((GLbyte *)base)[idx] = (GLbyte)v; break;
    case GL_UNSIGNED_SHORT: ((GLushort *)base)[idx] = (GLushort)v; break;
    case GL_SHORT: ((GLshort *)base)[idx] = (GLshort)v; break;
    case GL_UNSIGNED_INT: ((GLuint *)base)[idx] = (GLuint)v; break;
    case GL_INT: ((GLint *)base)[idx] = (GLint)v; break;
    case GL_FLOAT: ((GLfloat *)base)[idx] = (GLfloat)v; break;
    default: ((GLdouble *)base)[idx] = v; break;
    }
}

/* Immediate glColor*v of the given type and size. */
static void color_v(GLenum type, int size, const void *p)
{
    switch (type * 8 + (GLenum)size) {
    case GL_UNSIGNED_BYTE * 8 + 3: glColor3ubv(p); break;
    case GL_UNSIGNED_BYTE * 8 + 4: glColor4ubv(p); break;
    case GL_BYTE * 8 + 3: glColor3bv(p); break;
    case GL_BYTE * 8 + 4: glColor4bv(p); break;
    case GL_UNSIGNED_SHORT * 8 + 3: glColor3usv(p); break;
    case GL_UNSIGNED_SHORT * 8 + 4: glColor4usv(p); break;
    case GL_SHORT * 8 + 3: glColor3sv(p); break;
    case GL_SHORT * 8 + 4: glColor4sv(p); break;
    case GL_UNSIGNED_INT * 8 + 3: glColor3uiv(p); break;
    case GL_UNSIGNED_INT * 8 + 4: glColor4uiv(p); break;
    case GL_INT * 8 + 3: glColor3iv(p); break;
    case GL_INT * 8 + 4: glColor4iv(p); break;
    case GL_FLOAT * 8 + 3: glColor3fv(p); break;
    case GL_FLOAT * 8 + 4: glColor4fv(p); break;
    case GL_DOUBLE * 8 + 3: glColor3dv(p); break;
    default: glColor4dv(p); break;
    }
}

static size_t ctype_size(GLenum t)
{
    switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
    }
}

static void check_cells(GLenum type, int size, double vals[NCELL][4], const char *how)
{
    static unsigned char fb[W * H * 4];
    read_rgba(W, H, fb);
    for (int i = 0; i < NCELL; i++) {
        int cx = (i % 8) * 8 + 4, cy = (i / 8) * 8 + 4; /* the cell's centre pixel */
        const unsigned char *got = fb + 4 * (cy * W + cx);
        for (int k = 0; k < 4; k++) {
            double f = k < size ? conv(type, vals[i][k]) : 1.0;
            int lo, hi;
            /* The tie margin covers float rounding of the converted value. */
            unorm8_range(f, 1e-4, &lo, &hi);
            CHECK_MSG(got[k] >= lo && got[k] <= hi,
                      "%s type 0x%x size %d: cell %d comp %d value %.10g -> %d, want [%d, %d]",
                      how, type, size, i, k, vals[i][k], got[k], lo, hi);
        }
    }
}

static void test_color_types(void **state)
{
    (void)state;
    static const GLenum ctypes[] = {GL_UNSIGNED_BYTE, GL_BYTE,  GL_UNSIGNED_SHORT, GL_SHORT,
                                    GL_UNSIGNED_INT,  GL_INT,   GL_FLOAT,          GL_DOUBLE};
    glShadeModel(GL_FLAT);
    static double vals[NCELL][4];
    static GLfloat pos[NCELL * 4][2];
    for (int i = 0; i < NCELL; i++) {
        double x = (i % 8) * 8.0, y = (i / 8) * 8.0;
        const double q[4][2] = {{x, y}, {x + 8, y}, {x + 8, y + 8}, {x, y + 8}};
        for (int k = 0; k < 4; k++) {
            pos[i * 4 + k][0] = (GLfloat)q[k][0];
            pos[i * 4 + k][1] = (GLfloat)q[k][1];
        }
    }
    for (size_t t = 0; t < sizeof ctypes / sizeof ctypes[0]; t++)
        for (int size = 3; size <= 4; size++) {
            GLenum type = ctypes[t];
            fill_cells_values(type, vals);
            size_t es = ctype_size(type);
            unsigned char *arr = calloc(NCELL * 4 * 4, es);
            assert_non_null(arr);
            for (int i = 0; i < NCELL; i++)
                for (int v = 0; v < 4; v++)
                    for (int k = 0; k < size; k++)
                        store_value(type, arr, (i * 4 + v) * size + k, vals[i][k]);
            /* Through the color array. */
            clear_bg();
            glVertexPointer(2, GL_FLOAT, 0, pos);
            glColorPointer(size, type, 0, arr);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glDrawArrays(GL_QUADS, 0, NCELL * 4);
            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
            ASSERT_GL_OK();
            check_cells(type, size, vals, "color array");
            /* Through glColor*v. */
            clear_bg();
            glBegin(GL_QUADS);
            for (int i = 0; i < NCELL; i++)
                for (int v = 0; v < 4; v++) {
                    color_v(type, size, arr + (size_t)((i * 4 + v) * size) * es);
                    glVertex2fv(pos[i * 4 + v]);
                }
            glEnd();
            ASSERT_GL_OK();
            check_cells(type, size, vals, "glColor*v");
            free(arr);
        }
}

/* A few scalar glColor forms typed out, against the table 2.6 results. */
static void test_color_scalar_forms(void **state)
{
    (void)state;
    struct {
        int id;
        uint8_t want[4];
    } cases[] = {
        {0, {255, 127, 0, 255}}, /* glColor3b(127, 63, -128) */
        {1, {0, 255, 128, 255}},
        {2, {1, 2, 3, 4}},
        {3, {128, 0, 255, 255}},
        {4, {255, 0, 255, 0}},
        {5, {64, 191, 255, 255}},
        {6, {51, 102, 153, 204}},
        {7, {255, 255, 0, 128}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        clear_bg();
        switch (cases[c].id) {
        case 0: glColor3b(127, 63, -128); break;         /* 255, 127, 0 (clamped) */
        case 1: glColor3s(-32768, 32767, 16447); break;  /* 0, 255, (32895/65535)*255 */
        case 2: glColor4ub(1, 2, 3, 4); break;
        case 3: glColor3us(32896, 0, 65535); break;      /* 32896/257 = 128 */
        case 4: glColor4ui(4294967295u, 0, 4294967295u, 0); break;
        case 5: glColor3i(541065216, 1610612735, 2147483647); break;
        case 6: glColor4f(0.2f, 0.4f, 0.6f, 0.8f); break;
        default: glColor4d(1.0, 2.0, -1.0, 128.0 / 255.0); break;
        }
        rect(0, 0, W, H, 0);
        unsigned char p[4];
        read_pixel(10, 10, p);
        uint8_t want[4];
        memcpy(want, cases[c].want, 4);
        if (cases[c].id == 0)
            want[1] = (uint8_t)unorm8((2.0 * 63 + 1) / 255.0); /* 127 */
        if (cases[c].id == 1)
            want[2] = (uint8_t)unorm8((2.0 * 16447 + 1) / 65535.0);
        if (cases[c].id == 5) {
            want[0] = (uint8_t)unorm8((2.0 * 541065216 + 1) / 4294967295.0);
            want[1] = (uint8_t)unorm8((2.0 * 1610612735 + 1) / 4294967295.0);
        }
        CHECK_MSG(memcmp(p, want, 4) == 0, "case %d: (%d,%d,%d,%d), want (%d,%d,%d,%d)",
                  cases[c].id, p[0], p[1], p[2], p[3], want[0], want[1], want[2], want[3]);
    }
}

/* ---- rounding of clear and vertex colors ----------------------------------- */

/* Colors that are not k/255: the stored value is the nearest 8-bit value
 * (spec 2.13.9 / 4.2.3: c * (2^8 - 1) rounded). */
static void test_color_rounding(void **state)
{
    (void)state;
    static const float vals[][4] = {{0.25f, 0.375f, 0.0625f, 0.8125f},
                                    {0.999f, 0.001f, 0.6f, 0.002f},
                                    {0.123f, 0.456f, 0.789f, 0.997f}};
    for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
        glClearColor(vals[i][0], vals[i][1], vals[i][2], vals[i][3]);
        glClear(GL_COLOR_BUFFER_BIT);
        unsigned char p[4];
        read_pixel(3, 60, p);
        for (int c = 0; c < 4; c++) {
            int lo, hi;
            unorm8_range((double)vals[i][c], 1e-4, &lo, &hi);
            CHECK_MSG(p[c] >= lo && p[c] <= hi, "clear %g -> %d, want %d", (double)vals[i][c],
                      p[c], lo);
        }
        glShadeModel(GL_FLAT);
        glColor4fv(vals[(i + 1) % 3]);
        rect(0, 0, 32, 32, 0);
        read_pixel(10, 10, p);
        for (int c = 0; c < 4; c++) {
            int lo, hi;
            unorm8_range((double)vals[(i + 1) % 3][c], 1e-4, &lo, &hi);
            CHECK_MSG(p[c] >= lo && p[c] <= hi, "color %g -> %d, want %d",
                      (double)vals[(i + 1) % 3][c], p[c], lo);
        }
    }
}

/* ---- shared edges ----------------------------------------------------------- */

/* A mesh of triangles sharing edges, many of which pass exactly through
 * pixel centres (GL 1.1 spec 3.5.1: a pixel on an edge shared by two
 * polygons is produced by exactly one of them).  No gaps: every pixel
 * strictly inside the mesh's outline is drawn.  No double hits: drawn at
 * one depth with GL_LESS, a pixel hit twice would keep the first
 * triangle's color, so the image would depend on the drawing order; it
 * must not. */
#define GN 8

static double g_node[GN + 1][GN + 1][2];

static void make_mesh(int variant)
{
    static const double jit[] = {0.0, 0.5, -0.5, 1.5, -2.5, 2.0, 0.25, -1.5};
    for (int j = 0; j <= GN; j++)
        for (int i = 0; i <= GN; i++) {
            double x = 4 + 7 * i, y = 4 + 7 * j;
            if (i > 0 && i < GN)
                x += jit[(i * 3 + j * 5 + variant) % 8];
            if (j > 0 && j < GN)
                y += jit[(i * 7 + j * 3 + variant * 3) % 8];
            /* Half-integers are pixel centres. */
            g_node[j][i][0] = x + 0.5;
            g_node[j][i][1] = y + 0.5;
        }
}

static void mesh_triangle(int t, int order_variant, double out[3][2])
{
    int cell = t / 2, i = cell % GN, j = cell / GN;
    const double *a = g_node[j][i], *b = g_node[j][i + 1], *c = g_node[j + 1][i + 1],
                 *d = g_node[j + 1][i];
    const double *v[3];
    bool diag = ((i + j) % 2) == 0;
    if (t % 2 == 0) {
        v[0] = a; v[1] = b; v[2] = diag ? c : d;
    } else {
        v[0] = diag ? a : b; v[1] = c; v[2] = d;
    }
    /* Some triangles clockwise: the rule must not depend on winding. */
    bool flip = ((t * 7 + order_variant) % 3) == 0;
    for (int k = 0; k < 3; k++) {
        const double *src = v[flip ? 2 - k : k];
        out[k][0] = src[0];
        out[k][1] = src[1];
    }
}

static void draw_mesh(bool reverse, int variant)
{
    glBegin(GL_TRIANGLES);
    for (int n = 0; n < GN * GN * 2; n++) {
        int t = reverse ? GN * GN * 2 - 1 - n : n;
        double tri[3][2];
        mesh_triangle(t, variant, tri);
        glColor4ub((GLubyte)(t * 37 + 11), (GLubyte)(t * 91 + 3), (GLubyte)(t * 53 + 1), 255);
        for (int k = 0; k < 3; k++)
            glVertex3d(tri[k][0], tri[k][1], -3.0);
    }
    glEnd();
}

static void check_watertight(bool perspective)
{
    static unsigned char fwd[W * H * 4], rev[W * H * 4];
    for (int variant = 0; variant < 4; variant++) {
        make_mesh(variant);
        for (int pass = 0; pass < 2; pass++) {
            clear_bg();
            draw_mesh(pass == 1, variant);
            read_rgba(W, H, pass ? rev : fwd);
        }
        int diff = 0;
        for (int i = 0; i < W * H; i++)
            diff += memcmp(fwd + 4 * i, rev + 4 * i, 4) != 0;
        CHECK_MSG(diff == 0, "%s mesh %d: %d pixels depend on the drawing order (double hits)",
                  perspective ? "perspective" : "ortho", variant, diff);
        /* The outline is [4.5, 60.5]^2 in window coordinates (the frustum
         * below maps the mesh plane onto the window the same way). */
        int gaps = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (x + 0.5 > 4.5 + 1e-3 && x + 0.5 < 60.5 - 1e-3 && y + 0.5 > 4.5 + 1e-3 &&
                    y + 0.5 < 60.5 - 1e-3)
                    gaps += fwd[4 * (y * W + x) + 3] != 255;
        CHECK_MSG(gaps == 0, "%s mesh %d: %d gaps", perspective ? "perspective" : "ortho",
                  variant, gaps);
    }
}

static void test_shared_edges_watertight(void **state)
{
    (void)state;
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* Orthographic, z_ndc = -3 would be clipped: use an ortho volume that
     * contains z = -3. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, 1, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    check_watertight(false);
    /* Perspective with w = 3 at every vertex: the frustum whose near plane
     * (n = 1) spans [0, W/3] x [0, H/3] maps eye (x, y, -3) to window
     * (x, y).  Exercises the homogeneous path with w != 1. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(0, W / 3.0, 0, H / 3.0, 1, 5);
    glMatrixMode(GL_MODELVIEW);
    check_watertight(true);
    glDisable(GL_DEPTH_TEST);
    ortho_window(W, H);
}

/* ---- large scenes: hgl's worker threads ------------------------------------ */

#define BW 256
#define BH 256

static void set_threads(const char *v)
{
    if (v)
        setenv("HGL_NUM_THREADS", v, 1);
    else
        unsetenv("HGL_NUM_THREADS");
}

/* A big scene rendered by contexts with 1 and with 4 threads (README:
 * HGL_NUM_THREADS, read when a context first draws) must give the same
 * color and depth buffers: GL output does not depend on how an
 * implementation schedules its work (spec appendix A, repeatability). */
static void test_parallel_matches_single_thread(void **state)
{
    (void)state;
    const char *old = getenv("HGL_NUM_THREADS");
    char saved[32] = "";
    if (old)
        snprintf(saved, sizeof saved, "%s", old);
    static unsigned char c1[BW * BH * 4], c4[BW * BH * 4];
    static GLuint d1[BW * BH], d4[BW * BH];
    const char *counts[2] = {"1", "4"};
    for (int k = 0; k < 2; k++) {
        set_threads(counts[k]);
        struct tctx *t = tctx_new(OSMESA_RGBA, 24, BW, BH);
        ortho_window(BW, BH);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_random_scene(BW, BH, 99u, 3000);
        ASSERT_GL_OK();
        pack_defaults();
        glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, k ? c4 : c1);
        glReadPixels(0, 0, BW, BH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, k ? d4 : d1);
        tctx_free(t);
    }
    set_threads(old ? saved : NULL);
    int diff = 0;
    for (int i = 0; i < BW * BH; i++)
        diff += memcmp(c1 + 4 * i, c4 + 4 * i, 4) != 0 || d1[i] != d4[i];
    CHECK_MSG(diff == 0, "%d pixels differ between 1 and 4 threads", diff);
    int drawn = 0;
    for (int i = 0; i < BW * BH; i++)
        drawn += d1[i] != 0xFFFFFFFFu;
    assert_true(drawn > BW * BH / 2);
}

/* The shared-edge rules at a size where triangles are set up and
 * rasterized in parallel (more than one batch, many row bands). */
static void test_large_mesh_watertight(void **state)
{
    (void)state;
    enum { G = 40 }; /* 3200 triangles */
    struct tctx *t = tctx_new(OSMESA_RGBA, 24, BW, BH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, BW, 0, BH, 1, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    static double node[G + 1][G + 1][2];
    static const double jit[] = {0.0, 0.5, -0.5, 1.5, -2.5, 2.0, 0.25, -1.5};
    for (int j = 0; j <= G; j++)
        for (int i = 0; i <= G; i++) {
            node[j][i][0] = 8 + 6 * i + (i > 0 && i < G ? jit[(i * 3 + j * 5) % 8] : 0) + 0.5;
            node[j][i][1] = 8 + 6 * j + (j > 0 && j < G ? jit[(i * 7 + j * 3) % 8] : 0) + 0.5;
        }
    static unsigned char img[2][BW * BH * 4];
    for (int pass = 0; pass < 2; pass++) {
        glClearColor(0, 0, 0, 0);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int n = 0; n < G * G * 2; n++) {
            int tri = pass ? G * G * 2 - 1 - n : n;
            int cell = tri / 2, i = cell % G, j = cell / G;
            const double *a = node[j][i], *b = node[j][i + 1], *c = node[j + 1][i + 1],
                         *d = node[j + 1][i];
            const double *v[3];
            if (tri % 2 == 0) {
                v[0] = a; v[1] = b; v[2] = (i + j) % 2 ? d : c;
            } else {
                v[0] = (i + j) % 2 ? b : a; v[1] = c; v[2] = d;
            }
            glColor4ub((GLubyte)(tri * 37 + 11), (GLubyte)(tri * 91 + 3),
                       (GLubyte)((tri >> 4) * 53 + 1), 255);
            for (int k = 0; k < 3; k++)
                glVertex3d(v[k][0], v[k][1], -3.0);
        }
        glEnd();
        ASSERT_GL_OK();
        pack_defaults();
        glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, img[pass]);
    }
    int diff = 0, gaps = 0;
    const double lo = 8.5, hi = 8.5 + 6 * G;
    for (int y = 0; y < BH; y++)
        for (int x = 0; x < BW; x++) {
            int i = y * BW + x;
            diff += memcmp(img[0] + 4 * i, img[1] + 4 * i, 4) != 0;
            if (x + 0.5 > lo + 1e-3 && x + 0.5 < hi - 1e-3 && y + 0.5 > lo + 1e-3 &&
                y + 0.5 < hi - 1e-3)
                gaps += img[0][4 * i + 3] != 255;
        }
    CHECK_MSG(diff == 0, "%d pixels depend on the drawing order (double hits)", diff);
    CHECK_MSG(gaps == 0, "%d gaps", gaps);
    tctx_free(t);
}

/* ---- large coordinates and degenerate triangles ---------------------------- */

/* Vertices far outside the window: the visible part is exactly the part
 * of the triangle inside the window (no guard-band artifacts). */
static void test_huge_triangles(void **state)
{
    (void)state;
    glShadeModel(GL_FLAT);
    static const double tris[][3][2] = {
        {{-100000.5, -3.25}, {100000.25, 10.5}, {17.75, 90000.125}},
        {{-5000.25, 70.5}, {30.5, -7000.75}, {9000.125, 9000.5}},
        {{31.5, 1e6}, {32.75, -1e6}, {-1e6, 33.25}},
        {{-262144, 20.25}, {262144, 20.5}, {0.5, 20.75}}, /* a sliver along row 20 */
    };
    for (size_t i = 0; i < sizeof tris / sizeof tris[0]; i++) {
        clear_bg();
        glColor4ub(90, 180, 45, 255);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++)
            glVertex2dv(tris[i][k]);
        glEnd();
        ASSERT_GL_OK();
        static const uint8_t c[4] = {90, 180, 45, 255};
        model_reset();
        model_add(tris[i], 3, c, true);
        char what[32];
        snprintf(what, sizeof what, "huge triangle %zu", i);
        assert_true(model_check(what) > W * H / 2);
    }
    /* The sliver (drawn last) covers the centres of row 20 (y = 20.5, between
     * its edges at about 20.375 and 20.75) and nothing of rows 19 and 21. */
    unsigned char row[3][W * 4];
    glReadPixels(0, 19, W, 1, GL_RGBA, GL_UNSIGNED_BYTE, row[0]);
    glReadPixels(0, 20, W, 1, GL_RGBA, GL_UNSIGNED_BYTE, row[1]);
    glReadPixels(0, 21, W, 1, GL_RGBA, GL_UNSIGNED_BYTE, row[2]);
    for (int x = 1; x < W; x++) {
        assert_int_equal(row[0][4 * x + 1], 0);
        assert_int_equal(row[1][4 * x + 1], 180);
        assert_int_equal(row[2][4 * x + 1], 0);
    }
}

/* Zero-area triangles and polygons produce no fragments. */
static void test_degenerate_primitives(void **state)
{
    (void)state;
    clear_bg();
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.5f, 0.5f); /* collinear, through pixel centres */
    glVertex2f(32.5f, 32.5f);
    glVertex2f(63.5f, 63.5f);
    glVertex2f(10.5f, 40.5f); /* repeated vertex */
    glVertex2f(10.5f, 40.5f);
    glVertex2f(50.5f, 3.5f);
    glVertex2f(7.5f, 7.5f); /* all three equal */
    glVertex2f(7.5f, 7.5f);
    glVertex2f(7.5f, 7.5f);
    glEnd();
    glBegin(GL_QUADS); /* a quad collapsed to a segment */
    glVertex2f(2.5f, 60.5f);
    glVertex2f(60.5f, 60.5f);
    glVertex2f(60.5f, 60.5f);
    glVertex2f(2.5f, 60.5f);
    glEnd();
    glBegin(GL_POLYGON); /* collinear polygon */
    glVertex2f(3.5f, 20.5f);
    glVertex2f(20.5f, 20.5f);
    glVertex2f(40.5f, 20.5f);
    glVertex2f(60.5f, 20.5f);
    glEnd();
    ASSERT_GL_OK();
    model_reset();
    assert_int_equal(model_check("degenerate primitives"), W * H);
}

/* ---- viewport ------------------------------------------------------------ */

/* Window coordinates are x_w = o_x + (p_x / 2) x_ndc with o_x = x + w/2,
 * p_x = w (spec 2.10.1); primitives are clipped to the view volume, so
 * nothing is drawn outside the viewport even for a triangle that extends
 * far beyond it. */
static void test_viewport_mapping_and_clipping(void **state)
{
    (void)state;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    static const int vps[][4] = {{8, 4, 16, 20}, {-10, -6, 40, 30}, {40, 50, 40, 40},
                                 {0, 0, 64, 64}, {3, 5, 1, 1},     {-64, 0, 64, 64},
                                 {20, 10, 7, 33}};
    static const double ndc[3][2] = {{-3.0, -2.5}, {3.5, -1.5}, {0.25, 3.0}};
    static const double small[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.25}, {-0.5, 0.25}};
    static unsigned char fb[W * H * 4];
    for (size_t v = 0; v < sizeof vps / sizeof vps[0]; v++) {
        const int *vp = vps[v];
        glViewport(vp[0], vp[1], vp[2], vp[3]);
        clear_bg();
        glColor4ub(255, 128, 1, 255);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++)
            glVertex2dv(ndc[i]);
        glEnd();
        /* A small quad inside the volume, mapped by the same transform. */
        glColor4ub(7, 8, 9, 10);
        glBegin(GL_QUADS);
        for (int i = 0; i < 4; i++)
            glVertex2dv(small[i]);
        glEnd();
        ASSERT_GL_OK();
        double tw[3][2], qw[4][2];
        for (int i = 0; i < 3; i++) {
            tw[i][0] = vp[0] + vp[2] / 2.0 + vp[2] / 2.0 * ndc[i][0];
            tw[i][1] = vp[1] + vp[3] / 2.0 + vp[3] / 2.0 * ndc[i][1];
        }
        for (int i = 0; i < 4; i++) {
            qw[i][0] = vp[0] + vp[2] / 2.0 + vp[2] / 2.0 * small[i][0];
            qw[i][1] = vp[1] + vp[3] / 2.0 + vp[3] / 2.0 * small[i][1];
        }
        read_rgba(W, H, fb);
        int drawn = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double px = x + 0.5, py = y + 0.5;
                bool in_vp = px > vp[0] && px < vp[0] + vp[2] && py > vp[1] && py < vp[1] + vp[3];
                int kt = poly_classify((const double (*)[2])tw, 3, px, py, 1e-6);
                int kq = poly_classify((const double (*)[2])qw, 4, px, py, 1e-6);
                if (in_vp && (kt == 0 || kq == 0))
                    continue;
                static const uint8_t tri_c[4] = {255, 128, 1, 255}, q_c[4] = {7, 8, 9, 10};
                const uint8_t *want = !in_vp ? bgc : kq > 0 ? q_c : kt > 0 ? tri_c : bgc;
                const unsigned char *got = fb + 4 * (y * W + x);
                drawn += want != bgc;
                CHECK_MSG(memcmp(got, want, 4) == 0,
                          "viewport (%d,%d,%d,%d): pixel (%d,%d) = %d,%d,%d,%d", vp[0], vp[1],
                          vp[2], vp[3], x, y, got[0], got[1], got[2], got[3]);
            }
        if (v != 2 && v != 5)
            assert_true(drawn > 0);
    }
}

/* ---- enables ------------------------------------------------------------ */

static void test_disabled_vertex_array_draws_nothing(void **state)
{
    (void)state;
    static const GLfloat v[] = {0, 0, 64, 0, 0, 64, 64, 64};
    static const GLubyte c[] = {255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255,
                                255, 255, 255, 255};
    static const GLubyte idx[] = {0, 1, 2, 1, 3, 2};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glEnableClientState(GL_COLOR_ARRAY);
    clear_bg();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    ASSERT_GL_OK();
    model_reset();
    assert_int_equal(model_check("vertex array disabled"), W * H);
    /* Enabled, it does draw (so the above was not vacuous). */
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    unsigned char p[4];
    read_pixel(20, 30, p);
    assert_int_equal(p[0], 255);
    assert_int_equal(p[3], 255);
}

static void test_color_array_disabled_uses_current_color(void **state)
{
    (void)state;
    static const GLfloat v[] = {0, 0, 64, 0, 0, 64, 64, 64};
    static const GLubyte c[16] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
    static const GLubyte idx[] = {0, 1, 2, 1, 3, 2};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glShadeModel(GL_SMOOTH);
    glColor4ub(10, 20, 30, 40);
    clear_bg();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    const uint8_t want[4] = {10, 20, 30, 40};
    const double full[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
    model_reset();
    model_add(full, 4, want, true);
    model_check("glDrawArrays, color array disabled");
    /* After a draw with the color array, disabled again: current color. */
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4ub(50, 60, 70, 80);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    const uint8_t want2[4] = {50, 60, 70, 80};
    model_reset();
    model_add(full, 4, want2, true);
    model_check("glDrawElements, color array disabled");
    /* glArrayElement with only the color array: sets the color of the
     * following glVertex (flat: provoking vertex of each triangle). */
    static const GLubyte pal[3][4] = {{200, 0, 0, 255}, {0, 200, 0, 255}, {0, 0, 200, 255}};
    glDisableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, pal);
    glShadeModel(GL_FLAT);
    clear_bg();
    glBegin(GL_TRIANGLES);
    glArrayElement(1);
    glVertex2i(0, 0);
    glArrayElement(0);
    glVertex2i(64, 0);
    glArrayElement(2);
    glVertex2i(0, 64);
    glEnd();
    ASSERT_GL_OK();
    const double tri[3][2] = {{0, 0}, {64, 0}, {0, 64}};
    model_reset();
    model_add(tri, 3, pal[2], true);
    assert_true(model_check("glArrayElement color only") > 1000);
    glDisableClientState(GL_COLOR_ARRAY);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_flat_provoking_vertex, setup, teardown),
        cmocka_unit_test_setup_teardown(test_culling_and_strip_winding, setup, teardown),
        cmocka_unit_test_setup_teardown(test_incomplete_primitives, setup, teardown),
        cmocka_unit_test_setup_teardown(test_smooth_shading, setup, teardown),
        cmocka_unit_test_setup_teardown(test_arrays_match_immediate, setup, teardown),
        cmocka_unit_test_setup_teardown(test_vertex_types_and_sizes, setup, teardown),
        cmocka_unit_test_setup_teardown(test_strides, setup, teardown),
        cmocka_unit_test_setup_teardown(test_color_types, setup, teardown),
        cmocka_unit_test_setup_teardown(test_color_scalar_forms, setup, teardown),
        cmocka_unit_test_setup_teardown(test_color_rounding, setup, teardown),
        cmocka_unit_test_setup_teardown(test_shared_edges_watertight, setup, teardown),
        cmocka_unit_test_setup_teardown(test_huge_triangles, setup, teardown),
        cmocka_unit_test_setup_teardown(test_degenerate_primitives, setup, teardown),
        cmocka_unit_test_setup_teardown(test_viewport_mapping_and_clipping, setup, teardown),
        cmocka_unit_test(test_parallel_matches_single_thread),
        cmocka_unit_test(test_large_mesh_watertight),
        cmocka_unit_test_setup_teardown(test_disabled_vertex_array_draws_nothing, setup,
                                        teardown),
        cmocka_unit_test_setup_teardown(test_color_array_disabled_uses_current_color, setup,
                                        teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
