/*
 * Screen tiles for a batch of triangles (bin.h).
 */
#include "bin.h"

#include <stdlib.h>
#include <string.h>

bool hgl_bins_prepare(struct hgl_bins *b, size_t cap, int shares, int width, int height)
{
    if (shares < 1 || shares > HGL_BIN_MAX_SHARES || width < 1 || height < 1)
        return false;
    const int tx = (width + HGL_TILE - 1) / HGL_TILE, ty = (height + HGL_TILE - 1) / HGL_TILE;
    if (b->box && b->cap >= cap && b->shares >= shares && b->tiles_x == tx && b->tiles_y == ty)
        return true;
    hgl_bins_free(b);
    const size_t tiles = (size_t)tx * (size_t)ty;
    b->box = malloc(cap * sizeof *b->box);
    b->item = malloc(cap * HGL_TILE_LIST * sizeof *b->item);
    b->big = malloc(cap * sizeof *b->big);
    b->start = malloc((size_t)shares * (tiles + 1) * sizeof *b->start);
    if (!b->box || !b->item || !b->big || !b->start) {
        hgl_bins_free(b);
        return false;
    }
    b->cap = cap;
    b->shares = shares;
    b->tiles_x = tx;
    b->tiles_y = ty;
    return true;
}

void hgl_bins_free(struct hgl_bins *b)
{
    free(b->box);
    free(b->item);
    free(b->big);
    free(b->start);
    b->box = NULL;
    b->item = b->big = b->start = NULL;
    b->cap = 0;
    b->shares = 0;
    b->tiles_x = b->tiles_y = 0;
}

void hgl_bins_begin(struct hgl_bins *b, size_t n, int shares)
{
    for (int k = 0; k <= shares; k++)
        b->lo[k] = n * (size_t)k / (size_t)shares;
    for (int k = 0; k < shares; k++)
        b->nbig[k] = 0;
    b->shares_used = shares;
    atomic_store_explicit(&b->next_tile, 0, memory_order_relaxed);
}

/* The tiles box r meets: columns tx0..tx1, rows ty0..ty1. */
static void tile_span(const struct hgl_rect r, int *tx0, int *tx1, int *ty0, int *ty1)
{
    *tx0 = r.x0 / HGL_TILE;
    *tx1 = (r.x1 - 1) / HGL_TILE;
    *ty0 = r.y0 / HGL_TILE;
    *ty1 = (r.y1 - 1) / HGL_TILE;
}

void hgl_bins_fill(struct hgl_bins *b, int k)
{
    const int tiles = hgl_bins_tiles(b);
    uint32_t *st = b->start + (size_t)k * (size_t)(tiles + 1);
    uint32_t *item = b->item + b->lo[k] * HGL_TILE_LIST;
    memset(st, 0, (size_t)(tiles + 1) * sizeof *st);
    size_t nbig = 0;
    /* count each tile's triangles in st[tile + 1]; big ones aside */
    for (size_t t = b->lo[k]; t < b->lo[k + 1]; t++) {
        const struct hgl_rect r = b->box[t];
        if (r.x0 >= r.x1 || r.y0 >= r.y1)
            continue;
        int tx0, tx1, ty0, ty1;
        tile_span(r, &tx0, &tx1, &ty0, &ty1);
        if ((tx1 - tx0 + 1) * (ty1 - ty0 + 1) > HGL_TILE_LIST) {
            b->big[b->lo[k] + nbig++] = (uint32_t)t;
            continue;
        }
        for (int ty = ty0; ty <= ty1; ty++)
            for (int tx = tx0; tx <= tx1; tx++)
                st[ty * b->tiles_x + tx + 1]++;
    }
    b->nbig[k] = nbig;
    /* st[i] = where tile i's list starts; fill, moving st[i] to its end */
    for (int i = 0; i < tiles; i++)
        st[i + 1] += st[i];
    for (size_t t = b->lo[k]; t < b->lo[k + 1]; t++) {
        const struct hgl_rect r = b->box[t];
        if (r.x0 >= r.x1 || r.y0 >= r.y1)
            continue;
        int tx0, tx1, ty0, ty1;
        tile_span(r, &tx0, &tx1, &ty0, &ty1);
        if ((tx1 - tx0 + 1) * (ty1 - ty0 + 1) > HGL_TILE_LIST)
            continue;
        for (int ty = ty0; ty <= ty1; ty++)
            for (int tx = tx0; tx <= tx1; tx++)
                item[st[ty * b->tiles_x + tx]++] = (uint32_t)t;
    }
    /* now st[i] is the end of tile i's list: shift back to starts */
    memmove(st + 1, st, (size_t)tiles * sizeof *st);
    st[0] = 0;
}

static bool meets(const struct hgl_rect a, const struct hgl_rect b)
{
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

void hgl_bins_each(const struct hgl_bins *b, int i, void (*fn)(void *arg, size_t t), void *arg)
{
    const int tiles = hgl_bins_tiles(b);
    const struct hgl_rect tile = hgl_bins_tile_rect(b, i);
    for (int k = 0; k < b->shares_used; k++) {
        const uint32_t *st = b->start + (size_t)k * (size_t)(tiles + 1);
        const uint32_t *item = b->item + b->lo[k] * HGL_TILE_LIST;
        const uint32_t *big = b->big + b->lo[k];
        size_t a = st[i], ae = st[i + 1], g = 0, ge = b->nbig[k];
        /* the two ordered lists merged: primitive order */
        while (a < ae || g < ge) {
            if (g < ge && (a >= ae || big[g] < item[a])) {
                const uint32_t t = big[g++];
                if (meets(b->box[t], tile))
                    fn(arg, t);
            } else {
                fn(arg, item[a++]);
            }
        }
    }
}
