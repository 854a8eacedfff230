/*
 * The single-precision textured stage of GL_FASTEST and GL_DONT_CARE (kernels.h,
 * hgl_ftex_args), one pixel at a time in plain C: the reference every
 * implementation matches bit for bit.  The SIMD implementations compute
 * the same float operations in the same order for eight (AVX2) or four
 * (SSE2) pixels at once, and fall back to hgl_ftex_pixel for lanes that
 * would sample different mipmap levels.
 *
 * What it computes is the exact path's texturing (tri.c tex_exact and
 * fragment/texture.c) with floats where that path has doubles:
 *  - the texture planes S, T, Q are evaluated in double at the first
 *    pixel of the chunk's aligned group of HGL_CHUNK pixels and scaled by
 *    1/Q there, so that per pixel only a short step i (0 <= i <
 *    HGL_CHUNK) is taken in float: s = (S + S_x i) / (Q +
 *    Q_x i) keeps a relative error of a few float ulps however large the
 *    triangle's coordinates;
 *  - the level of detail from the same exact derivatives, with a log2 of
 *    its own (below) instead of the C library's;
 *  - bilinear weights and texels (0..255) in float, the environment on
 *    the 0..255 scale and one rounding to 8 bits.
 * No divide where w is constant: when the three vertices have the same w
 * and the same q (hgl_ftex_args.affine), the sum of the edge functions is
 * det / w everywhere, so q interpolates to a constant and s/q, t/q and the
 * barycentrics are affine in screen space.  Then the planes and edges,
 * still evaluated at the group's first pixel, are scaled by 1/q and by 1
 * over the edges' sum taken once for the triangle (hgl_ftex_args.qa and
 * ea: at the window's origin; elsewhere they differ from these by their
 * roundings alone), each pixel takes them as they are (no division), and
 * the level of detail, constant, is the same in every chunk.
 * The error this leaves against the exact path is measured by
 * tests/accuracy and the benchmark.
 */
#ifndef HGL_RASTER_KERN_FTEX_H
#define HGL_RASTER_KERN_FTEX_H

#include "kernels.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <string.h>

#include "fragment/texture.h"
#include "math/convert.h"

/* A chunk's starting values, in float (see hgl_ftex_setup). */
struct hgl_ftex_chunk {
    int off;                  /* the chunk's first pixel, from the group's */
    float sp, tp, qp;         /* the planes at the first pixel, over q there */
    float S0, S1, T0, T1, Q0, Q1; /* their x and y steps, over the same q */
    float e[3], a[3];         /* edges at the first pixel and x steps, over their sum */
    float w, h;               /* the base level's size (for the level of detail) */
    float lmin, lmax, cmag;   /* GL_TEXTURE_MIN_LOD, MAX_LOD; magnification below cmag */
    bool affine;              /* hgl_ftex_args.affine */
    float lam;                /* affine: the clamped level of detail of every pixel */
};

/* cv[0 .. 7] = cov[0 .. m-1] (m > 0; at most 8 taken), then zeros: a
 * constant-size copy for a whole vector, byte by byte for a short one (the
 * tail of a row, where a copy of variable size would be a call). */
static inline void hgl_cov_lanes8(uint8_t cv[8], const uint8_t *cov, int m)
{
    if (m >= 8) {
        memcpy(cv, cov, 8);
        return;
    }
    memset(cv, 0, 8);
    switch (m) {
    case 7: cv[6] = cov[6]; /* fallthrough */
    case 6: cv[5] = cov[5]; /* fallthrough */
    case 5: cv[4] = cov[4]; /* fallthrough */
    case 4: cv[3] = cov[3]; /* fallthrough */
    case 3: cv[2] = cov[2]; /* fallthrough */
    case 2: cv[1] = cov[1]; /* fallthrough */
    default: cv[0] = cov[0];
    }
}

/* 1 / v when that is a usable scale, else 1. */
static inline double hgl_ftex_scale(double v)
{
    return v != 0.0 && isfinite(v) && isfinite(1.0 / v) ? 1.0 / v : 1.0;
}

