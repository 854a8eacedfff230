/*
 * Framebuffer storage: the color and depth buffers a context renders into.
 *
 * Rows are stored bottom row first, as GL numbers window rows.  Color is
 * RGBA with 8 bits a channel, bytes in memory in the order R, G, B, A.
 * Depth is one uint32_t a pixel holding the window depth scaled to
 * 2^depth_bits - 1 (GL 1.1 spec 2.10.1: z_w * (2^m - 1), rounded to nearest).
 */
#ifndef HGL_FB_FRAMEBUFFER_H
#define HGL_FB_FRAMEBUFFER_H

#include <stdbool.h>
#include <stdint.h>

#define HGL_MAX_FB_SIZE 16384 /* OSMESA_MAX_WIDTH/HEIGHT and GL_MAX_VIEWPORT_DIMS */

/* The screen tiles (raster.h): the threads' share of the screen, and the
 * hierarchical depth's unit (zmax below). */
#define HGL_TILE_W 256
#define HGL_TILE_H 16

struct hgl_framebuffer {
    int width, height;  /* 0 x 0 until storage is attached */
    uint8_t *color;     /* width * height * 4 bytes */
    uint32_t *depth;    /* width * height values, or NULL without a depth buffer */
    int depth_bits;     /* 0, 16, 24 or 32 */
    uint32_t depth_max; /* 2^depth_bits - 1 */
    uint8_t *stencil;   /* width * height 8-bit values, or NULL without stencil */
    int stencil_bits;   /* 0 or 8 */
    bool no_alpha;      /* no alpha buffer: alpha stays 255, reads back as 1 */
    /* Hierarchical depth: for each screen tile (tiles_x across, row by row
     * of tiles), a value no smaller than any depth value in it; NULL
     * without a depth buffer.  Every write keeps that so: a clear sets it
     * (hgl_fb_hiz_cleared); under the tests LESS, LEQUAL, EQUAL and NEVER
     * no write raises a value; before a draw under the others (which can),
     * hgl_fb_hiz_reset; and a triangle lowers a tile's value only where it
     * certainly writes every pixel of the tile (tri.c). */
    uint32_t *zmax;
    uint8_t *zscanned;  /* per tile: zmax was read off the buffer (tri.c), and
                           no part drawn there has written depth values since */
    int tiles_x, tiles_y;
    bool hiz_off;       /* the application may write the depth buffer itself
                           (OSMesaGetDepthBuffer): zmax is never used */
    /* Deferred clears.  A clear of a whole buffer (every pixel, every
     * channel or bit) writes nothing: it marks every tile pending for that
     * buffer (HGL_PEND_*) with the value in pend_*.  A pending tile's
     * pixels of that buffer hold the value, whatever its memory holds, and
     * are written when something first needs them: the thread drawing a
     * triangle into the tile (tri.c), which skips the color where the
     * triangle overwrites every pixel of the tile; and, for the whole
     * framebuffer, any other reader or writer (hgl_fb_resolve). */
    uint8_t *pending;   /* per tile */
    unsigned pend_any;  /* HGL_PEND_* some tile may have */
    uint8_t pend_rgba[4];
    uint32_t pend_z;
    uint8_t pend_s;
    bool defer_off;     /* every clear is written at once */
};

#define HGL_PEND_COLOR 1u
#define HGL_PEND_DEPTH 2u
#define HGL_PEND_STENCIL 4u
#define HGL_PEND_ALL 7u

/* A pixel rectangle [x0, x1) x [y0, y1). */
struct hgl_rect {
    int x0, y0, x1, y1;
};

/* Tile b's pixels, as far as they are in the framebuffer. */
static inline struct hgl_rect hgl_fb_tile(const struct hgl_framebuffer *fb, int b)
{
    const int x0 = b % fb->tiles_x * HGL_TILE_W, y0 = b / fb->tiles_x * HGL_TILE_H;
    return (struct hgl_rect){x0, y0, x0 + HGL_TILE_W < fb->width ? x0 + HGL_TILE_W : fb->width,
                             y0 + HGL_TILE_H < fb->height ? y0 + HGL_TILE_H : fb->height};
}

