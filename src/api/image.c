/*
 * hglWriteColorBuffer / hglWriteDepthBuffer (hgl/hgl.h): the current
 * context's buffers to an image file; hglTexImage2DFromFile: a picture file
 * into a texture.  Both go through the OpenImageIO shim.
 */
#include <hgl/hgl.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/api.h"
#include "io/image_io.h"

static _Thread_local char last_error[512];

static hgl_status fail(hgl_status s, const char *msg)
{
    snprintf(last_error, sizeof last_error, "%s", msg);
    return s;
}

static hgl_status check(struct hgl_context *ctx, const char *path)
{
    if (!ctx || !ctx->fb.color)
        return fail(HGL_ERROR_NO_CONTEXT, "no current context with a bound buffer");
    if (!path || !*path)
        return fail(HGL_ERROR_ARGUMENT, "empty file name");
    return HGL_OK;
}

GLAPI hgl_status GLAPIENTRY hglWriteColorBuffer(const char *path)
{
    struct hgl_context *ctx = hgl_current();
    hgl_status s = check(ctx, path);
    if (s != HGL_OK)
        return s;
    hgl_flush_to_client(ctx);
    hgl_resolve(ctx, HGL_PEND_COLOR); /* (the internal buffer is read) */
    const struct hgl_framebuffer *fb = &ctx->fb;
    ptrdiff_t stride = (ptrdiff_t)fb->width * 4;
    /* The framebuffer's last row is the top of the picture. */
    const uint8_t *top = fb->color + (size_t)(fb->height - 1) * (size_t)stride;
    if (hgl_io_write(path, fb->width, fb->height, 4, HGL_IO_UINT8, top, -stride, last_error,
                     sizeof last_error) != 0)
        return HGL_ERROR_IO;
    last_error[0] = '\0';
    return HGL_OK;
}

GLAPI hgl_status GLAPIENTRY hglWriteDepthBuffer(const char *path)
{
    struct hgl_context *ctx = hgl_current();
    hgl_status s = check(ctx, path);
    if (s != HGL_OK)
        return s;
    const struct hgl_framebuffer *fb = &ctx->fb;
    if (!fb->depth)
        return fail(HGL_ERROR_NO_CONTEXT, "the current context has no depth buffer");
    hgl_resolve(ctx, HGL_PEND_DEPTH);
    size_t n = (size_t)fb->width * (size_t)fb->height;
    float *d = malloc(n * sizeof *d);
    if (!d)
        return fail(HGL_ERROR_IO, "out of memory converting the depth buffer");
    /* Top row of the picture first. */
    for (int y = 0; y < fb->height; y++) {
        const uint32_t *src = fb->depth + (size_t)(fb->height - 1 - y) * (size_t)fb->width;
        float *dst = d + (size_t)y * (size_t)fb->width;
        for (int x = 0; x < fb->width; x++)
            dst[x] = (float)((double)src[x] / (double)fb->depth_max);
    }
    int r = hgl_io_write(path, fb->width, fb->height, 1, HGL_IO_FLOAT, d,
                         (ptrdiff_t)fb->width * (ptrdiff_t)sizeof *d, last_error,
                         sizeof last_error);
    free(d);
    if (r != 0)
        return HGL_ERROR_IO;
    last_error[0] = '\0';
    return HGL_OK;
}

static int next_pow2(int v)
{
    int p = 1;
    while (p < v && p < (1 << (HGL_MAX_TEXTURE_LEVELS - 1)))
        p <<= 1;
    return p;
}

/* Bilinear resampling of an RGBA8 image (texel centres aligned). */
static void resample(const uint8_t *src, int sw, int sh, uint8_t *dst, int dw, int dh)
{
    for (int y = 0; y < dh; y++) {
        double fy = (y + 0.5) * sh / dh - 0.5;
        int y0 = (int)floor(fy);
        double b = fy - y0;
        int ya = y0 < 0 ? 0 : y0, yb = y0 + 1 >= sh ? sh - 1 : y0 + 1;
        ya = ya >= sh ? sh - 1 : ya;
        for (int x = 0; x < dw; x++) {
            double fx = (x + 0.5) * sw / dw - 0.5;
            int x0 = (int)floor(fx);
            double a = fx - x0;
            int xa = x0 < 0 ? 0 : x0, xb = x0 + 1 >= sw ? sw - 1 : x0 + 1;
            xa = xa >= sw ? sw - 1 : xa;
            for (int c = 0; c < 4; c++) {
                double v = (1 - a) * (1 - b) * src[((size_t)ya * sw + xa) * 4 + c] +
                           a * (1 - b) * src[((size_t)ya * sw + xb) * 4 + c] +
                           (1 - a) * b * src[((size_t)yb * sw + xa) * 4 + c] +
                           a * b * src[((size_t)yb * sw + xb) * 4 + c];
                dst[((size_t)y * dw + x) * 4 + c] = (uint8_t)(v + 0.5);
            }
        }
    }
}

