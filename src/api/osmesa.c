/*
 * The OSMesa off-screen context API, as Mesa defines it (GL/osmesa.h),
 * on top of hgl contexts.
 *
 * hgl renders into its own RGBA8 color buffer and copies it into the
 * client's buffer, converting to the client's format, row length and row
 * order, at glFlush, glFinish and OSMesaGetColorBuffer, as Mesa's Gallium
 * OSMesa does (a tile still pending a deferred clear gives the client the
 * clear's color without being written itself).  Never at OSMesaMakeCurrent
 * or OSMesaDestroyContext: a client may free its buffer before either, and
 * hgl must not write to it then.  On
 * binding, the client's buffer is copied in, so pixels that are never drawn
 * keep what the client had there.  Keeping one internal format means the
 * rasterizer never branches on the client's format.
 */
#include "api/api.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "raster/pool.h"

struct osmesa_context {
    struct hgl_context gl;
};

static bool format_ok(GLenum format)
{
    return format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB ||
           format == OSMESA_RGB || format == OSMESA_BGR;
}

static int format_bytes(GLenum format)
{
    return format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
}

/* Byte offsets of R, G, B, A in a client pixel (A = -1: none). */
static void format_layout(GLenum format, int off[4])
{
    static const int rgba[4] = {0, 1, 2, 3}, bgra[4] = {2, 1, 0, 3}, argb[4] = {1, 2, 3, 0},
                     rgb[4] = {0, 1, 2, -1}, bgr[4] = {2, 1, 0, -1};
    const int *l = format == OSMESA_BGRA   ? bgra
                   : format == OSMESA_ARGB ? argb
                   : format == OSMESA_RGB  ? rgb
                   : format == OSMESA_BGR  ? bgr
                                           : rgba;
    memcpy(off, l, sizeof rgba);
}

/* The client's row for framebuffer row y (0 = bottom). */
static uint8_t *client_row(struct hgl_context *ctx, int y)
{
    /* A row length shorter than the width would make rows overlap. */
    size_t row_len = ctx->user_row_length > ctx->user_width ? (size_t)ctx->user_row_length
                                                            : (size_t)ctx->user_width;
    int r = ctx->user_y_up ? y : ctx->user_height - 1 - y;
    return (uint8_t *)ctx->user_buffer + (size_t)r * row_len * (size_t)format_bytes(ctx->format);
}

/* The client's buffer into the internal one (binding). */
static void from_client(struct hgl_context *ctx)
{
    if (!ctx->user_buffer || !ctx->fb.color)
        return;
    int off[4];
    format_layout(ctx->format, off);
    int bpp = format_bytes(ctx->format);
    for (int y = 0; y < ctx->fb.height; y++) {
        const uint8_t *u = client_row(ctx, y);
        uint8_t *c = ctx->fb.color + (size_t)y * (size_t)ctx->fb.width * 4;
        if (ctx->format == OSMESA_RGBA) {
            memcpy(c, u, (size_t)ctx->fb.width * 4);
            continue;
        }
        for (int x = 0; x < ctx->fb.width; x++, u += bpp, c += 4)
            for (int k = 0; k < 4; k++)
                c[k] = off[k] < 0 ? 255 : u[off[k]];
    }
}

/* Framebuffer rows y0 .. y1 - 1 into the client's buffer.  A tile still
 * pending a color clear holds the clear's color: that is written to the
 * client's pixels directly, and the tile's own memory is neither written
 * nor read (it stays pending).  Runs of tiles alike go at once. */
