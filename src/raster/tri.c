/*
 * The pixel loop of homogeneous triangle rasterization, and the fragment
 * stages hgl has so far: texturing, the depth test, the color mask and the
 * write.
 *
 * The loop visits the pixels of Blinn's box row by row and evaluates each
 * edge function afresh at each pixel centre (never as a running sum), so
 * the watertightness argument of raster.h holds at every pixel.  It is
 * specialised, through constant flags to a static inline body, on whether
 * depth is tested, whether color is interpolated and whether a texture is
 * sampled: no per-pixel branches on GL state for those.
 *
 * The depth test runs before texturing: nothing after it in hgl's pipeline
 * (no alpha test yet) can change whether a fragment survives.
 */
#include "raster.h"

#include "exact.h"
#include "kern_ref.h"
#include "kernels.h"
#include "fragment/fragment.h"

#include <limits.h>
#include <math.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

_Static_assert(HGL_TILE_W % HGL_CHUNK == 0, "tiles cut no chunk of the pixel loop");

/* What the pixel loop reads: the prepared triangle and where it goes. */
struct tri_ctx {
    const struct hgl_raster_plan *pl;
    const struct hgl_raster_state *st;
    struct hgl_framebuffer *fb;
    const struct hgl_tri_setup *tri;
    const struct hgl_prepared *p;
    int x0, x1, y0, y1;            /* the part of the box to draw: [x0, x1) x [y0, y1) */
    bool edges_in;                 /* every pixel of it certainly inside the three edges */
    bool planes_in;                /* ... and inside the near, far and user clip planes */
    const struct hgl_kernels *k;   /* the data-parallel stages */
};

/* The exact decision for edge i at pixel (x, y): the sign of
 * sign(det) (v_a x v_b) . (x + 1/2, y + 1/2, 1), and for an exact 0 the tie
 * rule on the exact signs of the edge's a and b. */
static bool edge_inside_exact(const struct hgl_tri_setup *tri, int i, int x, int y)
{
    const double *a = tri->v[(i + 1) % 3], *b = tri->v[(i + 2) % 3];
    int s = hgl_exact_plane_sign(a, b, x + 0.5, y + 0.5, 1.0);
    if (s == 0) {
        double ek[3][4];
        int nk[3];
        hgl_exact_cross(a, b, ek, nk);
        int sa = hgl_expansion_sign(nk[0], ek[0]), sb = hgl_expansion_sign(nk[1], ek[1]);
        if (tri->sign < 0) {
            sa = -sa;
            sb = -sb;
        }
        return sa > 0 || (sa == 0 && sb > 0);
    }
    return tri->sign > 0 ? s > 0 : s < 0;
}

/* Does edge i own pixel (x, y)?  E is its double value there: decided by
 * its sign, or, within the band where rounding could flip that sign, by the
 * exact value (and an exact 0 by the tie rule).  See raster.h. */
static inline bool edge_inside(const struct hgl_tri_setup *tri, int i, double E, int x, int y)
{
    if (E > tri->band[i])
        return true;
    if (E < -tri->band[i])
        return false;
    return edge_inside_exact(tri, i, x, y);
}

/* Texture coordinates and level of detail at one pixel centre. */
struct texcoord {
    double s, t, lambda;
    double q;  /* the interpolated q: > 0 in front of the eye */
};

/* Exact: s/q and t/q as ratios of the coordinate planes, and the spec's rho
 * from their exact derivatives, d(S.p/Q.p)/dx = (S_x - (s/q) Q_x) / Q.p. */
static inline struct texcoord tex_exact(const struct tri_ctx *t, double px, double rs, double rt,
                                        double rq, bool need_lambda)
{
    const struct hgl_sampler *sm = t->st->sampler;
    const double sp = t->p->S[0] * px + rs, tp = t->p->T[0] * px + rt, qp = t->p->Q[0] * px + rq;
    const double iq = 1.0 / qp, s = sp * iq, tt = tp * iq;
    const double w = sm->level[sm->base_level].width, h = sm->level[sm->base_level].height;
    const double ux = (t->p->S[0] - s * t->p->Q[0]) * iq * w, uy = (t->p->S[1] - s * t->p->Q[1]) * iq * w;
    double vx = 0.0, vy = 0.0;
    if (sm->dims == 2) {
        vx = (t->p->T[0] - tt * t->p->Q[0]) * iq * h;
        vy = (t->p->T[1] - tt * t->p->Q[1]) * iq * h;
    }
    /* max(sqrt(A), sqrt(B)) is sqrt(max(A, B)) exactly (sqrt is correctly
     * rounded, so monotonic), NaN cases included: one square root */
    const double A = ux * ux + vx * vx, B = uy * uy + vy * vy, m = A > B ? A : B;
    /* Certain magnification needs no logarithm when only the sample is
     * wanted (need_lambda false): rho = sqrt(m) <= 0.999 makes log2(rho)
     * negative (any log2 within an ulp has the sign of the true value this
     * far from 1), so the clamped lambda is at most max(min_lod, 0) <= c;
     * the sampler then magnifies and ignores lambda's value. */
    if (!need_lambda && m <= 0.998 && sm->min_lod <= hgl_texture_mag_c(sm))
        return (struct texcoord){s, tt, -INFINITY, qp};
    return (struct texcoord){s, tt, hgl_texture_lod_inline(sm, sqrt(m)), qp};
}

/* GL_FASTEST where the single-precision stage (kern_ftex.h) does not take
 * the state: exact at the ends of screen-aligned spans of FAST_SPAN pixels,
 * linear in between where that is close to exact, exact elsewhere.
 *
 * Across a span whose ends have coordinates u_a, u_b (in texels) and
 * q_a, q_b, linear interpolation of u = (S.p)/(Q.p) is off by at most about
 * |u_b - u_a| * r / 4 with r = |q_b - q_a| / min(q_a, q_b).  The span is
 * interpolated when that is within FAST_TOL texels of the level sampled
 * (2^lambda base texels when mipmapping); otherwise, and where an end is
 * not in front of the eye (q <= 0), each pixel is exact.  A level floor
 * has constant q along screen rows, so its spans are all linear and exact.
 * The resulting error is measured in tests/accuracy. */
#define FAST_SPAN 8
#define FAST_TOL 0.5
struct span_cache {
    int seg;
    bool linear;
    struct texcoord a, b;
};

static inline struct texcoord tex_fastest(const struct tri_ctx *t, int x, double rs, double rt,
                                          double rq, struct span_cache *c)
{
    const int seg = x / FAST_SPAN;
    if (seg != c->seg) {
        const struct hgl_sampler *sm = t->st->sampler;
        c->seg = seg;
        c->a = tex_exact(t, seg * FAST_SPAN + 0.5, rs, rt, rq, true);
        c->b = tex_exact(t, seg * FAST_SPAN + FAST_SPAN + 0.5, rs, rt, rq, true);
        c->linear = false;
        double qmin = c->a.q < c->b.q ? c->a.q : c->b.q;
        if (qmin > 0.0) {
            const struct hgl_teximage *im = &sm->level[sm->base_level];
            double du = fabs(c->b.s - c->a.s) * im->width, dv = fabs(c->b.t - c->a.t) * im->height;
            double err = (du > dv ? du : dv) * fabs(c->b.q - c->a.q) / qmin * 0.25;
            bool mip = sm->min_filter != HGL_FILTER_NEAREST && sm->min_filter != HGL_FILTER_LINEAR;
            double lmin = c->a.lambda < c->b.lambda ? c->a.lambda : c->b.lambda;
            if (mip && lmin > 0.0)
                err = ldexp(err, -(int)floor(lmin));
            c->linear = err <= FAST_TOL;
        }
    }
    if (!c->linear)
        return tex_exact(t, x + 0.5, rs, rt, rq, false);
    const double f = (double)(x - seg * FAST_SPAN) / FAST_SPAN;
    return (struct texcoord){c->a.s + f * (c->b.s - c->a.s), c->a.t + f * (c->b.t - c->a.t),
                             c->a.lambda + f * (c->b.lambda - c->a.lambda),
                             c->a.q + f * (c->b.q - c->a.q)};
}

