/*
 * test_hierarchy.c - the screen tiles and blocks that the rasterizer
 * rejects or accepts whole, against a per-pixel reference.
 *
 * Large triangles on a framebuffer of several tiles across and down, so
 * that tiles and blocks lie wholly inside, wholly outside and across each
 * edge; with vertices behind the eye (w < 0), with depths beyond the near
 * and far planes, and with user clip planes, so that the plane tests are
 * decided for whole tiles too.  Each triangle is drawn twice: whole
 * (hgl_draw_triangle: its box walked tile by tile, neighbours merged) and
 * tile by tile as the threads draw it (hgl_raster_prepared with one tile's
 * rectangle at a time, in a scrambled order).  Both images must be the
 * same, and equal to the reference.
 *
 * Reference, in long double from the float clip coordinates: pixel centre
 * p is covered when it is sum a_i V_i with every a_i > 0 for the folded
 * vertices V_i = (x sx + w ox, y sy + w oy, w), that is when every edge
 * function (V_i+1 x V_i+2) . p has the sign of det(V) (which puts the
 * point in front of the eye), and when the clip-space point sum a_i v_i
 * satisfies -w <= z <= w and every user plane.  Pixels within TOL pixels of
 * an edge's or a plane's line in the window are not judged.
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

#include "raster/raster.h"
#include "rt_common.h"
#include "rt_rvertex.h"

typedef long double ld;

#define FW (2 * HGL_TILE_W + 45)
#define FH (5 * HGL_TILE_H + 7)
#define TOL 1e-6L /* pixels */

static struct hgl_raster_state make_state(struct rt_rng *rng, bool offset_viewport)
{
    int vx = 0, vy = 0, vw = FW, vh = FH;
    if (offset_viewport) {
        vx = (int)rt_int(rng, -40, 40);
        vy = (int)rt_int(rng, -20, 20);
        vw = (int)rt_int(rng, FW / 2, FW + 40);
        vh = (int)rt_int(rng, FH / 2, FH + 20);
    }
    struct hgl_raster_state st = rt_viewport_state(vx, vy, vw, vh, FW, FH);
    st.flat = true;
    return st;
}

/* +1 covered, -1 not, 0 too close to a line to judge. */
static int reference(const struct hgl_raster_state *st, const struct hgl_rvertex v[3], ld px,
                     ld py)
{
    ld V[3][3];
    for (int i = 0; i < 3; i++) {
        const ld w = v[i].clip[3];
        V[i][0] = (ld)v[i].clip[0] * st->sx + w * st->ox;
        V[i][1] = (ld)v[i].clip[1] * st->sy + w * st->oy;
        V[i][2] = w;
    }
    ld e[3][3], E[3];
    for (int i = 0; i < 3; i++) {
        const ld *a = V[(i + 1) % 3], *b = V[(i + 2) % 3];
        e[i][0] = a[1] * b[2] - a[2] * b[1];
        e[i][1] = a[2] * b[0] - a[0] * b[2];
        e[i][2] = a[0] * b[1] - a[1] * b[0];
        E[i] = e[i][0] * px + e[i][1] * py + e[i][2];
    }
    const ld det = V[0][0] * e[0][0] + V[0][1] * e[0][1] + V[0][2] * e[0][2];
    if (det == 0)
        return -1;
    const ld s = det > 0 ? 1 : -1;
    int res = 1;
    for (int i = 0; i < 3; i++) {
        const ld d = s * E[i] / hypotl(e[i][0], e[i][1]);
        if (d < -TOL)
            return -1;
        if (d <= TOL)
            res = 0;
    }
    if (res == 0)
        return 0;
    /* the planes: f . v_i at the vertices, sum (f . v_i) E_i over the window */
    ld planes[2 + HGL_MAX_CLIP_PLANES][4] = {{0, 0, 1, 1}, {0, 0, -1, 1}};
    int np = 2;
    for (int k = 0; k < st->nclip; k++, np++)
        for (int c = 0; c < 4; c++)
            planes[np][c] = st->clip_plane[k][c];
    for (int k = 0; k < np; k++) {
        ld A = 0, B = 0, P = 0;
        for (int i = 0; i < 3; i++) {
            ld f = 0;
            for (int c = 0; c < 4; c++)
                f += planes[k][c] * v[i].clip[c];
            A += f * e[i][0];
            B += f * e[i][1];
            P += f * E[i];
        }
        const ld d = s * P / hypotl(A, B);
        if (d < -TOL)
            return -1;
        if (d <= TOL)
            res = 0;
    }
    return res;
}

