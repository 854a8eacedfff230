/*
 * Fixed-function state entry points of the core pipeline: enables, clears,
 * viewport and depth range, depth and color masks, polygon facing and
 * shading, hints, pixel storage, errors, strings, glFlush and glFinish
 * (GL 1.1 spec chapters 2.10.1, 2.13.7, 3.5.1, 4.1.5, 4.2, 5.6, 6.1).
 */
#include "api/api.h"
#include "api/dlist.h"
#include "raster/pool.h"

#include <math.h>

/* The enable flag for cap, or NULL when hgl has no such capability. */
static bool *enable_flag(struct hgl_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_CULL_FACE: return &ctx->cull_face;
    case GL_DEPTH_TEST: return &ctx->depth_test;
    case GL_DITHER: return &ctx->dither;
    case GL_SCISSOR_TEST: return &ctx->scissor_test;
    case GL_LIGHTING: return &ctx->lighting_enabled;
    case GL_NORMALIZE: return &ctx->normalize;
    case GL_RESCALE_NORMAL: return &ctx->rescale_normal;
    case GL_COLOR_MATERIAL: return &ctx->color_material;
    case GL_FOG: return &ctx->fog;
    case GL_LINE_STIPPLE: return &ctx->line_stipple;
    case GL_POLYGON_STIPPLE: return &ctx->polygon_stipple;
    case GL_POLYGON_SMOOTH: return &ctx->polygon_smooth;
    case GL_POINT_SMOOTH: return &ctx->point_smooth;
    case GL_LINE_SMOOTH: return &ctx->line_smooth;
    case GL_POLYGON_OFFSET_FILL: return &ctx->offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &ctx->offset_line;
    case GL_POLYGON_OFFSET_POINT: return &ctx->offset_point;
    case GL_ALPHA_TEST: return &ctx->alpha_test;
    case GL_STENCIL_TEST: return &ctx->stencil_test;
    case GL_BLEND: return &ctx->blend;
    case GL_COLOR_LOGIC_OP: return &ctx->color_logic_op;
    case GL_INDEX_LOGIC_OP: return &ctx->index_logic_op;
    case GL_TEXTURE_1D: return &ctx->texture_enabled[0];
    case GL_TEXTURE_2D: return &ctx->texture_enabled[1];
    case GL_TEXTURE_GEN_S: return &ctx->texgen[0].enabled;
    case GL_TEXTURE_GEN_T: return &ctx->texgen[1].enabled;
    case GL_TEXTURE_GEN_R: return &ctx->texgen[2].enabled;
    case GL_TEXTURE_GEN_Q: return &ctx->texgen[3].enabled;
    default:
        if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + HGL_MAX_LIGHTS)
            return &ctx->lighting.light[cap - GL_LIGHT0].enabled;
        if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + HGL_MAX_CLIP_PLANES)
            return &ctx->clip_plane_enabled[cap - GL_CLIP_PLANE0];
        return hgl_eval_enable_flag(ctx, cap);
    }
}

GLAPI void GLAPIENTRY glEnable(GLenum cap)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glEnable, cap);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    bool *f = enable_flag(ctx, cap);
    HGL_CHECK(!f, GL_INVALID_ENUM, HGL_NOTHING);
    *f = true;
    if (cap == GL_COLOR_MATERIAL) /* the current color takes effect at once */
        hgl_track_color_material(ctx, ctx->current_color);
}

GLAPI void GLAPIENTRY glDisable(GLenum cap)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glDisable, cap);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    bool *f = enable_flag(ctx, cap);
    HGL_CHECK(!f, GL_INVALID_ENUM, HGL_NOTHING);
    *f = false;
}

GLAPI GLboolean GLAPIENTRY glIsEnabled(GLenum cap)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(GL_FALSE);
    const struct hgl_array *a = hgl_client_array(ctx, cap);
    if (a)
        return a->enabled ? GL_TRUE : GL_FALSE;
    bool *f = enable_flag(ctx, cap);
    HGL_CHECK(!f, GL_INVALID_ENUM, GL_FALSE);
    return *f ? GL_TRUE : GL_FALSE;
}