/* The texture stage: sample, then the texture environment.  rgba: the
 * fragment color in, the result out. */
static inline void texture_fragment(const struct tri_ctx *t, struct texcoord tc, double rgba[4])
{
    const struct hgl_sampler *sm = t->st->sampler;
    double texel[4];
    hgl_texture_sample(sm, tc.s, tc.t, tc.lambda, texel);
    if (t->st->texenv == HGL_ENV_MODULATE && sm->base == HGL_BASE_RGBA) {
        /* hgl_texenv_apply's MODULATE of an RGBA texel, inline: Cf Ct and
         * Af At, clamped to [0, 1] as it clamps (NaN stays NaN) */
        for (int k = 0; k < 4; k++) {
            const double v = rgba[k] * texel[k];
            rgba[k] = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
        }
        return;
    }
    hgl_texenv_apply(t->st->texenv, sm->base, t->st->texenv_color, rgba, texel, rgba);
}

/* Narrow [*x0, *x1) to the pixels of a row where edge (a, row term r) can
 * be >= 0, widened by a pixel against rounding in the division: the exact
 * per-pixel test still decides every visited pixel, so this only skips
 * pixels that are certainly outside.  False when no pixel of the row can be
 * inside. */
static inline bool narrow_span(double a, double r, double band, int *x0, int *x1)
{
    r += band; /* where the exact test could still say inside: E >= -band */
    if (a == 0.0)
        return r >= 0.0;
    double xc = -r / a - 0.5; /* the pixel index whose centre is on the edge */
    if (a > 0.0) {
        if (xc > *x0 + 1.0)
            *x0 = xc >= *x1 ? *x1 : (int)xc - 1;
    } else {
        if (xc < *x1 - 2.0)
            *x1 = xc < *x0 - 1.0 ? *x0 : (int)floor(xc) + 2; /* the same pixel of guard */
    }
    return *x0 < *x1;
}

/* With one w at the three vertices, (px, py, 1) = sum l_i v_i / w makes
 * E_i = |det| l_i / w (the edges carry sign(det)): the sum of the edge
 * functions is the constant |det| / w.  Its reciprocal then, else 0. */
static double edge_sum_inverse(const struct hgl_tri_setup *tri)
{
    const double w = tri->v[0][2], inv = w / fabs(tri->det);
    return w > 0.0 && w == tri->v[1][2] && w == tri->v[2][2] && isfinite(inv) && inv > 0.0 ? inv
                                                                                            : 0.0;
}

/* The stencil and depth tests of one fragment at pixel idx, the depth
 * from the triangle's depth plane at this pixel. */
static inline bool stencil_and_depth(const struct tri_ctx *t, const bool depth, size_t idx,
                                     double px, double rz)
{
    const struct hgl_raster_state *st = t->st;
    uint32_t z = 0;
    if (depth)
        z = hgl_fb_depth_value(t->fb, (t->tri->zplane[0] * px + rz) * st->depth_scale +
                                          st->depth_offset + t->tri->depth_offset);
    return hgl_frag_stencil_depth(st, t->fb, idx, depth, z);
}

/* The user clip planes that cut the triangle, at pixel centre (px, py). */
static inline bool inside_clip_planes(const struct hgl_tri_setup *tri, double px, double py)
{
    for (int i = 0; i < tri->nclip; i++)
        if (!(tri->clip[i][0] * px + (tri->clip[i][1] * py + tri->clip[i][2]) >= 0.0))
            return false;
    return true;
}

/* Fog from the perspective-correct eye position l0 e0 + l1 e1 + l2 e2. */
static inline void fog_fragment(const struct tri_ctx *t, double l0, double l1, double l2,
                                double c[4])
{
    double e[3];
    for (int k = 0; k < 3; k++)
        e[k] = l0 * t->p->eye[0][k] + l1 * t->p->eye[1][k] + l2 * t->p->eye[2][k];
    hgl_frag_fog(t->st, e, c);
}

/* The exact coverage decision at a pixel the coverage stage left in doubt. */
static bool doubtful_inside(const struct hgl_tri_setup *tri, int x, int y, double r0, double r1,
                            double r2)
{
    const double px = x + 0.5;
    const double E0 = tri->e[0][0] * px + r0;
    const double E1 = tri->e[1][0] * px + r1;
    const double E2 = tri->e[2][0] * px + r2;
    return edge_inside(tri, 0, E0, x, y) && edge_inside(tri, 1, E1, x, y) &&
           edge_inside(tri, 2, E2, x, y);
}

/* Is every pixel of x0 .. x0 + n - 1 certainly inside the three edges (the
 * coverage stage's answer 1 at each)?  Each edge's value a px + r, rounded
 * operation by operation, is a monotonic function of px: between its
 * values at the chunk's two ends.  So when both ends are beyond the band of
 * doubt, so is every pixel between: the chunk is accepted whole, with the
 * answer the pixels would give. */
static inline bool chunk_inside(const struct hgl_cov_args *c, int x0, int n)
{
    const double pa = x0 + 0.5, pb = x0 + n - 1 + 0.5;
    for (int k = 0; k < 3; k++)
        if (!(c->a[k] * pa + c->r[k] > c->band[k] && c->a[k] * pb + c->r[k] > c->band[k]))
            return false;
    return true;
}

/* Can no pixel of x0 .. x0 + n - 1 pass the depth test?  Each IEEE
 * operation rounds monotonically, so the computed depth value of
 * hgl_ref_depth_value is a monotonic function of x along the row: between
 * its values at the two ends (when they are finite).  Against the range of
 * the stored values, that decides a whole chunk for the ordering tests
 * without touching its pixels one by one; the answer is the one the
 * pixels would give. */
static bool chunk_hidden(const struct hgl_depth_args *d, const struct hgl_kernels *K, int x0,
                         int n, const uint32_t *zrow)
{
    const unsigned f = d->func;
    if (f != 1 && f != 3 && f != 4 && f != 6)
        return f == 0; /* NEVER hides all; EQUAL, NOTEQUAL, ALWAYS: per pixel */
    const double pa = x0 + 0.5, pb = x0 + n - 1 + 0.5;
    const double va = (d->za * pa + d->rz) * d->scale + d->offset + d->toffset;
    const double vb = (d->za * pb + d->rz) * d->scale + d->offset + d->toffset;
    if (!isfinite(va) || !isfinite(vb))
        return false;
    const uint32_t za = hgl_ref_depth_of(d, va), zb = hgl_ref_depth_of(d, vb);
    const uint32_t zlo = za < zb ? za : zb, zhi = za < zb ? zb : za;
    uint32_t slo, shi;
    K->zrange(zrow + x0, n, &slo, &shi);
    switch (f) {
    case 1: return zlo >= shi;  /* LESS */
    case 3: return zlo > shi;   /* LEQUAL */
    case 4: return zhi <= slo;  /* GREATER */
    default: return zhi < slo;  /* GEQUAL */
    }
}

