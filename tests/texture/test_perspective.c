/*
 * test_perspective.c -- perspective-correct texturing and the level of
 * detail, through OSMesa and glReadPixels, against the exact inverse
 * projection computed by the test.
 *
 * Every scene is a planar quad seen through glFrustum(-n, n, -n/2, n/2, n,
 * f) (so P00 = 1, P11 = 2 and every vertex's clip x, y, w is exact in
 * float), identity modelview, in a 256 x 128 viewport.  Texture
 * coordinates are an affine function of the object position on the plane,
 * s = A . P + a0 (their vertex values exact in float), so the spec's s/q at
 * a fragment is that function at the point of the plane seen through the
 * pixel.  The test computes it from first principles: the ray from the eye
 * through the pixel centre (px, py) = (x + 1/2, y + 1/2) is
 * d = (n (2 px / W - 1), (n / 2)(2 py / H - 1), -n); it meets the plane
 * N . P = k at P = d k / (N . d), in front of the eye when k / (N . d) > 0;
 * the fragment exists when P lies inside the quad and between the near and
 * far planes.
 *
 * Texel check: a 256 x 256 texture whose texel (i, j) is (i, j, check, 255),
 * NEAREST, REPEAT, GL_REPLACE: the pixel must hold texel (floor(u) mod 256,
 * floor(v) mod 256), u = 256 s, v = 256 t.  Pixels whose exact u or v lies
 * within BOUNDARY_MARGIN of an integer are not judged: there the texel
 * depends on the last bits of arithmetic, which the spec leaves to the
 * implementation.  Every scene is drawn twice: under GL_NICEST, where hgl
 * works in double (src/raster/tri.c), and under the default hint,
 * GL_DONT_CARE, where this state (GL_REPLACE of an RGBA texture that
 * repeats) goes through the single-precision stage (src/raster/kern_ftex.h),
 * which re-bases the texture planes in double every 64 pixels.  Both are
 * held to the same margin: 1e-3 texel is orders of magnitude above double
 * rounding even at the horizon, where one pixel spans thousands of texels,
 * and a float stage that did not re-base would fail it there.  Every other
 * covered pixel must match exactly.  Coverage is judged at the pixel centre and at four points
 * COVER_EPS pixels around it; a pixel is "ambiguous" (not judged for
 * coverage) when they disagree.
 *
 * LOD check: a mipmapped texture whose levels are solid distinct colors.
 * With NEAREST_MIPMAP_NEAREST the level at each pixel must be the spec's d
 * for lambda = log2(rho) (clamped to [MIN_LOD, MAX_LOD]), with rho = max(
 * |(du/dx, dv/dx)|, |(du/dy, dv/dy)|) from the exact derivatives of the
 * perspective mapping -- s(px, py) = (k A.d + a0 N.d) / (N.d) is a ratio of
 * affine functions of the pixel position, differentiated by the quotient
 * rule -- and u = w_b s, v = h_b t with the base level's size.  Pixels with
 * lambda within LOD_MARGIN of a level switch (k + 1/2) are not judged.
 * With LINEAR_MIPMAP_LINEAR the color must be the blend (1 - f) c_d1 + f c_d2
 * rounded to 8 bits (both neighbours accepted at exact half-way ties).
 * 1D textures take rho from u alone.
 *
 * Scenes: a receding floor (texture rotated on it), a plane crossing w = 0
 * (vertices behind the eye; the near plane cuts it on screen), a grazing
 * floor out to z = -8192, and the receding floor with projective vertex
 * coordinates (S, T, 0, Q), whose fragments get S/Q, T/Q.
 */
#include "tex_gl.h"
#include "tex_ref.h"

#define W 256
#define H 128
#define BOUNDARY_MARGIN 1e-3 /* texels */
#define COVER_EPS 1e-3       /* pixels */
#define LOD_MARGIN 1e-3

struct scene {
    const char *name;
    double n, f;             /* frustum near, far */
    double v[4][3];          /* the quad, convex, in order */
    double sa[4], ta[4];     /* s = sa . (x, y, z, 1), t = ta . (x, y, z, 1) */
    bool no_depth_clip;      /* ignore the near and far planes (for counting) */
    double qa[4];            /* if nonzero: vertex texture coordinates (S, T, 0, Q)
                              * with S = sa . P, T = ta . P, Q = qa . P; the
                              * fragment's are S/Q, T/Q */
};

