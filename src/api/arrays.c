/*
 * Vertex arrays (GL 1.1 spec 2.8): glVertexPointer, glColorPointer,
 * glTexCoordPointer, glNormalPointer, glEnable/DisableClientState, glArrayElement, glDrawArrays, glDrawElements.
 *
 * glDrawArrays and glDrawElements gather the array elements into the same
 * vertex buffer that glBegin/glEnd fills, as the spec defines them in terms
 * of glArrayElement; so they draw exactly what the equivalent immediate-mode
 * sequence draws.  With the vertex array disabled they draw nothing.  The
 * current attributes after a draw with their arrays enabled are left as they
 * were before the draw (the spec leaves them indeterminate).
 */
#include "api/api.h"
#include "api/dlist.h"
#include "math/convert.h"
#include "raster/pool.h"
#include "vertex/transform.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The size of an array element's component of type type (0 for a type no
 * array takes): GL_BYTE .. GL_DOUBLE are 0x1400 .. 0x140A, a table look-up
 * on the way of every element read. */
static inline size_t type_size(GLenum type)
{
    static const unsigned char sizes[] = {
        1, 1, 2, 2, 4, 4, 4, /* BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, INT, UNSIGNED_INT, FLOAT */
        0, 0, 0,             /* GL_2_BYTES, GL_3_BYTES, GL_4_BYTES */
        8};                  /* DOUBLE */
    const unsigned k = (unsigned)type - (unsigned)GL_BYTE;
    return k < sizeof sizes ? sizes[k] : 0;
}

/* The distance between elements of array a. */
static inline size_t stride_of(const struct hgl_array *a)
{
    return a->stride ? (size_t)a->stride : (size_t)a->size * type_size(a->type);
}

/* Element i of array a, whose elements are stride bytes apart. */
static inline const void *element_at(const struct hgl_array *a, size_t stride, size_t i)
{
    return (const char *)a->ptr + i * stride;
}

static inline const void *element(const struct hgl_array *a, size_t i)
{
    return element_at(a, stride_of(a), i);
}

/* Component k of element p as a double, without conversion (positions). */
static double fetch_raw(GLenum type, const void *p, int k)
{
    switch (type) {
    case GL_BYTE: { GLbyte v; memcpy(&v, (const GLbyte *)p + k, sizeof v); return v; }
    case GL_UNSIGNED_BYTE: { GLubyte v; memcpy(&v, (const GLubyte *)p + k, sizeof v); return v; }
    case GL_SHORT: { GLshort v; memcpy(&v, (const GLshort *)p + k, sizeof v); return v; }
    case GL_UNSIGNED_SHORT: { GLushort v; memcpy(&v, (const GLushort *)p + k, sizeof v); return v; }
    case GL_INT: { GLint v; memcpy(&v, (const GLint *)p + k, sizeof v); return v; }
    case GL_UNSIGNED_INT: { GLuint v; memcpy(&v, (const GLuint *)p + k, sizeof v); return v; }
    case GL_FLOAT: { GLfloat v; memcpy(&v, (const GLfloat *)p + k, sizeof v); return v; }
    case GL_DOUBLE: { GLdouble v; memcpy(&v, (const GLdouble *)p + k, sizeof v); return v; }
    default: return 0.0;
    }
}

/* Component k of a color element, with GL's normalising conversion. */
static float fetch_color(GLenum type, const void *p, int k)
{
    double r = fetch_raw(type, p, k);
    switch (type) {
    case GL_BYTE: return hgl_color_b((GLbyte)r);
    case GL_UNSIGNED_BYTE: return hgl_color_ub((GLubyte)r);
    case GL_SHORT: return hgl_color_s((GLshort)r);
    case GL_UNSIGNED_SHORT: return hgl_color_us((GLushort)r);
    case GL_INT: return hgl_color_i((GLint)r);
    case GL_UNSIGNED_INT: return hgl_color_ui((GLuint)r);
    default: return hgl_to_float(r);
    }
}

/* The n components of a GL_FLOAT element p, as they are: what converting
 * each to double and back (fetch_raw, then hgl_to_float) gives, without
 * the per-component switch on the type. */
static inline void fetch_floats(const void *p, int n, float *out)
{
    switch (n) { /* (copies of a constant size, inline) */
    case 1: memcpy(out, p, 1 * sizeof *out); break;
    case 2: memcpy(out, p, 2 * sizeof *out); break;
    case 3: memcpy(out, p, 3 * sizeof *out); break;
    default: memcpy(out, p, 4 * sizeof *out); break;
    }
}

/* The color, texture coordinate, normal and position of the element at p
 * of array a. */
static inline void color_at(const struct hgl_array *a, const void *p, float out[4])
{
    out[3] = 1.0f;
    if (a->type == GL_FLOAT) {
        fetch_floats(p, a->size, out);
        return;
    }
    for (int k = 0; k < a->size; k++)
        out[k] = fetch_color(a->type, p, k);
}

static inline void texcoord_at(const struct hgl_array *a, const void *p, float out[4])
{
    out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    if (a->type == GL_FLOAT) {
        fetch_floats(p, a->size, out);
        return;
    }
    for (int k = 0; k < a->size; k++)
        out[k] = hgl_to_float(fetch_raw(a->type, p, k));
}

static inline void normal_at(const struct hgl_array *a, const void *p, float out[3])
{
    if (a->type == GL_FLOAT) {
        fetch_floats(p, 3, out);
        return;
    }
    for (int k = 0; k < 3; k++)
        out[k] = fetch_color(a->type, p, k); /* integer normals map to [-1, 1] like colors */
}

/* The color, texture coordinate and normal of element i from the enabled
 * arrays (the others are left as they are). */