static void rows_to_client(struct hgl_context *ctx, int y0, int y1)
{
    const struct hgl_framebuffer *fb = &ctx->fb;
    int off[4];
    format_layout(ctx->format, off);
    const int bpp = format_bytes(ctx->format);
    uint8_t clear[4] = {0, 0, 0, 0}; /* (the clear's color as a client pixel) */
    for (int k = 0; k < 4; k++)
        if (off[k] >= 0)
            clear[off[k]] = fb->pend_rgba[k];
    const bool pend = (fb->pend_any & HGL_PEND_COLOR) != 0;
    for (int y = y0; y < y1; y++) {
        uint8_t *u = client_row(ctx, y);
        const uint8_t *c = fb->color + (size_t)y * (size_t)fb->width * 4;
        const uint8_t *tile = fb->pending + (size_t)(y / HGL_TILE_H) * (size_t)fb->tiles_x;
        for (int x0 = 0, x1; x0 < fb->width; x0 = x1) {
            const bool cleared = pend && (tile[x0 / HGL_TILE_W] & HGL_PEND_COLOR);
            x1 = x0;
            do
                x1 += HGL_TILE_W;
            while (x1 < fb->width && (pend && (tile[x1 / HGL_TILE_W] & HGL_PEND_COLOR)) == cleared);
            x1 = x1 < fb->width ? x1 : fb->width;
            uint8_t *d = u + (size_t)x0 * (size_t)bpp;
            const size_t n = (size_t)(x1 - x0);
            if (cleared && bpp == 4) {
                uint32_t v;
                memcpy(&v, clear, 4);
                for (size_t i = 0; i < n; i++)
                    memcpy(d + 4 * i, &v, 4);
            } else if (cleared) {
                for (size_t i = 0; i < n; i++)
                    memcpy(d + 3 * i, clear, 3);
            } else if (ctx->format == OSMESA_RGBA) {
                memcpy(d, c + 4 * (size_t)x0, 4 * n);
            } else {
                const uint8_t *s = c + 4 * (size_t)x0;
                for (size_t i = 0; i < n; i++, d += bpp, s += 4)
                    for (int k = 0; k < 4; k++)
                        if (off[k] >= 0)
                            d[off[k]] = s[k];
            }
        }
    }
}

/* (thread index of count: its bands of HGL_TILE_H rows) */
static void to_client_job(void *arg, int index, int count)
{
    struct hgl_context *ctx = arg;
    const int h = ctx->fb.height;
    for (int y0 = index * HGL_TILE_H; y0 < h; y0 += count * HGL_TILE_H)
        rows_to_client(ctx, y0, y0 + HGL_TILE_H < h ? y0 + HGL_TILE_H : h);
}

/* Fewer pixels go to the client on the calling thread alone. */
#define TO_CLIENT_PARALLEL_MIN 65536

void hgl_flush_to_client(struct hgl_context *ctx)
{
    if (!ctx->user_buffer || !ctx->fb.color) {
        hgl_resolve(ctx, HGL_PEND_COLOR);
        ctx->color_unflushed = false;
        return;
    }
    if ((int64_t)ctx->fb.width * ctx->fb.height >= TO_CLIENT_PARALLEL_MIN)
        hgl_pool_run(hgl_pool_get(&ctx->pool, &ctx->pool_threads), to_client_job, ctx);
    else
        to_client_job(ctx, 0, 1);
    ctx->color_unflushed = false;
}