/* GL_PERSPECTIVE_CORRECTION_HINT for draw_scene: each test runs under both */
static const GLenum hints[2] = {GL_NICEST, GL_DONT_CARE};
static GLenum g_hint;

static const char *hint_name(void)
{
    return g_hint == GL_NICEST ? "GL_NICEST" : "GL_DONT_CARE";
}

static bool projective(const struct scene *sc)
{
    return sc->qa[0] != 0 || sc->qa[1] != 0 || sc->qa[2] != 0 || sc->qa[3] != 0;
}

struct plane {
    double N[3], k; /* N . P = k */
};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static struct plane plane_of(const struct scene *sc)
{
    double e1[3], e2[3];
    struct plane p;
    for (int i = 0; i < 3; i++) {
        e1[i] = sc->v[1][i] - sc->v[0][i];
        e2[i] = sc->v[2][i] - sc->v[0][i];
    }
    cross3(e1, e2, p.N);
    p.k = dot3(p.N, sc->v[0]);
    return p;
}

static double affine(const double a[4], const double P[3])
{
    return a[0] * P[0] + a[1] * P[1] + a[2] * P[2] + a[3];
}

/* The ray direction through window point (px, py). */
static void ray(const struct scene *sc, double px, double py, double d[3])
{
    d[0] = sc->n * (2.0 * px / W - 1.0);
    d[1] = 0.5 * sc->n * (2.0 * py / H - 1.0);
    d[2] = -sc->n;
}

/* Where the ray through (px, py) meets the plane; false when it does not
 * (parallel, or behind the eye). */
static bool hit(const struct scene *sc, const struct plane *pl, double px, double py, double P[3])
{
    double d[3];
    ray(sc, px, py, d);
    const double nd = dot3(pl->N, d);
    if (nd == 0.0)
        return false;
    const double lam = pl->k / nd;
    if (!(lam > 0.0))
        return false;
    for (int i = 0; i < 3; i++)
        P[i] = lam * d[i];
    return true;
}

/* Is the point of the plane seen at (px, py) a fragment: inside the quad
 * and between the near and far planes? */
static bool inside(const struct scene *sc, const struct plane *pl, double px, double py)
{
    double P[3];
    if (!hit(sc, pl, px, py, P))
        return false;
    if (!sc->no_depth_clip && !(-P[2] >= sc->n && -P[2] <= sc->f))
        return false;
    int sign = 0;
    for (int i = 0; i < 4; i++) {
        const double *a = sc->v[i], *b = sc->v[(i + 1) % 4];
        double e[3], r[3], c[3];
        for (int k = 0; k < 3; k++) {
            e[k] = b[k] - a[k];
            r[k] = P[k] - a[k];
        }
        cross3(e, r, c);
        const double side = dot3(c, pl->N);
        const int sg = side > 0.0 ? 1 : (side < 0.0 ? -1 : 0);
        if (sg == 0)
            return false;
        if (sign == 0)
            sign = sg;
        else if (sg != sign)
            return false;
    }
    return true;
}

/* +1 covered, -1 not covered, 0 ambiguous. */
static int coverage(const struct scene *sc, const struct plane *pl, double px, double py)
{
    const bool c = inside(sc, pl, px, py);
    const double o[4][2] = {{COVER_EPS, COVER_EPS}, {-COVER_EPS, COVER_EPS},
                            {COVER_EPS, -COVER_EPS}, {-COVER_EPS, -COVER_EPS}};
    for (int i = 0; i < 4; i++)
        if (inside(sc, pl, px + o[i][0], py + o[i][1]) != c)
            return 0;
    return c ? 1 : -1;
}

/* Exact (s, t) at (px, py) and their derivatives by window x and y:
 * s = num / den, num = k A.d + a0 N.d, den = N.d, both affine in (px, py). */
struct stderiv {
    double s, t, sx, sy, tx, ty;
};

