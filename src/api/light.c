/*
 * Lighting state (GL 1.1 spec 2.13.1-2.13.3, 6.1.3): glLight, glLightModel,
 * glMaterial, glColorMaterial, glGetLight, glGetMaterial, and the lighting
 * of each vertex as it is specified (hgl_light_emitted): vertices are lit
 * when glVertex (or an array element) gives them, with the material and
 * current color of that moment, so glMaterial between glBegin and glEnd
 * works as the spec says.
 */
#include "api/api.h"
#include "api/dlist.h"

#include <math.h>
#include <string.h>

#include "math/convert.h"
#include "math/matrix.h"

#define PI 3.14159265358979323846

void hgl_lighting_init(struct hgl_context *ctx)
{
    struct hgl_lighting *l = &ctx->lighting;
    memset(l, 0, sizeof *l);
    for (int i = 0; i < HGL_MAX_LIGHTS; i++) {
        struct hgl_light *li = &l->light[i];
        li->ambient[3] = 1.0;
        for (int k = 0; k < 4; k++)
            li->diffuse[k] = li->specular[k] = (i == 0 || k == 3) ? 1.0 : 0.0;
        li->position[2] = 1.0;
        li->spot_direction[2] = -1.0;
        li->spot_cutoff = 180.0;
        li->constant_attenuation = 1.0;
    }
    for (int f = 0; f < 2; f++) {
        struct hgl_material *m = &l->material[f];
        for (int k = 0; k < 3; k++) {
            m->ambient[k] = 0.2;
            m->diffuse[k] = 0.8;
        }
        m->ambient[3] = m->diffuse[3] = m->specular[3] = m->emission[3] = 1.0;
        m->color_indexes[1] = m->color_indexes[2] = 1.0; /* (0, 1, 1) */
    }
    for (int k = 0; k < 3; k++)
        l->model_ambient[k] = 0.2;
    l->model_ambient[3] = 1.0;
    ctx->color_material_face = GL_FRONT_AND_BACK;
    ctx->color_material_mode = GL_AMBIENT_AND_DIFFUSE;
}

static bool is_color_param(GLenum p)
{
    return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
           p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

/* The number of values of a glLight parameter; 0 for an unknown one. */
static int light_param_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        return 1;
    default: return 0;
    }
}

static const double *modelview(const struct hgl_context *ctx)
{
    const struct hgl_matrix_stack *s = &ctx->stacks[0];
    return s->m[s->depth - 1];
}

static void light(struct hgl_context *ctx, GLenum which, GLenum pname, const double *p, bool vector)
{
    HGL_CHECK(which < GL_LIGHT0 || which >= GL_LIGHT0 + HGL_MAX_LIGHTS, GL_INVALID_ENUM,
              HGL_NOTHING);
    int n = light_param_count(pname);
    HGL_CHECK(n == 0 || (n > 1 && !vector), GL_INVALID_ENUM, HGL_NOTHING);
    struct hgl_light *li = &ctx->lighting.light[which - GL_LIGHT0];
    switch (pname) {
    case GL_AMBIENT: memcpy(li->ambient, p, 4 * sizeof *p); break;
    case GL_DIFFUSE: memcpy(li->diffuse, p, 4 * sizeof *p); break;
    case GL_SPECULAR: memcpy(li->specular, p, 4 * sizeof *p); break;
    case GL_POSITION: hgl_mat_transform(modelview(ctx), p, li->position); break;
    case GL_SPOT_DIRECTION: {
        const double *m = modelview(ctx);
        for (int r = 0; r < 3; r++) /* the upper-left 3x3 of the modelview */
            li->spot_direction[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2];
        break;
    }
    case GL_SPOT_EXPONENT:
        HGL_CHECK(!(p[0] >= 0.0 && p[0] <= 128.0), GL_INVALID_VALUE, HGL_NOTHING);
        li->spot_exponent = p[0];
        break;
    case GL_SPOT_CUTOFF:
        HGL_CHECK(!((p[0] >= 0.0 && p[0] <= 90.0) || p[0] == 180.0), GL_INVALID_VALUE,
                  HGL_NOTHING);
        li->spot_cutoff = p[0];
        break;
    default: /* the attenuations */
        HGL_CHECK(!(p[0] >= 0.0), GL_INVALID_VALUE, HGL_NOTHING);
        *(pname == GL_CONSTANT_ATTENUATION ? &li->constant_attenuation
          : pname == GL_LINEAR_ATTENUATION ? &li->linear_attenuation
                                           : &li->quadratic_attenuation) = p[0];
        break;
    }
}