static inline void array_values(const struct hgl_context *ctx, size_t i, float color[4], float tc[4],
                         float normal[3])
{
    if (ctx->color_array.enabled)
        color_at(&ctx->color_array, element(&ctx->color_array, i), color);
    if (ctx->texcoord_array.enabled)
        texcoord_at(&ctx->texcoord_array, element(&ctx->texcoord_array, i), tc);
    if (ctx->normal_array.enabled)
        normal_at(&ctx->normal_array, element(&ctx->normal_array, i), normal);
}

/* Element i's edge flag from the edge flag array (which must be enabled). */
static GLboolean array_edge_flag(const struct hgl_context *ctx, size_t i)
{
    return *(const GLboolean *)element(&ctx->edge_flag_array, i) ? GL_TRUE : GL_FALSE;
}

/* Element i's color index from the index array (which must be enabled). */
static float array_index(const struct hgl_context *ctx, size_t i)
{
    return hgl_to_float(fetch_raw(ctx->index_array.type, element(&ctx->index_array, i), 0));
}

/* The array elements other than the position: the current attributes of
 * element i (spec 2.8, ArrayElement). */
static void array_attributes(struct hgl_context *ctx, size_t i, float color[4], float tc[4],
                             float normal[3])
{
    array_values(ctx, i, color, tc, normal);
    if (ctx->edge_flag_array.enabled)
        ctx->current_edge_flag = array_edge_flag(ctx, i);
    if (ctx->index_array.enabled)
        ctx->current_index = array_index(ctx, i);
}

static inline void position_at(const struct hgl_array *a, const void *p, double out[4])
{
    out[2] = 0.0;
    out[3] = 1.0;
    if (a->type == GL_FLOAT) {
        float f[4];
        fetch_floats(p, a->size, f);
        for (int k = 0; k < a->size; k++)
            out[k] = f[k];
        return;
    }
    for (int k = 0; k < a->size; k++)
        out[k] = fetch_raw(a->type, p, k);
}

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(size < 2 || size > 4 || stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE,
              GL_INVALID_ENUM, HGL_NOTHING);
    ctx->vertex_array.size = size;
    ctx->vertex_array.type = type;
    ctx->vertex_array.stride = stride;
    ctx->vertex_array.ptr = ptr;
}

GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(size < 3 || size > 4 || stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type_size(type) == 0, GL_INVALID_ENUM, HGL_NOTHING);
    ctx->color_array.size = size;
    ctx->color_array.type = type;
    ctx->color_array.stride = stride;
    ctx->color_array.ptr = ptr;
}

GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride,
                                        const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(size < 1 || size > 4 || stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE,
              GL_INVALID_ENUM, HGL_NOTHING);
    ctx->texcoord_array.size = size;
    ctx->texcoord_array.type = type;
    ctx->texcoord_array.stride = stride;
    ctx->texcoord_array.ptr = ptr;
}

GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    ctx->edge_flag_array.stride = stride;
    ctx->edge_flag_array.ptr = ptr;
}

GLAPI void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT &&
                  type != GL_DOUBLE,
              GL_INVALID_ENUM, HGL_NOTHING);
    ctx->index_array.size = 1;
    ctx->index_array.type = type;
    ctx->index_array.stride = stride;
    ctx->index_array.ptr = ptr;
}

GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_CHECK(stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT &&
                  type != GL_DOUBLE,
              GL_INVALID_ENUM, HGL_NOTHING);
    ctx->normal_array.type = type;
    ctx->normal_array.stride = stride;
    ctx->normal_array.ptr = ptr;
}

struct hgl_array *hgl_client_array(struct hgl_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return &ctx->vertex_array;
    case GL_COLOR_ARRAY: return &ctx->color_array;
    case GL_TEXTURE_COORD_ARRAY: return &ctx->texcoord_array;
    case GL_NORMAL_ARRAY: return &ctx->normal_array;
    case GL_EDGE_FLAG_ARRAY: return &ctx->edge_flag_array;
    case GL_INDEX_ARRAY: return &ctx->index_array;
    default: return NULL;
    }
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum cap)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    struct hgl_array *a = hgl_client_array(ctx, cap);
    HGL_CHECK(!a, GL_INVALID_ENUM, HGL_NOTHING);
    a->enabled = true;
}

GLAPI void GLAPIENTRY glDisableClientState(GLenum cap)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    struct hgl_array *a = hgl_client_array(ctx, cap);
    HGL_CHECK(!a, GL_INVALID_ENUM, HGL_NOTHING);
    a->enabled = false;
}

/* Element k of a glDrawArrays (indices NULL: first + k) or glDrawElements. */
static size_t draw_element(const void *indices, GLenum itype, size_t first, size_t k)
{
    if (!indices)
        return first + k;
    if (itype == GL_UNSIGNED_BYTE)
        return ((const GLubyte *)indices)[k];
    if (itype == GL_UNSIGNED_SHORT)
        return ((const GLushort *)indices)[k];
    return ((const GLuint *)indices)[k];
}

/* The largest of count indices: for GL_UNSIGNED_INT, the usual type of a
 * large mesh, in a loop of its own, which the compiler vectorizes. */
static size_t max_index(const void *indices, GLenum itype, size_t count)
{
    if (itype == GL_UNSIGNED_INT) {
        const GLuint *p = indices;
        GLuint m = 0;
        for (size_t k = 0; k < count; k++)
            m = p[k] > m ? p[k] : m;
        return m;
    }
    size_t m = 0;
    for (size_t k = 0; k < count; k++) {
        const size_t i = draw_element(indices, itype, 0, k);
        m = i > m ? i : m;
    }
    return m;
}

/* While a list is compiled: element i as the commands it stands for
 * (spec 5.4), the arrays read now. */
static void save_element(struct hgl_context *ctx, size_t i)
{
    float c[4], tc[4], n[3];
    double p[4];
    GLboolean e = GL_FALSE;
    array_values(ctx, i, c, tc, n);
    if (ctx->edge_flag_array.enabled)
        e = array_edge_flag(ctx, i);
    if (ctx->vertex_array.enabled)
        position_at(&ctx->vertex_array, element(&ctx->vertex_array, i), p);
    if (ctx->index_array.enabled)
        hgl_dl_save_f(ctx, glIndexf, array_index(ctx, i));
    hgl_dl_save_element(ctx, ctx->color_array.enabled ? c : NULL,
                        ctx->texcoord_array.enabled ? tc : NULL,
                        ctx->normal_array.enabled ? n : NULL,
                        ctx->edge_flag_array.enabled ? &e : NULL,
                        ctx->vertex_array.enabled ? p : NULL);
}