/* The color stage's c0, d1 and d2 from triangle p's vertex colors. */
static inline void color_deltas(const struct hgl_prepared *p, struct hgl_color_args *cc)
{
    for (int k = 0; k < 4; k++) {
        const double a0 = p->color[0][k];
        cc->c0[k] = a0;
        cc->d1[k] = p->color[1][k] - a0;
        cc->d2[k] = p->color[2][k] - a0;
    }
}

/* Are a triangle's three colors (four floats each) the same, bit for bit?
 * (Then they interpolate to themselves, and the flat path draws it.) */
static inline bool colors_equal3(const float *c0, const float *c1, const float *c2)
{
#if defined(__SSE2__)
    const __m128i i0 = _mm_loadu_si128((const __m128i *)(const void *)c0);
    const __m128i i1 = _mm_loadu_si128((const __m128i *)(const void *)c1);
    const __m128i i2 = _mm_loadu_si128((const __m128i *)(const void *)c2);
    return _mm_movemask_epi8(_mm_and_si128(_mm_cmpeq_epi32(i0, i1), _mm_cmpeq_epi32(i0, i2))) == 0xffff;
#else
    return memcmp(c0, c1, 4 * sizeof *c0) == 0 && memcmp(c0, c2, 4 * sizeof *c0) == 0;
#endif
}

/* Are w and q the same at a triangle's three vertices? (Then the sum of
 * the edge functions is det / w throughout, and Q is q times it: its
 * texture coordinates are affine on screen.) */
static inline bool tex_affine3(const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                               const struct hgl_rvertex *v2)
{
    return v0->clip[3] == v1->clip[3] && v1->clip[3] == v2->clip[3] && v0->attr[7] == v1->attr[7] &&
           v1->attr[7] == v2->attr[7];
}

/* The float texture stage's colors: smooth, c0 and the differences of c1
 * and c2 from it (in float); else flat's, with no differences. */
static inline void ftex_colors(struct hgl_ftex_args *fa, bool smooth, const float *c0, const float *c1,
                               const float *c2, const float *flat)
{
#if defined(__SSE2__)
    const __m128 a0 = _mm_loadu_ps(smooth ? c0 : flat), zero = _mm_setzero_ps();
    _mm_storeu_ps(fa->c0, a0);
    _mm_storeu_ps(fa->d1, smooth ? _mm_sub_ps(_mm_loadu_ps(c1), a0) : zero);
    _mm_storeu_ps(fa->d2, smooth ? _mm_sub_ps(_mm_loadu_ps(c2), a0) : zero);
#else
    for (int k = 0; k < 4; k++) {
        const float a0 = smooth ? c0[k] : flat[k];
        fa->c0[k] = a0;
        fa->d1[k] = smooth ? c1[k] - a0 : 0.0f;
        fa->d2[k] = smooth ? c2[k] - a0 : 0.0f;
    }
#endif
}

/* The float texture stage's arguments for triangle p but the row's. */
static inline void ftex_args(const struct hgl_raster_state *st, const struct hgl_prepared *p,
                             bool smooth, struct hgl_ftex_args *fa)
{
    fa->sm = st->sampler;
    fa->S[0] = p->S[0];
    fa->S[1] = p->S[1];
    fa->T[0] = p->T[0];
    fa->T[1] = p->T[1];
    fa->Q[0] = p->Q[0];
    fa->Q[1] = p->Q[1];
    fa->smooth = smooth;
    fa->replace = st->texenv == HGL_ENV_REPLACE;
    fa->affine = p->tex_affine;
    fa->qa = p->Q[2];
    fa->ea = (p->tri.e[0][2] + p->tri.e[1][2]) + p->tri.e[2][2];
    for (int k = 0; k < 3; k++)
        fa->a[k] = p->tri.e[k][0];
    float flat[4];
    for (int k = 0; k < 4; k++)
        flat[k] = (float)p->flat_color[k];
    ftex_colors(fa, smooth, p->color[0], p->color[1], p->color[2], flat);
    fa->pre = p->ftex_pre;
    if (p->ftex_pre) {
        fa->vq = p->vq;
        fa->ve = p->ve;
        memcpy(fa->pv, p->pv, sizeof fa->pv);
        fa->plam = p->plam;
    }
}

/* The pixel loop.  Constant flags: depth (a depth test runs), smooth (color
 * is interpolated), tex (a texture is sampled), ops (any of the alpha test,
 * stencil test, fog, blending or logic op is on).  With no alpha test, stencil
 * and depth run before the color is computed, so hidden pixels are never
 * textured; the alpha test needs the color first, and then they follow it,
 * in the spec's order.
 *
 * Each row's span is worked in chunks of HGL_CHUNK pixels, stage by stage
 * (kernels.h): coverage of the whole chunk (accepted whole when its ends
 * are certainly inside, else pixel by pixel, the exact test only where the
 * double values leave it in doubt), then the depth test of the covered
 * pixels (without stencil and alpha tests), then the color, the
 * untextured smooth case all in one kernel.  The stages compute per pixel
 * exactly what a pixel-by-pixel loop would: the same expressions, from the
 * same screen-aligned positions, never a running sum. */
