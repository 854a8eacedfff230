/*
 * The reference texture sampler and texture environment (see texture.h).
 *
 * Level of detail and filters follow the GL 1.2 specification, 3.8.8:
 * lambda = log2(rho) clamped to [MIN_LOD, MAX_LOD]; magnification when
 * lambda <= c (c = 0.5 for a LINEAR magnification filter with a
 * NEAREST_MIPMAP_* minification filter, else 0); NEAREST is the texel
 * containing (u, v) = (s * w, t * h); LINEAR weighs the four texels around
 * (u - 1/2, v - 1/2); the mipmap filters choose levels as the spec's
 * formulas for d, d1 and d2 say.
 */
#include "texture.h"

#include "math/convert.h"
#include "raster/kernels.h"

#include <math.h>
#include <stddef.h>

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

double hgl_texture_lod(const struct hgl_sampler *sm, double rho)
{
    return hgl_texture_lod_inline(sm, rho);
}

/* v / 255.0 for every 8-bit v, folded by the compiler exactly as the
 * division rounds it. */
#define U1(n) (n) / 255.0
#define U4(n) U1(n), U1((n) + 1), U1((n) + 2), U1((n) + 3)
#define U16(n) U4(n), U4((n) + 4), U4((n) + 8), U4((n) + 12)
#define U64(n) U16(n), U16((n) + 16), U16((n) + 32), U16((n) + 48)
static const double unorm8_to_double[256] = {U64(0), U64(64), U64(128), U64(192)};

/* Texel (i, j) of a level, or the border color outside it (only CLAMP with a
 * LINEAR filter on a texture without a border reaches outside). */
static void fetch(const struct hgl_sampler *sm, const struct hgl_teximage *im, int i, int j,
                  double out[4])
{
    int b = im->border;
    int rows = sm->dims == 1 ? 1 : im->height + 2 * b;
    int jj = sm->dims == 1 ? 0 : j + b;
    int ii = i + b;
    if (ii < 0 || ii >= im->width + 2 * b || jj < 0 || jj >= rows) {
        for (int c = 0; c < 4; c++)
            out[c] = sm->border_color[c];
        return;
    }
    const uint8_t *p = im->texels + ((size_t)jj * (size_t)(im->width + 2 * b) + (size_t)ii) * 4;
    for (int c = 0; c < 4; c++)
        out[c] = unorm8_to_double[p[c]];
}

/* The coordinate after the wrap mode's treatment of s (spec 3.8.5). */
static double wrap_coord(enum hgl_wrap w, double s, int size)
{
    switch (w) {
    case HGL_WRAP_REPEAT:
        return s - floor(s);
    case HGL_WRAP_CLAMP:
        return clampd(s, 0.0, 1.0);
    case HGL_WRAP_CLAMP_TO_EDGE:
        return clampd(s, 0.5 / size, 1.0 - 0.5 / size);
    case HGL_WRAP_MIRRORED_REPEAT: {
        double f = floor(s);
        double m = fmod(f, 2.0) != 0.0 ? 1.0 - (s - f) : s - f; /* odd period: mirrored */
        return clampd(m, 0.5 / size, 1.0 - 0.5 / size);
    }
    }
    return s;
}

/* An integer texel index after wrapping (LINEAR's neighbours can leave
 * [0, size - 1]). */
static int wrap_index(enum hgl_wrap w, int i, int size)
{
    switch (w) {
    case HGL_WRAP_REPEAT:
        return ((i % size) + size) % size;
    case HGL_WRAP_CLAMP:
        return i; /* -1 and size are border texels */
    default:
        return i < 0 ? 0 : (i >= size ? size - 1 : i);
    }
}

/* A level the kernels' filters take (raster/kernels.h): 2D, no border,
 * sides powers of two, GL_REPEAT on both axes. */
static bool pot_repeat(const struct hgl_sampler *sm, const struct hgl_teximage *im)
{
    return sm->dims == 2 && sm->wrap_s == HGL_WRAP_REPEAT && sm->wrap_t == HGL_WRAP_REPEAT &&
           im->border == 0 && (im->width & (im->width - 1)) == 0 &&
           (im->height & (im->height - 1)) == 0;
}

static void sample_level(const struct hgl_sampler *sm, int level, bool linear, double s,
                         double t, double out[4])
{
    const struct hgl_teximage *im = &sm->level[level];
    if (linear && pot_repeat(sm, im)) {
        hgl_kernels()->bilinear(im, s, t, out);
        return;
    }
    int w = im->width, h = sm->dims == 1 ? 1 : im->height;
    double u = wrap_coord(sm->wrap_s, s, w) * w;
    double v = sm->dims == 1 ? 0.5 : wrap_coord(sm->wrap_t, t, h) * h;
    if (!linear) {
        int i = hgl_ifloor(u), j = hgl_ifloor(v);
        i = i >= w ? w - 1 : (i < 0 ? 0 : i);
        j = j >= h ? h - 1 : (j < 0 ? 0 : j);
        fetch(sm, im, i, j, out);
        return;
    }
    double a = u - 0.5, b = v - 0.5;
    int i0 = hgl_ifloor(a), j0 = hgl_ifloor(b);
    double al = a - floor(a), be = b - floor(b);
    int i1 = wrap_index(sm->wrap_s, i0 + 1, w);
    i0 = wrap_index(sm->wrap_s, i0, w);
    double t00[4], t10[4], t01[4], t11[4];
    if (sm->dims == 1) {
        fetch(sm, im, i0, 0, t00);
        fetch(sm, im, i1, 0, t10);
        for (int c = 0; c < 4; c++)
            out[c] = (1.0 - al) * t00[c] + al * t10[c];
        return;
    }
    int j1 = wrap_index(sm->wrap_t, j0 + 1, h);
    j0 = wrap_index(sm->wrap_t, j0, h);
    fetch(sm, im, i0, j0, t00);
    fetch(sm, im, i1, j0, t10);
    fetch(sm, im, i0, j1, t01);
    fetch(sm, im, i1, j1, t11);
    for (int c = 0; c < 4; c++)
        out[c] = (1.0 - al) * (1.0 - be) * t00[c] + al * (1.0 - be) * t10[c] +
                 (1.0 - al) * be * t01[c] + al * be * t11[c];
}