/* glDrawArrays and glDrawElements in a list: glBegin, the elements, glEnd,
 * and the current attributes back as they were, as after the immediate
 * draw (GL leaves them undefined; hgl's immediate draws keep them). */
static void save_draw(struct hgl_context *ctx, GLenum mode, size_t count, const void *indices,
                      GLenum itype, size_t first)
{
    if (!ctx->vertex_array.enabled || count == 0)
        return; /* draws nothing and changes nothing */
    hgl_dl_save_keep_current(ctx, false);
    hgl_dl_save_e(ctx, glBegin, mode);
    for (size_t k = 0; k < count && !ctx->dl.oom; k++) {
        size_t i = draw_element(indices, itype, first, k);
        save_element(ctx, i);
    }
    hgl_dl_save_v(ctx, glEnd);
    hgl_dl_save_keep_current(ctx, true);
}

GLAPI void GLAPIENTRY glArrayElement(GLint i)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        if (i < 0)
            hgl_dl_save_error(ctx, GL_INVALID_VALUE);
        else
            save_element(ctx, (size_t)i);
        return;
    }
    HGL_CHECK(i < 0, GL_INVALID_VALUE, HGL_NOTHING);
    array_attributes(ctx, (size_t)i, ctx->current_color, ctx->current_texcoord,
                     ctx->current_normal);
    if (ctx->vertex_array.enabled) {
        double p[4];
        position_at(&ctx->vertex_array, element(&ctx->vertex_array, (size_t)i), p);
        hgl_emit_vertex(ctx, p[0], p[1], p[2], p[3]);
    }
}

/* glInterleavedArrays (spec 2.8, table 2.5): which arrays a format has,
 * their sizes, and the offsets in a record of f floats (c: color). */
struct interleaved {
    GLenum format;
    bool t, c, n;
    int st, sc, sv;     /* components of texcoord, color, vertex */
    GLenum tc;          /* color type */
    int pc, pn, pv, s;  /* byte offsets of color, normal, vertex; record size */
};

#define F ((int)sizeof(GLfloat))
static const struct interleaved interleaved_formats[] = {
    {GL_V2F, false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * F},
    {GL_V3F, false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * F},
    {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, F, 3 * F},
    {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, F, 4 * F},
    {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * F, 6 * F},
    {GL_N3F_V3F, false, false, true, 0, 0, 3, 0, 0, 0, 3 * F, 6 * F},
    {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * F, 7 * F, 10 * F},
    {GL_T2F_V3F, true, false, false, 2, 0, 3, 0, 0, 0, 2 * F, 5 * F},
    {GL_T4F_V4F, true, false, false, 4, 0, 4, 0, 0, 0, 4 * F, 8 * F},
    {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * F, 0, 3 * F, 6 * F},
    {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT, 2 * F, 0, 5 * F, 8 * F},
    {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0, 0, 2 * F, 5 * F, 8 * F},
    {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT, 2 * F, 6 * F, 9 * F, 12 * F},
    {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT, 4 * F, 8 * F, 11 * F, 15 * F},
};
#undef F

GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(stride < 0, GL_INVALID_VALUE, HGL_NOTHING);
    const struct interleaved *f = NULL;
    for (size_t i = 0; i < sizeof interleaved_formats / sizeof interleaved_formats[0]; i++)
        if (interleaved_formats[i].format == format)
            f = &interleaved_formats[i];
    HGL_CHECK(!f, GL_INVALID_ENUM, HGL_NOTHING);
    GLsizei s = stride ? stride : f->s;
    const char *p = pointer;
    ctx->edge_flag_array.enabled = false;
    ctx->index_array.enabled = false;
    ctx->texcoord_array.enabled = f->t;
    if (f->t)
        ctx->texcoord_array = (struct hgl_array){true, f->st, GL_FLOAT, s, p};
    ctx->color_array.enabled = f->c;
    if (f->c)
        ctx->color_array = (struct hgl_array){true, f->sc, f->tc, s, p + f->pc};
    ctx->normal_array.enabled = f->n;
    if (f->n)
        ctx->normal_array = (struct hgl_array){true, 3, GL_FLOAT, s, p + f->pn};
    ctx->vertex_array = (struct hgl_array){true, f->sv, GL_FLOAT, s, p + f->pv};
}

GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid **params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    const struct hgl_array *a;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: a = &ctx->vertex_array; break;
    case GL_COLOR_ARRAY_POINTER: a = &ctx->color_array; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: a = &ctx->texcoord_array; break;
    case GL_NORMAL_ARRAY_POINTER: a = &ctx->normal_array; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: a = &ctx->edge_flag_array; break;
    case GL_INDEX_ARRAY_POINTER: a = &ctx->index_array; break;
    case GL_SELECTION_BUFFER_POINTER: *params = ctx->select.buffer; return;
    case GL_FEEDBACK_BUFFER_POINTER: *params = ctx->feedback.buffer; return;
    default: hgl_error(ctx, GL_INVALID_ENUM); return;
    }
    *params = (GLvoid *)a->ptr;
}

struct strides {
    size_t pos, color, tex, normal; /* stride_of each array, found once per draw */
};

static void strides_of(const struct hgl_context *ctx, struct strides *s)
{
    s->pos = stride_of(&ctx->vertex_array);
    s->color = stride_of(&ctx->color_array);
    s->tex = stride_of(&ctx->texcoord_array);
    s->normal = stride_of(&ctx->normal_array);
}