GLAPI void GLAPIENTRY glLightf(GLenum l, GLenum pname, GLfloat param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eef, glLightf, l, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    const double d[4] = {param, 0.0, 0.0, 0.0}; /* (light() rejects vector pnames here) */
    light(ctx, l, pname, d, false);
}

GLAPI void GLAPIENTRY glLighti(GLenum l, GLenum pname, GLint param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eei, glLighti, l, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    const double d[4] = {param, 0.0, 0.0, 0.0}; /* (light() rejects vector pnames here) */
    light(ctx, l, pname, d, false);
}

GLAPI void GLAPIENTRY glLightfv(GLenum l, GLenum pname, const GLfloat *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eefv, glLightfv, l, pname, params, params ? light_param_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d[4] = {0, 0, 0, 0};
    int n = light_param_count(pname);
    for (int k = 0; k < n; k++)
        d[k] = params[k];
    light(ctx, l, pname, d, true);
}

GLAPI void GLAPIENTRY glLightiv(GLenum l, GLenum pname, const GLint *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eeiv, glLightiv, l, pname, params, params ? light_param_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d[4] = {0, 0, 0, 0};
    int n = light_param_count(pname);
    for (int k = 0; k < n; k++)
        d[k] = is_color_param(pname) ? hgl_int_to_color(params[k]) : params[k];
    light(ctx, l, pname, d, true);
}

/* A light parameter's values; false for a bad light or pname. */
static bool get_light(struct hgl_context *ctx, GLenum which, GLenum pname, double *v, int *n)
{
    HGL_CHECK(which < GL_LIGHT0 || which >= GL_LIGHT0 + HGL_MAX_LIGHTS, GL_INVALID_ENUM, false);
    *n = light_param_count(pname);
    HGL_CHECK(*n == 0, GL_INVALID_ENUM, false);
    const struct hgl_light *li = &ctx->lighting.light[which - GL_LIGHT0];
    switch (pname) {
    case GL_AMBIENT: memcpy(v, li->ambient, 4 * sizeof *v); break;
    case GL_DIFFUSE: memcpy(v, li->diffuse, 4 * sizeof *v); break;
    case GL_SPECULAR: memcpy(v, li->specular, 4 * sizeof *v); break;
    case GL_POSITION: memcpy(v, li->position, 4 * sizeof *v); break;
    case GL_SPOT_DIRECTION: memcpy(v, li->spot_direction, 3 * sizeof *v); break;
    case GL_SPOT_EXPONENT: v[0] = li->spot_exponent; break;
    case GL_SPOT_CUTOFF: v[0] = li->spot_cutoff; break;
    case GL_CONSTANT_ATTENUATION: v[0] = li->constant_attenuation; break;
    case GL_LINEAR_ATTENUATION: v[0] = li->linear_attenuation; break;
    default: v[0] = li->quadratic_attenuation; break;
    }
    return true;
}

GLAPI void GLAPIENTRY glGetLightfv(GLenum l, GLenum pname, GLfloat *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double v[4];
    int n;
    if (get_light(ctx, l, pname, v, &n))
        for (int k = 0; k < n; k++)
            params[k] = hgl_to_float(v[k]);
}

GLAPI void GLAPIENTRY glGetLightiv(GLenum l, GLenum pname, GLint *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double v[4];
    int n;
    if (get_light(ctx, l, pname, v, &n))
        for (int k = 0; k < n; k++)
            params[k] = is_color_param(pname) ? hgl_color_to_int(v[k]) : hgl_round_to_int(v[k]);
}