static struct stderiv st_exact(const struct scene *sc, const struct plane *pl, double px, double py)
{
    double d[3];
    ray(sc, px, py, d);
    const double Dx[3] = {2.0 * sc->n / W, 0.0, 0.0}, Dy[3] = {0.0, sc->n / H, 0.0};
    const double den = dot3(pl->N, d), den_x = dot3(pl->N, Dx), den_y = dot3(pl->N, Dy);
    struct stderiv r;
    const double *coef[2] = {sc->sa, sc->ta};
    double val[2], dx[2], dy[2];
    for (int c = 0; c < 2; c++) {
        const double *a = coef[c];
        const double num = pl->k * dot3(a, d) + a[3] * den;
        const double num_x = pl->k * dot3(a, Dx) + a[3] * den_x;
        const double num_y = pl->k * dot3(a, Dy) + a[3] * den_y;
        val[c] = num / den;
        dx[c] = (num_x * den - num * den_x) / (den * den);
        dy[c] = (num_y * den - num * den_y) / (den * den);
    }
    r.s = val[0];
    r.t = val[1];
    r.sx = dx[0];
    r.sy = dy[0];
    r.tx = dx[1];
    r.ty = dy[1];
    return r;
}

/* Draw the scene's quad with its texture coordinates (checked exact in
 * float, so the vertex attributes are the test's values). */
static void draw_scene(const struct scene *sc)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-sc->n, sc->n, -sc->n / 2, sc->n / 2, sc->n, sc->f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, g_hint);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        const double s = affine(sc->sa, sc->v[i]), t = affine(sc->ta, sc->v[i]);
        const double q = projective(sc) ? affine(sc->qa, sc->v[i]) : 1.0;
        assert_true(float_exact(s) && float_exact(t) && float_exact(q));
        for (int k = 0; k < 3; k++)
            assert_true(float_exact(sc->v[i][k]));
        glTexCoord4d(s, t, 0.0, q);
        glVertex3d(sc->v[i][0], sc->v[i][1], sc->v[i][2]);
    }
    glEnd();
    ASSERT_GL_OK();
}

/* A receding floor y = -1 under the viewer, its texture rotated on it. */
static const struct scene floor_scene = {
    "receding floor", 1.0, 1000.0,
    {{-128, -1, -1}, {128, -1, -1}, {128, -1, -257}, {-128, -1, -257}},
    {1.0 / 8, 0, 1.0 / 16, 0.375},
    {1.0 / 32, 0, -1.0 / 8, 0.125},
    false,
    {0, 0, 0, 0},
};

/* A floor at y = -1/4 whose near edge is behind the eye (z = +16, w < 0):
 * the quad crosses w = 0, and the near plane (z = -1) cuts it on screen. */
static const struct scene wzero_scene = {
    "plane crossing w = 0", 1.0, 1000.0,
    {{-64, -0.25, 16}, {64, -0.25, 16}, {64, -0.25, -240}, {-64, -0.25, -240}},
    {1.0 / 4, 0, 1.0 / 32, 0.5},
    {0, 0, -1.0 / 4, 0.25},
    false,
    {0, 0, 0, 0},
};

/* A slightly rolled floor 1/64 below the eye out to z = -8192: seen at a
 * grazing angle, thousands of texels a pixel near its horizon. */
static const struct scene grazing_scene = {
    "grazing floor", 1.0 / 64, 16384.0,
    {{-128, -1.0 / 64 - 1.0 / 256, -1.0 / 32},
     {128, -1.0 / 64 + 1.0 / 256, -1.0 / 32},
     {128, -1.0 / 64 + 1.0 / 256, -8192},
     {-128, -1.0 / 64 - 1.0 / 256, -8192}},
    {2, 0, 0, 0.375},
    {0, 0, -2, 0.25},
    false,
    {0, 0, 0, 0},
};

/* The receding floor with projective texture coordinates: Q = 1 + x/512 -
 * z/1024 in [0.75, 1.5] over the quad. */
static const struct scene projective_scene = {
    "receding floor, projective (S, T, 0, Q)", 1.0, 1000.0,
    {{-128, -1, -1}, {128, -1, -1}, {128, -1, -257}, {-128, -1, -257}},
    {1.0 / 8, 0, 1.0 / 16, 0.375},
    {1.0 / 32, 0, -1.0 / 8, 0.125},
    false,
    {1.0 / 512, 0, -1.0 / 1024, 1},
};

static unsigned char g_fb[W * H * 4];

/* Pixels whose ray meets the quad in front of the eye but nearer than the
 * near plane (so the near plane, not the quad's edges, removes them). */