/* Element i of a draw as its vertex: the position, and the elements of the
 * other enabled arrays over the current attributes (spec 2.8, ArrayElement).
 * The context is only read, so threads can gather at once: the edge flag an
 * element gives is its vertex's alone (the current edge flag after a draw is
 * what it was before), and the current index is left to the caller. */
/* (always inline: it runs once per vertex, and the call's saving and
 * restoring of registers cost a fifth of it) */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void gather_element(const struct hgl_context *ctx, const struct strides *s, size_t i,
                                  struct hgl_vertex *v)
{
    const struct hgl_array *pa = &ctx->vertex_array, *ca = &ctx->color_array,
                           *ta = &ctx->texcoord_array, *na = &ctx->normal_array;
    position_at(pa, element_at(pa, s->pos, i), v->obj);
    /* (an enabled array sets every component: the current value only
     * stands in for a disabled one) */
    if (ca->enabled)
        color_at(ca, element_at(ca, s->color, i), v->color);
    else
        memcpy(v->color, ctx->current_color, sizeof v->color);
    if (ta->enabled)
        texcoord_at(ta, element_at(ta, s->tex, i), v->texcoord);
    else
        memcpy(v->texcoord, ctx->current_texcoord, sizeof v->texcoord);
    if (na->enabled)
        normal_at(na, element_at(na, s->normal, i), v->normal);
    else
        memcpy(v->normal, ctx->current_normal, sizeof v->normal);
    v->edge_flag = (ctx->edge_flag_array.enabled ? array_edge_flag(ctx, i)
                                                 : ctx->current_edge_flag) != GL_FALSE;
}

/* Ask the cache for the lines element i of the enabled arrays starts and
 * ends in (a gather's elements are scattered through the arrays: a mesh's
 * indices jump, and the frame in between has pushed the arrays out). */
HGL_PREFETCHES void prefetch_element(const struct hgl_context *ctx, const struct strides *s,
                                    size_t i)
{
    const struct hgl_array *a[4] = {&ctx->vertex_array, &ctx->color_array, &ctx->texcoord_array,
                                    &ctx->normal_array};
    const size_t stride[4] = {s->pos, s->color, s->tex, s->normal};
    for (int k = 0; k < 4; k++)
        if (a[k]->enabled && a[k]->ptr) {
            const char *p = element_at(a[k], stride[k], i);
            __builtin_prefetch(p);
            __builtin_prefetch(p + (size_t)a[k]->size * type_size(a[k]->type) - 1);
        }
}

/* How many elements ahead a gather asks for them. */
#define GATHER_AHEAD 16

/* Fewer elements are gathered on the calling thread alone. */
#define GATHER_PARALLEL_MIN 1024

/* Elements a lone gather makes before it copies their repeats. */
#define GATHER_WINDOW 256

struct gather_job {
    struct hgl_context *ctx;
    size_t count, first;
    const void *indices;
    GLenum itype;
    uint32_t *slot;     /* glDrawElements' slot of each index's first use, or NULL */
    struct strides st;
    const double *nm;   /* with lighting, the normal matrix (hgl_normal_matrix); else NULL */
};

/* Elements lo .. hi - 1 of g that repeat an earlier index: copied from its
 * first use (made and lit by now). */
static void copy_repeats(const struct gather_job *g, size_t lo, size_t hi)
{
    struct hgl_vertex *verts = g->ctx->verts;
    for (size_t k = lo; k < hi; k++) {
        const size_t i = draw_element(g->indices, g->itype, g->first, k);
        if (g->slot[i] != k)
            verts[k] = verts[g->slot[i]];
    }
}

/* Thread index of count gathers its share of the elements into ctx->verts.
 * With the vertex cache (slot) an index's first use is made and its repeats
 * copied from it.  Alone, the thread fills in the slots as it goes and copies
 * the repeats of each window of GATHER_WINDOW elements after it; in company,
 * the slots were all filled in beforehand (so they are only read), the first
 * uses are made, and after a barrier each thread copies the repeats of its
 * share, whose first uses may be anyone's. */
static void gather_job(void *arg, int index, int count)
{
    const struct gather_job *g = arg;
    struct hgl_context *ctx = g->ctx;
    uint32_t *slot = g->slot;
    const void *indices = g->indices; /* (in locals: the loop calls out) */
    const GLenum itype = g->itype;
    const size_t first = g->first;
    size_t lo, hi;
    hgl_pool_range(g->count, index, count, &lo, &hi);
    /* (lit with a copy of the lighting state of its own: hgl_light_with) */
    struct hgl_lighting light;
    struct hgl_light_prep prep;
    if (g->nm) {
        light = ctx->lighting;
        hgl_light_prepare(&light, &prep);
    }
    /* Lit four at a time where that is faster (hgl_light_with4): the
     * vertices made wait in group until there are four, or the window (a
     * repeat is copied from a first use that is lit), or the share ends. */
    const bool four = g->nm && hgl_light_vertex4_ok();
    struct hgl_vertex *group[4];
    int ng = 0;
    for (size_t w0 = lo; w0 < hi; w0 += GATHER_WINDOW) {
        const size_t w1 = hi - w0 < GATHER_WINDOW ? hi : w0 + GATHER_WINDOW;
        for (size_t k = w0; k < w1; k++) {
            if (k + GATHER_AHEAD < hi)
                prefetch_element(ctx, &g->st, draw_element(indices, itype, first, k + GATHER_AHEAD));
            size_t i = draw_element(indices, itype, first, k);
            struct hgl_vertex *v = &ctx->verts[k];
            if (slot) {
                if (slot[i] == UINT32_MAX)
                    slot[i] = (uint32_t)k; /* (alone: a first use) */
                if (slot[i] != k)
                    continue;
            }
            gather_element(ctx, &g->st, i, v);
            if (four) {
                group[ng++] = v;
                if (ng == 4) {
                    hgl_light_with4(ctx, &light, g->nm, &prep, group);
                    ng = 0;
                }
            } else if (g->nm) {
                hgl_light_with(ctx, &light, g->nm, &prep, v);
            } else {
                hgl_finish_vertex(ctx, v); /* (unlit: the color copied) */
            }
        }
        const bool last = w1 == hi;
        if (!last && (!slot || count > 1))
            continue;
        /* (the group's last few, one by one: the same colors) */
        for (int q = 0; q < ng; q++)
            hgl_light_with(ctx, &light, g->nm, &prep, group[q]);
        ng = 0;
        if (slot && count == 1)
            copy_repeats(g, w0, w1);
    }
    if (!slot || count == 1)
        return;
    hgl_pool_barrier(ctx->pool);
    copy_repeats(g, lo, hi);
}