static inline void raster_body(const struct tri_ctx *t, const bool depth, const bool smooth,
                               const bool tex, const bool ops)
{
    const struct hgl_tri_setup *tri = t->tri;
    const struct hgl_raster_state *st = t->st;
    struct hgl_framebuffer *fb = t->fb;
    const struct hgl_kernels *K = t->k;
    const struct hgl_raster_plan *pl = t->pl;
    const bool late = ops && pl->late;
    /* the depth stage (hgl_raster_plan) */
    const bool zk = depth && pl->zk;
    /* the color stage: smooth color, written as it is */
    const bool ck = smooth && !tex && !ops && pl->color15;
    /* the near, far and user clip planes, unless the part is inside them all */
    const bool edges_in = t->edges_in;
    const bool dplanes = tri->test_depth_planes && !t->planes_in;
    const int nclip = t->planes_in ? 0 : tri->nclip;
    const bool planes = dplanes || nclip || st->polygon_stipple;
    /* the single-precision texture stage (hgl_raster_plan) */
    const bool fk = tex && !ops && pl->fk;
    struct hgl_ftex_args fa;
    if (fk)
        ftex_args(st, t->p, smooth, &fa);

    struct hgl_cov_args ca = {{tri->e[0][0], tri->e[1][0], tri->e[2][0]},
                              {0.0, 0.0, 0.0},
                              {tri->band[0], tri->band[1], tri->band[2]}};
    struct hgl_depth_args da = pl->da;
    da.za = tri->zplane[0];
    da.toffset = tri->depth_offset;
    /* (0: the sum is divided out per pixel; only the color and fog of the
     * stages below read it) */
    const double cinv = ck || (smooth && !fk) || (ops && st->fog) ? edge_sum_inverse(tri) : 0.0;
    struct hgl_color_args cc;
    cc.inv = cinv;
    if (ck) {
        for (int k = 0; k < 3; k++)
            cc.a[k] = tri->e[k][0];
        color_deltas(t->p, &cc);
    }

    const int px0 = t->x0, px1 = t->x1, py0 = t->y0, py1 = t->y1;
    hgl_prefetch_small_rows(fb, (struct hgl_rect){px0, py0, px1, py1}, depth);
    struct span_cache cache = {.seg = -1};
    for (int y = py0; y < py1; y++) {
        const double py = y + 0.5;
        const double r0 = tri->e[0][1] * py + tri->e[0][2];
        const double r1 = tri->e[1][1] * py + tri->e[1][2];
        const double r2 = tri->e[2][1] * py + tri->e[2][2];
        const double rn = dplanes ? tri->near[1] * py + tri->near[2] : 0.0;
        const double rf = dplanes ? tri->far[1] * py + tri->far[2] : 0.0;
        const double rz = tri->zplane[1] * py + tri->zplane[2];
        const double rs = tex ? t->p->S[1] * py + t->p->S[2] : 0.0;
        const double rt = tex ? t->p->T[1] * py + t->p->T[2] : 0.0;
        const double rq = tex ? t->p->Q[1] * py + t->p->Q[2] : 0.0;
        cache.seg = -1; /* (a new row: nothing of it cached) */
        int xs = px0, xe = px1;
        /* (a box a few pixels wide is tested whole: cheaper than the three
         * divisions of narrowing it) */
        if (!edges_in && xe - xs > 12 && (!narrow_span(tri->e[0][0], r0, tri->band[0], &xs, &xe) ||
                             !narrow_span(tri->e[1][0], r1, tri->band[1], &xs, &xe) ||
                             !narrow_span(tri->e[2][0], r2, tri->band[2], &xs, &xe)))
            continue;
        const size_t row = (size_t)y * (size_t)fb->width;
        ca.r[0] = r0;
        ca.r[1] = r1;
        ca.r[2] = r2;
        da.rz = rz;
        if (ck) {
            cc.r[0] = r0;
            cc.r[1] = r1;
            cc.r[2] = r2;
        }
        if (fk) {
            fa.rs = rs;
            fa.rt = rt;
            fa.rq = rq;
            fa.r[0] = r0;
            fa.r[1] = r1;
            fa.r[2] = r2;
        }

        /* chunks are aligned groups of HGL_CHUNK pixels (the first and last
         * ones cut to the span) */
        for (int x0 = xs, n = 0; x0 < xe; x0 += n) {
            const int end = (x0 & ~(HGL_CHUNK - 1)) + HGL_CHUNK;
            n = (xe < end ? xe : end) - x0;
            /* (short spans are mostly not covered at all: coverage first, so
             * that their depth values are not even read) */
            if (zk && n >= 16 && chunk_hidden(&da, K, x0, n, fb->depth + row))
                continue;
            uint8_t cov[HGL_CHUNK];
            /* spans shorter than a vector: the reference pixel by pixel,
             * inline (what every kernel does with such a span anyway) */
            const bool short_span = n < 4;
            unsigned any = 0;
            if (edges_in) {
                memset(cov, 1, (size_t)n); /* the block was accepted whole */
                any = 1;
            } else if (short_span) {
                for (int i = 0; i < n; i++)
                    any |= cov[i] = hgl_ref_cov(&ca, x0 + i);
            } else if (n >= 16 && chunk_inside(&ca, x0, n)) {
                memset(cov, 1, (size_t)n); /* accepted whole */
                any = 1;
            } else {
                any = K->coverage(&ca, x0, n, cov);
            }
            if (!any)
                continue;
            if ((any & 2) || planes) {
                any = 0;
                for (int i = 0; i < n; i++) {
                    if (cov[i] == 2)
                        cov[i] = doubtful_inside(tri, x0 + i, y, r0, r1, r2);
                    if (planes && cov[i]) {
                        const double px = x0 + i + 0.5;
                        if (dplanes &&
                            !(tri->near[0] * px + rn >= 0.0 && tri->far[0] * px + rf >= 0.0))
                            cov[i] = 0;
                        else if (nclip && !inside_clip_planes(tri, px, py))
                            cov[i] = 0;
                        else if (st->polygon_stipple &&
                                 !(st->stipple_mask[y & 31] >> ((x0 + i) & 31) & 1))
                            cov[i] = 0; /* the polygon stipple (spec 3.5.2) */
                    }
                    any |= cov[i];
                }
                if (!any)
                    continue;
            }
            if (zk) {
                int pass = 0;
                if (short_span) {
                    for (int i = 0; i < n; i++)
                        pass += cov[i] =
                            (uint8_t)hgl_ref_depth_on(&da, x0 + i, fb->depth + row, cov[i]);
                } else {
                    pass = K->depth(&da, x0, n, cov, fb->depth + row);
                }
                if (!pass)
                    continue;
            }
            if (ck) {
                uint8_t *out = fb->color + 4 * (row + (size_t)x0);
                if (short_span) {
                    for (int i = 0; i < n; i++)
                        if (cov[i])
                            hgl_ref_color(&cc, x0 + i, out + 4 * i);
                } else {
                    K->color(&cc, x0, n, cov, out);
                }
                continue;
            }

            if (fk) {
                /* (a vector of eight lanes does even a short span at once) */
                K->ftex(&fa, x0, n, cov, fb->color + 4 * (row + (size_t)x0));
                continue;
            }

            for (int i = 0; i < n; i++) {
                if (!cov[i])
                    continue;
                const int x = x0 + i;
                const double px = x + 0.5;
                const size_t idx = row + (size_t)x;
                if (!zk && (depth || ops) && !late && !stencil_and_depth(t, depth, idx, px, rz))
                    continue;

                uint8_t *dst = fb->color + 4 * idx;
                if (!smooth && !tex && !ops) {
                    hgl_write_color(dst, t->p->flat_rgba, st->color_mask);
                    continue;
                }
                double c[4];
                const double E0 = tri->e[0][0] * px + r0;
                const double E1 = tri->e[1][0] * px + r1;
                const double E2 = tri->e[2][0] * px + r2;
                if (smooth) {
                    /* a0 + l1 (a1 - a0) + l2 (a2 - a0): a component equal at the
                     * three vertices interpolates to exactly that value (so the
                     * alpha test of a constant alpha is decided exactly). */
                    const double inv = cinv != 0.0 ? cinv : 1.0 / (E0 + E1 + E2);
                    const double l1 = E1 * inv, l2 = E2 * inv;
                    for (int k = 0; k < 4; k++) {
                        const double a0 = t->p->color[0][k];
                        c[k] = a0 + l1 * (t->p->color[1][k] - a0) + l2 * (t->p->color[2][k] - a0);
                    }
                } else {
                    memcpy(c, t->p->flat_color, sizeof c);
                }
                if (tex)
                    texture_fragment(t,
                                     st->tex_fastest ? tex_fastest(t, x, rs, rt, rq, &cache)
                                                     : tex_exact(t, px, rs, rt, rq, false),
                                     c);
                if (ops && st->fog) {
                    const double inv = cinv != 0.0 ? cinv : 1.0 / (E0 + E1 + E2);
                    fog_fragment(t, E0 * inv, E1 * inv, E2 * inv, c);
                }
                if (late &&
                    (!hgl_frag_alpha(st, c[3]) || !stencil_and_depth(t, depth, idx, px, rz)))
                    continue;
                hgl_frag_blend_write(st, dst, c);
            }
        }
    }
}

typedef void (*raster_fn)(const struct tri_ctx *t);
#define RASTER_VARIANT(d, s, x, o)                                                                 \
    static void raster_##d##s##x##o(const struct tri_ctx *t) { raster_body(t, d, s, x, o); }
