/*
 * The raster position and the pixel rectangles drawn at it (GL 1.1 spec
 * 2.12, 3.6, 4.3.3): glRasterPos, glBitmap, glDrawPixels, glCopyPixels,
 * glPixelZoom, and the scale and bias of glPixelTransfer, which also apply
 * to glReadPixels, glTexImage and glCopyTexImage.
 *
 * The raster position is a vertex: transformed, lit and textured as one,
 * kept only if inside the view volume and the user clip planes.  Bitmaps
 * and pixel rectangles become fragments at it, with its color, depth,
 * texture coordinates and eye position, through the same per-fragment
 * stages as every primitive (hgl_raster_fragment).
 *
 * Pixel maps are in pixelmap.c.  What is not here: the imaging subset's
 * convolution, color matrix and histogram.
 */
#include "api/api.h"
#include "api/dlist.h"
#include "api/pixels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "math/convert.h"
#include "math/matrix.h"

/* --- the raster position -------------------------------------------------- */

/* A window coordinate within float rounding (2^-20 relative) of an integer
 * is that integer: glRasterPos2i(5, 5) under glOrtho must place bitmaps,
 * whose corner is floor(x) (spec 3.7), at 5, not at 4 for a 4.9999995 that
 * rounding made. */
static double snap(double v)
{
    double r = floor(v + 0.5);
    return fabs(v - r) <= 0x1p-20 * (fabs(r) > 1.0 ? fabs(r) : 1.0) ? r : v;
}

static void raster_pos(struct hgl_context *ctx, double x, double y, double z, double w)
{
    struct hgl_vertex v;
    v.obj[0] = x;
    v.obj[1] = y;
    v.obj[2] = z;
    v.obj[3] = w;
    memcpy(v.color, ctx->current_color, sizeof v.color);
    memcpy(v.texcoord, ctx->current_texcoord, sizeof v.texcoord);
    memcpy(v.normal, ctx->current_normal, sizeof v.normal);
    v.edge_flag = true;
    hgl_finish_vertex(ctx, &v); /* lighting, as for a vertex */
    struct hgl_rvertex r;
    hgl_transform_for_raster(ctx, &v, &r);

    const float *c = r.clip;
    bool valid = c[3] > 0.0f && fabsf(c[0]) <= c[3] && fabsf(c[1]) <= c[3] && fabsf(c[2]) <= c[3];
    double eye[4];
    const struct hgl_matrix_stack *mv = &ctx->stacks[0];
    hgl_mat_transform(mv->m[mv->depth - 1], v.obj, eye);
    for (int i = 0; valid && i < HGL_MAX_CLIP_PLANES; i++) {
        const double *p = ctx->clip_plane[i];
        valid = !ctx->clip_plane_enabled[i] ||
                p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3] >= 0.0;
    }
    ctx->raster_valid = valid;
    if (!valid)
        return;
    const GLint *vp = ctx->viewport;
    ctx->raster_pos[0] = snap(c[0] / c[3] * (vp[2] * 0.5) + vp[0] + vp[2] * 0.5);
    ctx->raster_pos[1] = snap(c[1] / c[3] * (vp[3] * 0.5) + vp[1] + vp[3] * 0.5);
    ctx->raster_pos[2] = c[2] / c[3] * (ctx->depth_range[1] - ctx->depth_range[0]) * 0.5 +
                         (ctx->depth_range[1] + ctx->depth_range[0]) * 0.5;
    ctx->raster_pos[3] = c[3];
    memcpy(ctx->raster_color, r.attr, sizeof ctx->raster_color);
    memcpy(ctx->raster_texcoord, r.attr + 4, sizeof ctx->raster_texcoord);
    ctx->raster_index = ctx->current_index;
    double iw = eye[3] != 0.0 ? 1.0 / eye[3] : 1.0;
    for (int k = 0; k < 3; k++)
        ctx->raster_eye[k] = eye[k] * iw;
    ctx->raster_distance = sqrt(ctx->raster_eye[0] * ctx->raster_eye[0] +
                                ctx->raster_eye[1] * ctx->raster_eye[1] +
                                ctx->raster_eye[2] * ctx->raster_eye[2]);
    if (ctx->render_mode == GL_SELECT)
        hgl_select_feedback_raster(ctx, 0); /* a valid raster position is a hit */
}