/* Every tile's zmax to the largest depth value: true whatever the buffer
 * holds. */
void hgl_fb_hiz_reset(struct hgl_framebuffer *fb);
/* The depth buffer's rectangle r (inside the framebuffer) was set to
 * value: the tiles inside r hold only value, the others it among theirs. */
void hgl_fb_hiz_cleared(struct hgl_framebuffer *fb, struct hgl_rect r, uint32_t value);

/* Mark every tile pending for the buffers in bits (HGL_PEND_*), with the
 * values rgba, z and s for those; for the depth buffer, also its tiles'
 * bounds (exact: z is every value). */
void hgl_fb_defer_clear(struct hgl_framebuffer *fb, unsigned bits, const uint8_t rgba[4],
                        uint32_t z, uint8_t s);
/* Write tile b's pending buffers among bits, and drop them from its
 * pending set. */
void hgl_fb_resolve_tile_bits(struct hgl_framebuffer *fb, int b, unsigned bits);
static inline void hgl_fb_resolve_tile(struct hgl_framebuffer *fb, int b, unsigned bits)
{
    if (fb->pending[b] & bits)
        hgl_fb_resolve_tile_bits(fb, b, bits);
}
/* The same for every tile: afterwards no tile is pending for bits. */
void hgl_fb_resolve(struct hgl_framebuffer *fb, unsigned bits);
/* pend_any made exact again (the rasterizer's threads resolve tiles but
 * leave it as it is): between draws, with no thread drawing. */
void hgl_fb_settle(struct hgl_framebuffer *fb);

/* An empty framebuffer with a depth buffer of depth_bits (0: none) and no
 * stencil buffer; hgl_fb_want_stencil before the first resize adds one. */
void hgl_fb_init(struct hgl_framebuffer *fb, int depth_bits);
void hgl_fb_want_stencil(struct hgl_framebuffer *fb, int stencil_bits);
/* (Re)allocate storage for width x height; contents are undefined after a
 * size change.  Returns false (and leaves fb unchanged) on allocation
 * failure or a size outside 1..HGL_MAX_FB_SIZE. */
bool hgl_fb_resize(struct hgl_framebuffer *fb, int width, int height);
void hgl_fb_free(struct hgl_framebuffer *fb);

/* Clear the color buffer inside r: channels whose bit (1 R, 2 G, 4 B, 8 A)
 * is set in mask get rgba[c]. */
void hgl_fb_clear_color(struct hgl_framebuffer *fb, struct hgl_rect r, const uint8_t rgba[4],
                        unsigned mask);
void hgl_fb_clear_depth(struct hgl_framebuffer *fb, struct hgl_rect r, uint32_t value);
/* Clear the stencil buffer inside r: the bits of writemask get value's. */
void hgl_fb_clear_stencil(struct hgl_framebuffer *fb, struct hgl_rect r, uint8_t value,
                          uint8_t writemask);

/* The depth value max * d (max = 2^bits - 1, dmax the same as a double), d
 * clamped to [0, 1], rounded to nearest (the truncation of a positive value
 * + 0.5 is its floor); also the pixel loop's depth stage's
 * (raster/kern_ref.h, with dmax found once per triangle). */
static inline uint32_t hgl_depth_stored(double d, uint32_t max, double dmax)
{
    if (!(d > 0.0)) /* also NaN */
        return 0;
    if (d >= 1.0)
        return max;
    return (uint32_t)(d * dmax + 0.5);
}

/* The same for fb's depth buffer. */
static inline uint32_t hgl_fb_depth_value(const struct hgl_framebuffer *fb, double d)
{
    return hgl_depth_stored(d, fb->depth_max, (double)fb->depth_max);
}

#endif