RASTER_VARIANT(0, 0, 0, 0) RASTER_VARIANT(0, 0, 0, 1) RASTER_VARIANT(0, 0, 1, 0)
RASTER_VARIANT(0, 0, 1, 1) RASTER_VARIANT(0, 1, 0, 0) RASTER_VARIANT(0, 1, 0, 1)
RASTER_VARIANT(0, 1, 1, 0) RASTER_VARIANT(0, 1, 1, 1) RASTER_VARIANT(1, 0, 0, 0)
RASTER_VARIANT(1, 0, 0, 1) RASTER_VARIANT(1, 0, 1, 0) RASTER_VARIANT(1, 0, 1, 1)
RASTER_VARIANT(1, 1, 0, 0) RASTER_VARIANT(1, 1, 0, 1) RASTER_VARIANT(1, 1, 1, 0)
RASTER_VARIANT(1, 1, 1, 1)
/* Indexed by depth * 8 + smooth * 4 + texture * 2 + ops. */
static const raster_fn raster_fns[16] = {
    raster_0000, raster_0001, raster_0010, raster_0011, raster_0100, raster_0101,
    raster_0110, raster_0111, raster_1000, raster_1001, raster_1010, raster_1011,
    raster_1100, raster_1101, raster_1110, raster_1111};

bool hgl_prepare_triangle(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                          const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                          const struct hgl_rvertex *provoking, struct hgl_prepared *p)
{
    return hgl_prepare_box(st, v0, v1, v2, p) && hgl_prepare_finish(st, v0, v1, v2, provoking, p);
}

bool hgl_prepare_box(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                     const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                     struct hgl_prepared *p)
{
    return hgl_setup_box(st, v0, v1, v2, &p->tri);
}

bool hgl_prepare_finish(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                        const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                        const struct hgl_rvertex *provoking, struct hgl_prepared *p)
{
    if (!hgl_setup_finish(st, v0, v1, v2, &p->tri))
        return false;
    hgl_prepare_attrs(st, v0, v1, v2, provoking, p, NULL, 0);
    return true;
}

void hgl_prepare_attrs(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                       const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                       const struct hgl_rvertex *provoking, struct hgl_prepared *p,
                       const struct hgl_ftex_quad *tq, int lane)
{
    /* Two-sided lighting: back faces take the back colors (spec 2.13.1). */
    const int co = st->two_sided && !p->tri.front ? 8 : 0;
    bool smooth = !st->flat;
    const struct hgl_rvertex *vs[3] = {v0, v1, v2};
    /* what the pixel loop reads of the varyings: the colors (smooth) and
     * the eye positions (fog, flat or smooth) */
    if (st->fog)
        for (int i = 0; i < 3; i++)
            memcpy(p->eye[i], vs[i]->attr + HGL_VARYING_EYE, sizeof p->eye[i]);
    if (smooth) {
        for (int i = 0; i < 3; i++)
            memcpy(p->color[i], vs[i]->attr + co, sizeof p->color[i]);
        if (colors_equal3(v0->attr + co, v1->attr + co, v2->attr + co)) {
            smooth = false;
            provoking = v0;
        }
    }
    p->smooth = smooth;
    p->ftex_pre = false;
    if (!smooth)
        for (int c = 0; c < 4; c++) {
            p->flat_color[c] = provoking->attr[co + c];
            p->flat_rgba[c] = hgl_unorm8(provoking->attr[co + c]);
        }
    if (st->sampler) {
        p->tex_affine = tex_affine3(v0, v1, v2);
        if (tq) {
            for (int k = 0; k < 3; k++) {
                p->S[k] = tq->S[k][lane];
                p->T[k] = tq->T[k][lane];
                p->Q[k] = tq->Q[k][lane];
            }
            p->ftex_pre = p->tex_affine;
            p->vq = tq->vq[lane];
            p->ve = tq->ve[lane];
            for (int k = 0; k < 9; k++)
                p->pv[k] = tq->pv[k][lane];
            p->plam = tq->lam[lane];
        } else {
            for (int k = 0; k < 3; k++) {
                p->S[k] = p->T[k] = p->Q[k] = 0.0;
                for (int i = 0; i < 3; i++) {
                    p->S[k] += (double)vs[i]->attr[4] * p->tri.e[i][k];
                    p->T[k] += (double)vs[i]->attr[5] * p->tri.e[i][k];
                    p->Q[k] += (double)vs[i]->attr[7] * p->tri.e[i][k];
                }
            }
        }
    }
}

/* The pixels in both a and b (empty when x0 >= x1 or y0 >= y1). */
static inline struct hgl_rect rect_meet(struct hgl_rect a, struct hgl_rect b)
{
    return (struct hgl_rect){a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0,
                             a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1};
}

