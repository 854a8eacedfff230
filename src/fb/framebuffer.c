/*
 * Framebuffer storage and clears (GL 1.1 spec, 4.2.3 "Clearing the Buffers").
 */
#include "framebuffer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void hgl_fb_want_stencil(struct hgl_framebuffer *fb, int stencil_bits)
{
    fb->stencil_bits = stencil_bits > 0 ? 8 : 0;
}

void hgl_fb_init(struct hgl_framebuffer *fb, int depth_bits)
{
    memset(fb, 0, sizeof *fb);
    fb->depth_bits = depth_bits;
    fb->depth_max = depth_bits >= 32 ? UINT32_MAX
                    : depth_bits > 0 ? (uint32_t)((1ull << depth_bits) - 1u)
                                     : 0;
}

/* Free fb's buffers and per-tile arrays (the pointers are left as they are). */
static void free_storage(const struct hgl_framebuffer *fb)
{
    free(fb->color);
    free(fb->depth);
    free(fb->stencil);
    free(fb->zmax);
    free(fb->zscanned);
    free(fb->pending);
}

bool hgl_fb_resize(struct hgl_framebuffer *fb, int width, int height)
{
    if (width < 1 || height < 1 || width > HGL_MAX_FB_SIZE || height > HGL_MAX_FB_SIZE)
        return false;
    if (width == fb->width && height == fb->height && fb->color)
        return true;
    const size_t n = (size_t)width * (size_t)height;
    const int tx = (width + HGL_TILE_W - 1) / HGL_TILE_W, ty = (height + HGL_TILE_H - 1) / HGL_TILE_H;
    const size_t nt = (size_t)tx * (size_t)ty;
    struct hgl_framebuffer s = *fb; /* (the new storage, fb's settings) */
    s.color = calloc(n, 4);
    s.depth = fb->depth_bits > 0 ? calloc(n, sizeof *s.depth) : NULL;
    s.stencil = fb->stencil_bits > 0 ? calloc(n, 1) : NULL;
    s.zmax = s.depth ? malloc(nt * sizeof *s.zmax) : NULL;
    s.zscanned = s.depth ? malloc(nt) : NULL;
    s.pending = calloc(nt, 1);
    if (!s.color || !s.pending || (fb->depth_bits > 0 && (!s.depth || !s.zmax || !s.zscanned)) ||
        (fb->stencil_bits > 0 && !s.stencil)) {
        free_storage(&s);
        return false;
    }
    if (fb->no_alpha)
        for (size_t i = 0; i < n; i++)
            s.color[4 * i + 3] = 255;
    free_storage(fb);
    s.pend_any = 0;
    s.tiles_x = tx;
    s.tiles_y = ty;
    s.width = width;
    s.height = height;
    *fb = s;
    hgl_fb_hiz_reset(fb);
    return true;
}

void hgl_fb_free(struct hgl_framebuffer *fb)
{
    free_storage(fb);
    fb->color = NULL;
    fb->depth = NULL;
    fb->stencil = NULL;
    fb->zmax = NULL;
    fb->zscanned = NULL;
    fb->pending = NULL;
    fb->pend_any = 0;
    fb->width = fb->height = 0;
}

void hgl_fb_hiz_reset(struct hgl_framebuffer *fb)
{
    if (!fb->zmax)
        return;
    const size_t n = (size_t)fb->tiles_x * (size_t)fb->tiles_y;
    for (size_t i = 0; i < n; i++)
        fb->zmax[i] = fb->depth_max;
    memset(fb->zscanned, 0, n);
}