static void light_model(struct hgl_context *ctx, GLenum pname, const double *p, bool vector)
{
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        HGL_CHECK(!vector, GL_INVALID_ENUM, HGL_NOTHING);
        memcpy(ctx->lighting.model_ambient, p, 4 * sizeof *p);
        break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: ctx->lighting.local_viewer = p[0] != 0.0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: ctx->lighting.two_side = p[0] != 0.0; break;
    default: hgl_error(ctx, GL_INVALID_ENUM); break;
    }
}

/* The values glLightModel*v reads for pname. */
static int model_count(GLenum pname)
{
    return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1;
}

GLAPI void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ef, glLightModelf, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d = param;
    light_model(ctx, pname, &d, false);
}

GLAPI void GLAPIENTRY glLightModeli(GLenum pname, GLint param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ei, glLightModeli, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d = param;
    light_model(ctx, pname, &d, false);
}

GLAPI void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(efv, glLightModelfv, pname, params, params ? model_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d[4] = {params[0], 0, 0, 0};
    if (pname == GL_LIGHT_MODEL_AMBIENT)
        for (int k = 1; k < 4; k++)
            d[k] = params[k];
    light_model(ctx, pname, d, true);
}

GLAPI void GLAPIENTRY glLightModeliv(GLenum pname, const GLint *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eiv, glLightModeliv, pname, params, params ? model_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double d[4] = {params[0], 0, 0, 0};
    if (pname == GL_LIGHT_MODEL_AMBIENT)
        for (int k = 0; k < 4; k++)
            d[k] = hgl_int_to_color(params[k]);
    light_model(ctx, pname, d, true);
}

/* --- materials ------------------------------------------------------------- */

static int material_param_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
        return 4;
    case GL_SHININESS: return 1;
    case GL_COLOR_INDEXES: return 3; /* color-index mode only: kept, no effect */
    default: return 0;
    }
}

/* Set pname of material m from p (4 values, or 1 for shininess). */
static void set_material(struct hgl_material *m, GLenum pname, const double *p)
{
    switch (pname) {
    case GL_AMBIENT: memcpy(m->ambient, p, 4 * sizeof *p); break;
    case GL_DIFFUSE: memcpy(m->diffuse, p, 4 * sizeof *p); break;
    case GL_SPECULAR: memcpy(m->specular, p, 4 * sizeof *p); break;
    case GL_EMISSION: memcpy(m->emission, p, 4 * sizeof *p); break;
    case GL_AMBIENT_AND_DIFFUSE:
        memcpy(m->ambient, p, 4 * sizeof *p);
        memcpy(m->diffuse, p, 4 * sizeof *p);
        break;
    case GL_COLOR_INDEXES: memcpy(m->color_indexes, p, 3 * sizeof *p); break;
    default: m->shininess = p[0]; break;
    }
}

/* glMaterial is one of the few commands allowed between glBegin and glEnd. */
static void material(struct hgl_context *ctx, GLenum face, GLenum pname, const double *p,
                     bool vector)
{
    HGL_CHECK(face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK, GL_INVALID_ENUM,
              HGL_NOTHING);
    int n = material_param_count(pname);
    HGL_CHECK(n == 0 || (n > 1 && !vector), GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(pname == GL_SHININESS && !(p[0] >= 0.0 && p[0] <= 128.0), GL_INVALID_VALUE,
              HGL_NOTHING);
    if (face != GL_BACK)
        set_material(&ctx->lighting.material[0], pname, p);
    if (face != GL_FRONT)
        set_material(&ctx->lighting.material[1], pname, p);
}

GLAPI void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eef, glMaterialf, face, pname, param);
    double d = param;
    material(ctx, face, pname, &d, false);
}

GLAPI void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eei, glMateriali, face, pname, param);
    double d = param;
    material(ctx, face, pname, &d, false);
}

