/*
 * test_coverage_internal.c - coverage of hgl_draw_triangle on a struct
 * hgl_framebuffer for triangles that are NOT on a grid: arbitrary float clip
 * coordinates, all w > 0 with random per-vertex w (perspective), random
 * viewports (offset, partly outside the framebuffer, non-square).
 *
 * Reference: the window-space triangle, computed in long double from the
 * float clip coordinates (x*sx + w*ox)/w, and a point-in-triangle test
 * with the signed distance of each pixel centre to each edge.  Pixels
 * within 1e-7 pixel of an edge are not judged; every other pixel inside the
 * viewport must be drawn exactly when it is inside, and no pixel outside the
 * viewport may ever be written.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "raster/raster.h"
#include "rt_common.h"
#include "rt_rvertex.h"

typedef long double ld;

#define FW 80
#define FH 48
#define EDGE_TOL 1e-7L /* pixels */

static struct hgl_raster_state make_state(int vx, int vy, int vw, int vh)
{
    return rt_viewport_state(vx, vy, vw, vh, FW, FH);
}

/* +1 inside, -1 outside, 0 within EDGE_TOL of an edge. */
static int classify(const ld q[3][2], ld px, ld py)
{
    ld area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
    ld s = area > 0 ? 1 : -1;
    int res = 1;
    for (int i = 0; i < 3; i++) {
        const ld *a = q[i], *b = q[(i + 1) % 3];
        ld len = sqrtl((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
        ld d = s * ((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])) / len;
        if (d < -EDGE_TOL)
            return -1;
        if (d <= EDGE_TOL)
            res = 0;
    }
    return res;
}

struct stats {
    long missing, extra, outside_vp, wrong_color, judged, skipped, tris;
};

/* Draw v into a cleared fb and compare with the reference. */
static void run_one(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                    const struct hgl_rvertex v[3], bool flat, struct stats *s)
{
    memset(fb->color, 0, (size_t)FW * FH * 4);
    struct hgl_raster_state st2 = *st;
    st2.flat = flat;
    hgl_draw_triangle(&st2, fb, &v[0], &v[1], &v[2], &v[2]);
    ld q[3][2];
    for (int i = 0; i < 3; i++) {
        ld w = v[i].clip[3];
        q[i][0] = ((ld)v[i].clip[0] * st->sx + w * st->ox) / w;
        q[i][1] = ((ld)v[i].clip[1] * st->sy + w * st->oy) / w;
    }
    ld area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
    s->tris++;
    for (int y = 0; y < FH; y++)
        for (int x = 0; x < FW; x++) {
            const uint8_t *p = fb->color + ((size_t)y * FW + x) * 4;
            bool drawn = p[3] != 0;
            bool in_vp = x >= st->clip.x0 && x < st->clip.x1 && y >= st->clip.y0 && y < st->clip.y1;
            if (!in_vp) {
                s->outside_vp += drawn;
                continue;
            }
            int c = area == 0 ? -1 : classify(q, x + 0.5L, y + 0.5L);
            if (c == 0) {
                s->skipped++;
                continue;
            }
            s->judged++;
            if (c > 0 && !drawn)
                s->missing++;
            if (c < 0 && drawn)
                s->extra++;
            if (drawn && flat && memcmp(p, (const uint8_t[]){255, 128, 0, 255}, 4) != 0)
                s->wrong_color++;
        }
}

static void check(const struct stats *s, const char *what)
{
    print_message("%s: %ld triangles, %ld pixels judged, %ld within %.0Le px of an edge\n", what,
                  s->tris, s->judged, s->skipped, EDGE_TOL);
    if (s->missing || s->extra || s->outside_vp || s->wrong_color)
        fail_msg("%s: %ld inside pixels missing, %ld outside drawn, %ld written outside the "
                 "viewport, %ld flat colors wrong",
                 what, s->missing, s->extra, s->outside_vp, s->wrong_color);
}

static void test_random_float_triangles(void **state)
{
    (void)state;
    struct hgl_framebuffer fb;
    hgl_fb_init(&fb, 0);
    assert_true(hgl_fb_resize(&fb, FW, FH));
    struct rt_rng rng = {0xc0fe1001};
    struct stats s;
    memset(&s, 0, sizeof s);
    const float col[3][4] = {{1, 0.5f, 0, 1}, {1, 0.5f, 0, 1}, {1, 0.5f, 0, 1}};
    const float smooth[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    for (int n = 0; n < 4000; n++) {
        struct hgl_raster_state st;
        if (n % 2 == 0)
            st = make_state(0, 0, FW, FH);
        else
            st = make_state((int)rt_int(&rng, -30, 60), (int)rt_int(&rng, -20, 40),
                            (int)rt_int(&rng, 1, 100), (int)rt_int(&rng, 1, 70));
        if (st.clip.x0 >= st.clip.x1 || st.clip.y0 >= st.clip.y1)
            st = make_state(3, 5, 17, 29);
        struct hgl_rvertex v[3];
        double scale = n % 4 == 0 ? 0.05 : n % 4 == 1 ? 0.3 : n % 4 == 2 ? 1.2 : 20;
        double cx = rt_range(&rng, -1, 1), cy = rt_range(&rng, -1, 1);
        for (int i = 0; i < 3; i++) {
            double w = n % 3 == 0 ? 1.0 : pow(10.0, rt_range(&rng, -2, 2));
            double x = cx + rt_range(&rng, -scale, scale), y = cy + rt_range(&rng, -scale, scale);
            rt_rvertex_rgba(&v[i], x * w, y * w, rt_range(&rng, -1, 1) * w, w,
                       n % 2 ? col[i] : smooth[i]);
        }
        if (n % 5 == 0) { /* sliver */
            double t = rt_range(&rng, 0.1, 0.9), eps = pow(10.0, rt_range(&rng, -4, -1));
            for (int k = 0; k < 2; k++) {
                float a = v[0].clip[k] / v[0].clip[3], b = v[1].clip[k] / v[1].clip[3];
                v[2].clip[k] = (float)((a + t * (b - a) + (k ? eps : -eps)) * v[2].clip[3]);
            }
        }
        run_one(&st, &fb, v, n % 2 == 1, &s);
    }
    hgl_fb_free(&fb);
    check(&s, "float triangles");
}

/* Integer window coordinates with per-vertex w = 2^k, k in [-20, 20]: the
 * window positions are exact whatever w is, so the perspective scaling of
 * the homogeneous coordinates must not move any edge.  Pixel centres are
 * never on these edges' lattice points, but can lie on an edge; those are
 * skipped by the tolerance.  Depth testing (GL_ALWAYS) takes the depth path. */
static void test_scaled_w_exact(void **state)
{
    (void)state;
    struct hgl_framebuffer fb;
    hgl_fb_init(&fb, 24);
    assert_true(hgl_fb_resize(&fb, FW, FH));
    struct rt_rng rng = {0xc0fe1002};
    struct stats s;
    memset(&s, 0, sizeof s);
    const float c[4] = {1, 0.5f, 0, 1};
    struct hgl_raster_state st = make_state(0, 0, FW, FH);
    st.depth_test = true;
    st.depth_func = HGL_DEPTH_ALWAYS;
    for (int n = 0; n < 1500; n++) {
        struct hgl_rvertex v[3];
        for (int i = 0; i < 3; i++) {
            double w = ldexp(1.0, (int)rt_int(&rng, -20, 20));
            double X = (double)rt_int(&rng, -10, FW + 10), Y = (double)rt_int(&rng, -10, FH + 10);
            rt_rvertex_rgba(&v[i], (X - st.ox) / st.sx * w, (Y - st.oy) / st.sy * w, 0, w, c);
        }
        run_one(&st, &fb, v, true, &s);
    }
    hgl_fb_free(&fb);
    check(&s, "integer window coordinates, w = 2^k");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_float_triangles),
        cmocka_unit_test(test_scaled_w_exact),
    };
    return cmocka_run_group_tests_name("raster_coverage_internal", tests, NULL, NULL);
}
