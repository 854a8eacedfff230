/*
 * One pixel of each stage of kernels.h in plain C: the reference every
 * implementation must match bit for bit.  kern_c.c loops over these; the
 * SIMD implementations use them for the pixels left over at the end of a
 * chunk.
 */
#ifndef HGL_RASTER_KERN_REF_H
#define HGL_RASTER_KERN_REF_H

#include "kernels.h"

#include <math.h>
#include <string.h>

#include "fb/framebuffer.h"
#include "fragment/texture.h"
#include "math/convert.h"

static inline uint8_t hgl_ref_cov(const struct hgl_cov_args *c, int x)
{
    const double px = x + 0.5;
    const double E0 = c->a[0] * px + c->r[0];
    const double E1 = c->a[1] * px + c->r[1];
    const double E2 = c->a[2] * px + c->r[2];
    /* (without branches: whether a pixel of a small triangle is inside is
     * as good as random to a branch predictor) */
    const unsigned in = (unsigned)(E0 > c->band[0]) & (unsigned)(E1 > c->band[1]) &
                        (unsigned)(E2 > c->band[2]);
    const unsigned out = (unsigned)(E0 < -c->band[0]) | (unsigned)(E1 < -c->band[1]) |
                         (unsigned)(E2 < -c->band[2]);
    return (uint8_t)(in | ((in | out) ^ 1u) << 1); /* 1 inside, 0 outside, else 2 */
}

/* The stored value of window depth v (d->dmax is d->max as a double). */
static inline uint32_t hgl_ref_depth_of(const struct hgl_depth_args *d, double v)
{
    return hgl_depth_stored(v, d->max, d->dmax);
}

static inline uint32_t hgl_ref_depth_value(const struct hgl_depth_args *d, int x)
{
    const double px = x + 0.5;
    return hgl_ref_depth_of(d, (d->za * px + d->rz) * d->scale + d->offset + d->toffset);
}

/* One pixel of the depth stage where on (else nothing, and 0): 1 when it
 * passes.  (Without a branch on the test: the stored value is written
 * back where it fails.) */
static inline unsigned hgl_ref_depth_on(const struct hgl_depth_args *d, int x, uint32_t *zrow,
                                        unsigned on)
{
    const uint32_t z = hgl_ref_depth_value(d, x), stored = zrow[x];
    const unsigned rel = (unsigned)(z < stored) | (unsigned)(z == stored) << 1 |
                         (unsigned)(z > stored) << 2;
    const unsigned pass = on & (unsigned)((d->func & rel) != 0);
    if (d->write)
        zrow[x] = pass ? z : stored;
    return pass;
}

/* One pixel of the depth stage (cov[i] must be 1): true when it passes. */
static inline bool hgl_ref_depth(const struct hgl_depth_args *d, int x, uint32_t *zrow)
{
    return hgl_ref_depth_on(d, x, zrow, 1u) != 0;
}

static inline uint8_t hgl_ref_unorm8(double c)
{
    if (!(c > 0.0))
        return 0;
    if (c >= 1.0)
        return 255;
    return (uint8_t)(c * 255.0 + 0.5);
}

static inline void hgl_ref_color(const struct hgl_color_args *c, int x, uint8_t *out)
{
    const double px = x + 0.5;
    const double E0 = c->a[0] * px + c->r[0];
    const double E1 = c->a[1] * px + c->r[1];
    const double E2 = c->a[2] * px + c->r[2];
    const double inv = c->inv != 0.0 ? c->inv : 1.0 / (E0 + E1 + E2);
    const double l1 = E1 * inv, l2 = E2 * inv;
    for (int k = 0; k < 4; k++)
        out[k] = hgl_ref_unorm8(c->c0[k] + l1 * c->d1[k] + l2 * c->d2[k]);
}