/* 2 / ln 2 divided by 1, 3, 5, 7: log2 x = (2 / ln 2) atanh z with
 * z = (x - 1) / (x + 1), whose series z + z^3/3 + ... with |z| < 0.172
 * (x in [sqrt(1/2), sqrt(2)]) is within a float ulp after four terms. */
#define HGL_FTEX_L1 2.8853900817779268f
#define HGL_FTEX_L3 0.9617966939259756f
#define HGL_FTEX_L5 0.5770780163555854f
#define HGL_FTEX_L7 0.4121985831111324f
#define HGL_FTEX_SQRT2 1.41421356f

/* log2 m for m >= 0: -inf for 0 and subnormals, +inf for +inf and NaN (the
 * coarsest level, as the exact path takes it). */
static inline float hgl_ftex_log2(float m)
{
    uint32_t b;
    memcpy(&b, &m, sizeof b);
    int e = (int)(b >> 23 & 0xffu) - 127;
    const uint32_t mb = (b & 0x7fffffu) | 0x3f800000u;
    float x;
    memcpy(&x, &mb, sizeof x);
    const bool big = x > HGL_FTEX_SQRT2; /* (halved by a multiplication, no branch) */
    x = x * (big ? 0.5f : 1.0f);
    e = e + (int)big;
    const float z = (x - 1.0f) / (x + 1.0f), z2 = z * z;
    float l = (float)e + z * (HGL_FTEX_L1 + z2 * (HGL_FTEX_L3 + z2 * (HGL_FTEX_L5 + z2 * HGL_FTEX_L7)));
    if (!(m >= FLT_MIN))
        l = m != m ? INFINITY : -INFINITY;
    if (m == INFINITY)
        l = INFINITY;
    return l;
}

/* The level of detail from the texel-space derivatives (du/dx, du/dy,
 * dv/dx, dv/dy): log2 of the larger of the two lengths, clamped to
 * GL_TEXTURE_MIN_LOD and MAX_LOD. */
static inline float hgl_ftex_lambda(const struct hgl_ftex_chunk *c, float ux, float uy, float vx,
                                    float vy)
{
    const float A = ux * ux + vx * vx, B = uy * uy + vy * vy;
    float l = 0.5f * hgl_ftex_log2(A > B ? A : B);
    l = l > c->lmin ? l : c->lmin;
    return l < c->lmax ? l : c->lmax;
}

/* The values of hgl_ftex_chunk that come from the sampler and f->affine
 * alone, the same for every chunk. */
static inline void hgl_ftex_setup_fields(const struct hgl_ftex_args *f, struct hgl_ftex_chunk *c)
{
    const struct hgl_sampler *sm = f->sm;
    c->w = (float)sm->level[sm->base_level].width;
    c->h = (float)sm->level[sm->base_level].height;
    c->lmin = hgl_to_float(sm->min_lod);
    c->lmax = hgl_to_float(sm->max_lod);
    c->cmag = (float)hgl_texture_mag_c(sm);
    c->affine = f->affine;
}

/* The rest of hgl_ftex_setup, from the sampler and the planes' steps
 * (the SIMD setups share it). */
static inline void hgl_ftex_setup_sampler(const struct hgl_ftex_args *f, struct hgl_ftex_chunk *c)
{
    hgl_ftex_setup_fields(f, c);
    c->lam = 0.0f;
    if (f->affine) { /* the derivatives of hgl_ftex_coords with Q_x = Q_y = 0, q = 1 */
        c->lam = hgl_ftex_lambda(c, c->S0 * c->w, c->S1 * c->w, c->T0 * c->h, c->T1 * c->h);
    }
}

/* The starting values are those of the first pixel of the aligned group of
 * HGL_CHUNK pixels that holds x0 (kernels.h: a chunk never leaves its
 * group), so that a pixel's value does not depend on where the chunk
 * starts: on how a row was cut into chunks, spans or tiles. */