struct stats {
    long judged, skipped, missing, extra, outside, tile_diff, tris;
};

/* A test's framebuffer, the image of each triangle drawn whole, its
 * random numbers and its counts. */
struct fixture {
    struct hgl_framebuffer fb;
    uint8_t *whole;
    struct rt_rng rng;
    struct stats s;
};

static void fixture_open(struct fixture *f, uint64_t seed)
{
    memset(f, 0, sizeof *f);
    hgl_fb_init(&f->fb, 0);
    assert_true(hgl_fb_resize(&f->fb, FW, FH));
    f->whole = malloc((size_t)FW * FH * 4);
    assert_non_null(f->whole);
    f->rng.s = seed;
}

static void fixture_close(struct fixture *f)
{
    free(f->whole);
    hgl_fb_free(&f->fb);
}

static void run_one(const struct hgl_raster_state *st, struct fixture *f,
                    const struct hgl_rvertex v[3])
{
    struct hgl_framebuffer *fb = &f->fb;
    uint8_t *whole = f->whole;
    struct stats *s = &f->s;
    const size_t bytes = (size_t)FW * FH * 4;
    memset(fb->color, 0, bytes);
    hgl_draw_triangle(st, fb, &v[0], &v[1], &v[2], &v[0]);
    memcpy(whole, fb->color, bytes);
    /* tile by tile, in a scrambled order */
    memset(fb->color, 0, bytes);
    struct hgl_prepared p;
    if (hgl_prepare_triangle(st, &v[0], &v[1], &v[2], &v[0], &p)) {
        const int tw = (FW + HGL_TILE_W - 1) / HGL_TILE_W, th = (FH + HGL_TILE_H - 1) / HGL_TILE_H;
        const int n = tw * th, step = 7; /* (n is not a multiple of 7 here) */
        const int first = (int)rt_int(&f->rng, 0, n - 1);
        for (int k = 0; k < n; k++) {
            const int b = (first + k * step) % n;
            const int x0 = b % tw * HGL_TILE_W, y0 = b / tw * HGL_TILE_H;
            hgl_raster_prepared(st, fb, &p,
                                (struct hgl_rect){x0, y0, x0 + HGL_TILE_W, y0 + HGL_TILE_H});
        }
    }
    s->tile_diff += memcmp(whole, fb->color, bytes) != 0;
    s->tris++;
    for (int y = 0; y < FH; y++)
        for (int x = 0; x < FW; x++) {
            const bool drawn = whole[((size_t)y * FW + x) * 4 + 3] != 0;
            if (x < st->clip.x0 || x >= st->clip.x1 || y < st->clip.y0 || y >= st->clip.y1) {
                s->outside += drawn;
                continue;
            }
            const int c = reference(st, v, x + 0.5L, y + 0.5L);
            if (c == 0) {
                s->skipped++;
                continue;
            }
            s->judged++;
            s->missing += c > 0 && !drawn;
            s->extra += c < 0 && drawn;
        }
}

static void check(const struct stats *s, const char *what)
{
    print_message("%s: %ld triangles, %ld pixels judged, %ld within %.0Le px of a line\n", what,
                  s->tris, s->judged, s->skipped, TOL);
    if (s->missing || s->extra || s->outside || s->tile_diff)
        fail_msg("%s: %ld covered pixels missing, %ld uncovered drawn, %ld written outside the "
                 "viewport, %ld triangles drawn differently tile by tile",
                 what, s->missing, s->extra, s->outside, s->tile_diff);
}

enum kind { IN_FRONT, BEHIND_EYE, DEPTH_PLANES, USER_PLANES };