static long near_clipped(const struct scene *sc, const struct plane *pl)
{
    long n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double P[3];
            if (!hit(sc, pl, x + 0.5, y + 0.5, P) || -P[2] >= sc->n)
                continue;
            struct scene wide = *sc;
            wide.no_depth_clip = true; /* the same quad without the near plane */
            if (coverage(&wide, pl, x + 0.5, y + 0.5) == 1 && coverage(sc, pl, x + 0.5, y + 0.5) == -1)
                n++;
        }
    return n;
}

static void check_texels_hint(const struct scene *sc)
{
    struct glctx *c = glctx_new(W, H);
    load_coord_texture();
    draw_scene(sc);
    read_fb(c, g_fb);
    const struct plane pl = plane_of(sc);
    long covered = 0, checked = 0, near_boundary = 0, ambiguous = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const unsigned char *p = g_fb + 4 * (y * W + x);
            const double px = x + 0.5, py = y + 0.5;
            const int cov = coverage(sc, &pl, px, py);
            const bool drawn = p[3] == 255;
            if (cov == 0) {
                ambiguous++;
                if (!drawn)
                    continue;
            } else if (cov < 0) {
                if (drawn || p[0] || p[1] || p[2])
                    fail_msg("%s (%s): pixel (%d, %d) is outside the plane's visible part but holds "
                             "(%u %u %u %u)",
                             sc->name, hint_name(), x, y, p[0], p[1], p[2], p[3]);
                continue;
            } else {
                covered++;
                if (!drawn)
                    fail_msg("%s (%s): pixel (%d, %d) is covered by the plane but was not drawn "
                             "(%u %u %u %u)",
                             sc->name, hint_name(), x, y, p[0], p[1], p[2], p[3]);
            }
            double P[3];
            if (!hit(sc, &pl, px, py, P))
                continue;
            /* S, T and Q are affine on the plane, so they interpolate to
             * S(P), T(P), Q(P) (whatever the triangulation); the fragment's
             * coordinates are S/Q, T/Q */
            double u = 256.0 * affine(sc->sa, P), v = 256.0 * affine(sc->ta, P);
            if (projective(sc)) {
                const double q = affine(sc->qa, P);
                u /= q;
                v /= q;
            }
            if (dist_to_int(u) < BOUNDARY_MARGIN || dist_to_int(v) < BOUNDARY_MARGIN) {
                near_boundary++;
                continue;
            }
            const unsigned i = wrap256(u), j = wrap256(v);
            checked++;
            if (p[0] != i || p[1] != j || p[2] != coord_check(i, j))
                fail_msg("%s (%s): pixel (%d, %d): exact (u, v) = (%.6f, %.6f) is texel (%u, %u), "
                         "hgl fetched (%u, %u) (check %u, want %u)",
                         sc->name, hint_name(), x, y, u, v, i, j, p[0], p[1], p[2], coord_check(i, j));
        }
    print_message("%s, %s: %ld covered pixels, %ld texels checked exactly, %ld within %g texel "
                  "of a boundary, %ld coverage-ambiguous\n",
                  sc->name, hint_name(), covered, checked, near_boundary, BOUNDARY_MARGIN,
                  ambiguous);
    /* The scene must exercise something. */
    assert_true(covered > W * H / 8);
    assert_true(checked > covered * 9 / 10);
    glctx_free(c);
}

static void check_texels(const struct scene *sc)
{
    for (int h = 0; h < 2; h++) {
        g_hint = hints[h];
        check_texels_hint(sc);
    }
}

static void test_floor(void **state)
{
    (void)state;
    check_texels(&floor_scene);
}

static void test_wzero(void **state)
{
    (void)state;
    check_texels(&wzero_scene);
    /* The near plane really cuts this quad on screen (below ndc y =
     * 2 (-1/4) / 1 = -1/2, window row 32): those pixels were judged
     * "not covered" above, and hgl had to leave them. */
    const struct plane pl = plane_of(&wzero_scene);
    const long clipped = near_clipped(&wzero_scene, &pl);
    print_message("%s: %ld pixels removed by the near plane\n", wzero_scene.name, clipped);
    assert_true(clipped > W * 16);
}

static void test_grazing(void **state)
{
    (void)state;
    check_texels(&grazing_scene);
}

static void test_projective(void **state)
{
    (void)state;
    check_texels(&projective_scene);
}

/* ---- level of detail ------------------------------------------------------ */

#define LEVELS 9 /* 256 .. 1 */

