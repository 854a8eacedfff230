/*
 * glReadPixels (GL 1.1 spec 4.3.2) with the pack parameters of
 * glPixelStore (alignment, row length, skip pixels and rows, byte swap).
 *
 * Formats: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE,
 * GL_ALPHA, GL_LUMINANCE (R + G + B, clamped), GL_LUMINANCE_ALPHA and
 * GL_DEPTH_COMPONENT and GL_STENCIL_INDEX (stored as integers, as indices
 * are); types: every GL 1.1 type but GL_BITMAP.  Values are
 * converted exactly: an 8-bit color v becomes v / 255 and then the type's
 * conversion of 4.3.2 (ubyte v, ushort 257 v, uint 16843009 v, float v/255).
 * Pixels outside the framebuffer are undefined in GL; hgl leaves the
 * client's memory for them untouched.
 */
#include "api/api.h"
#include "api/pixels.h"


/* A pixel through glPixelTransfer's scale and bias, then packed: the
 * transferred value v in [0, 1] is stored as round(v 2^24) / 2^24. */
static void pack_transferred(const struct hgl_context *ctx, GLenum format, GLenum type, void *dst,
                             const uint8_t *src, bool swap)
{
    /* scale and bias, unclamped; luminance is R + G + B of those, and only
     * the final conversion clamps (spec 4.3.2) */
    float c[4];
    for (int k = 0; k < 4; k++)
        c[k] = src[k] / 255.0f * ctx->transfer_scale[k] + ctx->transfer_bias[k];
    if (ctx->map_color)
        hgl_map_color(ctx, c); /* clamps, then looks up */
    if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA)
        c[0] = c[0] + c[1] + c[2];
    for (int k = 0; k < 4; k++)
        c[k] = c[k] > 0.0f ? (c[k] < 1.0f ? c[k] : 1.0f) : 0.0f;
    int nc = hgl_color_format_components(format);
    size_t ts = hgl_pixel_type_size(type);
    for (int k = 0; k < nc; k++) {
        int ch;
        switch (format) {
        case GL_RGBA: case GL_RGB: ch = k; break;
        case GL_BGRA: case GL_BGR: ch = k < 3 ? 2 - k : 3; break;
        case GL_GREEN: ch = 1; break;
        case GL_BLUE: ch = 2; break;
        case GL_ALPHA: ch = 3; break;
        case GL_LUMINANCE_ALPHA: ch = k ? 3 : 0; break;
        default: ch = 0; break; /* GL_RED, GL_LUMINANCE */
        }
        hgl_pack_component(type, (uint8_t *)dst + (size_t)k * ts,
                           (uint64_t)(c[ch] * 16777216.0 + 0.5), 16777216u, swap);
    }
}

GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                   GLenum type, GLvoid *pixels)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(width < 0 || height < 0, GL_INVALID_VALUE, HGL_NOTHING);
    const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
    int nc = depth || stencil ? 1 : hgl_color_format_components(format);
    if (nc == 0) {
        /* A valid GL format this context has no buffer for. */
        HGL_CHECK(format == GL_COLOR_INDEX, GL_INVALID_OPERATION, HGL_NOTHING);
        HGL_CHECK(true, GL_INVALID_ENUM, HGL_NOTHING);
    }
    HGL_CHECK(hgl_pixel_type_size(type) == 0, GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK((depth && !ctx->fb.depth) || (stencil && !ctx->fb.stencil), GL_INVALID_OPERATION,
              HGL_NOTHING);
    if (width == 0 || height == 0 || !ctx->fb.color)
        return;
    hgl_resolve(ctx, depth ? HGL_PEND_DEPTH : stencil ? HGL_PEND_STENCIL : HGL_PEND_COLOR);

    struct hgl_pixel_layout l = hgl_pixel_layout(&ctx->pack, nc, type, width);
    uint8_t *base = (uint8_t *)pixels + l.skip;
    bool swap = ctx->pack.swap_bytes && l.type_size > 1;
    const struct hgl_framebuffer *fb = &ctx->fb;

    for (GLsizei j = 0; j < height; j++) {
        int64_t fy = (int64_t)y + j;
        if (fy < 0 || fy >= fb->height)
            continue;
        for (GLsizei i = 0; i < width; i++) {
            int64_t fx = (int64_t)x + i;
            if (fx < 0 || fx >= fb->width)
                continue;
            uint8_t *dst = base + (size_t)j * l.stride + (size_t)i * l.group;
            size_t idx = (size_t)fy * (size_t)fb->width + (size_t)fx;
            if (depth && (ctx->transfer_depth_scale != 1.0f || ctx->transfer_depth_bias != 0.0f)) {
                /* depth scale and bias (spec 4.3.2), clamped */
                double d = (double)fb->depth[idx] / fb->depth_max * ctx->transfer_depth_scale +
                           ctx->transfer_depth_bias;
                d = d > 0.0 ? (d < 1.0 ? d : 1.0) : 0.0;
                hgl_pack_component(type, dst, (uint64_t)(d * 4294967295.0 + 0.5), 4294967295u, swap);
            } else if (depth)
                hgl_pack_component(type, dst, fb->depth[idx], fb->depth_max, swap);
            else if (stencil) {
                hgl_pack_index(type, dst, hgl_index_transfer(ctx, fb->stencil[idx]), swap);
            }
            else if (ctx->transfer_identity && !ctx->map_color)
                hgl_pack_rgba8(format, type, dst, fb->color + idx * 4, swap);
            else
                pack_transferred(ctx, format, type, dst, fb->color + idx * 4, swap);
        }
    }
}