static GLclampf clampf(GLfloat v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

static GLclampd clampd(GLdouble v)
{
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

GLAPI void GLAPIENTRY glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ffff, glClearColor, red, green, blue, alpha);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->clear_color[0] = clampf(red);
    ctx->clear_color[1] = clampf(green);
    ctx->clear_color[2] = clampf(blue);
    ctx->clear_color[3] = clampf(alpha);
}

GLAPI void GLAPIENTRY glClearDepth(GLclampd depth)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(d, glClearDepth, depth);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->clear_depth = clampd(depth);
}

struct hgl_rect hgl_clear_rect(struct hgl_context *ctx)
{
    /* The whole window, or its intersection with the scissor box. */
    struct hgl_rect r = {0, 0, ctx->fb.width, ctx->fb.height};
    return ctx->scissor_test ? hgl_scissor_rect(ctx, r) : r;
}

struct hgl_rect hgl_scissor_rect(const struct hgl_context *ctx, struct hgl_rect r)
{
    const GLint *s = ctx->scissor;
    int64_t x1 = (int64_t)s[0] + s[2], y1 = (int64_t)s[1] + s[3];
    r.x0 = s[0] > r.x0 ? s[0] : r.x0;
    r.y0 = s[1] > r.y0 ? s[1] : r.y0;
    r.x1 = x1 < r.x1 ? (int)x1 : r.x1;
    r.y1 = y1 < r.y1 ? (int)y1 : r.y1;
    return r;
}

/* A clear of the color, depth and stencil buffers: thread i of n clears
 * the bands of CLEAR_BAND_ROWS rows b with b % n == i, all three buffers of
 * a band at once. */
#define CLEAR_PARALLEL_MIN 65536 /* pixels: fewer are cleared on the calling thread */
#define CLEAR_BAND_ROWS 16

struct clear_job {
    struct hgl_framebuffer *fb;
    struct hgl_rect r;
    bool color, depth, stencil;
    uint8_t rgba[4];
    unsigned color_mask;
    uint32_t z;
    uint8_t s, s_mask;
};

static void clear_rows(const struct clear_job *j, struct hgl_rect r)
{
    if (j->color)
        hgl_fb_clear_color(j->fb, r, j->rgba, j->color_mask);
    if (j->depth)
        hgl_fb_clear_depth(j->fb, r, j->z);
    if (j->stencil)
        hgl_fb_clear_stencil(j->fb, r, j->s, j->s_mask);
}

static void clear_job(void *arg, int index, int count)
{
    const struct clear_job *j = arg;
    if (count == 1) {
        clear_rows(j, j->r);
        return;
    }
    for (int b = j->r.y0 / CLEAR_BAND_ROWS; b * CLEAR_BAND_ROWS < j->r.y1; b++) {
        if (b % count != index)
            continue;
        struct hgl_rect r = j->r;
        r.y0 = b * CLEAR_BAND_ROWS > r.y0 ? b * CLEAR_BAND_ROWS : r.y0;
        r.y1 = (b + 1) * CLEAR_BAND_ROWS < r.y1 ? (b + 1) * CLEAR_BAND_ROWS : r.y1;
        clear_rows(j, r);
    }
}

struct resolve_job {
    struct hgl_framebuffer *fb;
    unsigned bits;
};

static void resolve_job(void *arg, int index, int count)
{
    const struct resolve_job *j = arg;
    const int n = j->fb->tiles_x * j->fb->tiles_y;
    for (int b = index; b < n; b += count)
        hgl_fb_resolve_tile(j->fb, b, j->bits);
}

void hgl_resolve(struct hgl_context *ctx, unsigned bits)
{
    struct hgl_framebuffer *fb = &ctx->fb;
    if (!(fb->pend_any & bits))
        return;
    struct resolve_job j = {fb, bits};
    if ((int64_t)fb->width * fb->height >= CLEAR_PARALLEL_MIN)
        hgl_pool_run(hgl_pool_get(&ctx->pool, &ctx->pool_threads), resolve_job, &j);
    else
        resolve_job(&j, 0, 1);
    fb->pend_any &= ~bits;
}