void hgl_texture_sample(const struct hgl_sampler *sm, double s, double t, double lambda,
                        double out[4])
{
    const bool mag_linear = sm->mag_filter == HGL_FILTER_LINEAR;
    const double c = hgl_texture_mag_c(sm);
    const int b = sm->base_level, q = sm->max_level;
    if (!(lambda > c)) { /* magnification (also a NaN lambda) */
        sample_level(sm, b, mag_linear, s, t, out);
        return;
    }
    switch (sm->min_filter) {
    case HGL_FILTER_NEAREST:
    case HGL_FILTER_LINEAR:
        sample_level(sm, b, sm->min_filter == HGL_FILTER_LINEAR, s, t, out);
        return;
    case HGL_FILTER_NEAREST_MIPMAP_NEAREST:
    case HGL_FILTER_LINEAR_MIPMAP_NEAREST: {
        int d;
        if (lambda <= 0.5)
            d = b;
        else if (lambda <= (q - b) + 0.5) /* b + lambda <= q + 1/2, with no rounding */
            d = b + (int)ceil(lambda - 0.5); /* = ceil(lambda + 1/2) - 1, exactly */
        else
            d = q;
        sample_level(sm, d, sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_NEAREST, s, t, out);
        return;
    }
    default: { /* *_MIPMAP_LINEAR */
        bool lin = sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR;
        if (lambda >= q - b) {
            sample_level(sm, q, lin, s, t, out);
            return;
        }
        int d1 = b + (int)floor(lambda);
        double f = lambda - floor(lambda);
        if (lin && pot_repeat(sm, &sm->level[d1]) && pot_repeat(sm, &sm->level[d1 + 1])) {
            hgl_kernels()->trilinear(&sm->level[d1], &sm->level[d1 + 1], s, t, f, out);
            return;
        }
        double t1[4], t2[4];
        sample_level(sm, d1, lin, s, t, t1);
        sample_level(sm, d1 + 1, lin, s, t, t2);
        for (int k = 0; k < 4; k++)
            out[k] = (1.0 - f) * t1[k] + f * t2[k];
        return;
    }
    }
}

void hgl_texenv_apply(enum hgl_texenv mode, enum hgl_base_format base, const double env[4],
                      const double cf[4], const double ct[4], double out[4])
{
    /* Which of the texel's components exist for this base format. */
    const bool has_color = base != HGL_BASE_ALPHA;
    const bool has_alpha = base == HGL_BASE_ALPHA || base == HGL_BASE_LUMINANCE_ALPHA ||
                           base == HGL_BASE_INTENSITY || base == HGL_BASE_RGBA;
    for (int k = 0; k < 3; k++) {
        double c = cf[k];
        if (has_color) {
            switch (mode) {
            case HGL_ENV_REPLACE: c = ct[k]; break;
            case HGL_ENV_MODULATE: c = cf[k] * ct[k]; break;
            case HGL_ENV_DECAL:
                if (base == HGL_BASE_RGB)
                    c = ct[k];
                else if (base == HGL_BASE_RGBA)
                    c = cf[k] * (1.0 - ct[3]) + ct[k] * ct[3];
                /* the spec leaves DECAL undefined for other formats: Cf */
                break;
            case HGL_ENV_BLEND: c = cf[k] * (1.0 - ct[k]) + env[k] * ct[k]; break;
            case HGL_ENV_ADD: c = cf[k] + ct[k]; break;
            }
        }
        out[k] = clampd(c, 0.0, 1.0);
    }
    double a = cf[3];
    if (has_alpha) {
        switch (mode) {
        case HGL_ENV_REPLACE: a = ct[3]; break;
        case HGL_ENV_DECAL: break; /* Af */
        case HGL_ENV_BLEND:
            a = base == HGL_BASE_INTENSITY ? cf[3] * (1.0 - ct[3]) + env[3] * ct[3] : cf[3] * ct[3];
            break;
        case HGL_ENV_ADD:
            a = base == HGL_BASE_INTENSITY ? cf[3] + ct[3] : cf[3] * ct[3];
            break;
        case HGL_ENV_MODULATE: a = cf[3] * ct[3]; break;
        }
    }
    out[3] = clampd(a, 0.0, 1.0);
}