#define RASTER_POS(suffix, type, n)                                                               \
    GLAPI void GLAPIENTRY glRasterPos##n##suffix##v(const type *v)                                \
    {                                                                                              \
        HGL_GET_CONTEXT(HGL_NOTHING);                                                              \
        const double x = v[0], y = v[1], z = n > 2 ? v[n > 2 ? 2 : 0] : 0.0,                       \
                     w = n > 3 ? v[n > 3 ? 3 : 0] : 1.0;                                           \
        HGL_COMPILE(dddd, glRasterPos4d, x, y, z, w);                                              \
        HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);                                                        \
        raster_pos(ctx, x, y, z, w);                                                               \
    }
RASTER_POS(s, GLshort, 2) RASTER_POS(i, GLint, 2) RASTER_POS(f, GLfloat, 2) RASTER_POS(d, GLdouble, 2)
RASTER_POS(s, GLshort, 3) RASTER_POS(i, GLint, 3) RASTER_POS(f, GLfloat, 3) RASTER_POS(d, GLdouble, 3)
RASTER_POS(s, GLshort, 4) RASTER_POS(i, GLint, 4) RASTER_POS(f, GLfloat, 4) RASTER_POS(d, GLdouble, 4)

GLAPI void GLAPIENTRY glRasterPos2s(GLshort x, GLshort y) { const GLshort v[2] = {x, y}; glRasterPos2sv(v); }
GLAPI void GLAPIENTRY glRasterPos2i(GLint x, GLint y) { const GLint v[2] = {x, y}; glRasterPos2iv(v); }
GLAPI void GLAPIENTRY glRasterPos2f(GLfloat x, GLfloat y) { const GLfloat v[2] = {x, y}; glRasterPos2fv(v); }
GLAPI void GLAPIENTRY glRasterPos2d(GLdouble x, GLdouble y) { const GLdouble v[2] = {x, y}; glRasterPos2dv(v); }
GLAPI void GLAPIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) { const GLshort v[3] = {x, y, z}; glRasterPos3sv(v); }
GLAPI void GLAPIENTRY glRasterPos3i(GLint x, GLint y, GLint z) { const GLint v[3] = {x, y, z}; glRasterPos3iv(v); }
GLAPI void GLAPIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { const GLfloat v[3] = {x, y, z}; glRasterPos3fv(v); }
GLAPI void GLAPIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) { const GLdouble v[3] = {x, y, z}; glRasterPos3dv(v); }
GLAPI void GLAPIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) { const GLshort v[4] = {x, y, z, w}; glRasterPos4sv(v); }
GLAPI void GLAPIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) { const GLint v[4] = {x, y, z, w}; glRasterPos4iv(v); }
GLAPI void GLAPIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { const GLfloat v[4] = {x, y, z, w}; glRasterPos4fv(v); }
GLAPI void GLAPIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { const GLdouble v[4] = {x, y, z, w}; glRasterPos4dv(v); }

/* The raster state for bitmaps and pixel rectangles: the viewport does not
 * clip them, the window and the scissor box do (spec 3.6.4, 3.7). */
static void rect_state(struct hgl_context *ctx, struct hgl_raster_state *st)
{
    hgl_derive_raster_state(ctx, st);
    struct hgl_rect r = {0, 0, ctx->fb.width, ctx->fb.height};
    st->clip = ctx->scissor_test ? hgl_scissor_rect(ctx, r) : r;
}

/* A fragment of a bitmap or pixel rectangle at (x, y): the raster
 * position's attributes, color c and window depth z. */
static void rect_fragment(struct hgl_context *ctx, const struct hgl_raster_state *st, int x, int y,
                          double z, double c[4])
{
    double tc[3] = {0.0, 0.0, 0.0};
    if (st->sampler) {
        double q = ctx->raster_texcoord[3];
        tc[0] = ctx->raster_texcoord[0] / q;
        tc[1] = ctx->raster_texcoord[1] / q;
        tc[2] = hgl_texture_lod(st->sampler, 0.0);
    }
    hgl_raster_fragment(st, &ctx->fb, x, y, z, c, tc, ctx->raster_eye);
}

/* --- glBitmap -------------------------------------------------------------- */

GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                               GLfloat xmove, GLfloat ymove, const GLubyte *bitmap)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_bitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(width < 0 || height < 0, GL_INVALID_VALUE, HGL_NOTHING);
    if (!ctx->raster_valid)
        return; /* an invalid raster position: the bitmap is ignored (spec 3.7) */
    if (ctx->render_mode != GL_RENDER)
        hgl_select_feedback_raster(ctx, GL_BITMAP_TOKEN); /* and no fragments */
    else if (bitmap && width > 0 && height > 0 && ctx->fb.color) {
        hgl_resolve(ctx, HGL_PEND_ALL);
        struct hgl_raster_state st;
        rect_state(ctx, &st);
        const struct hgl_pixelstore *ps = &ctx->unpack;
        size_t stride = hgl_bitmap_stride(ps, width);
        int x0 = (int)floor(ctx->raster_pos[0] - xorig), y0 = (int)floor(ctx->raster_pos[1] - yorig);
        for (GLsizei j = 0; j < height; j++) {
            for (GLsizei i = 0; i < width; i++) {
                unsigned shift;
                size_t at = hgl_bitmap_bit(ps, stride, i, j, &shift); /* sets shift first */
                if (!(bitmap[at] >> shift & 1))
                    continue;
                double c[4] = {ctx->raster_color[0], ctx->raster_color[1], ctx->raster_color[2],
                               ctx->raster_color[3]};
                rect_fragment(ctx, &st, x0 + i, y0 + j, ctx->raster_pos[2], c);
            }
        }
    }
    ctx->raster_pos[0] += xmove;
    ctx->raster_pos[1] += ymove;
}

/* --- pixel transfer --------------------------------------------------------- */

GLAPI void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ef, glPixelTransferf, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    switch (pname) {
    case GL_RED_SCALE: ctx->transfer_scale[0] = param; break;
    case GL_GREEN_SCALE: ctx->transfer_scale[1] = param; break;
    case GL_BLUE_SCALE: ctx->transfer_scale[2] = param; break;
    case GL_ALPHA_SCALE: ctx->transfer_scale[3] = param; break;
    case GL_RED_BIAS: ctx->transfer_bias[0] = param; break;
    case GL_GREEN_BIAS: ctx->transfer_bias[1] = param; break;
    case GL_BLUE_BIAS: ctx->transfer_bias[2] = param; break;
    case GL_ALPHA_BIAS: ctx->transfer_bias[3] = param; break;
    case GL_DEPTH_SCALE: ctx->transfer_depth_scale = param; break;
    case GL_DEPTH_BIAS: ctx->transfer_depth_bias = param; break;
    case GL_INDEX_SHIFT: ctx->transfer_index_shift = hgl_round_to_int(param); break;
    case GL_INDEX_OFFSET: ctx->transfer_index_offset = hgl_round_to_int(param); break;
    case GL_MAP_COLOR: ctx->map_color = param != 0.0f; break;
    case GL_MAP_STENCIL: ctx->map_stencil = param != 0.0f; break;
    default: hgl_error(ctx, GL_INVALID_ENUM); return;
    }
    ctx->transfer_identity = true;
    for (int k = 0; k < 4; k++)
        ctx->transfer_identity &= ctx->transfer_scale[k] == 1.0f && ctx->transfer_bias[k] == 0.0f;
}

GLAPI void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param)
{
    glPixelTransferf(pname, (GLfloat)param);
}

void hgl_pixel_transfer(const struct hgl_context *ctx, float *rgba, size_t n)
{
    for (size_t i = 0; i < 4 * n; i++) {
        int k = (int)(i & 3);
        float v = ctx->transfer_identity ? rgba[i]
                                         : rgba[i] * ctx->transfer_scale[k] + ctx->transfer_bias[k];
        rgba[i] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; /* NaN -> 0 */
    }
    if (!ctx->map_color)
        return;
    for (size_t i = 0; i < n; i++)
        hgl_map_color(ctx, rgba + 4 * i);
    /* the tables' values may be outside [0, 1]: final conversion clamps */
    for (size_t i = 0; i < 4 * n; i++)
        rgba[i] = rgba[i] > 0.0f ? (rgba[i] < 1.0f ? rgba[i] : 1.0f) : 0.0f;
}

GLAPI void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ff, glPixelZoom, xfactor, yfactor);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->zoom[0] = xfactor;
    ctx->zoom[1] = yfactor;
}

/* --- glDrawPixels and glCopyPixels ------------------------------------------ */

/* The fragments of pixel (i, j) of a rectangle zoomed at the raster
 * position: those whose centres are in [xr + zx i, xr + zx (i + 1)) (and
 * the same in y; negative zooms mirror), spec 3.6.4. */
static void zoomed_span(double r, double zoom, int i, int *lo, int *hi)
{
    double a = r + zoom * i, b = r + zoom * (i + 1);
    if (a > b) {
        double t = a;
        a = b;
        b = t;
    }
    double la = ceil(a - 0.5), lb = ceil(b - 0.5); /* centres k + 1/2 in [a, b) */
    la = la < -1e9 ? -1e9 : (la > 1e9 ? 1e9 : la);
    lb = lb < -1e9 ? -1e9 : (lb > 1e9 ? 1e9 : lb);
    *lo = (int)la;
    *hi = (int)lb;
}