static inline bool rect_same(struct hgl_rect a, struct hgl_rect b)
{
    return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

/* The values of f[0] px + (f[1] py + f[2]) at the pixel centres of r, as
 * the pixel loop computes them, lie between the least and the greatest of
 * their values at r's four corner pixels: each rounded operation is
 * monotonic, so the computed value is monotonic in px and in py, in the
 * same direction across the whole rectangle.  False when a corner's value is
 * NaN (then nothing is known). */
static bool rect_range(const double f[3], struct hgl_rect r, double *lo, double *hi)
{
    const double xa = r.x0 + 0.5, xb = r.x1 - 0.5;
    const double ra = f[1] * (r.y0 + 0.5) + f[2], rb = f[1] * (r.y1 - 0.5) + f[2];
    const double v[4] = {f[0] * xa + ra, f[0] * xb + ra, f[0] * xa + rb, f[0] * xb + rb};
    double l = v[0], h = v[0];
    for (int i = 1; i < 4; i++) {
        l = v[i] < l ? v[i] : l;
        h = v[i] > h ? v[i] : h;
    }
    *lo = l;
    *hi = h;
    return v[0] == v[0] && v[1] == v[1] && v[2] == v[2] && v[3] == v[3];
}

/* Decide the pixels of r at once where the tests allow it: false when no
 * pixel of r can be drawn (all certainly outside one edge, or outside one
 * plane); otherwise t->edges_in says that every pixel is certainly inside
 * the three edges (beyond the band of doubt, so the coverage stage would
 * answer 1 at each), and t->planes_in that every pixel is inside the near,
 * far and user clip planes.  These are the answers the pixels themselves
 * would give. */
static bool classify_rect(const struct hgl_tri_setup *tri, struct hgl_rect r, struct tri_ctx *t)
{
    double lo, hi;
    bool in = true;
    for (int k = 0; k < 3; k++) {
        if (!rect_range(tri->e[k], r, &lo, &hi)) {
            in = false;
            continue;
        }
        if (hi < -tri->band[k])
            return false;
        in = in && lo > tri->band[k];
    }
    bool pin = true;
    const double(*pl[2 + HGL_MAX_CLIP_PLANES])[3];
    int np = 0;
    if (tri->test_depth_planes) {
        pl[np++] = &tri->near;
        pl[np++] = &tri->far;
    }
    for (int i = 0; i < tri->nclip; i++)
        pl[np++] = &tri->clip[i];
    for (int i = 0; i < np; i++) {
        if (!rect_range(*pl[i], r, &lo, &hi)) {
            pin = false;
            continue;
        }
        if (hi < 0.0)
            return false;
        pin = pin && lo >= 0.0;
    }
    t->edges_in = in;
    t->planes_in = pin;
    return true;
}

/* The least and greatest depth values the pixel loop computes at the pixel
 * centres of r (stencil_and_depth, hgl_ref_depth_value): the value is
 * ((f px + r_y) scale + offset) + toffset, rounded operation by operation,
 * each monotonic in its argument, then hgl_fb_depth_value, monotonic too;
 * so the extremes are those at the corners, where rect_range finds the
 * plane's.  False when they are not finite (nothing is known). */
static bool depth_range(const struct hgl_raster_state *st, const struct hgl_framebuffer *fb,
                        const struct hgl_tri_setup *tri, struct hgl_rect r, uint32_t *zlo,
                        uint32_t *zhi)
{
    double lo, hi;
    if (!rect_range(tri->zplane, r, &lo, &hi))
        return false;
    const double a = lo * st->depth_scale + st->depth_offset + tri->depth_offset;
    const double b = hi * st->depth_scale + st->depth_offset + tri->depth_offset;
    if (!isfinite(a) || !isfinite(b))
        return false;
    const uint32_t za = hgl_fb_depth_value(fb, a), zb = hgl_fb_depth_value(fb, b);
    *zlo = za < zb ? za : zb;
    *zhi = za < zb ? zb : za;
    return true;
}

/* Parts of fewer pixels are not judged against their tile's depth bound:
 * the pixel loop's own early test (chunk_hidden) costs them less. */
#define HIZ_MIN_PIXELS 64

/* Is every pixel of part r of tile b certainly hidden: its depth value at
 * least the tile's bound under LESS, above it under LEQUAL, so that the
 * test fails wherever the buffer holds a value no greater?  A bound that
 * does not tell, for a part of half the tile or more, is first read off
 * the buffer (the tile's greatest value: a quad's two triangles, say, each
 * cover a tile on their diagonal only in part, and lower no bound there),
 * once until a part drawn in the tile writes depth values (which may then
 * lie below it), or the bound is set or lowered. */
static bool hiz_skip(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                     const struct hgl_kernels *K, const struct hgl_tri_setup *tri,
                     struct hgl_rect r, int b)
{
    const int area = (r.x1 - r.x0) * (r.y1 - r.y0);
    uint32_t lo, hi;
    if (area < HIZ_MIN_PIXELS || !depth_range(st, fb, tri, r, &lo, &hi))
        return false;
    const bool less = st->depth_func == HGL_DEPTH_LESS;
    if (less ? lo >= fb->zmax[b] : lo > fb->zmax[b])
        return true;
    if ((fb->pend_any & HGL_PEND_DEPTH) && (fb->pending[b] & HGL_PEND_DEPTH))
        /* (a deferred clear: pend_z is every value) */
        return less ? lo >= fb->pend_z : lo > fb->pend_z;
    if (fb->zscanned[b] || 2 * area < HGL_TILE_W * HGL_TILE_H)
        return false;
    const struct hgl_rect tile = hgl_fb_tile(fb, b);
    uint32_t mx = 0;
    for (int y = tile.y0; y < tile.y1; y++) {
        uint32_t rlo, rhi;
        K->zrange(fb->depth + (size_t)y * (size_t)fb->width + (size_t)tile.x0, tile.x1 - tile.x0,
                  &rlo, &rhi);
        mx = rhi > mx ? rhi : mx;
    }
    fb->zmax[b] = mx;
    fb->zscanned[b] = 1;
    return less ? lo >= mx : lo > mx;
}

/* The deferred clears (fb/framebuffer.h) of the buffers in bits written
 * in the tiles r meets. */
static inline void resolve_rect(struct hgl_framebuffer *fb, struct hgl_rect r, unsigned bits)
{
    /* (r is in the framebuffer: no negative coordinates) */
    const unsigned tx0 = (unsigned)r.x0 / HGL_TILE_W, tx1 = (unsigned)(r.x1 - 1) / HGL_TILE_W;
    const unsigned ty0 = (unsigned)r.y0 / HGL_TILE_H, ty1 = (unsigned)(r.y1 - 1) / HGL_TILE_H;
    if (tx0 == tx1 && ty0 == ty1) { /* (one tile: a small triangle's mostly) */
        hgl_fb_resolve_tile(fb, (int)(ty0 * (unsigned)fb->tiles_x + tx0), bits);
        return;
    }
    for (unsigned ty = ty0; ty <= ty1; ty++)
        for (unsigned tx = tx0; tx <= tx1; tx++)
            hgl_fb_resolve_tile(fb, (int)(ty * (unsigned)fb->tiles_x + tx), bits);
}

/* Draw the part r of the box with fn, as classified (t->edges_in,
 * t->planes_in).  With `blocks`, a part not accepted whole goes block by
 * block of HGL_BLOCK_ROWS rows, each again rejected or accepted whole
 * where it can be. */
static inline void raster_part(raster_fn fn, struct tri_ctx *t, struct hgl_rect r, bool blocks)
{
    t->x0 = r.x0;
    t->x1 = r.x1;
    if (!blocks || (t->edges_in && t->planes_in) || r.y1 - r.y0 <= HGL_BLOCK_ROWS) {
        t->y0 = r.y0;
        t->y1 = r.y1;
        fn(t);
        return;
    }
    for (int y = r.y0; y < r.y1;) {
        const int end = (y / HGL_BLOCK_ROWS + 1) * HGL_BLOCK_ROWS;
        const struct hgl_rect b = rect_meet(r, (struct hgl_rect){r.x0, y, r.x1, end});
        if (classify_rect(t->tri, b, t)) {
            t->y0 = b.y0;
            t->y1 = b.y1;
            fn(t);
        }
        y = b.y1;
    }
}

bool hgl_raster_tiny_on = true;

void hgl_raster_plan(struct hgl_raster_plan *pl, const struct hgl_raster_state *st,
                     struct hgl_framebuffer *fb)
{
    pl->st = st;
    pl->fb = fb;
    pl->k = hgl_kernels();
    pl->queue = NULL;
    const bool depth = st->depth_test && fb->depth;
    const bool tex = st->sampler != NULL;
    const bool ops = st->alpha_test || st->stencil_test || st->blend || st->logic_op || st->fog;
    pl->depth = depth;
    /* raster_fns' index: depth * 8 + smooth * 4 + texture * 2 + ops */
    pl->variant = (depth ? 8u : 0u) + (tex ? 2u : 0u) + (ops ? 1u : 0u);
    pl->less_equal = st->depth_func == HGL_DEPTH_LESS || st->depth_func == HGL_DEPTH_LEQUAL;
    /* The tiles' depth bounds (fb/framebuffer.h, zmax), under LESS and
     * LEQUAL without a stencil test (whose depth-fail operation a skipped
     * pixel would miss): a part whose every pixel would fail against its
     * tile's bound is skipped; and where the triangle certainly covers a
     * tile whole and writes every pixel of it (no alpha test or stipple to
     * drop one), each pixel then holds at most the triangle's depth there
     * (the less of the two), so the bound comes down to the part's
     * greatest depth value if that is less. */
    pl->hiz = depth && fb->zmax && !fb->hiz_off && !st->stencil_test && pl->less_equal;
    pl->lower = pl->hiz && st->depth_write && !st->alpha_test && !st->polygon_stipple;
    /* The deferred clears of the buffers a triangle reads or writes are
     * written in each tile it draws in first, but for the color of a tile
     * the triangle overwrites whole: one it covers entirely whose every
     * pixel passes (no alpha, stencil or stipple test; a depth test, if
     * any, passed by the triangle's depth values wherever the tile holds
     * the clear's) and takes the fragment's color as it is. */
    pl->touch = HGL_PEND_COLOR | (depth ? HGL_PEND_DEPTH : 0u) |
                (st->stencil_test ? HGL_PEND_STENCIL : 0u);
    pl->overwrite = st->color_mask == 15u && !st->blend && !st->logic_op && !st->alpha_test &&
                    !st->stencil_test && !st->polygon_stipple && (!depth || pl->less_equal);
    pl->late = ops && st->alpha_test;
    /* the depth stage: no stencil, no alpha test, depth values below 2^31 */
    pl->zk = depth && !st->stencil_test && !pl->late && fb->depth_max <= 0x7fffffffu;
    pl->color15 = st->color_mask == 15u;
    /* the single-precision texture stage of GL_FASTEST and GL_DONT_CARE
     * (kern_ftex.h): the states it computes, with nothing after texturing
     * but the write, and the depth test (if any) already done by the depth
     * stage */
    const struct hgl_sampler *sm = st->sampler;
    pl->fk = tex && !ops && (!depth || pl->zk) && st->tex_float && pl->color15 &&
             sm->pot_repeat &&
             (st->texenv == HGL_ENV_MODULATE
                  ? sm->base == HGL_BASE_RGBA || sm->base == HGL_BASE_RGB
                  : st->texenv == HGL_ENV_REPLACE && sm->base == HGL_BASE_RGBA);
    pl->tiny = hgl_raster_tiny_on && pl->zk && !tex && !ops && pl->color15 &&
               !st->polygon_stipple;
    pl->tiny_tex = hgl_raster_tiny_on && pl->fk && pl->zk && !st->polygon_stipple;
    pl->da = (struct hgl_depth_args){0.0,
                                     0.0,
                                     st->depth_scale,
                                     st->depth_offset,
                                     0.0,
                                     (double)fb->depth_max,
                                     fb->depth_max,
                                     (unsigned)st->depth_func,
                                     st->depth_write};
}

/* The float texture stage (fa) over the pixels of small box b that passed
 * the tiny stage (pass), the texture planes' constant terms S2, T2 and Q2,
 * the rows' edge terms b's. */
static void tiny_texture(const struct hgl_raster_plan *pl, const struct hgl_tiny_args *b, const unsigned *pass,
                         struct hgl_ftex_args *fa, double S2, double T2, double Q2)
{
    const struct hgl_ftex_box tb = {b->x0, b->y0, b->w, b->h, pass, S2, T2, Q2,
                                    {hgl_tiny_e(b, 0, 1), hgl_tiny_e(b, 1, 1), hgl_tiny_e(b, 2, 1)},
                                    {hgl_tiny_e(b, 0, 2), hgl_tiny_e(b, 1, 2), hgl_tiny_e(b, 2, 2)}};
    pl->k->ftex_box(fa, &tb, pl->fb->color, (size_t)pl->fb->width, pl->queue);
}

/* hgl_raster_planned's part r (not empty) of a small triangle through the
 * tiny stage (and the texture stage after it): false, nothing drawn, when
 * a pixel's coverage is in doubt. */
static bool raster_tiny(const struct hgl_raster_plan *pl, const struct hgl_prepared *p,
                        struct hgl_rect r)
{
    const struct hgl_tri_setup *tri = &p->tri;
    struct hgl_framebuffer *fb = pl->fb;
    /* (the plan's arguments as they are where the triangle's offset is
     * theirs, 0 without glPolygonOffset: no copy) */
    const struct hgl_depth_args *dp = &pl->da;
    struct hgl_depth_args da;
    if (memcmp(&tri->depth_offset, &pl->da.toffset, sizeof(double)) != 0) {
        da = pl->da;
        da.toffset = tri->depth_offset;
        dp = &da;
    }
    const struct hgl_tiny_args b = {r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, &tri->e[0][0], tri->band, tri->zplane, 1};
    unsigned pass[HGL_TINY_H];
    const size_t stride = (size_t)fb->width;
    if (!pl->tiny_tex) {
        struct hgl_color_args cc;
        cc.inv = edge_sum_inverse(tri);
        color_deltas(p, &cc);
        return pl->k->tiny(&b, dp, fb->depth, &cc, fb->color, stride, pass);
    }
    /* textured: the coverage and depth of the box, then the texture stage
     * over the pixels that passed (kernels.h, hgl_ftex_box: the values the
     * pixel loop's chunks would give them).  (The rows' lines are not asked
     * for ahead, here or when a group's boxes are found: on this machine
     * each request was no faster than none, and in some pairings 1 to 3%
     * slower (small_tris).  Untextured, a mesh's next triangle mostly finds
     * them in the cache: the bunny was 2.4% slower with them.) */
    if (!pl->k->tiny(&b, dp, fb->depth, NULL, NULL, stride, pass))
        return false;
    struct hgl_ftex_args fa;
    ftex_args(pl->st, p, p->smooth, &fa);
    tiny_texture(pl, &b, pass, &fa, p->S[2], p->T[2], p->Q[2]);
    return true;
}

enum hgl_quad_draw hgl_raster_quad(const struct hgl_raster_plan *pl, const struct hgl_box_quad *q, int lane,
                                   const struct hgl_ftex_quad *tq, const struct hgl_rvertex *const vs[4],
                                   struct hgl_rect r)
{
    const struct hgl_raster_state *st = pl->st;
    /* (hgl_raster_planned's case of the tiny stage: no plane to test, and
     * the plan's depth offset, 0, the triangle's) */
    if (!pl->tiny_tex || !(q->between >> lane & 1u) || st->offset_fill)
        return HGL_QUAD_SETUP;
    r = rect_meet(r, (struct hgl_rect){q->x0[lane], q->y0[lane], q->x1[lane], q->y1[lane]});
    if (r.x0 >= r.x1 || r.y0 >= r.y1 || r.x1 - r.x0 > HGL_TINY_W || r.y1 - r.y0 > HGL_TINY_H)
        return HGL_QUAD_SETUP;
    bool front; /* (hgl_setup_quad's facing) */
    if (!hgl_facing_kept(st, q->det[lane], &front))
        return HGL_QUAD_CULLED;
    struct hgl_framebuffer *fb = pl->fb;
    const unsigned touch = fb->pend_any ? pl->touch : 0u;
    if (fb->pend_any & touch)
        resolve_rect(fb, r, touch);
    /* (the lane's edges, bands and depth plane read where they are) */
    const struct hgl_tiny_args b = {r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, &q->es[0][0][lane], &q->band[0][lane],
                                    &q->zplane[0][lane], 4};
    _Static_assert(sizeof q->es[0][0] == 4 * sizeof(double) && sizeof q->band[0] == 4 * sizeof(double) &&
                       sizeof q->zplane[0] == 4 * sizeof(double),
                   "a lane's values four apart");
    unsigned pass[HGL_TINY_H];
    const size_t stride = (size_t)fb->width;
    if (!pl->k->tiny(&b, &pl->da, fb->depth, NULL, NULL, stride, pass))
        return HGL_QUAD_SETUP; /* (nothing written: the rows decide) */
    /* hgl_prepare_attrs's colors and texture planes, as ftex_args has them
     * (three equal colors: the first, as the flat path takes it) */
    const int co = st->two_sided && !front ? 8 : 0;
    const float *c[3] = {vs[0]->attr + co, vs[1]->attr + co, vs[2]->attr + co};
    const bool smooth = !st->flat && !colors_equal3(c[0], c[1], c[2]);
    struct hgl_ftex_args fa;
    ftex_colors(&fa, smooth, c[0], c[1], c[2], st->flat ? vs[3]->attr + co : c[0]);
    fa.sm = st->sampler;
    fa.S[0] = tq->S[0][lane];
    fa.S[1] = tq->S[1][lane];
    fa.T[0] = tq->T[0][lane];
    fa.T[1] = tq->T[1][lane];
    fa.Q[0] = tq->Q[0][lane];
    fa.Q[1] = tq->Q[1][lane];
    fa.smooth = smooth;
    fa.replace = st->texenv == HGL_ENV_REPLACE;
    fa.affine = tex_affine3(vs[0], vs[1], vs[2]);
    fa.qa = tq->Q[2][lane];
    fa.ea = (hgl_tiny_e(&b, 0, 2) + hgl_tiny_e(&b, 1, 2)) + hgl_tiny_e(&b, 2, 2);
    for (int k = 0; k < 3; k++)
        fa.a[k] = hgl_tiny_e(&b, k, 0);
    fa.pre = fa.affine;
    if (fa.pre) {
        fa.vq = tq->vq[lane];
        fa.ve = tq->ve[lane];
        for (int k = 0; k < 9; k++)
            fa.pv[k] = tq->pv[k][lane];
        fa.plam = tq->lam[lane];
    }
    tiny_texture(pl, &b, pass, &fa, tq->S[2][lane], tq->T[2][lane], tq->Q[2][lane]);
    return HGL_QUAD_DRAWN;
}

void hgl_raster_flush(const struct hgl_raster_plan *pl)
{
    if (pl->queue && pl->queue->n)
        pl->k->ftex_flush(pl->queue);
}

void hgl_raster_prepared(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                         const struct hgl_prepared *p, struct hgl_rect r)
{
    struct hgl_raster_plan pl;
    hgl_raster_plan(&pl, st, fb);
    hgl_raster_planned(&pl, p, r);
}

void hgl_raster_planned(const struct hgl_raster_plan *pl, const struct hgl_prepared *p,
                        struct hgl_rect r)
{
    const struct hgl_rect *box = &p->tri.box;
    r = rect_meet(r, *box);
    if (r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    const struct hgl_raster_state *st = pl->st;
    struct hgl_framebuffer *fb = pl->fb;
    /* Rows as wide as the box all hold pixels of the triangle (it touches
     * its box's sides) and never lie inside it whole: where no plane cuts
     * the triangle, such a part is drawn as it is, without classifying. */
    const bool planes = p->tri.test_depth_planes || p->tri.nclip;
    const unsigned touch = fb->pend_any ? pl->touch : 0u;
    const bool pend = (fb->pend_any & touch) != 0;
    /* A box of a few pixels (most of a small triangle's) where only the
     * coverage, depth and color stages run, the color smooth (or the float
     * texture stage after the first two): the tiny stage over the box at
     * once, the same values pixel by pixel as the rows compute (and with a
     * pixel in doubt, the rows do it).  (Such a part is too small for the
     * tiles' depth bounds, and covers no tile whole.) */
    if (((pl->tiny && p->smooth) || pl->tiny_tex) && !planes && r.x1 - r.x0 <= HGL_TINY_W &&
        r.y1 - r.y0 <= HGL_TINY_H) {
        if (pend)
            resolve_rect(fb, r, touch);
        if (raster_tiny(pl, p, r))
            return;
    }
    hgl_raster_flush(pl); /* (the pixels held are written before this part's) */
    struct tri_ctx t = {pl, st, fb, &p->tri, p, 0, 0, 0, 0, false, false, pl->k};
    const bool depth = pl->depth;
    const raster_fn fn = raster_fns[pl->variant + (p->smooth ? 4u : 0u)];
    /* (hgl_raster_plan: the tiles' depth bounds, for a part not too small) */
    const bool small = (r.x1 - r.x0) * (r.y1 - r.y0) < 4 * HIZ_MIN_PIXELS;
    const bool hiz = !small && pl->hiz;
    if (!planes && r.x0 == box->x0 && r.x1 == box->x1) {
        /* (such a part is never inside the triangle whole: it lowers no
         * bound and overwrites no tile; and one too small for the bounds
         * spans tiles as it likes) */
        if (!hiz) {
            if (pend)
                resolve_rect(fb, r, touch);
            raster_part(fn, &t, r, false);
            return;
        }
        const int tx0 = r.x0 / HGL_TILE_W, ty0 = r.y0 / HGL_TILE_H;
        if ((r.x1 - 1) / HGL_TILE_W == tx0 && (r.y1 - 1) / HGL_TILE_H == ty0) {
            const int b = ty0 * fb->tiles_x + tx0;
            if (!hiz_skip(st, fb, t.k, &p->tri, r, b)) {
                if (pend)
                    hgl_fb_resolve_tile(fb, b, touch);
                raster_part(fn, &t, r, false);
                fb->zscanned[b] &= !st->depth_write; /* (its values may be lower now) */
            }
            return;
        }
    }
    const bool lower = hiz && pl->lower;
    const bool overwrite = pend && pl->overwrite;
    /* The screen tiles r meets, row by row of tiles, each tile rejected or
     * accepted whole where it can be.  Neighbours in a row that classify
     * alike are drawn as one part (one span per row instead of one per
     * tile: the pixels and their values are the same). */
    for (int ty = r.y0 / HGL_TILE_H * HGL_TILE_H; ty < r.y1; ty += HGL_TILE_H) {
        struct hgl_rect run = {0, 0, 0, 0};
        int run_class = -1; /* -1 none, else edges_in + 2 planes_in */
        for (int tx = r.x0 / HGL_TILE_W * HGL_TILE_W; tx < r.x1 + HGL_TILE_W; tx += HGL_TILE_W) {
            int c = -1; /* (past the end: the last run is drawn) */
            const struct hgl_rect tr =
                rect_meet(r, (struct hgl_rect){tx, ty, tx + HGL_TILE_W, ty + HGL_TILE_H});
            const int b = ty / HGL_TILE_H * fb->tiles_x + tx / HGL_TILE_W;
            if (tx < r.x1 && !(hiz && hiz_skip(st, fb, t.k, &p->tri, tr, b)) &&
                classify_rect(&p->tri, tr, &t)) {
                c = t.edges_in + 2 * t.planes_in;
                uint32_t lo, hi;
                const bool whole =
                    c == 3 && (overwrite || lower) && rect_same(tr, hgl_fb_tile(fb, b));
                if (pend && (fb->pending[b] & touch)) {
                    unsigned moot = 0; /* what the part overwrites whole: left unwritten */
                    if (overwrite && whole &&
                        (!depth || ((fb->pending[b] & HGL_PEND_DEPTH) &&
                                    depth_range(st, fb, &p->tri, tr, &lo, &hi) &&
                                    (st->depth_func == HGL_DEPTH_LESS ? hi < fb->pend_z
                                                                      : hi <= fb->pend_z))))
                        moot = HGL_PEND_COLOR;
                    hgl_fb_resolve_tile(fb, b, touch & ~moot);
                    fb->pending[b] = (uint8_t)(fb->pending[b] & ~moot);
                }
                if (hiz) /* (drawn below: a bound read off the buffer may be loose then) */
                    fb->zscanned[b] &= !st->depth_write;
                if (lower && whole && depth_range(st, fb, &p->tri, tr, &lo, &hi) &&
                    hi < fb->zmax[b]) {
                    fb->zmax[b] = hi; /* (the part is drawn below, with this run or the next) */
                    fb->zscanned[b] = 0;
                }
            }
            if (c == run_class && c >= 0) {
                run.x1 = tr.x1;
                continue;
            }
            if (run_class >= 0) {
                t.edges_in = run_class & 1;
                t.planes_in = run_class >> 1;
                raster_part(fn, &t, run, true);
            }
            run_class = c;
            run = tr;
        }
    }
}

void hgl_draw_triangle(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                       const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                       const struct hgl_rvertex *v2, const struct hgl_rvertex *provoking)
{
    struct hgl_prepared p;
    if (fb->color && hgl_prepare_triangle(st, v0, v1, v2, provoking, &p))
        hgl_raster_prepared(st, fb, &p, (struct hgl_rect){INT_MIN, INT_MIN, INT_MAX, INT_MAX});
}
