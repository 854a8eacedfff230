/*
 * test_tiny.c - the small box's stages (kernels.h, hgl_tiny_args: a small
 * triangle's coverage, depth and color over its box at once) draw what the
 * pixel loop's rows draw.
 *
 * Sequences of small smooth triangles, untextured and textured (the float
 * texture stage after the tiny stage's coverage and depth, under each
 * filter), (boxes of one to about six pixels a
 * side, w varying from vertex to vertex, vertices now and then exactly on
 * pixel centres so that some pixel's coverage is in doubt and the rows
 * must decide it), overlapping in a framebuffer of several tiles so that
 * boxes cross tile boundaries and depth values meet, under each depth
 * function with and without depth writes, with a polygon offset at times,
 * onto a deferred clear: drawn with the tiny stage (hgl_raster_tiny_on)
 * and without it, whole (hgl_draw_triangle) and tile by tile as the threads
 * draw (hgl_raster_prepared with one tile's rectangle at a time).  The
 * color and depth buffers must be byte-identical, under each SIMD
 * implementation the CPU has.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raster/kernels.h"
#include "raster/raster.h"
#include "rt_common.h"
#include "rt_rvertex.h"

#define FW (2 * HGL_TILE_W + 9)
#define FH (3 * HGL_TILE_H + 5)
#define NTRIS 1500

struct scene {
    struct hgl_raster_state st;
    struct hgl_rvertex v[NTRIS][3];
};

/* A mipmapped RGBA texture of random texels, 32 x 32 down to 1 x 1, with
 * filter f (the float texture stage's states: power-of-two sides, GL_REPEAT). */
static uint8_t texels[32 * 32 * 4];

static void make_sampler(struct rt_rng *rng, int f, struct hgl_sampler *sm)
{
    for (size_t i = 0; i < sizeof texels; i++)
        texels[i] = (uint8_t)rt_int(rng, 0, 255);
    memset(sm, 0, sizeof *sm);
    sm->dims = 2;
    sm->base = HGL_BASE_RGBA;
    sm->max_level = 5;
    for (int l = 0; l <= 5; l++)
        sm->level[l] = (struct hgl_teximage){32 >> l, 32 >> l, 0, texels};
    sm->min_filter = (enum hgl_filter)f;
    sm->mag_filter = HGL_FILTER_LINEAR;
    sm->min_lod = -1000.0;
    sm->max_lod = 1000.0;
    sm->pot_repeat = true;
}

static void make_scene(struct rt_rng *rng, int it, const struct hgl_sampler *sm, struct scene *s)
{
    s->st = rt_viewport_state(0, 0, FW, FH, FW, FH);
    if (sm) { /* the float texture stage: GL_DONT_CARE's, MODULATE or REPLACE */
        s->st.sampler = sm;
        s->st.texenv = it % 4 == 1 ? HGL_ENV_REPLACE : HGL_ENV_MODULATE;
        s->st.tex_float = true;
    }
    s->st.depth_test = true;
    s->st.depth_func = (enum hgl_depth_func)(it % 8);
    s->st.depth_write = it % 3 != 2;
    s->st.flat = it % 7 == 6; /* (GL_FLAT: never the tiny stage) */
    if (it % 5 == 4) {
        s->st.offset_fill = true;
        s->st.offset_factor = 0.75;
        s->st.offset_units_z = 2e-7;
    }
    for (int t = 0; t < NTRIS; t++) {
        /* around a point near a tile boundary half the time */
        double cx = rt_range(rng, 1, FW - 1), cy = rt_range(rng, 1, FH - 1);
        if (rt_int(rng, 0, 1)) {
            cx = HGL_TILE_W * (double)rt_int(rng, 1, 2) + rt_range(rng, -3, 3);
            cy = HGL_TILE_H * (double)rt_int(rng, 1, 3) + rt_range(rng, -3, 3);
        }
        const double span = rt_range(rng, 0.3, 9.0);
        const float z0 = (float)rt_range(rng, -0.9, 0.9);
        float rgba[3][4];
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 4; k++)
                rgba[i][k] = (float)rt_range(rng, 0, 1);
        if (rt_int(rng, 0, 9) == 0) /* one color: flat, not through the tiny stage */
            memcpy(rgba[1], rgba[0], sizeof rgba[0]), memcpy(rgba[2], rgba[0], sizeof rgba[0]);
        for (int i = 0; i < 3; i++) {
            double X = cx + rt_range(rng, -span / 2, span / 2);
            double Y = cy + rt_range(rng, -span / 2, span / 2);
            double w = rt_int(rng, 0, 2) ? 1.0 : rt_range(rng, 0.5, 4.0);
            if (rt_int(rng, 0, 5) == 0) { /* on a pixel centre, w a power of two: exact */
                X = floor(X) + 0.5;
                Y = floor(Y) + 0.5;
                w = rt_int(rng, 0, 1) ? 1.0 : 2.0;
            }
            const double z = (z0 + rt_range(rng, -0.05, 0.05)) * w;
            rt_rvertex_rgba(&s->v[t][i], (X - s->st.ox) / s->st.sx * w,
                            (Y - s->st.oy) / s->st.sy * w, z, w, rgba[i]);
            /* texture coordinates a few texels apart (s, t, and q = 1) */
            s->v[t][i].attr[4] = (float)(X / 5.0 + rt_range(rng, -0.02, 0.02));
            s->v[t][i].attr[5] = (float)(Y / 7.0 + rt_range(rng, -0.02, 0.02));
            s->v[t][i].attr[7] = 1.0f;
        }
    }
}