GLAPI void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eefv, glMaterialfv, face, pname, params, params ? material_param_count(pname) : 0);
    double d[4] = {params[0], 0, 0, 0};
    for (int k = 1; k < material_param_count(pname); k++)
        d[k] = params[k];
    material(ctx, face, pname, d, true);
}

GLAPI void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eeiv, glMaterialiv, face, pname, params, params ? material_param_count(pname) : 0);
    double d[4] = {params[0], 0, 0, 0};
    if (material_param_count(pname) == 4)
        for (int k = 0; k < 4; k++)
            d[k] = hgl_int_to_color(params[k]);
    else if (pname == GL_COLOR_INDEXES) /* indices are integers, not colors */
        for (int k = 0; k < 3; k++)
            d[k] = params[k];
    material(ctx, face, pname, d, true);
}

static bool get_material(struct hgl_context *ctx, GLenum face, GLenum pname, double *v, int *n)
{
    HGL_CHECK(face != GL_FRONT && face != GL_BACK, GL_INVALID_ENUM, false);
    *n = material_param_count(pname);
    HGL_CHECK(*n == 0 || pname == GL_AMBIENT_AND_DIFFUSE, GL_INVALID_ENUM, false);
    const struct hgl_material *m = &ctx->lighting.material[face == GL_BACK];
    switch (pname) {
    case GL_AMBIENT: memcpy(v, m->ambient, 4 * sizeof *v); break;
    case GL_DIFFUSE: memcpy(v, m->diffuse, 4 * sizeof *v); break;
    case GL_SPECULAR: memcpy(v, m->specular, 4 * sizeof *v); break;
    case GL_EMISSION: memcpy(v, m->emission, 4 * sizeof *v); break;
    case GL_COLOR_INDEXES: memcpy(v, m->color_indexes, 3 * sizeof *v); break;
    default: v[0] = m->shininess; break;
    }
    return true;
}

GLAPI void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double v[4];
    int n;
    if (get_material(ctx, face, pname, v, &n))
        for (int k = 0; k < n; k++)
            params[k] = hgl_to_float(v[k]);
}

GLAPI void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    double v[4];
    int n;
    if (get_material(ctx, face, pname, v, &n))
        for (int k = 0; k < n; k++)
            params[k] = pname == GL_SHININESS || pname == GL_COLOR_INDEXES ? hgl_round_to_int(v[k])
                                                                           : hgl_color_to_int(v[k]);
}

GLAPI void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ee, glColorMaterial, face, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK, GL_INVALID_ENUM,
              HGL_NOTHING);
    HGL_CHECK(mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE &&
                  mode != GL_SPECULAR && mode != GL_AMBIENT_AND_DIFFUSE,
              GL_INVALID_ENUM, HGL_NOTHING);
    ctx->color_material_face = face;
    ctx->color_material_mode = mode;
    if (ctx->color_material)
        hgl_track_color_material(ctx, ctx->current_color);
}

/* With GL_COLOR_MATERIAL on, the current color is the tracked material
 * parameter (spec 2.13.3): called whenever the current color changes. */
/* The color material's tracking of color into the materials of l. */
static void track_into(const struct hgl_context *ctx, struct hgl_lighting *l, const float color[4])
{
    double c[4] = {color[0], color[1], color[2], color[3]};
    GLenum f = ctx->color_material_face;
    if (f != GL_BACK)
        set_material(&l->material[0], ctx->color_material_mode, c);
    if (f != GL_FRONT)
        set_material(&l->material[1], ctx->color_material_mode, c);
}

void hgl_track_color_material(struct hgl_context *ctx, const float color[4])
{
    track_into(ctx, &ctx->lighting, color);
}

/* --- lighting a vertex ----------------------------------------------------- */

/* The matrix that takes normals to eye space: the inverse of the
 * modelview's upper-left 3x3 (n' = n M^-1, spec 2.10.3), row-major (the
 * identity for a singular one); cached until the modelview changes.
 * GL_RESCALE_NORMAL's factor comes from its third row (hgl_light_with). */