/* Independent primitives of a long draw go through in pieces of this many
 * elements (a multiple of 1, 2, 3 and 4; one batch of triangles), made,
 * transformed and drawn one after the other: each piece's vertices are
 * still in the cache when they are transformed and set up, where a whole
 * draw's would have gone out to memory and back between the steps.  The
 * pieces draw the same primitives in the same order.  Without lighting,
 * filled polygons are not even gathered into a buffer: each vertex is made
 * from the arrays as it is transformed (hgl_draw_sourced). */
#define PIECE 12288

static bool independent(enum hgl_prim prim)
{
    return prim == HGL_PRIM_POINTS || prim == HGL_PRIM_LINES || prim == HGL_PRIM_TRIANGLES ||
           prim == HGL_PRIM_QUADS;
}

/* Index array entries from k on. */
static const void *indices_from(const void *indices, GLenum itype, size_t k)
{
    if (!indices)
        return NULL;
    return (const char *)indices + k * type_size(itype);
}

/* What a draw leaves in the context, from its last element: the index
 * array's current index, and under lighting the color material of the
 * last vertex (the vertices were lit with copies of the lighting state,
 * hgl_light_with, into which the color material was tracked instead). */
static void leave_current(struct hgl_context *ctx, size_t count, const void *indices,
                          GLenum itype, size_t first)
{
    /* the index array leaves the current index at the last element's */
    if (ctx->index_array.enabled)
        ctx->current_index = array_index(ctx, draw_element(indices, itype, first, count - 1));
    if (ctx->lighting_enabled && ctx->color_material) {
        float c[4]; /* (the vertices hold their lit colors by now) */
        memcpy(c, ctx->current_color, sizeof c);
        if (ctx->color_array.enabled)
            color_at(&ctx->color_array,
                     element(&ctx->color_array, draw_element(indices, itype, first, count - 1)), c);
        hgl_track_color_material(ctx, c);
    }
}

/* Elements made on demand for hgl_draw_sourced (without lighting, which
 * changes the context as it goes): element first + k of a glDrawArrays or
 * index k of a glDrawElements, or (elem) the element of vertex k. */
struct element_source {
    const struct hgl_context *ctx;
    const void *indices;
    GLenum itype;
    size_t first;
    const uint32_t *elem;
    struct strides st;
};

/* A run of elements, attribute by attribute: gather_element's values for
 * elements idx[0 .. n-1] into out[0 .. n-1], with the checks of each
 * array's type and size made once for the run, and the common float
 * layouts copied without the per-component loops. */
static void positions_run(const struct hgl_array *a, size_t stride, const size_t *idx, size_t n,
                          struct hgl_vertex *out)
{
    if (a->type == GL_FLOAT && a->size == 3) {
        for (size_t k = 0; k < n; k++) {
            float f[3];
            memcpy(f, element_at(a, stride, idx[k]), sizeof f);
            double *o = out[k].obj;
            o[0] = f[0];
            o[1] = f[1];
            o[2] = f[2];
            o[3] = 1.0;
        }
        return;
    }
    for (size_t k = 0; k < n; k++)
        position_at(a, element_at(a, stride, idx[k]), out[k].obj);
}

static void colors_run(const struct hgl_context *ctx, size_t stride, const size_t *idx, size_t n,
                       struct hgl_vertex *out)
{
    const struct hgl_array *a = &ctx->color_array;
    if (!a->enabled) {
        for (size_t k = 0; k < n; k++)
            memcpy(out[k].color, ctx->current_color, sizeof out[k].color);
    } else if (a->type == GL_FLOAT && a->size == 3) {
        for (size_t k = 0; k < n; k++) {
            memcpy(out[k].color, element_at(a, stride, idx[k]), 3 * sizeof out[k].color[0]);
            out[k].color[3] = 1.0f;
        }
    } else if (a->type == GL_FLOAT && a->size == 4) {
        for (size_t k = 0; k < n; k++)
            memcpy(out[k].color, element_at(a, stride, idx[k]), sizeof out[k].color);
    } else {
        for (size_t k = 0; k < n; k++)
            color_at(a, element_at(a, stride, idx[k]), out[k].color);
    }
    for (size_t k = 0; k < n; k++) /* hgl_finish_vertex, unlit */
        memcpy(out[k].back_color, out[k].color, sizeof out[k].back_color);
}

static void texcoords_run(const struct hgl_context *ctx, size_t stride, const size_t *idx,
                          size_t n, struct hgl_vertex *out)
{
    const struct hgl_array *a = &ctx->texcoord_array;
    if (!a->enabled) {
        for (size_t k = 0; k < n; k++)
            memcpy(out[k].texcoord, ctx->current_texcoord, sizeof out[k].texcoord);
    } else if (a->type == GL_FLOAT && a->size == 2) {
        for (size_t k = 0; k < n; k++) {
            float *t = out[k].texcoord;
            memcpy(t, element_at(a, stride, idx[k]), 2 * sizeof *t);
            t[2] = 0.0f;
            t[3] = 1.0f;
        }
    } else {
        for (size_t k = 0; k < n; k++)
            texcoord_at(a, element_at(a, stride, idx[k]), out[k].texcoord);
    }
}