static OSMesaContext create(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits)
{
    if (!format_ok(format) || depth_bits < 0 || depth_bits > 32 || stencil_bits < 0 ||
        accum_bits < 0)
        return NULL;
    int db = depth_bits == 0 ? 0 : depth_bits <= 16 ? 16 : depth_bits <= 24 ? 24 : 32;
    struct osmesa_context *c = malloc(sizeof *c);
    if (!c)
        return NULL;
    if (!hgl_context_init(&c->gl, db)) {
        free(c);
        return NULL;
    }
    hgl_fb_want_stencil(&c->gl.fb, stencil_bits);
    /* OSMESA_RGB and OSMESA_BGR buffers have no alpha: GL_ALPHA_BITS is 0
     * and destination alpha reads as 1, as in Mesa. */
    c->gl.fb.no_alpha = format == OSMESA_RGB || format == OSMESA_BGR;
    c->gl.format = format;
    c->gl.stencil_bits_requested = stencil_bits;
    c->gl.accum_bits_requested = accum_bits;
    return c;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    (void)sharelist; /* hgl has no shareable objects yet */
    return create(format, 24, 8, 0);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist)
{
    (void)sharelist;
    return create(format, depthBits, stencilBits, accumBits);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                          OSMesaContext sharelist)
{
    (void)sharelist;
    GLenum format = OSMESA_RGBA;
    int depth = 0, stencil = 0, accum = 0, major = 1, minor = 0;
    int profile = OSMESA_COMPAT_PROFILE;
    for (int i = 0; attribList && attribList[i]; i += 2) {
        int v = attribList[i + 1];
        switch (attribList[i]) {
        case OSMESA_FORMAT: format = (GLenum)v; break;
        case OSMESA_DEPTH_BITS: depth = v; break;
        case OSMESA_STENCIL_BITS: stencil = v; break;
        case OSMESA_ACCUM_BITS: accum = v; break;
        case OSMESA_PROFILE: profile = v; break;
        case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
        case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
        default: return NULL; /* unknown attribute */
        }
    }
    /* Only a GL 1.0/1.1 compatibility context can be had. */
    if (profile != OSMESA_COMPAT_PROFILE || major < 1 || major > 1 || minor < 0 || minor > 1)
        return NULL;
    return create(format, depth, stencil, accum);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c)
{
    if (!c)
        return;
    if (hgl_current() == &c->gl)
        hgl_set_current(NULL);
    hgl_context_fini(&c->gl);
    free(c);
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height)
{
    if (!c && !buffer) { /* release */
        hgl_set_current(NULL);
        return GL_TRUE;
    }
    if (!c || !buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 ||
        width > HGL_MAX_FB_SIZE || height > HGL_MAX_FB_SIZE)
        return GL_FALSE;
    struct hgl_context *ctx = &c->gl;
    /* The client's pixels are read in, so that what is not drawn keeps
     * them; but not over what this context drew into this same buffer and
     * has not flushed yet (bound again, or after another context), which
     * would be lost. */
    const bool keep = ctx->color_unflushed && buffer == ctx->user_buffer &&
                      width == ctx->fb.width && height == ctx->fb.height;
    if (!hgl_fb_resize(&ctx->fb, width, height))
        return GL_FALSE;
    ctx->user_buffer = buffer;
    ctx->user_width = width;
    ctx->user_height = height;
    if (!keep) {
        hgl_resolve(ctx, HGL_PEND_COLOR); /* (read in over whatever a clear left to do) */
        from_client(ctx);
    }
    ctx->color_unflushed = keep;
    if (!ctx->viewport_set) {
        /* The first binding sizes the viewport and the scissor box. */
        ctx->viewport[0] = ctx->viewport[1] = 0;
        ctx->viewport[2] = width;
        ctx->viewport[3] = height;
        ctx->scissor[0] = ctx->scissor[1] = 0;
        ctx->scissor[2] = width;
        ctx->scissor[3] = height;
        ctx->viewport_set = true;
    }
    hgl_set_current(ctx);
    return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void)
{
    struct hgl_context *ctx = hgl_current();
    return ctx ? (OSMesaContext)((char *)ctx - offsetof(struct osmesa_context, gl)) : NULL;
}

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        HGL_CHECK(value < 0, GL_INVALID_VALUE, HGL_NOTHING);
        ctx->user_row_length = value;
        break;
    case OSMESA_Y_UP:
        ctx->user_y_up = value != 0;
        break;
    default:
        hgl_error(ctx, GL_INVALID_ENUM);
        break;
    }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value)
{
    struct hgl_context *ctx = hgl_current();
    switch (pname) {
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = HGL_MAX_FB_SIZE; return;
    default: break;
    }
    if (!ctx)
        return;
    switch (pname) {
    case OSMESA_WIDTH: *value = ctx->user_width; break;
    case OSMESA_HEIGHT: *value = ctx->user_height; break;
    case OSMESA_FORMAT: *value = (GLint)ctx->format; break;
    case OSMESA_TYPE: *value = GL_UNSIGNED_BYTE; break;
    case OSMESA_ROW_LENGTH: *value = ctx->user_row_length; break;
    case OSMESA_Y_UP: *value = ctx->user_y_up ? 1 : 0; break;
    default: hgl_error(ctx, GL_INVALID_ENUM); break;
    }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer)
{
    if (!c || !c->gl.fb.depth) {
        *width = *height = *bytesPerValue = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    *width = c->gl.fb.width;
    *height = c->gl.fb.height;
    *bytesPerValue = (GLint)sizeof(uint32_t);
    /* The application may now read and write the buffer itself: behind the
     * tiles' bounds, and where a deferred clear would not be seen. */
    hgl_resolve(&c->gl, HGL_PEND_DEPTH);
    *buffer = c->gl.fb.depth;
    c->gl.fb.hiz_off = true;
    c->gl.fb.defer_off = true;
    return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer)
{
    if (!c || !c->gl.user_buffer) {
        *width = *height = *format = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    hgl_flush_to_client(&c->gl);
    *width = c->gl.user_width;
    *height = c->gl.user_height;
    *format = (GLint)c->gl.format;
    *buffer = c->gl.user_buffer;
    return GL_TRUE;
}