static inline void hgl_ftex_setup(const struct hgl_ftex_args *f, int x0, struct hgl_ftex_chunk *c)
{
    const int base = x0 & ~(HGL_CHUNK - 1);
    c->off = x0 - base;
    const double px = base + 0.5;
    const double sp = f->S[0] * px + f->rs, tp = f->T[0] * px + f->rt, qp = f->Q[0] * px + f->rq;
    const double nq = hgl_ftex_scale(f->affine ? f->qa : qp);
    c->sp = hgl_to_float(sp * nq);
    c->tp = hgl_to_float(tp * nq);
    c->qp = hgl_to_float(qp * nq);
    c->S0 = hgl_to_float(f->S[0] * nq);
    c->S1 = hgl_to_float(f->S[1] * nq);
    c->T0 = hgl_to_float(f->T[0] * nq);
    c->T1 = hgl_to_float(f->T[1] * nq);
    c->Q0 = hgl_to_float(f->Q[0] * nq);
    c->Q1 = hgl_to_float(f->Q[1] * nq);
    double E[3];
    for (int k = 0; k < 3; k++)
        E[k] = f->a[k] * px + f->r[k];
    const double ne = f->smooth ? hgl_ftex_scale(f->affine ? f->ea : E[0] + E[1] + E[2]) : 1.0;
    for (int k = 0; k < 3; k++) {
        c->e[k] = f->smooth ? hgl_to_float(E[k] * ne) : 0.0f;
        c->a[k] = f->smooth ? hgl_to_float(f->a[k] * ne) : 0.0f;
    }
    hgl_ftex_setup_sampler(f, c);
}

/* s/q, t/q and the clamped level of detail at step i of the chunk. */
static inline void hgl_ftex_coords(const struct hgl_ftex_chunk *c, float fi, float *s, float *t,
                                   float *lambda)
{
    if (c->affine) {
        *s = c->sp + c->S0 * fi;
        *t = c->tp + c->T0 * fi;
        *lambda = c->lam;
        return;
    }
    const float sp = c->sp + c->S0 * fi, tp = c->tp + c->T0 * fi, qp = c->qp + c->Q0 * fi;
    const float iq = 1.0f / qp;
    const float ss = sp * iq, tt = tp * iq;
    const float ux = (c->S0 - ss * c->Q0) * iq * c->w, uy = (c->S1 - ss * c->Q1) * iq * c->w;
    const float vx = (c->T0 - tt * c->Q0) * iq * c->h, vy = (c->T1 - tt * c->Q1) * iq * c->h;
    *s = ss;
    *t = tt;
    *lambda = hgl_ftex_lambda(c, ux, uy, vx, vy);
}

/* The levels a pixel samples: la alone (la == lb), or (1 - f) la + f lb;
 * lin: GL_LINEAR within a level, else GL_NEAREST (spec 3.8.8). */
struct hgl_ftex_levels {
    int la, lb;
    float f;
    bool lin;
};

static inline struct hgl_ftex_levels hgl_ftex_choose(const struct hgl_sampler *sm,
                                                    const struct hgl_ftex_chunk *c, float lambda)
{
    const int b = sm->base_level, q = sm->max_level;
    if (!(lambda > c->cmag))
        return (struct hgl_ftex_levels){b, b, 0.0f, sm->mag_filter == HGL_FILTER_LINEAR};
    switch (sm->min_filter) {
    case HGL_FILTER_NEAREST:
    case HGL_FILTER_LINEAR:
        return (struct hgl_ftex_levels){b, b, 0.0f, sm->min_filter == HGL_FILTER_LINEAR};
    case HGL_FILTER_NEAREST_MIPMAP_NEAREST:
    case HGL_FILTER_LINEAR_MIPMAP_NEAREST: {
        const bool lin = sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_NEAREST;
        int d = q;
        if (lambda <= 0.5f)
            d = b;
        else if (lambda <= (float)(q - b) + 0.5f)
            d = b + (int)ceilf(lambda - 0.5f);
        return (struct hgl_ftex_levels){d, d, 0.0f, lin};
    }
    default: {
        const bool lin = sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR;
        if (lambda >= (float)(q - b))
            return (struct hgl_ftex_levels){q, q, 0.0f, lin};
        const float fl = floorf(lambda);
        const int d = b + (int)fl;
        return (struct hgl_ftex_levels){d, d + 1, lambda - fl, lin};
    }
    }
}

/* The levels of a vector of `lanes` pixels whose clamped levels of detail
 * are lam, for its active lanes (cv[j] != 0; `first` is the first of them):
 * true, with the levels in *L and each lane's fraction in f[] (0 for the
 * inactive ones), when every active lane samples the same levels the same
 * way; false when they differ (the vector is then done pixel by pixel). */