static void run_kind(enum kind kind, int count, uint64_t seed, const char *what)
{
    struct fixture f;
    fixture_open(&f, seed);
    struct rt_rng *rng = &f.rng;
    for (int n = 0; n < count; n++) {
        struct hgl_raster_state st = make_state(rng, n % 3 == 2);
        struct hgl_rvertex v[3];
        /* large: each vertex anywhere in twice the view, so the triangle
         * covers many tiles wholly and cuts many */
        for (int i = 0; i < 3; i++) {
            double w = n % 2 ? pow(10.0, rt_range(rng, -1, 1)) : 1.0;
            double z = rt_range(rng, -0.9, 0.9);
            if (kind == BEHIND_EYE && i < 1 + n % 2)
                w = -pow(10.0, rt_range(rng, -1, 1));
            if (kind == DEPTH_PLANES && i == n % 3)
                z = n % 2 ? rt_range(rng, -4, -1.05) : rt_range(rng, 1.05, 4);
            rt_rvertex(&v[i], rt_range(rng, -2, 2) * w, rt_range(rng, -2, 2) * w, z * w, w);
        }
        if (kind == USER_PLANES) {
            st.nclip = 1 + n % 2;
            for (int k = 0; k < st.nclip; k++) {
                const double a = rt_range(rng, 0, 6.283185307179586);
                st.clip_plane[k][0] = cos(a);
                st.clip_plane[k][1] = sin(a);
                st.clip_plane[k][2] = rt_range(rng, -0.3, 0.3);
                st.clip_plane[k][3] = rt_range(rng, -0.5, 0.5);
            }
        }
        run_one(&st, &f, v);
    }
    fixture_close(&f);
    check(&f.s, what);
}

static void test_in_front(void **state)
{
    (void)state;
    run_kind(IN_FRONT, 80, 0x7e57001, "in front of the eye");
}

static void test_behind_eye(void **state)
{
    (void)state;
    run_kind(BEHIND_EYE, 80, 0x7e57002, "vertices behind the eye");
}

static void test_depth_planes(void **state)
{
    (void)state;
    run_kind(DEPTH_PLANES, 80, 0x7e57003, "cut by the near or far plane");
}

static void test_user_planes(void **state)
{
    (void)state;
    run_kind(USER_PLANES, 80, 0x7e57004, "cut by user clip planes");
}

/* A triangle much larger than the framebuffer, all of whose tiles lie
 * inside it, and a rectangle whose sides run along tile boundaries (pixel
 * centres are never on them), as two triangles. */
static void test_whole_tiles(void **state)
{
    (void)state;
    struct fixture f;
    fixture_open(&f, 0x7e57005);
    struct hgl_raster_state st = make_state(&f.rng, false);
    struct hgl_rvertex v[3];
    rt_rvertex(&v[0], -5, -5, 0, 1);
    rt_rvertex(&v[1], 15, -5, 0, 1);
    rt_rvertex(&v[2], -5, 15, 0, 1);
    run_one(&st, &f, v);
    for (size_t i = 0; i < (size_t)FW * FH; i++)
        assert_int_equal(f.whole[4 * i + 3], 255); /* every pixel */
    /* the rectangle [HGL_TILE_W, 2 HGL_TILE_W) x [HGL_TILE_H, FH), as two
     * triangles in window coordinates, edges on tile boundaries */
    const double X0 = HGL_TILE_W, X1 = 2 * HGL_TILE_W, Y0 = HGL_TILE_H, Y1 = FH;
    const double px[4] = {X0, X1, X1, X0}, py[4] = {Y0, Y0, Y1, Y1};
    double cx[4], cy[4];
    for (int i = 0; i < 4; i++) {
        cx[i] = (px[i] - st.ox) / st.sx;
        cy[i] = (py[i] - st.oy) / st.sy;
    }
    for (int half = 0; half < 2; half++) {
        const int k[3] = {0, half ? 2 : 1, half ? 3 : 2};
        for (int i = 0; i < 3; i++)
            rt_rvertex(&v[i], cx[k[i]], cy[k[i]], 0, 1);
        run_one(&st, &f, v);
    }
    fixture_close(&f);
    check(&f.s, "whole tiles");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_in_front),     cmocka_unit_test(test_behind_eye),
        cmocka_unit_test(test_depth_planes), cmocka_unit_test(test_user_planes),
        cmocka_unit_test(test_whole_tiles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