static void element_vertices(void *arg, size_t lo, size_t hi, struct hgl_vertex *out)
{
    const struct element_source *e = arg;
    const struct hgl_context *ctx = e->ctx;
    const size_t n = hi - lo;
    size_t idx[HGL_SOURCE_RUN];
    for (size_t k = 0; k < n; k++)
        idx[k] = e->elem ? e->elem[lo + k] : draw_element(e->indices, e->itype, e->first, lo + k);
    positions_run(&ctx->vertex_array, e->st.pos, idx, n, out);
    colors_run(ctx, e->st.color, idx, n, out);
    texcoords_run(ctx, e->st.tex, idx, n, out);
    /* The normal only where the vertex stage reads it: for a sphere map.
     * The edge flag is for outlines, and these vertices are only filled
     * (can_source); it is set all the same. */
    bool sphere = false;
    for (int c = 0; c < 4; c++)
        sphere |= ctx->texgen[c].enabled && ctx->texgen[c].mode == GL_SPHERE_MAP;
    const struct hgl_array *na = &ctx->normal_array;
    for (size_t k = 0; k < n; k++) {
        if (sphere && na->enabled)
            normal_at(na, element_at(na, e->st.normal, idx[k]), out[k].normal);
        else if (sphere)
            memcpy(out[k].normal, ctx->current_normal, sizeof out[k].normal);
        out[k].edge_flag = true;
    }
}

/* The element of a sourced draw's vertex k. */
static inline size_t source_element(const struct element_source *e, size_t k)
{
    return e->elem ? e->elem[k] : draw_element(e->indices, e->itype, e->first, k);
}

/* Where a plain draw's attributes are (plain_arrays): element i's
 * position at p + i ps, color at c + i cs and texture coordinates at t +
 * i ts, a disabled array's current value with stride 0; color4 and tex4
 * as hgl_transform_plain reads them. */
struct plain_layout {
    const char *p, *c, *t;
    size_t ps, cs, ts;
    bool color4, tex4;
};

static struct plain_layout plain_layout_of(const struct element_source *e)
{
    const struct hgl_context *ctx = e->ctx;
    const struct hgl_array *ca = &ctx->color_array, *ta = &ctx->texcoord_array;
    return (struct plain_layout){ctx->vertex_array.ptr,
                                 ca->enabled ? ca->ptr : (const void *)ctx->current_color,
                                 ta->enabled ? ta->ptr : (const void *)ctx->current_texcoord,
                                 e->st.pos,
                                 ca->enabled ? e->st.color : 0,
                                 ta->enabled ? e->st.tex : 0,
                                 !ca->enabled || ca->size == 4,
                                 !ta->enabled || ta->size == 4};
}

/* element_vertices transformed (hgl_plain_source's run), for arrays that
 * are plain (plain_arrays): each element's position, color and texture
 * coordinates read where they are, or the current color and texture
 * coordinates for a disabled array. */
static void element_plain(void *arg, const struct hgl_vertex_state *vs, size_t lo, size_t hi,
                          struct hgl_rvertex *out)
{
    const struct element_source *e = arg;
    const struct plain_layout a = plain_layout_of(e);
    const size_t n = hi - lo;
    const void *pos[HGL_SOURCE_RUN], *col[HGL_SOURCE_RUN], *tex[HGL_SOURCE_RUN];
    if (!e->elem && !e->indices) {
        /* glDrawArrays: elements first + lo on, each array's a stride
         * after the one before, in a loop with no choice in it */
        const size_t i0 = e->first + lo;
        const char *p = a.p + i0 * a.ps, *c = a.c + i0 * a.cs, *t = a.t + i0 * a.ts;
        for (size_t k = 0; k < n; k++) {
            pos[k] = p + k * a.ps;
            col[k] = c + k * a.cs;
            tex[k] = t + k * a.ts;
        }
    } else {
        for (size_t k = 0; k < n; k++) {
            const size_t i = source_element(e, lo + k);
            pos[k] = a.p + i * a.ps;
            col[k] = a.c + i * a.cs;
            tex[k] = a.t + i * a.ts;
        }
    }
    hgl_transform_plain(vs, n, pos, col, a.color4, tex, a.tex4, out);
}

/* element_plain of some triangles of independent ones (hgl_plain_source's
 * tris): the picked ones' vertices, up to HGL_SOURCE_RUN / 3 triangles at
 * a time. */
static void element_plain_tris(void *arg, const struct hgl_vertex_state *vs, size_t lo,
                               const uint8_t *pick, size_t n, struct hgl_rvertex *out)
{
    const struct element_source *e = arg;
    const struct plain_layout a = plain_layout_of(e);
    const void *pos[HGL_SOURCE_RUN], *col[HGL_SOURCE_RUN], *tex[HGL_SOURCE_RUN];
    const bool seq = !e->elem && !e->indices;
    enum { RUN = HGL_SOURCE_RUN / 3 };
    for (size_t k0 = 0; k0 < n; k0 += RUN) {
        const size_t m = n - k0 < RUN ? n - k0 : RUN;
        for (size_t k = 0; k < m; k++) {
            const size_t v = lo + 3 * (size_t)pick[k0 + k];
            for (size_t i = 0; i < 3; i++) {
                const size_t el = seq ? e->first + v + i : source_element(e, v + i);
                pos[3 * k + i] = a.p + el * a.ps;
                col[3 * k + i] = a.c + el * a.cs;
                tex[3 * k + i] = a.t + el * a.ts;
            }
        }
        hgl_transform_plain(vs, 3 * m, pos, col, a.color4, tex, a.tex4, out + 3 * k0);
    }
}

/* The clip y and w alone of independent triangles (hgl_plain_source's
 * yw): of glDrawArrays' only (the positions a stride apart), vertex i of
 * each triangle three strides after the one before. */
