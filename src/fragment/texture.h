/*
 * Texture sampling and the texture environment (GL 1.1 spec 3.8.5-3.8.9,
 * with GL 1.2's LOD clamps, base/max level and GL_CLAMP_TO_EDGE, and GL
 * 1.4's GL_MIRRORED_REPEAT).
 *
 * The sampler is a plain description of one complete texture and its
 * parameters, derived from GL state once per draw; nothing here knows GL
 * enums.  Texels are stored as RGBA8 with the base format's components
 * expanded (luminance in R, G and B; a missing alpha as 255; a missing
 * color as 255), and the base format decides the texture-environment
 * formula, as the spec's table 3.17 does.
 *
 * Everything is computed in double: this is hgl's reference sampler, the
 * exact answer fast paths are measured against.
 */
#ifndef HGL_FRAGMENT_TEXTURE_H
#define HGL_FRAGMENT_TEXTURE_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#define HGL_MAX_TEXTURE_LEVELS 14 /* GL_MAX_TEXTURE_SIZE = 2^13 = 8192 */

enum hgl_filter {
    HGL_FILTER_NEAREST,
    HGL_FILTER_LINEAR,
    HGL_FILTER_NEAREST_MIPMAP_NEAREST,
    HGL_FILTER_LINEAR_MIPMAP_NEAREST,
    HGL_FILTER_NEAREST_MIPMAP_LINEAR,
    HGL_FILTER_LINEAR_MIPMAP_LINEAR
};

enum hgl_wrap { HGL_WRAP_REPEAT, HGL_WRAP_CLAMP, HGL_WRAP_CLAMP_TO_EDGE, HGL_WRAP_MIRRORED_REPEAT };

/* The base internal formats of spec table 3.15. */
enum hgl_base_format {
    HGL_BASE_ALPHA,
    HGL_BASE_LUMINANCE,
    HGL_BASE_LUMINANCE_ALPHA,
    HGL_BASE_INTENSITY,
    HGL_BASE_RGB,
    HGL_BASE_RGBA
};

enum hgl_texenv { HGL_ENV_MODULATE, HGL_ENV_REPLACE, HGL_ENV_DECAL, HGL_ENV_BLEND, HGL_ENV_ADD };

/* One mipmap level: width x height texels inside a border of `border`
 * texels on every side; texel (i, j), -border <= i < width + border, is at
 * texels[((j + border) * (width + 2 border) + i + border) * 4]. */
struct hgl_teximage {
    int width, height, border;
    const uint8_t *texels;
};

struct hgl_sampler {
    int dims;                   /* 1 or 2 */
    enum hgl_base_format base;
    struct hgl_teximage level[HGL_MAX_TEXTURE_LEVELS];
    int base_level;             /* level b of the spec */
    int max_level;              /* q: the last level mipmapping may use */
    enum hgl_filter min_filter, mag_filter;
    enum hgl_wrap wrap_s, wrap_t;
    double border_color[4];
    double min_lod, max_lod;
    bool pot_repeat;            /* 2D, GL_REPEAT both ways, and every level from
                                   base_level to max_level without a border
                                   and with power-of-two sides */
};

/* lambda' of spec 3.8.7 from the scale factor rho, clamped to the LOD range. */
double hgl_texture_lod(const struct hgl_sampler *sm, double rho);

/* The level of detail c at which magnification ends (spec 3.8.8): 0.5 for
 * a LINEAR magnification filter with a NEAREST_MIPMAP_* minification
 * filter, else 0.  hgl_texture_sample magnifies exactly when !(lambda > c),
 * and then does not look at lambda otherwise. */
static inline double hgl_texture_mag_c(const struct hgl_sampler *sm)
{
    return sm->mag_filter == HGL_FILTER_LINEAR && (sm->min_filter == HGL_FILTER_NEAREST_MIPMAP_NEAREST ||
                                                   sm->min_filter == HGL_FILTER_NEAREST_MIPMAP_LINEAR)
               ? 0.5
               : 0.0;
}

/* The same, inline (hgl_texture_lod is this). */
static inline double hgl_texture_lod_inline(const struct hgl_sampler *sm, double rho)
{
    double l = rho > 0.0 ? log2(rho) : -INFINITY;
    if (isnan(l))
        l = sm->max_lod; /* rho infinite or NaN: the coarsest allowed */
    return l < sm->min_lod ? sm->min_lod : (l > sm->max_lod ? sm->max_lod : l);
}

/* The filtered texel at (s, t) for level-of-detail lambda (already clamped),
 * as RGBA in [0, 1]. */
void hgl_texture_sample(const struct hgl_sampler *sm, double s, double t, double lambda,
                        double out[4]);

/* The texture environment (spec table 3.17, and GL_ADD of GL 1.3):
 * combine the fragment color cf with texel ct of base format `base`. */
void hgl_texenv_apply(enum hgl_texenv mode, enum hgl_base_format base, const double env_color[4],
                      const double cf[4], const double ct[4], double out[4]);

#endif