const double *hgl_normal_matrix(struct hgl_context *ctx)
{
    if (ctx->normal_matrix_dirty) {
        const double *mv = modelview(ctx);
        double m3[16], inv[16];
        hgl_mat_identity(m3);
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++)
                m3[c * 4 + r] = mv[c * 4 + r];
        if (!hgl_mat_invert(inv, m3))
            hgl_mat_identity(inv);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                ctx->normal_matrix[r * 3 + c] = inv[c * 4 + r];
        ctx->normal_matrix_dirty = false;
    }
    return ctx->normal_matrix;
}

void hgl_light_emitted(struct hgl_context *ctx, struct hgl_vertex *v)
{
    struct hgl_light_prep prep;
    hgl_light_prepare(&ctx->lighting, &prep);
    hgl_light_with(ctx, &ctx->lighting, hgl_normal_matrix(ctx), &prep, v);
}

/* The eye position and the eye-space normal hgl_light_with lights v with. */
static void light_inputs(const struct hgl_context *ctx, const double *nm,
                         const struct hgl_vertex *v, double eye[4], double n[3])
{
    hgl_mat_transform(modelview(ctx), v->obj, eye);
    for (int k = 0; k < 3; k++)
        n[k] = v->normal[0] * nm[0 * 3 + k] + v->normal[1] * nm[1 * 3 + k] + v->normal[2] * nm[2 * 3 + k];
    if (ctx->rescale_normal && !ctx->normalize) {
        /* 1 / the length of the inverse's third row, the image of (0, 0, 1):
         * the factor that makes unit normals unit again (spec 2.10.3) */
        double l = sqrt(nm[6] * nm[6] + nm[7] * nm[7] + nm[8] * nm[8]);
        if (l > 0.0)
            for (int k = 0; k < 3; k++)
                n[k] /= l;
    }
    if (ctx->normalize) {
        double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (l > 0.0)
            for (int k = 0; k < 3; k++)
                n[k] /= l;
    }
}

void hgl_light_with(const struct hgl_context *ctx, struct hgl_lighting *ls, const double *nm,
                    const struct hgl_light_prep *prep, struct hgl_vertex *v)
{
    if (ctx->color_material)
        track_into(ctx, ls, v->color);
    double eye[4], n[3];
    light_inputs(ctx, nm, v, eye, n);
    hgl_light_vertex_prep(ls, prep, 0, eye, n, v->color);
    if (ls->two_side)
        hgl_light_vertex_prep(ls, prep, 1, eye, n, v->back_color);
    else
        memcpy(v->back_color, v->color, sizeof v->back_color);
}

void hgl_light_with4(const struct hgl_context *ctx, struct hgl_lighting *ls, const double *nm,
                     const struct hgl_light_prep *prep, struct hgl_vertex *const v[4])
{
    /* (with a color material, each vertex's materials as tracking its color
     * in turn leaves them: a copy per vertex) */
    struct hgl_material mat[4][2];
    const struct hgl_material *front[4], *back[4];
    double eye[4][4], n[4][3];
    for (int j = 0; j < 4; j++) {
        if (ctx->color_material) {
            track_into(ctx, ls, v[j]->color);
            mat[j][0] = ls->material[0];
            if (ls->two_side)
                mat[j][1] = ls->material[1];
            front[j] = &mat[j][0];
            back[j] = &mat[j][1];
        } else {
            front[j] = &ls->material[0];
            back[j] = &ls->material[1];
        }
        light_inputs(ctx, nm, v[j], eye[j], n[j]);
    }
    float out[4][4];
    hgl_light_vertex4(ls, prep, 0, front, eye, n, out);
    for (int j = 0; j < 4; j++)
        memcpy(v[j]->color, out[j], sizeof out[j]);
    if (ls->two_side) /* (else the back colors are the front ones, still in out) */
        hgl_light_vertex4(ls, prep, 1, back, eye, n, out);
    for (int j = 0; j < 4; j++)
        memcpy(v[j]->back_color, out[j], sizeof out[j]);
}