/* The small box's stages (kernels.h, hgl_tiny_args), pixel by pixel. */
static inline bool hgl_ref_tiny(const struct hgl_tiny_args *b, const struct hgl_depth_args *d,
                                uint32_t *zbuf, const struct hgl_color_args *c, uint8_t *rgba,
                                size_t stride, unsigned *pass)
{
    struct hgl_cov_args cv;
    struct hgl_color_args cr = {{0.0}, {0.0}, {0.0}, {0.0}, {0.0}, 0.0};
    if (c)
        cr = *c;
    struct hgl_depth_args dr = *d;
    dr.za = hgl_tiny_z(b, 0);
    for (int k = 0; k < 3; k++) {
        cv.a[k] = cr.a[k] = hgl_tiny_e(b, k, 0);
        cv.band[k] = hgl_tiny_band(b, k);
    }
    unsigned in[HGL_TINY_H];
    for (int j = 0; j < b->h; j++) {
        const double py = (b->y0 + j) + 0.5;
        for (int k = 0; k < 3; k++)
            cv.r[k] = hgl_tiny_e(b, k, 1) * py + hgl_tiny_e(b, k, 2);
        in[j] = 0;
        for (int i = 0; i < b->w; i++) {
            const unsigned v = hgl_ref_cov(&cv, b->x0 + i);
            if (v == 2)
                return false;
            in[j] |= v << i;
        }
    }
    for (int j = 0; j < b->h; j++) {
        pass[j] = 0;
        if (!in[j])
            continue;
        const double py = (b->y0 + j) + 0.5;
        dr.rz = hgl_tiny_z(b, 1) * py + hgl_tiny_z(b, 2);
        for (int k = 0; k < 3; k++)
            cr.r[k] = hgl_tiny_e(b, k, 1) * py + hgl_tiny_e(b, k, 2);
        const size_t row = (size_t)(b->y0 + j) * stride;
        for (int i = 0; i < b->w; i++)
            if ((in[j] >> i & 1u) && hgl_ref_depth(&dr, b->x0 + i, zbuf + row)) {
                pass[j] |= 1u << i;
                if (c)
                    hgl_ref_color(&cr, b->x0 + i, rgba + 4 * (row + (size_t)(b->x0 + i)));
            }
    }
    return true;
}

/* v / 255.0 for every 8-bit v, folded by the compiler exactly as the
 * division rounds it (the table of fragment/texture.c, again). */
#define HGL_U1(n) (n) / 255.0
#define HGL_U4(n) HGL_U1(n), HGL_U1((n) + 1), HGL_U1((n) + 2), HGL_U1((n) + 3)
#define HGL_U16(n) HGL_U4(n), HGL_U4((n) + 4), HGL_U4((n) + 8), HGL_U4((n) + 12)
#define HGL_U64(n) HGL_U16(n), HGL_U16((n) + 16), HGL_U16((n) + 32), HGL_U16((n) + 48)
static const double hgl_ref_unorm8_to_double[256] = {HGL_U64(0), HGL_U64(64), HGL_U64(128),
                                                     HGL_U64(192)};

/* GL_LINEAR at (s, t) in a 2D level without a border whose sides are powers
 * of two, GL_REPEAT on both axes (spec 3.8.8): u = frac(s) w, the four
 * texels around (u - 1/2, v - 1/2), wrapped by a mask (for a power of two,
 * i & (size - 1) is ((i % size) + size) % size), and the weighted sum
 * ((w00 t00 + w10 t10) + w01 t01) + w11 t11 of each channel. */
static inline void hgl_ref_bilinear(const struct hgl_teximage *im, double s, double t,
                                    double out[4])
{
    const int w = im->width, h = im->height;
    const double u = (s - floor(s)) * w, v = (t - floor(t)) * h;
    const uint8_t *tx = im->texels;
    const double a = u - 0.5, b = v - 0.5;
    const int i0 = hgl_ifloor(a), j0 = hgl_ifloor(b);
    const double al = a - floor(a), be = b - floor(b);
    const unsigned mw = (unsigned)w - 1u, mh = (unsigned)h - 1u;
    const size_t x0 = (unsigned)i0 & mw, x1 = ((unsigned)i0 + 1u) & mw;
    const size_t y0 = ((unsigned)j0 & mh) * (size_t)w, y1 = (((unsigned)j0 + 1u) & mh) * (size_t)w;
    const uint8_t *p00 = tx + (y0 + x0) * 4, *p10 = tx + (y0 + x1) * 4;
    const uint8_t *p01 = tx + (y1 + x0) * 4, *p11 = tx + (y1 + x1) * 4;
    const double w00 = (1.0 - al) * (1.0 - be), w10 = al * (1.0 - be);
    const double w01 = (1.0 - al) * be, w11 = al * be;
    const double *u8 = hgl_ref_unorm8_to_double;
    for (int c = 0; c < 4; c++)
        out[c] = w00 * u8[p00[c]] + w10 * u8[p10[c]] + w01 * u8[p01[c]] + w11 * u8[p11[c]];
}

/* Between two such levels: (1 - f) A + f B, channel by channel. */
static inline void hgl_ref_trilinear(const struct hgl_teximage *la, const struct hgl_teximage *lb,
                                     double s, double t, double f, double out[4])
{
    double A[4], B[4];
    hgl_ref_bilinear(la, s, t, A);
    hgl_ref_bilinear(lb, s, t, B);
    for (int k = 0; k < 4; k++)
        out[k] = (1.0 - f) * A[k] + f * B[k];
}

static inline void hgl_ref_zrange(const uint32_t *z, int n, uint32_t *lo, uint32_t *hi)
{
    uint32_t a = z[0], b = z[0];
    for (int i = 1; i < n; i++) {
        a = z[i] < a ? z[i] : a;
        b = z[i] > b ? z[i] : b;
    }
    *lo = a;
    *hi = b;
}

#endif