static inline bool hgl_ftex_agree(const struct hgl_sampler *sm, const struct hgl_ftex_chunk *c,
                                  const float *lam, const uint8_t *cv, int lanes, int first,
                                  struct hgl_ftex_levels *L, float *f)
{
    *L = hgl_ftex_choose(sm, c, lam[first]);
    for (int j = 0; j < lanes; j++) {
        f[j] = 0.0f;
        if (!cv[j])
            continue;
        const struct hgl_ftex_levels lv = j == first ? *L : hgl_ftex_choose(sm, c, lam[j]);
        if (lv.la != L->la || lv.lb != L->lb || lv.lin != L->lin)
            return false;
        f[j] = lv.f;
    }
    return true;
}

/* A float as an int when it is one in range, else INT_MIN (what the SIMD
 * conversions give). */
static inline int hgl_ftex_int(float v)
{
    return v >= -2147483648.0f && v < 2147483648.0f ? (int)v : INT_MIN;
}

/* The texels (0..255 per channel) at (s, t) in level im: the texel holding
 * (u, v) = (frac(s) w, frac(t) h), or the four around (u - 1/2, v - 1/2)
 * weighted ((w00 t00 + w10 t10) + w01 t01) + w11 t11. */
static inline void hgl_ftex_sample(const struct hgl_teximage *im, bool lin, float s, float t,
                                   float out[4])
{
    const unsigned mw = (unsigned)im->width - 1u, mh = (unsigned)im->height - 1u;
    const float u = (s - floorf(s)) * (float)im->width, v = (t - floorf(t)) * (float)im->height;
    const uint8_t *tx = im->texels;
    const size_t row = (size_t)im->width;
    if (!lin) {
        const size_t x = (unsigned)hgl_ftex_int(floorf(u)) & mw;
        const size_t y = (unsigned)hgl_ftex_int(floorf(v)) & mh;
        const uint8_t *p = tx + (y * row + x) * 4;
        for (int k = 0; k < 4; k++)
            out[k] = (float)p[k];
        return;
    }
    const float a = u - 0.5f, b = v - 0.5f, fa = floorf(a), fb = floorf(b);
    const unsigned i0 = (unsigned)hgl_ftex_int(fa), j0 = (unsigned)hgl_ftex_int(fb);
    const float al = a - fa, be = b - fb;
    const size_t x0 = i0 & mw, x1 = (i0 + 1u) & mw;
    const size_t y0 = (j0 & mh) * row, y1 = ((j0 + 1u) & mh) * row;
    const uint8_t *p00 = tx + (y0 + x0) * 4, *p10 = tx + (y0 + x1) * 4;
    const uint8_t *p01 = tx + (y1 + x0) * 4, *p11 = tx + (y1 + x1) * 4;
    const float w00 = (1.0f - al) * (1.0f - be), w10 = al * (1.0f - be);
    const float w01 = (1.0f - al) * be, w11 = al * be;
    for (int k = 0; k < 4; k++)
        out[k] = w00 * (float)p00[k] + w10 * (float)p10[k] + w01 * (float)p01[k] +
                 w11 * (float)p11[k];
}

/* The environment and the 8-bit result, from the filtered texel T
 * (0..255) and the fragment color cf: REPLACE (replace) or MODULATE. */
static inline void hgl_ftex_env(bool replace, const float T[4], const float cf[4], uint8_t *out)
{
    for (int k = 0; k < 4; k++) {
        float y = (replace ? T[k] : cf[k] * T[k]) + 0.5f;
        y = y > 0.0f ? y : 0.0f;
        y = y < 255.0f ? y : 255.0f;
        out[k] = (uint8_t)(int)y;
    }
}

/* The fragment color at step i (smooth: perspective-correct, as the exact
 * path's l1 and l2), then the environment and the 8-bit result, from the
 * filtered texel T (0..255). */
