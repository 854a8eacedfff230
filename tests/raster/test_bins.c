/*
 * test_bins.c - screen tiles for a batch of triangles (src/raster/bin.c)
 * against brute force: for every tile, hgl_bins_each must give exactly the
 * triangles whose box meets the tile's rectangle (counted here by testing
 * every box against every tile), each once, in increasing order; for 1 to
 * 5 shares, framebuffers whose sides are and are not multiples of the
 * tile, empty boxes, boxes over many tiles (the big lists) and boxes of one
 * pixel on tile corners.  Reused bins (a second batch) must not keep
 * anything of the first.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "raster/bin.h"

static uint64_t rng = 88172645463325252ull;
static unsigned rnd(unsigned n)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (unsigned)(rng % n);
}

struct seen {
    size_t count;
    size_t last;
    bool any;
    bool ordered;
    uint8_t *hit; /* per triangle: reported for this tile */
};

static void record(void *arg, size_t t)
{
    struct seen *s = arg;
    if (s->any && t <= s->last)
        s->ordered = false;
    s->any = true;
    s->last = t;
    s->count++;
    s->hit[t]++;
}

static struct hgl_rect random_box(int w, int h)
{
    struct hgl_rect r;
    switch (rnd(6)) {
    case 0: /* empty */
        r.x0 = (int)rnd((unsigned)w);
        r.y0 = (int)rnd((unsigned)h);
        r.x1 = r.x0;
        r.y1 = r.y0 + (int)rnd(3);
        return r;
    case 1: /* big: most of the framebuffer */
        r.x0 = (int)rnd((unsigned)w / 4 + 1);
        r.y0 = (int)rnd((unsigned)h / 4 + 1);
        r.x1 = w - (int)rnd((unsigned)w / 4 + 1);
        r.y1 = h - (int)rnd((unsigned)h / 4 + 1);
        return r;
    case 2: /* one pixel on a tile corner */
        r.x0 = (int)(rnd((unsigned)(w / HGL_TILE) + 1)) * HGL_TILE - (int)rnd(2);
        r.y0 = (int)(rnd((unsigned)(h / HGL_TILE) + 1)) * HGL_TILE - (int)rnd(2);
        r.x0 = r.x0 < 0 ? 0 : (r.x0 >= w ? w - 1 : r.x0);
        r.y0 = r.y0 < 0 ? 0 : (r.y0 >= h ? h - 1 : r.y0);
        r.x1 = r.x0 + 1;
        r.y1 = r.y0 + 1;
        return r;
    default: { /* small to medium */
        const int sw = 1 + (int)rnd(rnd(4) ? 20 : 300), sh = 1 + (int)rnd(rnd(4) ? 20 : 300);
        r.x0 = (int)rnd((unsigned)w);
        r.y0 = (int)rnd((unsigned)h);
        r.x1 = r.x0 + sw > w ? w : r.x0 + sw;
        r.y1 = r.y0 + sh > h ? h : r.y0 + sh;
        return r;
    }
    }
}

static bool meets(struct hgl_rect a, struct hgl_rect b)
{
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

static void test_bins_brute_force(void **state)
{
    (void)state;
    const int sizes[][2] = {{256, 192}, {1024, 768}, {100, 37}, {1, 1}, {65, 129}};
    struct hgl_bins b;
    memset(&b, 0, sizeof b);
    long checked = 0, bigs = 0;
    for (int si = 0; si < 5; si++)
        for (int shares = 1; shares <= 5; shares++)
            for (int batch = 0; batch < 2; batch++) {
                const int w = sizes[si][0], h = sizes[si][1];
                const size_t n = 1 + rnd(3000);
                assert_true(hgl_bins_prepare(&b, 4096, shares, w, h));
                hgl_bins_begin(&b, n, shares);
                for (size_t t = 0; t < n; t++)
                    b.box[t] = random_box(w, h);
                /* the shares in reverse order: each fills alone */
                for (int k = shares - 1; k >= 0; k--)
                    hgl_bins_fill(&b, k);
                for (int k = 0; k < shares; k++)
                    bigs += (long)b.nbig[k];
                uint8_t *hit = calloc(n, 1);
                assert_non_null(hit);
                const int tiles = hgl_bins_tiles(&b);
                assert_int_equal(tiles, ((w + HGL_TILE - 1) / HGL_TILE) * ((h + HGL_TILE - 1) / HGL_TILE));
                for (int i = 0; i < tiles; i++) {
                    memset(hit, 0, n);
                    struct seen s = {0, 0, false, true, hit};
                    hgl_bins_each(&b, i, record, &s);
                    assert_true(s.ordered);
                    const struct hgl_rect tr = hgl_bins_tile_rect(&b, i);
                    size_t want = 0;
                    for (size_t t = 0; t < n; t++) {
                        const struct hgl_rect r = b.box[t];
                        const bool in = r.x0 < r.x1 && r.y0 < r.y1 && meets(r, tr);
                        want += in;
                        assert_int_equal(hit[t], in ? 1 : 0);
                    }
                    assert_int_equal(s.count, want);
                    checked += (long)want;
                }
                free(hit);
            }
    print_message("bins: %ld (triangle, tile) pairs checked, %ld big triangles\n", checked, bigs);
    assert_true(checked > 100000);
    assert_true(bigs > 100);
    assert_false(hgl_bins_prepare(&b, 16, 0, 10, 10));
    hgl_bins_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bins_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