GLAPI void GLAPIENTRY glClear(GLbitfield mask)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glClear, mask);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    const GLbitfield valid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                             GL_ACCUM_BUFFER_BIT;
    HGL_CHECK(mask & ~valid, GL_INVALID_VALUE, HGL_NOTHING);
    if (ctx->render_mode != GL_RENDER)
        return; /* selection and feedback write no pixels */
    struct clear_job j = {.fb = &ctx->fb, .r = hgl_clear_rect(ctx)};
    if (mask & GL_COLOR_BUFFER_BIT) {
        j.color = true;
        ctx->color_unflushed = true;
        for (int c = 0; c < 4; c++)
            j.rgba[c] = (uint8_t)floor(ctx->clear_color[c] * 255.0 + 0.5);
        for (int c = 0; c < 4; c++)
            j.color_mask |= ctx->color_mask[c] && ctx->draw_buffer != GL_NONE ? 1u << c : 0u;
        if (ctx->fb.no_alpha)
            j.color_mask &= ~8u; /* no alpha buffer: its 255 is never overwritten */
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && ctx->depth_mask) {
        j.depth = true;
        j.z = hgl_fb_depth_value(&ctx->fb, ctx->clear_depth);
    }
    if (mask & GL_STENCIL_BUFFER_BIT) {
        j.stencil = true;
        j.s = (uint8_t)ctx->clear_stencil;
        j.s_mask = (uint8_t)ctx->stencil_writemask;
    }
    const struct hgl_rect r = j.r;
    /* A buffer cleared whole, every channel or bit of it, is cleared by
     * deferring (fb/framebuffer.h); the others are written now, over
     * their own deferred clears written first. */
    struct hgl_framebuffer *fb = &ctx->fb;
    unsigned defer = 0;
    if (!fb->defer_off && fb->color && r.x0 == 0 && r.y0 == 0 && r.x1 == fb->width &&
        r.y1 == fb->height) {
        if (j.color && (j.color_mask | (fb->no_alpha ? 8u : 0u)) == 15u)
            defer |= HGL_PEND_COLOR;
        if (j.depth && fb->depth)
            defer |= HGL_PEND_DEPTH;
        if (j.stencil && j.s_mask == 0xffu && fb->stencil)
            defer |= HGL_PEND_STENCIL;
    }
    j.color = j.color && !(defer & HGL_PEND_COLOR);
    j.depth = j.depth && !(defer & HGL_PEND_DEPTH);
    j.stencil = j.stencil && !(defer & HGL_PEND_STENCIL);
    hgl_resolve(ctx, (j.color ? HGL_PEND_COLOR : 0u) | (j.depth ? HGL_PEND_DEPTH : 0u) |
                         (j.stencil ? HGL_PEND_STENCIL : 0u));
    const bool big = r.x0 < r.x1 && r.y0 < r.y1 &&
                     (int64_t)(r.x1 - r.x0) * (r.y1 - r.y0) >= CLEAR_PARALLEL_MIN;
    if ((j.color || j.depth || j.stencil) && big)
        hgl_pool_run(hgl_pool_get(&ctx->pool, &ctx->pool_threads), clear_job, &j);
    else
        clear_rows(&j, r);
    if (j.depth)
        hgl_fb_hiz_cleared(fb, r, j.z);
    if (defer) {
        const uint8_t rgba[4] = {j.rgba[0], j.rgba[1], j.rgba[2], fb->no_alpha ? 255 : j.rgba[3]};
        hgl_fb_defer_clear(fb, defer, rgba, j.z, j.s);
    }
    if (mask & GL_ACCUM_BUFFER_BIT) /* nothing without one, as for any buffer */
        hgl_clear_accum(ctx, r);
}

GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(iiii, glViewport, x, y, width, height);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(width < 0 || height < 0, GL_INVALID_VALUE, HGL_NOTHING);
    /* Sizes are silently clamped to GL_MAX_VIEWPORT_DIMS (spec 2.10.1);
     * the origin is limited so that x + width cannot overflow. */
    const GLint maxd = HGL_MAX_FB_SIZE, lim = 1 << 30;
    ctx->viewport[0] = x < -lim ? -lim : (x > lim ? lim : x);
    ctx->viewport[1] = y < -lim ? -lim : (y > lim ? lim : y);
    ctx->viewport[2] = width > maxd ? maxd : width;
    ctx->viewport[3] = height > maxd ? maxd : height;
    ctx->viewport_set = true;
}

GLAPI void GLAPIENTRY glDepthRange(GLclampd near_val, GLclampd far_val)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(dd, glDepthRange, near_val, far_val);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->depth_range[0] = clampd(near_val);
    ctx->depth_range[1] = clampd(far_val);
}

