/*
 * test_tiles.c - hgl_raster_prepared_rect: a triangle drawn tile by tile
 * (the rectangles of any grid, in any order of tiles) leaves the color and
 * depth buffers byte for byte as the same triangle drawn whole, for random
 * triangles (some crossing w = 0, some huge) with the depth test, smooth and
 * flat color, and textures under both perspective hints (the float stage of
 * GL_FASTEST included), on grids of 1x1 to 64x64 pixels that do not line up
 * with the 64-pixel chunks.  And that it draws something: the whole-drawn
 * buffers must change.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "fb/framebuffer.h"
#include "raster/raster.h"

#define FW 300
#define FH 200

static uint64_t rng = 0x2545f4914f6cdd1dull;
static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static uint8_t texels[9][256 * 256 * 4];

static struct hgl_sampler make_sampler(void)
{
    struct hgl_sampler sm;
    memset(&sm, 0, sizeof sm);
    sm.dims = 2;
    sm.base = HGL_BASE_RGBA;
    for (int l = 0; l <= 8; l++) {
        for (size_t i = 0; i < sizeof texels[l]; i++)
            texels[l][i] = (uint8_t)(urand() * 256);
        sm.level[l] = (struct hgl_teximage){256 >> l, 256 >> l, 0, texels[l]};
    }
    sm.base_level = 0;
    sm.max_level = 8;
    sm.min_filter = HGL_FILTER_LINEAR_MIPMAP_LINEAR;
    sm.mag_filter = HGL_FILTER_LINEAR;
    sm.min_lod = -1000.0;
    sm.max_lod = 1000.0;
    sm.pot_repeat = true;
    return sm;
}

static struct hgl_raster_state make_state(const struct hgl_sampler *sm, bool fastest)
{
    struct hgl_raster_state st;
    memset(&st, 0, sizeof st);
    st.sx = FW * 0.5;
    st.sy = FH * 0.5;
    st.ox = FW * 0.5;
    st.oy = FH * 0.5;
    st.depth_scale = 0.5;
    st.depth_offset = 0.5;
    st.clip = (struct hgl_rect){0, 0, FW, FH};
    st.front_is_ccw = true;
    st.depth_test = true;
    st.depth_func = HGL_DEPTH_LESS;
    st.depth_write = true;
    st.color_mask = 15;
    st.sampler = sm;
    st.texenv = HGL_ENV_MODULATE;
    st.tex_fastest = fastest;
    return st;
}

static void random_vertex(struct hgl_rvertex *v, double scale, bool wild)
{
    memset(v, 0, sizeof *v);
    const double w = wild ? urand() * 2.0 - 0.5 : 0.5 + urand();
    v->clip[0] = (float)((urand() * 2 - 1) * scale * w);
    v->clip[1] = (float)((urand() * 2 - 1) * scale * w);
    v->clip[2] = (float)((urand() * 2 - 1) * 0.9 * w);
    v->clip[3] = (float)w;
    for (int k = 0; k < 4; k++)
        v->attr[k] = (float)urand();
    v->attr[4] = (float)(urand() * 4 - 2);
    v->attr[5] = (float)(urand() * 4 - 2);
    v->attr[7] = 1.0f;
}

static void test_tiles_match_whole(void **state)
{
    (void)state;
    static struct hgl_sampler sm;
    sm = make_sampler();
    struct hgl_framebuffer whole, tiled;
    hgl_fb_init(&whole, 24);
    hgl_fb_init(&tiled, 24);
    assert_true(hgl_fb_resize(&whole, FW, FH));
    assert_true(hgl_fb_resize(&tiled, FW, FH));
    const int grids[] = {64, 1, 7, 16, 33, 64, 100};
    long changed = 0;
    for (int round = 0; round < 14; round++) {
        const struct hgl_raster_state st = make_state(round % 7 ? &sm : NULL, round % 2);
        const struct hgl_rect all = {0, 0, FW, FH};
        const uint8_t bg[4] = {10, 20, 30, 40};
        hgl_fb_clear_color(&whole, all, bg, 15);
        hgl_fb_clear_depth(&whole, all, whole.depth_max);
        hgl_fb_clear_color(&tiled, all, bg, 15);
        hgl_fb_clear_depth(&tiled, all, tiled.depth_max);
        const int g = grids[round % 7];
        for (int t = 0; t < 60; t++) {
            struct hgl_rvertex v[3];
            const double scale = t % 10 == 0 ? 20.0 : 0.05 + urand() * 0.6;
            for (int i = 0; i < 3; i++)
                random_vertex(&v[i], scale, t % 7 == 3);
            struct hgl_prepared p;
            if (!hgl_prepare_triangle(&st, &v[0], &v[1], &v[2], &v[t % 3], &p))
                continue;
            hgl_raster_prepared(&st, &whole, &p, 1, 0);
            /* the grid's tiles, bottom-right first */
            for (int y = (FH - 1) / g * g; y >= 0; y -= g)
                for (int x = (FW - 1) / g * g; x >= 0; x -= g)
                    hgl_raster_prepared_rect(&st, &tiled, &p, (struct hgl_rect){x, y, x + g, y + g});
        }
        assert_memory_equal(whole.color, tiled.color, (size_t)FW * FH * 4);
        assert_memory_equal(whole.depth, tiled.depth, (size_t)FW * FH * 4);
        for (size_t i = 0; i < (size_t)FW * FH; i++)
            changed += memcmp(whole.color + 4 * i, bg, 4) != 0;
    }
    print_message("tiles: %ld pixels drawn in all, identical tile by tile\n", changed);
    assert_true(changed > 14L * FW * FH / 4);
    hgl_fb_free(&whole);
    hgl_fb_free(&tiled);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tiles_match_whole),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