/* The scene onto a deferred clear, whole or tile by tile. */
static void draw(const struct scene *s, struct hgl_framebuffer *fb, bool tiles, int *small)
{
    static const uint8_t bg[4] = {10, 20, 30, 40};
    hgl_fb_defer_clear(fb, HGL_PEND_COLOR | HGL_PEND_DEPTH, bg, fb->depth_max / 3u * 2u, 0);
    hgl_fb_hiz_reset(fb);
    for (int t = 0; t < NTRIS; t++) {
        const struct hgl_rvertex *v = s->v[t];
        struct hgl_prepared p;
        if (!hgl_prepare_triangle(&s->st, &v[0], &v[1], &v[2], &v[2], &p))
            continue;
        *small += (p.smooth || s->st.sampler) && p.tri.box.x1 - p.tri.box.x0 <= HGL_TINY_W &&
                  p.tri.box.y1 - p.tri.box.y0 <= HGL_TINY_H;
        if (!tiles) {
            hgl_draw_triangle(&s->st, fb, &v[0], &v[1], &v[2], &v[2]);
            continue;
        }
        for (int y0 = 0; y0 < FH; y0 += HGL_TILE_H)
            for (int x0 = 0; x0 < FW; x0 += HGL_TILE_W)
                hgl_raster_prepared(&s->st, fb, &p,
                                    (struct hgl_rect){x0, y0, x0 + HGL_TILE_W, y0 + HGL_TILE_H});
    }
    hgl_fb_resolve(fb, HGL_PEND_ALL);
}

static void test_tiny_as_rows(void **state)
{
    (void)state;
    static const char *const impls[4] = {"c", "sse2", "avx2", "avx512"};
    struct scene *s = malloc(sizeof *s);
    assert_non_null(s);
    struct hgl_framebuffer fa, fr;
    hgl_fb_init(&fa, 24);
    hgl_fb_init(&fr, 24);
    assert_true(hgl_fb_resize(&fa, FW, FH) && hgl_fb_resize(&fr, FW, FH));
    const size_t cbytes = (size_t)FW * FH * 4, zbytes = (size_t)FW * FH * sizeof(uint32_t);
    int ran = 0, small = 0, differ = 0, changed = 0;
    struct hgl_sampler sm;
    for (int im = 0; im < 4; im++) {
        if (!hgl_kernels_force(impls[im]))
            continue;
        ran++;
        struct rt_rng rng = {0x7171u + (uint64_t)im};
        for (int it = 0; it < 48; it++) {
            /* untextured, then textured under each filter in turn */
            const bool tex = it >= 24;
            if (tex)
                make_sampler(&rng, it % 6, &sm);
            make_scene(&rng, it, tex ? &sm : NULL, s);
            for (int tiles = 0; tiles < 2; tiles++) {
                int n = 0;
                hgl_raster_tiny_on = true;
                draw(s, &fa, tiles, &n);
                hgl_raster_tiny_on = false;
                draw(s, &fr, tiles, &n);
                hgl_raster_tiny_on = true;
                small += n / 2;
                if (memcmp(fa.color, fr.color, cbytes) != 0 || memcmp(fa.depth, fr.depth, zbytes) != 0) {
                    if (differ++ < 5)
                        print_error("%s, scene %d (depth function %d, writes %d%s)%s: the tiny "
                                    "stage draws differently\n",
                                    impls[im], it, (int)s->st.depth_func, s->st.depth_write,
                                    tex ? ", textured" : "", tiles ? ", tile by tile" : "");
                }
                /* (the scene draws something: not all the background) */
                for (size_t i = 0; i < cbytes; i += 4)
                    if (fa.color[i] != 10) {
                        changed++;
                        break;
                    }
            }
        }
    }
    if (!hgl_kernels_force("avx512") && !hgl_kernels_force("avx2") && !hgl_kernels_force("sse2"))
        hgl_kernels_force("c");
    print_message("tiny: %d implementations, %d small smooth boxes drawn\n", ran, small);
    hgl_fb_free(&fa);
    hgl_fb_free(&fr);
    free(s);
    assert_int_equal(differ, 0);
    assert_true(ran >= 1 && small > ran * 48 * 2 * NTRIS / 3 && changed >= ran * 48 * 2 * 3 / 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tiny_as_rows),
    };
    return cmocka_run_group_tests_name("raster_tiny", tests, NULL, NULL);
}
