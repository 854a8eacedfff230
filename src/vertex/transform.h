/*
 * The per-vertex stage (GL 1.1 spec 2.10): object coordinates to clip
 * coordinates, and the attributes the rasterizer interpolates: the color
 * (clamped to [0, 1], spec 2.13.9) and the texture coordinates, generated
 * (spec 2.10.4) where glTexGen asks and multiplied by the texture matrix.
 * Everything is in double; clip coordinates are rounded once to float.
 */
#ifndef HGL_VERTEX_TRANSFORM_H
#define HGL_VERTEX_TRANSFORM_H

#include <stdbool.h>
#include <stddef.h>

#include "raster/raster.h"

enum hgl_texgen_mode { HGL_TEXGEN_OBJECT_LINEAR, HGL_TEXGEN_EYE_LINEAR, HGL_TEXGEN_SPHERE_MAP };

struct hgl_vertex_state {
    double mvp[16];             /* projection * modelview */
    double modelview[16];
    double normal_matrix[9];    /* inverse of the modelview's upper 3x3, row-major */
    double texture_matrix[16];
    bool texturing;             /* compute texture coordinates at all */
    bool texgen;                /* some coordinate is generated (gen[c].enabled) */
    bool texture_identity;      /* texture_matrix is exactly the identity */
    bool eye_position;          /* store the eye-space position (for fog) */
    struct {
        bool enabled;
        enum hgl_texgen_mode mode;
        double plane[4];        /* object plane, or eye plane as stored */
    } gen[4];                   /* s, t, r, q */
};

/* An input vertex: position and current attributes. */
struct hgl_vertex_in {
    const double *obj;          /* x, y, z, w */
    const float *color;         /* RGBA */
    const float *texcoord;      /* s, t, r, q */
    const float *normal;        /* x, y, z */
    const float *back_color;    /* RGBA, two-sided lighting's */
};

void hgl_transform_vertex(const struct hgl_vertex_state *vs, const struct hgl_vertex_in *in,
                          struct hgl_rvertex *out);

/* Can hgl_transform_plain stand in for hgl_transform_vertex under vs? Where
 * no eye position is kept and texture coordinates are not generated, and
 * the texture matrix is the identity when they are computed at all. */
static inline bool hgl_transform_plain_ok(const struct hgl_vertex_state *vs)
{
    return !vs->eye_position && !vs->texgen && (!vs->texturing || vs->texture_identity);
}

/* hgl_transform_vertex of n vertices read straight from memory (any
 * alignment), with the results of the vertices (x, y, z, 1), color and back
 * color (r, g, b, a) and texture coordinates (s, t, r, q) that they stand
 * for, bit for bit, where hgl_transform_plain_ok: pos[k] holds three floats
 * x, y, z; color[k] r, g, b and, with color4, a (else a = 1); tex[k] s, t
 * and, with tex4, r and q (else r = 0, q = 1). */
void hgl_transform_plain(const struct hgl_vertex_state *vs, size_t n, const void *const pos[],
                         const void *const color[], bool color4, const void *const tex[],
                         bool tex4, struct hgl_rvertex *out);

/* The clip y and w alone that hgl_transform_plain makes of n vertices
 * whose positions (three floats x, y, z, any alignment) are at pos, pos +
 * stride, pos + 2 stride and so on (bytes), bit for bit, into y[k] and
 * w[k]: enough to tell which rows a triangle may meet before the rest is
 * made. */
void hgl_transform_plain_yw(const struct hgl_vertex_state *vs, size_t n, const void *pos,
                            size_t stride, float *y, float *w);

#endif