/* One 2x2 box-filter step: w x h to max(w/2,1) x max(h/2,1). */
static void halve(const uint8_t *src, int w, int h, uint8_t *dst)
{
    int hw = w > 1 ? w / 2 : 1, hh = h > 1 ? h / 2 : 1;
    for (int y = 0; y < hh; y++)
        for (int x = 0; x < hw; x++)
            for (int c = 0; c < 4; c++) {
                int x1 = w > 1 ? 2 * x + 1 : 0, y1 = h > 1 ? 2 * y + 1 : 0;
                int x0 = w > 1 ? 2 * x : 0, y0 = h > 1 ? 2 * y : 0;
                unsigned s = src[((size_t)y0 * w + x0) * 4 + c] + src[((size_t)y0 * w + x1) * 4 + c] +
                             src[((size_t)y1 * w + x0) * 4 + c] + src[((size_t)y1 * w + x1) * 4 + c];
                dst[((size_t)y * hw + x) * 4 + c] = (uint8_t)((s + 2) / 4);
            }
}

GLAPI hgl_status GLAPIENTRY hglTexImage2DFromFile(const char *path, GLint internalformat,
                                                  GLboolean mipmaps)
{
    struct hgl_context *ctx = hgl_current();
    if (!ctx)
        return fail(HGL_ERROR_NO_CONTEXT, "no current context");
    if (!path || !*path)
        return fail(HGL_ERROR_ARGUMENT, "empty file name");
    struct hgl_io_image img;
    if (hgl_io_read(path, HGL_IO_UINT8, &img, last_error, sizeof last_error) != 0)
        return HGL_ERROR_IO;
    static const GLint formats[5] = {0, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA};
    if (internalformat == 0)
        internalformat = formats[img.channels];

    /* RGBA8 with the file's bottom row first (t = 0). */
    int w = img.width, h = img.height;
    uint8_t *rgba = malloc((size_t)w * (size_t)h * 4);
    int pw = next_pow2(w), ph = next_pow2(h);
    uint8_t *pot = (pw != w || ph != h) ? malloc((size_t)pw * (size_t)ph * 4) : NULL;
    uint8_t *half = malloc((size_t)pw * (size_t)ph * 4);
    if (!rgba || !half || (pw != w || ph != h ? !pot : false)) {
        free(rgba);
        free(pot);
        free(half);
        hgl_io_free(&img);
        return fail(HGL_ERROR_IO, "out of memory loading the picture");
    }
    const uint8_t *px = img.pixels;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const uint8_t *p = px + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * img.channels;
            uint8_t *q = rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
            switch (img.channels) {
            case 1: q[0] = q[1] = q[2] = p[0]; q[3] = 255; break;
            case 2: q[0] = q[1] = q[2] = p[0]; q[3] = p[1]; break;
            case 3: q[0] = p[0]; q[1] = p[1]; q[2] = p[2]; q[3] = 255; break;
            default: memcpy(q, p, 4); break;
            }
        }
    hgl_io_free(&img);
    uint8_t *level = rgba;
    if (pot) {
        resample(rgba, w, h, pot, pw, ph);
        level = pot;
    }
    GLint saved_align = ctx->unpack.alignment, saved_row = ctx->unpack.row_length,
          saved_sp = ctx->unpack.skip_pixels, saved_sr = ctx->unpack.skip_rows;
    GLboolean saved_swap = ctx->unpack.swap_bytes;
    ctx->unpack.alignment = 1;
    ctx->unpack.row_length = ctx->unpack.skip_pixels = ctx->unpack.skip_rows = 0;
    ctx->unpack.swap_bytes = GL_FALSE;
    glTexImage2D(GL_TEXTURE_2D, 0, internalformat, pw, ph, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    for (int lv = 1; mipmaps && (pw > 1 || ph > 1); lv++) {
        halve(level, pw, ph, half);
        pw = pw > 1 ? pw / 2 : 1;
        ph = ph > 1 ? ph / 2 : 1;
        memcpy(level, half, (size_t)pw * (size_t)ph * 4);
        glTexImage2D(GL_TEXTURE_2D, lv, internalformat, pw, ph, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    }
    ctx->unpack.alignment = saved_align;
    ctx->unpack.row_length = saved_row;
    ctx->unpack.skip_pixels = saved_sp;
    ctx->unpack.skip_rows = saved_sr;
    ctx->unpack.swap_bytes = saved_swap;
    free(rgba);
    free(pot);
    free(half);
    last_error[0] = '\0';
    return HGL_OK;
}

GLAPI const char *GLAPIENTRY hglGetErrorString(void)
{
    return last_error;
}