enum rect_kind { RECT_COLOR, RECT_DEPTH, RECT_STENCIL };

/* Draw a w x h rectangle at the raster position: colors (RGBA floats),
 * depths (in [0, 1]) or stencil indices, row 0 first. */
static void draw_rect(struct hgl_context *ctx, enum rect_kind kind, int w, int h, const float *rgba,
                      const double *depth, const unsigned *index)
{
    if (!ctx->raster_valid || !ctx->fb.color)
        return;
    hgl_resolve(ctx, HGL_PEND_ALL);
    struct hgl_raster_state st;
    rect_state(ctx, &st);
    for (int j = 0; j < h; j++) {
        int y0, y1;
        zoomed_span(ctx->raster_pos[1], ctx->zoom[1], j, &y0, &y1);
        for (int i = 0; i < w; i++) {
            int x0, x1;
            zoomed_span(ctx->raster_pos[0], ctx->zoom[0], i, &x0, &x1);
            size_t p = (size_t)j * (size_t)w + (size_t)i;
            for (int y = y0; y < y1; y++)
                for (int x = x0; x < x1; x++) {
                    if (kind == RECT_STENCIL) {
                        /* Stencil indices go to the stencil buffer, through
                         * the write mask, inside the window and scissor. */
                        if (x < st.clip.x0 || x >= st.clip.x1 || y < st.clip.y0 || y >= st.clip.y1)
                            continue;
                        uint8_t *s = &ctx->fb.stencil[(size_t)y * (size_t)ctx->fb.width + (size_t)x];
                        uint8_t m = (uint8_t)ctx->stencil_writemask;
                        *s = (uint8_t)((*s & ~m) | (index[p] & m));
                        continue;
                    }
                    double c[4];
                    const float *src = kind == RECT_COLOR ? rgba + 4 * p : ctx->raster_color;
                    for (int k = 0; k < 4; k++)
                        c[k] = src[k];
                    rect_fragment(ctx, &st, x, y, kind == RECT_DEPTH ? depth[p] : ctx->raster_pos[2], c);
                }
        }
    }
}

/* The bytes of one client component of `type`, byte-swapped if asked. */
static void read_component(GLenum type, const uint8_t *p, bool swap, uint8_t b[4])
{
    size_t n = hgl_pixel_type_size(type);
    memset(b, 0, 4);
    for (size_t i = 0; i < n; i++)
        b[i] = swap ? p[n - 1 - i] : p[i];
}

/* An unpacked depth component in [0, 1] (GL's conversion of table 2.6 for
 * unsigned types, clamped), after the depth scale and bias. */
static double depth_component(const struct hgl_context *ctx, GLenum type, const uint8_t *p, bool swap)
{
    uint8_t b[4];
    read_component(type, p, swap, b);
    double v;
    switch (type) {
    case GL_UNSIGNED_BYTE: v = b[0] / 255.0; break;
    case GL_BYTE: v = (2.0 * (int8_t)b[0] + 1.0) / 255.0; break;
    case GL_UNSIGNED_SHORT: { uint16_t u; memcpy(&u, b, 2); v = u / 65535.0; break; }
    case GL_SHORT: { int16_t u; memcpy(&u, b, 2); v = (2.0 * u + 1.0) / 65535.0; break; }
    case GL_UNSIGNED_INT: { uint32_t u; memcpy(&u, b, 4); v = u / 4294967295.0; break; }
    case GL_INT: { int32_t u; memcpy(&u, b, 4); v = hgl_int_to_color(u); break; }
    default: { float f; memcpy(&f, b, 4); v = f; break; }
    }
    v = v * ctx->transfer_depth_scale + ctx->transfer_depth_bias;
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

GLAPI void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   const GLvoid *pixels)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_draw_pixels(ctx, width, height, format, type, pixels);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(width < 0 || height < 0, GL_INVALID_VALUE, HGL_NOTHING);
    const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
    const bool index = stencil || format == GL_COLOR_INDEX;
    HGL_CHECK(!depth && !index && hgl_color_format_components(format) == 0, GL_INVALID_ENUM,
              HGL_NOTHING);
    /* GL_BITMAP: one bit a pixel, for index formats only (spec 3.6.3) */
    const bool bits = type == GL_BITMAP;
    HGL_CHECK(bits ? !index : hgl_pixel_type_size(type) == 0, GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK((depth && !ctx->fb.depth) || (stencil && !ctx->fb.stencil), GL_INVALID_OPERATION,
              HGL_NOTHING);
    if (ctx->render_mode != GL_RENDER) { /* no fragments: a token in feedback */
        hgl_select_feedback_raster(ctx, GL_DRAW_PIXEL_TOKEN);
        return;
    }
    if (!ctx->raster_valid || !pixels || width == 0 || height == 0)
        return;
    size_t n = (size_t)width * (size_t)height;
    if (!depth && !stencil) { /* color, from components or from color indices */
        float *rgba = malloc(n * 4 * sizeof *rgba);
        if (!rgba || !hgl_unpack_color(ctx, format, type, width, height, pixels, rgba))
            hgl_error(ctx, GL_OUT_OF_MEMORY);
        else
            draw_rect(ctx, RECT_COLOR, width, height, rgba, NULL, NULL);
        free(rgba);
        return;
    }
    double *d = depth ? malloc(n * sizeof *d) : NULL;
    unsigned *s = stencil ? malloc(n * sizeof *s) : NULL;
    int64_t *idx = stencil ? malloc(n * sizeof *idx) : NULL;
    if ((depth && !d) || (stencil && (!s || !idx))) {
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        free(d);
        free(s);
        free(idx);
        return;
    }
    if (stencil) {
        hgl_unpack_indices(&ctx->unpack, type, width, height, pixels, idx);
        for (size_t k = 0; k < n; k++)
            s[k] = hgl_index_transfer_fixed(ctx, idx[k]);
        free(idx);
    } else {
        struct hgl_pixel_layout l = hgl_pixel_layout(&ctx->unpack, 1, type, width);
        bool swap = ctx->unpack.swap_bytes && l.type_size > 1;
        for (GLsizei j = 0; j < height; j++)
            for (GLsizei i = 0; i < width; i++)
                d[(size_t)j * (size_t)width + (size_t)i] = depth_component(
                    ctx, type,
                    (const uint8_t *)pixels + l.skip + (size_t)j * l.stride + (size_t)i * l.group,
                    swap);
    }
    draw_rect(ctx, depth ? RECT_DEPTH : RECT_STENCIL, width, height, NULL, d, s);
    free(d);
    free(s);
}