static void level_color(int lv, unsigned char c[4])
{
    c[0] = (unsigned char)(10 + 27 * lv);
    c[1] = (unsigned char)(240 - 25 * lv);
    c[2] = (unsigned char)(lv * lv * 3 + 1);
    c[3] = 255;
}

/* Solid-color mipmaps 256 .. 1 on GL_TEXTURE_2D (256 x 256) or GL_TEXTURE_1D
 * (256 wide), the only texture target enabled. */
static void load_solid_mipmaps(GLenum target)
{
    static unsigned char img[256 * 256 * 4];
    unpack_defaults();
    for (int lv = 0; lv < LEVELS; lv++) {
        const int size = 256 >> lv;
        unsigned char c[4];
        level_color(lv, c);
        for (int k = 0; k < size * size; k++)
            memcpy(img + 4 * k, c, 4);
        if (target == GL_TEXTURE_1D)
            glTexImage1D(GL_TEXTURE_1D, lv, GL_RGBA, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        else
            glTexImage2D(GL_TEXTURE_2D, lv, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(target);
    ASSERT_GL_OK();
}

struct lodcfg {
    GLenum target; /* GL_TEXTURE_2D, or GL_TEXTURE_1D: rho from u alone */
    GLenum min_filter;
    int base, max_level;     /* GL_TEXTURE_BASE_LEVEL / MAX_LEVEL */
    double min_lod, max_lod; /* GL_TEXTURE_MIN_LOD / MAX_LOD (float-exact) */
};

static void check_lod_hint(const struct scene *sc, const struct lodcfg *cfg)
{
    struct glctx *c = glctx_new(W, H);
    const GLenum tg = cfg->target;
    load_solid_mipmaps(tg);
    glTexParameteri(tg, GL_TEXTURE_MIN_FILTER, (GLint)cfg->min_filter);
    glTexParameteri(tg, GL_TEXTURE_BASE_LEVEL, cfg->base);
    glTexParameteri(tg, GL_TEXTURE_MAX_LEVEL, cfg->max_level);
    glTexParameterf(tg, GL_TEXTURE_MIN_LOD, (GLfloat)cfg->min_lod);
    glTexParameterf(tg, GL_TEXTURE_MAX_LOD, (GLfloat)cfg->max_lod);
    ASSERT_GL_OK();
    draw_scene(sc);
    read_fb(c, g_fb);
    const struct plane pl = plane_of(sc);
    /* q = min(b + log2(base level size), max_level); size of level b */
    const int b = cfg->base;
    const int p = b + (LEVELS - 1 - b);
    const int q = p < cfg->max_level ? p : cfg->max_level;
    const double wb = 256 >> b, hb = tg == GL_TEXTURE_1D ? 0.0 : 256 >> b; /* 1D: no v */
    long checked = 0, margin = 0, levels_seen = 0;
    bool seen[LEVELS] = {false};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const double px = x + 0.5, py = y + 0.5;
            if (coverage(sc, &pl, px, py) != 1)
                continue;
            const unsigned char *pix = g_fb + 4 * (y * W + x);
            const struct stderiv d = st_exact(sc, &pl, px, py);
            const double ux = wb * d.sx, uy = wb * d.sy, vx = hb * d.tx, vy = hb * d.ty;
            const double rho = fmax(sqrt(ux * ux + vx * vx), sqrt(uy * uy + vy * vy));
            const double lambda = ref_lambda(rho, cfg->min_lod, cfg->max_lod);
            if (cfg->min_filter == GL_NEAREST_MIPMAP_NEAREST) {
                bool near_switch = false;
                for (int k = 0; k < q - b; k++)
                    near_switch |= fabs(lambda - (k + 0.5)) < LOD_MARGIN;
                if (near_switch) {
                    margin++;
                    continue;
                }
                /* magnification (lambda <= c = 0) uses level b as well */
                const int lv = lambda <= 0.0 ? b : ref_level_nearest(lambda, b, q);
                unsigned char want[4];
                level_color(lv, want);
                checked++;
                if (!seen[lv]) {
                    seen[lv] = true;
                    levels_seen++;
                }
                if (memcmp(pix, want, 4) != 0) {
                    int got_lv = -1;
                    for (int k = 0; k < LEVELS; k++) {
                        unsigned char ck[4];
                        level_color(k, ck);
                        if (memcmp(pix, ck, 4) == 0)
                            got_lv = k;
                    }
                    fail_msg("%s (%s), base %d, q %d, lod [%g, %g]: pixel (%d, %d): rho %.9g, lambda "
                             "%.9g: want level %d, got level %d (%u %u %u %u)",
                             sc->name, hint_name(), b, q, cfg->min_lod, cfg->max_lod, x, y, rho,
                             lambda, lv,
                             got_lv, pix[0], pix[1], pix[2], pix[3]);
                }
            } else { /* GL_LINEAR_MIPMAP_LINEAR */
                int d1, d2;
                double f;
                if (lambda <= 0.0) {
                    d1 = d2 = b;
                    f = 0.0;
                } else {
                    ref_levels_linear(lambda, b, q, &d1, &d2, &f);
                }
                unsigned char c1[4], c2[4];
                level_color(d1, c1);
                level_color(d2, c2);
                checked++;
                for (int ch = 0; ch < 4; ch++) {
                    const double want = ((1.0 - f) * c1[ch] + f * c2[ch]) / 255.0;
                    if (!ref_unorm8_ok(want, 1e-6, pix[ch]))
                        fail_msg("%s (%s) LINEAR_MIPMAP_LINEAR, base %d, q %d: pixel (%d, %d): lambda "
                                 "%.9g (levels %d, %d, f %.6f): channel %d is %u, want %.4f",
                                 sc->name, hint_name(), b, q, x, y, lambda, d1, d2, f, ch, pix[ch],
                                 want * 255.0);
                }
            }
        }
    print_message("%s, %s, %s %s, base %d, max level %d, lod [%g, %g]: %ld pixels checked, %ld "
                  "within %g of a level switch, %ld levels seen\n",
                  sc->name, hint_name(), tg == GL_TEXTURE_1D ? "1D" : "2D",
                  cfg->min_filter == GL_NEAREST_MIPMAP_NEAREST ? "NEAREST_MIPMAP_NEAREST"
                                                               : "LINEAR_MIPMAP_LINEAR",
                  b, cfg->max_level, cfg->min_lod, cfg->max_lod, checked, margin, LOD_MARGIN, levels_seen);
    assert_true(checked > W * H / 8);
    if (cfg->min_filter == GL_NEAREST_MIPMAP_NEAREST)
        assert_true(levels_seen >= 3);
    glctx_free(c);
}

static void check_lod(const struct scene *sc, const struct lodcfg *cfg)
{
    for (int h = 0; h < 2; h++) {
        g_hint = hints[h];
        check_lod_hint(sc, cfg);
    }
}

static void test_lod_floor(void **state)
{
    (void)state;
    const struct lodcfg cfgs[] = {
        {GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, 0, 1000, -1000, 1000},
        {GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, 1, 5, -1000, 1000},   /* u = 128 s; q = 5 */
        {GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, 0, 1000, 0.75, 3.25}, /* lambda clamped */
        {GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, 0, 1000, -1000, 1000},
        {GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, 2, 6, -1000, 1000},
        {GL_TEXTURE_1D, GL_NEAREST_MIPMAP_NEAREST, 0, 1000, -1000, 1000},
        {GL_TEXTURE_1D, GL_LINEAR_MIPMAP_LINEAR, 1, 1000, -1000, 1000},
    };
    for (size_t i = 0; i < sizeof cfgs / sizeof cfgs[0]; i++)
        check_lod(&floor_scene, &cfgs[i]);
}

static void test_lod_grazing(void **state)
{
    (void)state;
    const struct lodcfg cfgs[] = {
        {GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, 0, 1000, -1000, 1000},
        {GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, 0, 1000, -1000, 1000},
    };
    for (size_t i = 0; i < sizeof cfgs / sizeof cfgs[0]; i++)
        check_lod(&grazing_scene, &cfgs[i]);
}

static void test_lod_wzero(void **state)
{
    (void)state;
    const struct lodcfg cfg = {GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, 0, 1000, -1000, 1000};
    check_lod(&wzero_scene, &cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_floor),
        cmocka_unit_test(test_wzero),
        cmocka_unit_test(test_grazing),
        cmocka_unit_test(test_projective),
        cmocka_unit_test(test_lod_floor),
        cmocka_unit_test(test_lod_grazing),
        cmocka_unit_test(test_lod_wzero),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
