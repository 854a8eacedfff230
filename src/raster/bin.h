/*
 * Screen tiles for a batch of triangles.
 *
 * The framebuffer is cut into tiles of HGL_TILE x HGL_TILE pixels.  A batch
 * of triangles is binned by their boxes: each thread takes a contiguous,
 * ordered share of the batch and lists, for every tile, the triangles of its
 * share whose box meets the tile, in order (a counting sort, with no
 * allocation: a triangle meets at most HGL_TILE_LIST tiles through the lists;
 * one that would meet more goes to its share's list of big triangles, which
 * every tile its box meets reads).  Then the tiles are shared out between
 * the threads, each tile drawn whole by one thread: its triangles are the
 * lists of share 0, then of share 1, ..., each merged with its big list -
 * primitive order.  A tile's depth and color rows stay in cache while every
 * triangle over it is drawn, and which thread draws a tile changes nothing
 * in it (raster.h hgl_raster_prepared_rect).
 */
#ifndef HGL_RASTER_BIN_H
#define HGL_RASTER_BIN_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "fb/framebuffer.h"

#define HGL_TILE 64
#define HGL_TILE_LIST 16 /* tiles a triangle may meet through the lists */
#define HGL_BIN_MAX_SHARES 64

struct hgl_bins {
    size_t cap;            /* triangles a batch may hold */
    int shares;            /* shares (threads) the arrays are made for */
    int shares_used;       /* the current batch's (hgl_bins_begin) */
    int tiles_x, tiles_y;  /* the framebuffer the tiles cover */
    struct hgl_rect *box;  /* [cap]: each triangle's box (empty: nothing to draw) */
    uint32_t *item;        /* [cap * HGL_TILE_LIST]: share k's lists from lo(k) * HGL_TILE_LIST */
    uint32_t *big;         /* [cap]: share k's big triangles from lo(k) */
    uint32_t *start;       /* [shares * (tiles + 1)]: share k's list of tile i is
                              item[start[k][i] .. start[k][i + 1]) */
    size_t nbig[HGL_BIN_MAX_SHARES];
    size_t lo[HGL_BIN_MAX_SHARES + 1]; /* share k: triangles lo[k] .. lo[k + 1] - 1 */
    atomic_int next_tile;  /* the next tile no thread has taken */
};

/* Make the arrays fit a batch of cap triangles in `shares` shares over a
 * width x height framebuffer (kept when they already do); false when out of
 * memory (then the bins are not used). */
bool hgl_bins_prepare(struct hgl_bins *b, size_t cap, int shares, int width, int height);
void hgl_bins_free(struct hgl_bins *b);

/* Start a batch of n triangles in `shares` shares (<= the prepared count). */
void hgl_bins_begin(struct hgl_bins *b, size_t n, int shares);

/* Share k's lists, once box[lo[k] .. lo[k + 1]) are set (by its thread). */
void hgl_bins_fill(struct hgl_bins *b, int k);

static inline int hgl_bins_tiles(const struct hgl_bins *b)
{
    return b->tiles_x * b->tiles_y;
}

/* The rectangle of tile i. */
static inline struct hgl_rect hgl_bins_tile_rect(const struct hgl_bins *b, int i)
{
    const int tx = i % b->tiles_x, ty = i / b->tiles_x;
    return (struct hgl_rect){tx * HGL_TILE, ty * HGL_TILE, (tx + 1) * HGL_TILE, (ty + 1) * HGL_TILE};
}

/* fn(arg, t) for every triangle t whose box meets tile i, in order. */
void hgl_bins_each(const struct hgl_bins *b, int i, void (*fn)(void *arg, size_t t), void *arg);

#endif