static void element_plain_yw(void *arg, const struct hgl_vertex_state *vs, size_t lo, size_t n,
                             float *const y[3], float *const w[3])
{
    const struct element_source *e = arg;
    const struct hgl_array *pa = &e->ctx->vertex_array;
    for (size_t i = 0; i < 3; i++)
        hgl_transform_plain_yw(vs, n, element_at(pa, e->st.pos, e->first + lo + i), 3 * e->st.pos, y[i],
                               w[i]);
}

/* The plain sources: with glDrawArrays' positions (no index), also in two
 * steps. */
static const struct hgl_plain_source plain_run = {element_plain, NULL, NULL},
                                     plain_steps = {element_plain, element_plain_yw, element_plain_tris};

/* Are the arrays of a sourced draw plain for element_plain: float x, y, z
 * positions, float RGB or RGBA colors, float s, t or s, t, r, q texture
 * coordinates (or disabled arrays)? */
static bool plain_arrays(const struct hgl_context *ctx)
{
    const struct hgl_array *pa = &ctx->vertex_array, *ca = &ctx->color_array,
                           *ta = &ctx->texcoord_array;
    return pa->type == GL_FLOAT && pa->size == 3 &&
           (!ca->enabled || (ca->type == GL_FLOAT && (ca->size == 3 || ca->size == 4))) &&
           (!ta->enabled || (ta->type == GL_FLOAT && (ta->size == 2 || ta->size == 4)));
}

/* Can a draw of prim make its vertices on demand? */
static bool can_source(const struct hgl_context *ctx, enum hgl_prim prim)
{
    return !ctx->lighting_enabled && hgl_draw_can_index(ctx, prim);
}

/* Draw through the post-transform cache made from these indices:
 * ctx->elem_remap holds each element's vertex, then the element of each of
 * the nv vertices. */
static void draw_remapped(struct hgl_context *ctx, enum hgl_prim prim, size_t count,
                          const void *indices, GLenum itype, size_t nv)
{
    uint32_t *remap = ctx->elem_remap, *elem = ctx->elem_remap + count;
    struct strides st;
    strides_of(ctx, &st);
    if (can_source(ctx, prim)) {
        struct element_source src = {ctx, NULL, 0, 0, elem, st};
        leave_current(ctx, count, indices, itype, 0);
        hgl_draw_sourced(ctx, prim, element_vertices, plain_arrays(ctx) ? &plain_run : NULL, &src,
                         nv, remap, count);
        return;
    }
    /* lit (can_source refused), each unique vertex once, in parallel */
    struct gather_job job = {ctx, nv, 0, elem, GL_UNSIGNED_INT, NULL, st, hgl_normal_matrix(ctx)};
    hgl_pool_run(nv >= GATHER_PARALLEL_MIN ? hgl_pool_get(&ctx->pool, &ctx->pool_threads) : NULL,
                 gather_job, &job);
    leave_current(ctx, count, indices, itype, 0);
    hgl_draw_indexed(ctx, prim, ctx->verts, nv, remap, count);
}

/* Room for n gathered vertices in ctx->verts; false without it. */
static bool verts_for(struct hgl_context *ctx, size_t n)
{
    if (n <= ctx->cap_verts)
        return true;
    struct hgl_vertex *p = n > SIZE_MAX / sizeof *p ? NULL : realloc(ctx->verts, n * sizeof *p);
    if (!p)
        return false;
    ctx->verts = p;
    ctx->cap_verts = n;
    return true;
}

/* Are these the indices the post-transform cache was last made from? */
static bool indices_seen(const struct hgl_context *ctx, const void *indices, GLenum itype,
                         size_t count)
{
    return ctx->elem_seen_count == count && count > 0 && ctx->elem_seen_type == itype &&
           count <= ctx->cap_elem_remap &&
           memcmp(ctx->elem_seen, indices, count * type_size(itype)) == 0;
}

/* The post-transform vertex cache of glDrawElements: each index's vertex
 * made once, in the order of first use, and drawn through remap, so that it
 * is also transformed once.  Without lighting the vertices are made as they
 * are transformed (hgl_draw_sourced); with it, here, one after the other
 * (lighting tracks the color material through the context).  False when
 * its arrays cannot be had (then the caller gathers each use, as without a
 * cache). */
static bool draw_unique(struct hgl_context *ctx, enum hgl_prim prim, size_t count,
                        const void *indices, GLenum itype, uint32_t *slot)
{
    if (count > ctx->cap_elem_remap) {
        uint32_t *p = count > SIZE_MAX / (2 * sizeof *p) ? NULL
                                                          : realloc(ctx->elem_remap, 2 * count * sizeof *p);
        if (!p)
            return false;
        ctx->elem_remap = p;
        ctx->cap_elem_remap = count;
    }
    ctx->elem_seen_count = 0; /* (remap is made anew) */
    uint32_t *remap = ctx->elem_remap, *elem = ctx->elem_remap + count;
    size_t nv = 0;
    for (size_t k = 0; k < count; k++) {
        const size_t i = draw_element(indices, itype, 0, k);
        if (slot[i] == UINT32_MAX) {
            slot[i] = (uint32_t)nv;
            elem[nv++] = (uint32_t)i;
        }
        remap[k] = slot[i];
    }
    const size_t bytes = count * type_size(itype);
    if (bytes > ctx->cap_elem_seen) {
        void *p = realloc(ctx->elem_seen, bytes);
        if (p) {
            ctx->elem_seen = p;
            ctx->cap_elem_seen = bytes;
        }
    }
    if (bytes <= ctx->cap_elem_seen) {
        memcpy(ctx->elem_seen, indices, bytes);
        ctx->elem_seen_count = count;
        ctx->elem_seen_nv = nv;
        ctx->elem_seen_type = itype;
    }
    draw_remapped(ctx, prim, count, indices, itype, nv);
    return true;
}