GLAPI void GLAPIENTRY glDepthFunc(GLenum func)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glDepthFunc, func);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(func < GL_NEVER || func > GL_ALWAYS, GL_INVALID_ENUM, HGL_NOTHING);
    ctx->depth_func = func;
}

GLAPI void GLAPIENTRY glDepthMask(GLboolean flag)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(b, glDepthMask, flag);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->depth_mask = flag ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(bbbb, glColorMask, red, green, blue, alpha);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->color_mask[0] = red ? GL_TRUE : GL_FALSE;
    ctx->color_mask[1] = green ? GL_TRUE : GL_FALSE;
    ctx->color_mask[2] = blue ? GL_TRUE : GL_FALSE;
    ctx->color_mask[3] = alpha ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glCullFace(GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glCullFace, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK, GL_INVALID_ENUM,
              HGL_NOTHING);
    ctx->cull_mode = mode;
}

GLAPI void GLAPIENTRY glFrontFace(GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glFrontFace, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(mode != GL_CW && mode != GL_CCW, GL_INVALID_ENUM, HGL_NOTHING);
    ctx->front_face = mode;
}

GLAPI void GLAPIENTRY glShadeModel(GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glShadeModel, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(mode != GL_FLAT && mode != GL_SMOOTH, GL_INVALID_ENUM, HGL_NOTHING);
    ctx->shade_model = mode;
}

GLAPI void GLAPIENTRY glPointSize(GLfloat size)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(f, glPointSize, size);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(!(size > 0.0f), GL_INVALID_VALUE, HGL_NOTHING);
    ctx->point_size = size;
}

GLAPI void GLAPIENTRY glLineWidth(GLfloat width)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(f, glLineWidth, width);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(!(width > 0.0f), GL_INVALID_VALUE, HGL_NOTHING);
    ctx->line_width = width;
}

/* hgl's contexts are single-buffered, monoscopic, without auxiliary
 * buffers: the front left buffer is the only color buffer (spec 4.2.1). */
static bool buffer_enum(GLenum b)
{
    return (b >= GL_FRONT_LEFT && b <= GL_FRONT_AND_BACK) || (b >= GL_AUX0 && b <= GL_AUX0 + 3);
}

static bool names_front_left(GLenum b)
{
    return b == GL_FRONT || b == GL_FRONT_LEFT || b == GL_LEFT || b == GL_FRONT_AND_BACK;
}

GLAPI void GLAPIENTRY glDrawBuffer(GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glDrawBuffer, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(mode != GL_NONE && !buffer_enum(mode), GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(mode != GL_NONE && !names_front_left(mode), GL_INVALID_OPERATION, HGL_NOTHING);
    ctx->draw_buffer = mode; /* GL_NONE: no color is written */
}

GLAPI void GLAPIENTRY glReadBuffer(GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glReadBuffer, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(!buffer_enum(mode) || mode == GL_FRONT_AND_BACK, GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(!names_front_left(mode), GL_INVALID_OPERATION, HGL_NOTHING);
    ctx->read_buffer = mode;
}

/* The color-index framebuffer state: kept and read back; an RGBA
 * framebuffer has no indices for it to act on. */
GLAPI void GLAPIENTRY glClearIndex(GLfloat c)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(f, glClearIndex, c);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->clear_index = c;
}

GLAPI void GLAPIENTRY glIndexMask(GLuint mask)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(e, glIndexMask, mask);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->index_writemask = mask;
}

