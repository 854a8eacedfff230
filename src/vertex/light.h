/*
 * Per-vertex lighting (GL 1.1 spec 2.13.1): the lighting equation
 * evaluated in eye space, in double.  Plain data, no GL enums: the API layer
 * keeps these structs as the GL state itself.
 */
#ifndef HGL_VERTEX_LIGHT_H
#define HGL_VERTEX_LIGHT_H

#include <stdbool.h>

#define HGL_MAX_LIGHTS 8

struct hgl_light {
    bool enabled;
    double ambient[4], diffuse[4], specular[4];
    double position[4];          /* eye coordinates (transformed at glLight time) */
    double spot_direction[3];    /* eye coordinates */
    double spot_exponent;
    double spot_cutoff;          /* degrees; 180: not a spotlight */
    double constant_attenuation, linear_attenuation, quadratic_attenuation;
};

struct hgl_material {
    double ambient[4], diffuse[4], specular[4], emission[4];
    double shininess;
    double color_indexes[3];     /* GL_COLOR_INDEXES: color-index mode only, kept */
};

struct hgl_lighting {
    struct hgl_light light[HGL_MAX_LIGHTS];
    struct hgl_material material[2];   /* front, back */
    double model_ambient[4];
    bool local_viewer;
    bool two_side;
};

/* The color of a vertex at eye position `eye` (w != 0) with eye-space
 * normal n (normalized or not, as GL_NORMALIZE decided), lit with face's
 * material (0 front, 1 back: the normal is negated, spec 2.13.1).
 * The result is clamped to [0, 1]. */
void hgl_light_vertex(const struct hgl_lighting *l, int face, const double eye[4],
                      const double n[3], float out[4]);

/* What hgl_light_vertex computes of the enabled lights that is the same at
 * every vertex: for a draw's vertices, found once (hgl_light_prepare) from
 * the lights and the viewer, which the materials (the color material
 * changes them vertex by vertex) do not enter. */
struct hgl_light_prep {
    int n; /* the enabled lights, in order */
    const struct hgl_light *light[HGL_MAX_LIGHTS];
    double p[HGL_MAX_LIGHTS][3];  /* positional: position / its w; directional: unit VP */
    double h[HGL_MAX_LIGHTS][3];  /* directional, infinite viewer: the unit half vector */
    double sd[HGL_MAX_LIGHTS][3]; /* a spotlight's unit direction */
    double cutoff[HGL_MAX_LIGHTS]; /* and the cosine of its cutoff */
};
void hgl_light_prepare(const struct hgl_lighting *l, struct hgl_light_prep *p);
/* hgl_light_vertex with p = hgl_light_prepare(l): the same bits. */
void hgl_light_vertex_prep(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                           const double eye[4], const double n[3], float out[4]);

/* Four vertices at once, lane j lit with material m[j] (face's): what
 * hgl_light_vertex_prep gives for each, bit for bit (with AVX2 in one
 * pass, else one by one).  hgl_light_vertex4_ok: whether that pass runs
 * (else there is nothing to gain from grouping vertices). */
void hgl_light_vertex4(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                       const struct hgl_material *const m[4], const double eye[4][4],
                       const double n[4][3], float out[4][4]);
bool hgl_light_vertex4_ok(void);
/* For the tests: the colors of the four before they are clamped, from
 * hgl_light_vertex4's pass (four) or from hgl_light_vertex_prep's code. */
void hgl_light_sums(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                    const struct hgl_material *const m[4], const double eye[4][4],
                    const double n[4][3], bool four, double out[4][3]);

#endif