/* Gather elements idx(0..count-1) into the vertex buffer and draw. */
static void draw_gathered(struct hgl_context *ctx, enum hgl_prim prim, size_t count,
                          const void *indices, GLenum itype, size_t first)
{
    if (!ctx->vertex_array.enabled || count == 0)
        return;
    /* (lit vertices too: each thread lights with a copy of the lighting
     * state, hgl_light_with, and the normal matrix found here first) */
    struct hgl_pool *pool = NULL;
    if (count >= GATHER_PARALLEL_MIN)
        pool = hgl_pool_get(&ctx->pool, &ctx->pool_threads);
    const double *nm = ctx->lighting_enabled ? hgl_normal_matrix(ctx) : NULL;
    /* glDrawElements names most vertices several times (a mesh's about six):
     * each index's vertex, lighting included, is made once.  Filled polygons
     * then draw it through the post-transform cache (draw_unique), so that
     * it is transformed once too; other primitives and modes get copies of it
     * for its repeats.  A vertex depends only on its own elements (color
     * material takes each vertex's own color), so either is what the
     * computation would give; only the index array (which sets the current
     * index as it goes) keeps the plain path. */
    uint32_t *slot = NULL;
    size_t max = 0; /* the largest index (with the cache) */
    const bool cached = indices && count >= 64 && count < UINT32_MAX && !ctx->index_array.enabled;
    /* The same indices as the cache was last made from (a mesh drawn frame
     * after frame): the same cache, without making it again. */
    if (cached && hgl_draw_can_index(ctx, prim) && indices_seen(ctx, indices, itype, count) &&
        verts_for(ctx, ctx->elem_seen_nv)) {
        draw_remapped(ctx, prim, count, indices, itype, ctx->elem_seen_nv);
        return;
    }
    if (cached) {
        max = max_index(indices, itype, count);
        if (max < 4 * count + 1024) {
            if (max + 1 > ctx->cap_elem_slot) {
                uint32_t *p = realloc(ctx->elem_slot, (max + 1) * sizeof *p);
                if (p) {
                    ctx->elem_slot = p;
                    ctx->cap_elem_slot = max + 1;
                }
            }
            if (max + 1 <= ctx->cap_elem_slot) {
                slot = ctx->elem_slot;
                memset(slot, 0xFF, (max + 1) * sizeof *slot);
            }
        }
    }
    /* Without lighting, filled polygons are made as they are transformed;
     * the rest is gathered into ctx->verts.  Independent primitives without
     * the cache go through in pieces; but glDrawArrays' filled triangles
     * made on demand whole, since no vertex of theirs is kept past the chunk
     * it is set up in (hgl_draw_sourced: each chunk's transformed where it
     * is set up, a batch at a time). */
    const bool source = !slot && can_source(ctx, prim);
    const bool whole = source && !indices && prim == HGL_PRIM_TRIANGLES && !ctx->polygon_smooth;
    const size_t step = !slot && !whole && independent(prim) ? PIECE : count;
    const size_t piece = step < count ? step : count;
    if (!source && !verts_for(ctx, piece)) {
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    if (slot && max < UINT32_MAX && hgl_draw_can_index(ctx, prim) &&
        draw_unique(ctx, prim, count, indices, itype, slot))
        return;
    if (slot && pool) { /* the first uses, for the threads to read */
        for (size_t k = 0; k < count; k++) {
            size_t i = draw_element(indices, itype, 0, k);
            if (slot[i] == UINT32_MAX)
                slot[i] = (uint32_t)k;
        }
    }
    struct strides st;
    strides_of(ctx, &st);
    for (size_t k = 0; k < count; k += step) {
        const size_t m = count - k < step ? count - k : step;
        const void *ix = indices_from(indices, itype, k);
        const size_t f = indices ? 0 : first + k;
        if (source) {
            struct element_source src = {ctx, ix, itype, f, NULL, st};
            const struct hgl_plain_source *plain = !plain_arrays(ctx) ? NULL
                                                   : ix                ? &plain_run
                                                                       : &plain_steps;
            hgl_draw_sourced(ctx, prim, element_vertices, plain, &src, m, NULL, m);
        } else {
            struct gather_job job = {ctx, m, f, ix, itype, slot, st, nm};
            hgl_pool_run(m >= GATHER_PARALLEL_MIN ? pool : NULL, gather_job, &job);
            hgl_draw_vertices(ctx, prim, ctx->verts, m);
        }
    }
    leave_current(ctx, count, indices, itype, first);
}

GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    enum hgl_prim prim;
    if (ctx->dl.saving) {
        size_t group = hgl_dl_begin_group(ctx);
        if (!hgl_prim_from_gl(mode, &prim))
            hgl_dl_save_error(ctx, GL_INVALID_ENUM);
        else if (first < 0 || count < 0)
            hgl_dl_save_error(ctx, GL_INVALID_VALUE);
        else
            save_draw(ctx, mode, (size_t)count, NULL, 0, (size_t)first);
        hgl_dl_end_group(ctx, group);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(!hgl_prim_from_gl(mode, &prim), GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(first < 0 || count < 0, GL_INVALID_VALUE, HGL_NOTHING);
    draw_gathered(ctx, prim, (size_t)count, NULL, 0, (size_t)first);
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type,
                                     const GLvoid *indices)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    enum hgl_prim prim;
    if (ctx->dl.saving) {
        const bool type_ok =
            type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
        size_t group = hgl_dl_begin_group(ctx);
        if (!hgl_prim_from_gl(mode, &prim))
            hgl_dl_save_error(ctx, GL_INVALID_ENUM);
        else if (count < 0)
            hgl_dl_save_error(ctx, GL_INVALID_VALUE);
        else if (!type_ok)
            hgl_dl_save_error(ctx, GL_INVALID_ENUM);
        else if (indices)
            save_draw(ctx, mode, (size_t)count, indices, type, 0);
        hgl_dl_end_group(ctx, group);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(!hgl_prim_from_gl(mode, &prim), GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(count < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT,
              GL_INVALID_ENUM, HGL_NOTHING);
    if (count > 0 && !indices)
        return; /* no element array buffers in GL 1.1: nothing to read */
    draw_gathered(ctx, prim, (size_t)count, indices, type, 0);
}