GLAPI void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ius, glLineStipple, factor, pattern);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->line_stipple_factor = factor < 1 ? 1 : (factor > 256 ? 256 : factor); /* spec 3.4.2 */
    ctx->line_stipple_pattern = pattern;
}

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ee, glHint, target, mode);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE, GL_INVALID_ENUM,
              HGL_NOTHING);
    /* GL_PERSPECTIVE_CORRECTION_HINT: GL_NICEST is the exact path at every
     * pixel.  GL_DONT_CARE (the default) and GL_FASTEST texture in single
     * precision where the state allows it (src/raster/kern_ftex.h); other
     * states GL_DONT_CARE keeps exact, and GL_FASTEST interpolates texture
     * coordinates linearly between exact points 8 pixels apart
     * (src/raster/tri.c).  docs/accuracy.md has their errors.  GL_FOG_HINT GL_NICEST uses the true eye distance for fog,
     * otherwise |z_eye|, both per pixel.  The other hints are recorded; hgl
     * has no smooth points, lines or polygons for them to steer yet. */
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: ctx->hint_perspective = mode; break;
    case GL_POINT_SMOOTH_HINT: ctx->hint_point_smooth = mode; break;
    case GL_LINE_SMOOTH_HINT: ctx->hint_line_smooth = mode; break;
    case GL_POLYGON_SMOOTH_HINT: ctx->hint_polygon_smooth = mode; break;
    case GL_FOG_HINT: ctx->hint_fog = mode; break;
    default: hgl_error(ctx, GL_INVALID_ENUM); break;
    }
}

GLAPI void GLAPIENTRY glPixelStorei(GLenum pname, GLint param)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    struct hgl_pixelstore *ps;
    switch (pname) {
    case GL_PACK_ALIGNMENT: case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_PIXELS:
    case GL_PACK_SKIP_ROWS: case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST:
        ps = &ctx->pack;
        break;
    case GL_UNPACK_ALIGNMENT: case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_ROWS: case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST:
        ps = &ctx->unpack;
        break;
    default:
        hgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    switch (pname) {
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
        HGL_CHECK(param != 1 && param != 2 && param != 4 && param != 8, GL_INVALID_VALUE,
                  HGL_NOTHING);
        ps->alignment = param;
        break;
    case GL_PACK_ROW_LENGTH:
    case GL_UNPACK_ROW_LENGTH:
        HGL_CHECK(param < 0, GL_INVALID_VALUE, HGL_NOTHING);
        ps->row_length = param;
        break;
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_PIXELS:
        HGL_CHECK(param < 0, GL_INVALID_VALUE, HGL_NOTHING);
        ps->skip_pixels = param;
        break;
    case GL_PACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_ROWS:
        HGL_CHECK(param < 0, GL_INVALID_VALUE, HGL_NOTHING);
        ps->skip_rows = param;
        break;
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES:
        ps->swap_bytes = param ? GL_TRUE : GL_FALSE;
        break;
    default: /* GL_PACK_LSB_FIRST, GL_UNPACK_LSB_FIRST */
        ps->lsb_first = param ? GL_TRUE : GL_FALSE;
        break;
    }
}

GLAPI void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param)
{
    /* Spec 3.6.1: a float parameter is rounded to the nearest integer
     * (booleans: nonzero is true). */
    GLint v;
    if (pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
        pname == GL_UNPACK_SWAP_BYTES || pname == GL_UNPACK_LSB_FIRST)
        v = param != 0.0f;
    else if (!(param >= -2147483648.0f && param < 2147483648.0f))
        v = param > 0.0f ? 2147483647 : -1; /* out of range or NaN: invalid */
    else
        v = (GLint)lrintf(param);
    glPixelStorei(pname, v);
}

GLAPI GLenum GLAPIENTRY glGetError(void)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(GL_NO_ERROR);
    GLenum e = ctx->error;
    ctx->error = GL_NO_ERROR;
    return e;
}

GLAPI const GLubyte *GLAPIENTRY glGetString(GLenum name)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(NULL);
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)"hgl";
    case GL_RENDERER: return (const GLubyte *)"hgl homogeneous rasterizer";
    /* "1.1" because the entry points hgl has follow GL 1.1; what of 1.1 is
     * not implemented yet the vendor part says. */
    case GL_VERSION: return (const GLubyte *)"1.1 hgl 0.1.0";
    case GL_EXTENSIONS:
        return (const GLubyte *)"GL_EXT_bgra GL_EXT_texture_env_add GL_SGIS_texture_edge_clamp "
                                "GL_SGIS_texture_lod GL_ARB_texture_mirrored_repeat "
                                "GL_EXT_blend_color GL_EXT_blend_minmax GL_EXT_blend_subtract";
    default: hgl_error(ctx, GL_INVALID_ENUM); return NULL;
    }
}

GLAPI void GLAPIENTRY glFlush(void)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    hgl_flush_to_client(ctx);
}

GLAPI void GLAPIENTRY glFinish(void)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    hgl_flush_to_client(ctx);
}