static inline void hgl_ftex_finish(const struct hgl_ftex_args *f, const struct hgl_ftex_chunk *c,
                                   float fi, const float T[4], uint8_t *out)
{
    float l1 = 0.0f, l2 = 0.0f;
    if (f->smooth) {
        const float E0 = c->e[0] + c->a[0] * fi, E1 = c->e[1] + c->a[1] * fi,
                    E2 = c->e[2] + c->a[2] * fi;
        if (c->affine) { /* the edges' sum is 1 throughout */
            l1 = E1;
            l2 = E2;
        } else {
            const float inv = 1.0f / (E0 + E1 + E2);
            l1 = E1 * inv;
            l2 = E2 * inv;
        }
    }
    float cf[4];
    for (int k = 0; k < 4; k++)
        cf[k] = f->smooth ? f->c0[k] + l1 * f->d1[k] + l2 * f->d2[k] : f->c0[k];
    hgl_ftex_env(f->replace, T, cf, out);
}

/* The filtered texel (0..255) at (s, t) with clamped level of detail
 * lambda: in the levels hgl_ftex_choose picks, and between them. */
static inline void hgl_ftex_texel(const struct hgl_sampler *sm, const struct hgl_ftex_chunk *c,
                                  float lambda, float s, float t, float A[4])
{
    const struct hgl_ftex_levels lv = hgl_ftex_choose(sm, c, lambda);
    hgl_ftex_sample(&sm->level[lv.la], lv.lin, s, t, A);
    if (lv.la != lv.lb) {
        float B[4];
        hgl_ftex_sample(&sm->level[lv.lb], lv.lin, s, t, B);
        for (int k = 0; k < 4; k++)
            A[k] = (1.0f - lv.f) * A[k] + lv.f * B[k];
    }
}

/* The whole stage at pixel i of the chunk. */
static inline void hgl_ftex_pixel(const struct hgl_ftex_args *f, const struct hgl_ftex_chunk *c,
                                  int i, uint8_t *out)
{
    const float fi = (float)(c->off + i);
    float s, t, lambda, A[4];
    hgl_ftex_coords(c, fi, &s, &t, &lambda);
    hgl_ftex_texel(f->sm, c, lambda, s, t, A);
    hgl_ftex_finish(f, c, fi, A, out);
}

/* The active lanes of a vector of `lanes` pixels from pixel i of the chunk,
 * one by one (rgba: the chunk's first pixel). */
static inline void hgl_ftex_each(const struct hgl_ftex_args *f, const struct hgl_ftex_chunk *c,
                                 int i, const uint8_t *cv, int lanes, uint8_t *rgba)
{
    for (int j = 0; j < lanes; j++)
        if (cv[j])
            hgl_ftex_pixel(f, c, i + j, rgba + 4 * (i + j));
}

/* hgl_kernels.ftex_box row by row, each row's chunks through ftex. */
typedef void (*hgl_ftex_fn)(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov,
                            uint8_t *rgba);
static inline void hgl_ftex_rows(hgl_ftex_fn ftex, struct hgl_ftex_args *f,
                                 const struct hgl_ftex_box *b, uint8_t *color, size_t stride)
{
    const int x1 = b->x0 + b->w, split = (b->x0 & ~(HGL_CHUNK - 1)) + HGL_CHUNK;
    const int n0 = split < x1 ? split - b->x0 : b->w; /* (the first group's part) */
    for (int j = 0; j < b->h; j++) {
        const unsigned m = b->pass[j];
        if (!m)
            continue;
        const double py = (b->y0 + j) + 0.5;
        f->rs = f->S[1] * py + b->S2;
        f->rt = f->T[1] * py + b->T2;
        f->rq = f->Q[1] * py + b->Q2;
        for (int k = 0; k < 3; k++)
            f->r[k] = b->eb[k] * py + b->ec[k];
        uint8_t cov[HGL_TINY_W];
        for (int i = 0; i < HGL_TINY_W; i++)
            cov[i] = (uint8_t)(m >> i & 1u);
        uint8_t *out = color + 4 * ((size_t)(b->y0 + j) * stride + (size_t)b->x0);
        if (m & ((1u << n0) - 1u))
            ftex(f, b->x0, n0, cov, out);
        if (n0 < b->w && m >> n0)
            ftex(f, split, b->w - n0, cov + n0, out + 4 * (size_t)n0);
    }
}

#endif