void hgl_fb_hiz_cleared(struct hgl_framebuffer *fb, struct hgl_rect r, uint32_t value)
{
    if (!fb->zmax || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    for (int ty = r.y0 / HGL_TILE_H; ty * HGL_TILE_H < r.y1; ty++)
        for (int tx = r.x0 / HGL_TILE_W; tx * HGL_TILE_W < r.x1; tx++) {
            const int b = ty * fb->tiles_x + tx;
            const struct hgl_rect t = hgl_fb_tile(fb, b);
            if (r.x0 <= t.x0 && r.y0 <= t.y0 && r.x1 >= t.x1 && r.y1 >= t.y1)
                fb->zmax[b] = value;
            else if (value > fb->zmax[b])
                fb->zmax[b] = value;
            fb->zscanned[b] = 0;
        }
}

/* A clear of rectangle r as runs of pixels: the number of runs (each row
 * of r, or one when r has whole rows: they follow one another), and in *n
 * the pixels of each. */
static int clear_runs(const struct hgl_framebuffer *fb, struct hgl_rect r, size_t *n)
{
    const bool whole = r.x0 == 0 && r.x1 == fb->width;
    *n = whole ? (size_t)(r.y1 - r.y0) * (size_t)fb->width : (size_t)(r.x1 - r.x0);
    return whole ? 1 : r.y1 - r.y0;
}

void hgl_fb_clear_color(struct hgl_framebuffer *fb, struct hgl_rect r, const uint8_t rgba[4],
                        unsigned mask)
{
    if (!fb->color || r.x0 >= r.x1 || r.y0 >= r.y1 || (mask & 15u) == 0)
        return;
    uint8_t keep[4], set[4];
    for (int c = 0; c < 4; c++) {
        keep[c] = (mask >> c) & 1u ? 0x00 : 0xff;
        set[c] = (mask >> c) & 1u ? rgba[c] : 0x00;
    }
    size_t n;
    const int rows = clear_runs(fb, r, &n);
    for (int k = 0; k < rows; k++) {
        uint8_t *p = fb->color + ((size_t)(r.y0 + k) * (size_t)fb->width + (size_t)r.x0) * 4;
        if ((mask & 15u) == 15u) {
            uint32_t v;
            memcpy(&v, rgba, 4);
            if (v == 0u) {
                memset(p, 0, 4 * n);
                continue;
            }
            for (size_t i = 0; i < n; i++)
                memcpy(p + 4 * i, &v, 4);
        } else {
            for (size_t i = 0; i < 4 * n; i++)
                p[i] = (uint8_t)((p[i] & keep[i & 3]) | set[i & 3]);
        }
    }
}

void hgl_fb_clear_depth(struct hgl_framebuffer *fb, struct hgl_rect r, uint32_t value)
{
    if (!fb->depth || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    size_t n;
    const int rows = clear_runs(fb, r, &n);
    for (int k = 0; k < rows; k++) {
        uint32_t *p = fb->depth + (size_t)(r.y0 + k) * (size_t)fb->width + (size_t)r.x0;
        for (size_t i = 0; i < n; i++)
            p[i] = value;
    }
}

void hgl_fb_clear_stencil(struct hgl_framebuffer *fb, struct hgl_rect r, uint8_t value,
                          uint8_t writemask)
{
    if (!fb->stencil || r.x0 >= r.x1 || r.y0 >= r.y1 || writemask == 0)
        return;
    for (int y = r.y0; y < r.y1; y++) {
        uint8_t *p = fb->stencil + (size_t)y * (size_t)fb->width + (size_t)r.x0;
        for (int x = r.x0; x < r.x1; x++, p++)
            *p = (uint8_t)((*p & ~writemask) | (value & writemask));
    }
}

void hgl_fb_defer_clear(struct hgl_framebuffer *fb, unsigned bits, const uint8_t rgba[4],
                        uint32_t z, uint8_t s)
{
    if (!fb->color)
        return;
    if (!fb->depth)
        bits &= ~HGL_PEND_DEPTH;
    if (!fb->stencil)
        bits &= ~HGL_PEND_STENCIL;
    if (bits & HGL_PEND_COLOR)
        memcpy(fb->pend_rgba, rgba, 4);
    if (bits & HGL_PEND_DEPTH)
        fb->pend_z = z;
    if (bits & HGL_PEND_STENCIL)
        fb->pend_s = s;
    const int n = fb->tiles_x * fb->tiles_y;
    for (int b = 0; b < n; b++)
        fb->pending[b] |= (uint8_t)bits;
    fb->pend_any |= bits;
    if (bits & HGL_PEND_DEPTH)
        for (int b = 0; b < n; b++) {
            fb->zmax[b] = z;
            fb->zscanned[b] = 1; /* (the bound is every value: nothing to read) */
        }
}

void hgl_fb_resolve_tile_bits(struct hgl_framebuffer *fb, int b, unsigned bits)
{
    const unsigned p = fb->pending[b] & bits;
    const struct hgl_rect t = hgl_fb_tile(fb, b);
    fb->pending[b] = (uint8_t)(fb->pending[b] & ~p);
    if (p & HGL_PEND_COLOR)
        hgl_fb_clear_color(fb, t, fb->pend_rgba, 15u);
    if (p & HGL_PEND_DEPTH)
        hgl_fb_clear_depth(fb, t, fb->pend_z);
    if (p & HGL_PEND_STENCIL)
        hgl_fb_clear_stencil(fb, t, fb->pend_s, 0xffu);
}

void hgl_fb_resolve(struct hgl_framebuffer *fb, unsigned bits)
{
    if (!(fb->pend_any & bits))
        return;
    for (int b = 0, n = fb->tiles_x * fb->tiles_y; b < n; b++)
        hgl_fb_resolve_tile(fb, b, bits);
    fb->pend_any &= ~bits;
}

void hgl_fb_settle(struct hgl_framebuffer *fb)
{
    if (!fb->pend_any)
        return;
    unsigned any = 0;
    for (int b = 0, n = fb->tiles_x * fb->tiles_y; b < n; b++)
        any |= fb->pending[b];
    fb->pend_any = any;
}