GLAPI void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(iiiie, glCopyPixels, x, y, width, height, type);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(width < 0 || height < 0, GL_INVALID_VALUE, HGL_NOTHING);
    HGL_CHECK(type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL, GL_INVALID_ENUM,
              HGL_NOTHING);
    HGL_CHECK((type == GL_DEPTH && !ctx->fb.depth) || (type == GL_STENCIL && !ctx->fb.stencil),
              GL_INVALID_OPERATION, HGL_NOTHING);
    if (ctx->render_mode != GL_RENDER) {
        hgl_select_feedback_raster(ctx, GL_COPY_PIXEL_TOKEN);
        return;
    }
    if (!ctx->raster_valid || width == 0 || height == 0 || !ctx->fb.color)
        return;
    hgl_resolve(ctx, HGL_PEND_ALL); /* (read, then drawn) */
    size_t n = (size_t)width * (size_t)height;
    /* Read the whole source first: source and destination may overlap.
     * Pixels outside the window read as 0 (GL leaves them undefined). */
    float *rgba = type == GL_COLOR ? calloc(n * 4, sizeof *rgba) : NULL;
    double *d = type == GL_DEPTH ? calloc(n, sizeof *d) : NULL;
    unsigned *s = type == GL_STENCIL ? calloc(n, sizeof *s) : NULL;
    if (!rgba && !d && !s) {
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    const struct hgl_framebuffer *fb = &ctx->fb;
    for (GLsizei j = 0; j < height; j++)
        for (GLsizei i = 0; i < width; i++) {
            int64_t fx = (int64_t)x + i, fy = (int64_t)y + j;
            if (fx < 0 || fy < 0 || fx >= fb->width || fy >= fb->height)
                continue;
            size_t src = (size_t)fy * (size_t)fb->width + (size_t)fx;
            size_t k = (size_t)j * (size_t)width + (size_t)i;
            if (rgba)
                for (int c = 0; c < 4; c++)
                    rgba[4 * k + c] = fb->color[4 * src + c] / 255.0f;
            else if (d) {
                double v = (double)fb->depth[src] / fb->depth_max * ctx->transfer_depth_scale +
                           ctx->transfer_depth_bias;
                d[k] = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
            } else {
                s[k] = hgl_index_transfer(ctx, fb->stencil[src]);
            }
        }
    if (rgba)
        hgl_pixel_transfer(ctx, rgba, n);
    draw_rect(ctx, rgba ? RECT_COLOR : d ? RECT_DEPTH : RECT_STENCIL, width, height, rgba, d, s);
    free(rgba);
    free(d);
    free(s);
}
