/*
 * test_simd.c - hgl's images do not depend on which SIMD implementation of
 * the pixel loop's stages runs (src/raster/kernels.h).
 *
 *  - kernel by kernel: each implementation the CPU can run against the
 *    plain C one, on random rows and on special values (NaN and infinite
 *    edge coefficients, depths at and beyond 0 and 1, every depth function,
 *    16- to 31-bit depth ranges, stored depths with the top bit set, colors
 *    outside [0, 1]); and the plain C kernels against decisions computed
 *    here from the formulas of kernels.h (long double for the edge values
 *    away from the band and for bilinear filtering, exact integer
 *    comparisons for depth); the texture filters on random levels and
 *    coordinates (huge, infinite and NaN ones too);
 *  - whole scenes through the GL API (smooth and flat triangles, textures
 *    with both perspective hints, every depth function, a reversed depth
 *    range, polygon offset, stencil, blending, alpha test, fog, color
 *    masks, user clip planes, triangles crossing w = 0, stacked full-screen
 *    quads, 16-, 24- and 32-bit depth buffers) rendered with each
 *    implementation forced, at 1, 2 and 3 threads: color and depth buffers
 *    byte for byte equal to the plain C path's at 1 thread, and each scene
 *    draws a good share of the window (so the comparison is not empty).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "fragment/texture.h"
#include "raster/kernels.h"
#include "raster/kern_ftex.h"
#include "raster/pool.h"
#include "raster/raster.h"

static const char *const names[] = {"c", "sse2", "avx2", "avx512"};

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}
static double urand(void) { return (double)(next() >> 11) / 9007199254740992.0; }

/* A double that is sometimes special. */
static double val(double scale)
{
    switch (next() % 40) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return 0.0;
    case 4: return -0.0;
    default: return (urand() * 2.0 - 1.0) * scale;
    }
}

/* ---- kernels ------------------------------------------------------------ */

static void check_coverage(const struct hgl_kernels *k)
{
    const struct hgl_kernels *c = &hgl_kernels_c;
    for (int it = 0; it < 20000; it++) {
        struct hgl_cov_args a;
        for (int e = 0; e < 3; e++) {
            a.a[e] = val(4.0);
            a.r[e] = val(400.0);
            a.band[e] = next() % 4 ? urand() * 1e-3 : urand() * 50.0;
        }
        int x0 = (int)(next() % 2000) - 100, n = 1 + (int)(next() % HGL_CHUNK);
        uint8_t want[HGL_CHUNK], got[HGL_CHUNK];
        unsigned aw = c->coverage(&a, x0, n, want), ag = k->coverage(&a, x0, n, got);
        assert_memory_equal(want, got, (size_t)n);
        assert_int_equal(aw, ag);
    }
}

/* A depth stage's arguments for case it, depth values up to max: the
 * range mapped either way, a polygon offset at times, each function. */
static struct hgl_depth_args depth_args(int it, uint32_t max, double za, double rz, bool write)
{
    struct hgl_depth_args d;
    d.za = za;
    d.rz = rz;
    d.scale = next() % 5 ? 0.5 : -0.5;
    d.offset = 0.5;
    d.toffset = next() % 3 ? 0.0 : val(1e-4);
    d.dmax = (double)max;
    d.max = max;
    d.func = (unsigned)(it % 8);
    d.write = write;
    return d;
}

static void check_depth(const struct hgl_kernels *k)
{
    const struct hgl_kernels *c = &hgl_kernels_c;
    const int bits[] = {16, 24, 31};
    for (int it = 0; it < 20000; it++) {
        const uint32_t max = (uint32_t)((1ull << bits[it % 3]) - 1);
        const double za = next() % 8 ? val(1e-3) : val(1.0), rz = val(1.5);
        struct hgl_depth_args d = depth_args(it, max, za, rz, next() % 2);
        int x0 = (int)(next() % 200), n = 1 + (int)(next() % HGL_CHUNK);
        uint32_t zw[300], zg[300];
        for (int i = 0; i < 300; i++)
            zw[i] = next() % 7 ? (uint32_t)(next() % ((uint64_t)max + 1))
                               : (next() % 2 ? 0x80000000u | (uint32_t)next() : max);
        memcpy(zg, zw, sizeof zw);
        uint8_t cw[HGL_CHUNK], cg[HGL_CHUNK];
        for (int i = 0; i < n; i++)
            cw[i] = cg[i] = next() % 4 != 0;
        int pw = c->depth(&d, x0, n, cw, zw), pg = k->depth(&d, x0, n, cg, zg);
        assert_int_equal(pw, pg);
        assert_memory_equal(cw, cg, (size_t)n);
        assert_memory_equal(zw, zg, sizeof zw);
        uint32_t lw, hw, lg, hg;
        c->zrange(zw + x0, n, &lw, &hw);
        k->zrange(zw + x0, n, &lg, &hg);
        assert_int_equal(lw, lg);
        assert_int_equal(hw, hg);
    }
}

static void check_color(const struct hgl_kernels *k)
{
    const struct hgl_kernels *c = &hgl_kernels_c;
    for (int it = 0; it < 20000; it++) {
        struct hgl_color_args a;
        for (int e = 0; e < 3; e++) {
            a.a[e] = val(3.0);
            a.r[e] = next() % 30 ? 100.0 + urand() * 300.0 : val(100.0);
        }
        for (int ch = 0; ch < 4; ch++) {
            a.c0[ch] = next() % 10 ? urand() : val(2.0);
            a.d1[ch] = next() % 10 ? urand() - a.c0[ch] : val(2.0);
            a.d2[ch] = next() % 10 ? urand() - a.c0[ch] : val(2.0);
        }
        /* a third with the constant sum of a triangle of one w */
        a.inv = next() % 3 ? 0.0 : 1.0 / (100.0 + urand() * 900.0);
        int x0 = (int)(next() % 500), n = 1 + (int)(next() % HGL_CHUNK);
        uint8_t cov[HGL_CHUNK], want[4 * HGL_CHUNK], got[4 * HGL_CHUNK];
        for (int i = 0; i < n; i++)
            cov[i] = next() % 5 != 0;
        memset(want, 0x5a, sizeof want);
        memset(got, 0x5a, sizeof got);
        c->color(&a, x0, n, cov, want);
        k->color(&a, x0, n, cov, got);
        assert_memory_equal(want, got, sizeof want);
    }
}

/* The small box's stages (boxes of 1 to 8 pixels across, 1 to 4 down): a
 * small triangle's edges (window-space edge
 * functions of three points near the box, the band mostly small, now and
 * then wide enough to leave a pixel in doubt), a depth plane, the depth
 * buffer and colors random. */
static void check_tiny(const struct hgl_kernels *k)
{
    const struct hgl_kernels *c = &hgl_kernels_c;
    enum { ZW = 40, ZH = 12 };
    int doubt = 0, drawn = 0, passed = 0;
    for (int it = 0; it < 20000; it++) {
        struct hgl_tiny_args b;
        b.w = 1 + (int)(next() % HGL_TINY_W);
        b.h = 1 + (int)(next() % HGL_TINY_H);
        b.x0 = (int)(next() % (ZW - HGL_TINY_W));
        b.y0 = (int)(next() % (ZH - HGL_TINY_H));
        double P[3][2], e[3][3], band[3], z[3];
        for (int i = 0; i < 3; i++) {
            P[i][0] = b.x0 + urand() * (b.w + 2.0) - 1.0;
            P[i][1] = b.y0 + urand() * 6.0 - 1.0;
        }
        for (int i = 0; i < 3; i++) {
            const double *p0 = P[(i + 1) % 3], *p1 = P[(i + 2) % 3];
            e[i][0] = p0[1] - p1[1];
            e[i][1] = p1[0] - p0[0];
            e[i][2] = p0[0] * p1[1] - p1[0] * p0[1];
            band[i] = next() % 16 ? 1e-12 * urand() : urand() * 2.0;
        }
        /* (positive inside, as the setup's edges are) */
        if (e[0][0] * P[0][0] + e[0][1] * P[0][1] + e[0][2] < 0.0)
            for (int i = 0; i < 3; i++)
                for (int u = 0; u < 3; u++)
                    e[i][u] = -e[i][u];
        if (next() % 8 == 0) /* an edge value exactly at its band at the first pixel */
            band[0] = fabs(e[0][0] * (b.x0 + 0.5) + (e[0][1] * (b.y0 + 0.5) + e[0][2]));
        z[0] = val(1e-2);
        z[1] = val(1e-2);
        z[2] = next() % 8 ? urand() * 2.0 - 1.0 : val(2.0);
        /* (every other box's values a lane of a group's, four apart) */
        double lanes[15][4];
        const int lane = (int)(next() % 4);
        for (int i = 0; i < 3; i++) {
            for (int u = 0; u < 3; u++)
                lanes[3 * i + u][lane] = e[i][u];
            lanes[9 + i][lane] = band[i];
            lanes[12 + i][lane] = z[i];
        }
        const bool strided = it / 2 % 2;
        b.e = strided ? &lanes[0][lane] : &e[0][0];
        b.band = strided ? &lanes[9][lane] : band;
        b.z = strided ? &lanes[12][lane] : z;
        b.step = strided ? 4 : 1;
        /* (the plain C stage with the values in arrays of their own: the
         * reference for both ways of reading them) */
        struct hgl_tiny_args bc = b;
        bc.e = &e[0][0];
        bc.band = band;
        bc.z = z;
        bc.step = 1;
        const uint32_t max = it % 2 ? 0xffffffu : 0xffffu;
        const struct hgl_depth_args d = depth_args(it, max, 0.0, 0.0, next() % 4 != 0);
        struct hgl_color_args a;
        memset(&a, 0, sizeof a);
        for (int ch = 0; ch < 4; ch++) {
            a.c0[ch] = next() % 10 ? urand() : val(2.0);
            a.d1[ch] = urand() - a.c0[ch];
            a.d2[ch] = urand() - a.c0[ch];
        }
        a.inv = next() % 3 ? 0.0 : 1.0 / (1.0 + urand() * 30.0);
        uint32_t zw[ZW * ZH], zg[ZW * ZH];
        uint8_t cw[4 * ZW * ZH], cg[4 * ZW * ZH];
        for (int i = 0; i < ZW * ZH; i++)
            zw[i] = (uint32_t)(next() % ((uint64_t)max + 1));
        memcpy(zg, zw, sizeof zw);
        for (size_t i = 0; i < sizeof cw; i++)
            cw[i] = (uint8_t)next();
        memcpy(cg, cw, sizeof cw);
        uint8_t c0[4 * ZW * ZH];
        memcpy(c0, cw, sizeof cw);
        /* (a quarter of them without the color stage) */
        const struct hgl_color_args *ap = it % 4 == 3 ? NULL : &a;
        unsigned pw[HGL_TINY_H], pg[HGL_TINY_H];
        const bool rw = c->tiny(&bc, &d, zw, ap, cw, ZW, pw), rg = k->tiny(&b, &d, zg, ap, cg, ZW, pg);
        if (rw)
            assert_memory_equal(pw, pg, (size_t)b.h * sizeof pw[0]);
        assert_int_equal(rw, rg);
        assert_memory_equal(zw, zg, sizeof zw);
        assert_memory_equal(cw, cg, sizeof cw);
        doubt += !rw;
        drawn += memcmp(cw, c0, sizeof cw) != 0;
        for (int j = 0; rw && !ap && j < b.h; j++)
            passed += pw[j] != 0;
        if (!rw) /* (nothing written then) */
            assert_memory_equal(cw, c0, sizeof cw);
    }
    /* both outcomes reached, and pixels drawn */
    print_message("simd %s: tiny boxes: %d in doubt, %d drawn\n", k->name, doubt, drawn);
    assert_true(doubt > 200 && drawn > 1500 && passed > 500);
}

static void check_texture(const struct hgl_kernels *k)
{
    const struct hgl_kernels *c = &hgl_kernels_c;
    static uint8_t texels[2][64 * 32 * 4];
    for (size_t i = 0; i < sizeof texels; i++)
        ((uint8_t *)texels)[i] = (uint8_t)next();
    for (int it = 0; it < 20000; it++) {
        struct hgl_teximage la = {1 << (next() % 7), 1 << (next() % 6), 0, texels[0]};
        struct hgl_teximage lb = {1 << (next() % 7), 1 << (next() % 6), 0, texels[1]};
        double s = next() % 5 ? (urand() * 2 - 1) * 8.0 : val(1e10);
        double t = next() % 5 ? (urand() * 2 - 1) * 8.0 : val(1e10);
        if (next() % 8 == 0) /* on texel centres and edges */
            s = (double)(int)(next() % 512) / 64.0;
        double f = urand();
        double want[4], got[4];
        c->bilinear(&la, s, t, want);
        k->bilinear(&la, s, t, got);
        assert_memory_equal(want, got, sizeof want);
        c->trilinear(&la, &lb, s, t, f, want);
        k->trilinear(&la, &lb, s, t, f, got);
        assert_memory_equal(want, got, sizeof want);
    }
}


/* A random sampler for the single-precision texture stage: levels b..q of
 * power-of-two sides (not necessarily halving: the stage does not care),
 * random filters and level-of-detail range. */
static struct hgl_sampler ftex_sampler(const uint8_t *texels)
{
    struct hgl_sampler sm;
    memset(&sm, 0, sizeof sm);
    sm.dims = 2;
    sm.base = next() % 2 ? HGL_BASE_RGBA : HGL_BASE_RGB;
    sm.base_level = (int)(next() % 3);
    sm.max_level = sm.base_level + (int)(next() % 6);
    for (int l = sm.base_level; l <= sm.max_level; l++)
        sm.level[l] = (struct hgl_teximage){1 << (next() % 8), 1 << (next() % 7), 0, texels};
    sm.min_filter = (enum hgl_filter)(next() % 6);
    sm.mag_filter = next() % 2 ? HGL_FILTER_LINEAR : HGL_FILTER_NEAREST;
    sm.min_lod = next() % 4 ? -1000.0 : (urand() * 2 - 1) * 4;
    sm.max_lod = next() % 4 ? 1000.0 : urand() * 8;
    sm.pot_repeat = true;
    return sm;
}

static void ftex_random_args(struct hgl_ftex_args *a, const struct hgl_sampler *sm)
{
    a->sm = sm;
    const double sc = next() % 3 ? 1.0 : 1e6 * urand();
    for (int k = 0; k < 2; k++) {
        a->S[k] = next() % 30 ? (urand() * 2 - 1) * sc : val(sc);
        a->T[k] = next() % 30 ? (urand() * 2 - 1) * sc : val(sc);
        a->Q[k] = next() % 30 ? (urand() * 2 - 1) * 0.01 * sc : val(sc);
    }
    a->rs = (urand() * 2 - 1) * 300 * sc;
    a->rt = (urand() * 2 - 1) * 300 * sc;
    a->rq = (0.5 + urand()) * 100 * sc;
    for (int e = 0; e < 3; e++) {
        a->a[e] = next() % 30 ? (urand() * 2 - 1) * 4 : val(4);
        a->r[e] = (urand() * 2 - 1) * 400;
    }
    a->smooth = next() % 2;
    a->replace = next() % 3 == 0;
    a->affine = next() % 3 == 0; /* (its formulas on any planes) */
    a->qa = next() % 30 ? (0.5 + urand()) * 100 * sc : val(sc);
    a->ea = next() % 30 ? (urand() * 2 - 1) * 400 : val(400);
    for (int k = 0; k < 4; k++) {
        a->c0[k] = (float)(urand() * 1.2 - 0.1);
        a->d1[k] = (float)(urand() * 2 - 1);
        a->d2[k] = (float)(urand() * 2 - 1);
    }
    a->pre = false;
}

/* f's affine constants made ahead (hgl_ftex_args.pre) from the plain C
 * setup's values: what a box stage must take as they are. */
static void ftex_make_pre(struct hgl_ftex_args *f)
{
    struct hgl_ftex_chunk c;
    hgl_ftex_setup(f, 0, &c);
    f->vq = hgl_ftex_scale(f->qa);
    f->ve = hgl_ftex_scale(f->ea);
    const float pv[9] = {c.S0, c.S1, c.T0, c.T1, c.Q0, c.Q1, hgl_to_float(f->a[0] * f->ve),
                         hgl_to_float(f->a[1] * f->ve), hgl_to_float(f->a[2] * f->ve)};
    memcpy(f->pv, pv, sizeof pv);
    f->plam = c.lam;
    f->pre = true;
}

static void check_ftex(const struct hgl_kernels *k)
{
    static uint8_t texels[128 * 64 * 4];
    for (size_t i = 0; i < sizeof texels; i++)
        texels[i] = (uint8_t)next();
    for (int it = 0; it < 20000; it++) {
        const struct hgl_sampler sm = ftex_sampler(texels);
        struct hgl_ftex_args a;
        ftex_random_args(&a, &sm);
        if (it % 16 == 0) {
            /* q exactly 1 at every pixel and a plane at the edge of the
             * float range: FLT_MAX, or a double just beyond it, which the
             * setup takes to infinity although rounding would give FLT_MAX */
            static const double edge[] = {FLT_MAX, FLT_MAX * (1.0 + 0x1p-30), FLT_MAX * (1.0 + 0x1p-23)};
            const double e = (next() % 2 ? 1.0 : -1.0) * edge[next() % 3];
            a.Q[0] = a.Q[1] = 0.0;
            a.rq = 1.0;
            switch (next() % 4) {
            case 0: a.rs = e; break;
            case 1: a.S[0] = 0.0; a.rt = e; break;
            case 2: a.S[1] = e; break;
            default: a.T[1] = e; break;
            }
        }
        /* a chunk within its aligned group (kernels.h) */
        const int x0 = (int)(next() % 1000), room = HGL_CHUNK - x0 % HGL_CHUNK;
        const int n = 1 + (int)(next() % (unsigned)room);
        uint8_t cov[HGL_CHUNK], want[HGL_CHUNK * 4], got[HGL_CHUNK * 4];
        /* (a third of the chunks sparse: vectors of one or two pixels to
         * draw, which the AVX2 stage fetches without a gather) */
        const bool sparse = it % 3 == 0;
        for (int i = 0; i < n; i++)
            cov[i] = sparse ? next() % 6 == 0 : next() % 4 != 0;
        memset(want, 0x5a, sizeof want);
        memset(got, 0x5a, sizeof got);
        hgl_kernels_c.ftex(&a, x0, n, cov, want);
        k->ftex(&a, x0, n, cov, got);
        assert_memory_equal(want, got, sizeof want);
        /* a pixel's value does not depend on where its chunk starts: the
         * same pixels in pieces (as other spans, tiles or threads cut them) */
        memset(got, 0x5a, sizeof got);
        for (int i = 0, len; i < n; i += len) {
            len = 1 + (int)(next() % (unsigned)(n - i));
            k->ftex(&a, x0 + i, len, cov + i, got + 4 * i);
        }
        assert_memory_equal(want, got, sizeof want);
    }
}


/* A random box for the texture stage (hgl_kernels.ftex_box) at (x0, y0) of
 * a buffer bw pixels wide, with planes a (some at the float range's edge,
 * as in check_ftex), edges and pixels: few or many a row. */
enum { BW = 300, BH = 20 };
static void ftex_random_box(struct hgl_ftex_args *a, const struct hgl_sampler *sm, int x0, int y0, int w,
                            int h, unsigned pass[HGL_TINY_H], struct hgl_ftex_box *b)
{
    ftex_random_args(a, sm);
    if (next() % 16 == 0) { /* q 1 everywhere and a plane at or just beyond FLT_MAX */
        static const double edge[] = {FLT_MAX, FLT_MAX * (1.0 + 0x1p-30), FLT_MAX * (1.0 + 0x1p-23)};
        const double e = (next() % 2 ? 1.0 : -1.0) * edge[next() % 3];
        a->Q[0] = a->Q[1] = 0.0;
        a->rq = 1.0;
        switch (next() % 3) {
        case 0: a->S[1] = e; break;
        case 1: a->T[0] = e; break;
        default: a->S[0] = a->S[1] = 0.0; a->rs = e; break;
        }
    }
    *b = (struct hgl_ftex_box){x0, y0, w, h, pass, a->rs, a->rt, a->rq, {0, 0, 0}, {a->r[0], a->r[1], a->r[2]}};
    for (int e = 0; e < 3; e++)
        b->eb[e] = (urand() * 2 - 1) * 4;
    const int density = (int)(next() % 4);
    for (int j = 0; j < HGL_TINY_H; j++) {
        pass[j] = 0;
        for (int i = 0; j < h && i < w; i++)
            if (density == 3 ? next() % 8 != 0 : next() % 8 < (unsigned)(1 + density))
                pass[j] |= 1u << i;
    }
}

/* What ftex_box must write for box b: each pixel textured alone through
 * the plain C stage (a chunk of one pixel, with its row's values computed
 * here; a pixel's value does not depend on the chunk it is in), into want
 * (BW pixels a row); returns how many. */
static int ftex_box_want(const struct hgl_ftex_args *a, const struct hgl_ftex_box *b, uint8_t *want)
{
    int pixels = 0;
    struct hgl_ftex_args r = *a;
    for (int j = 0; j < b->h; j++) {
        const double py = (b->y0 + j) + 0.5;
        r.rs = a->S[1] * py + b->S2;
        r.rt = a->T[1] * py + b->T2;
        r.rq = a->Q[1] * py + b->Q2;
        for (int e = 0; e < 3; e++)
            r.r[e] = b->eb[e] * py + b->ec[e];
        for (int i = 0; i < b->w; i++) {
            if (!(b->pass[j] >> i & 1u))
                continue;
            const uint8_t one = 1;
            const int x = b->x0 + i;
            hgl_kernels_c.ftex(&r, x, 1, &one, want + 4 * ((size_t)(b->y0 + j) * BW + (size_t)x));
            pixels++;
        }
    }
    return pixels;
}

/* The texture stage over a small triangle's box, in every implementation
 * including the plain C one, against ftex_box_want: boxes of every size up
 * to 8 x 8, a third of them across two aligned groups; nothing else of the
 * buffer written.  Then runs of up to 16 boxes through a queue (held
 * pixels, hgl_ftex_queue), at overlapping places, each with its own
 * planes, edges and colors and now and then another sampler or
 * environment: after ftex_flush, each pixel the last box's value. */
static void check_ftex_box(const struct hgl_kernels *k)
{
    static uint8_t texels[128 * 64 * 4];
    for (size_t i = 0; i < sizeof texels; i++)
        texels[i] = (uint8_t)next();
    static uint8_t want[BW * BH * 4], got[BW * BH * 4];
    int straddled = 0, pixels = 0, pre = 0;
    for (int it = 0; it < 20000; it++) {
        const struct hgl_sampler sm = ftex_sampler(texels);
        struct hgl_ftex_args a;
        unsigned pass[HGL_TINY_H];
        struct hgl_ftex_box b;
        const int w = 1 + (int)(next() % HGL_TINY_W), h = 1 + (int)(next() % HGL_TINY_H);
        const int x0 = it % 3 == 0 ? 4 * HGL_CHUNK - (int)(next() % (unsigned)w) : (int)(next() % (BW - HGL_TINY_W));
        ftex_random_box(&a, &sm, x0, (int)(next() % (BH - HGL_TINY_H)), w, h, pass, &b);
        straddled += b.x0 / HGL_CHUNK != (b.x0 + b.w - 1) / HGL_CHUNK;
        memset(want, 0x5a, sizeof want);
        memset(got, 0x5a, sizeof got);
        pixels += ftex_box_want(&a, &b, want);
        struct hgl_ftex_args f = a;
        k->ftex_box(&f, &b, got, BW, NULL);
        assert_memory_equal(want, got, sizeof want);
        if (a.affine) { /* (and with the constants made ahead) */
            memset(got, 0x5a, sizeof got);
            f = a;
            ftex_make_pre(&f);
            k->ftex_box(&f, &b, got, BW, NULL);
            assert_memory_equal(want, got, sizeof want);
            pre++;
        }
    }
    print_message("simd %s: ftex boxes: %d pixels, %d boxes across two groups, %d with constants made ahead\n",
                  k->name, pixels, straddled, pre);
    assert_true(straddled > 3000 && pixels > 100000 && pre > 3000);
    int held = 0, runs = 0;
    for (int it = 0; it < 3000; it++) {
        struct hgl_sampler sm[2] = {ftex_sampler(texels), ftex_sampler(texels)};
        const bool replace = next() % 4 == 0;
        struct hgl_ftex_queue q;
        memset(&q, 0, sizeof q);
        memset(want, 0x5a, sizeof want);
        memset(got, 0x5a, sizeof got);
        const int nb = 1 + (int)(next() % 16), px = (int)(next() % (BW - 24)), py = (int)(next() % (BH - 12));
        for (int n = 0; n < nb; n++) {
            struct hgl_ftex_args a;
            unsigned pass[HGL_TINY_H];
            struct hgl_ftex_box b;
            const int w = 1 + (int)(next() % HGL_TINY_W), h = 1 + (int)(next() % HGL_TINY_H);
            ftex_random_box(&a, &sm[next() % 5 == 0], px + (int)(next() % 16), py + (int)(next() % 4), w, h,
                            pass, &b);
            a.replace = next() % 6 == 0 ? !replace : replace;
            held += ftex_box_want(&a, &b, want);
            struct hgl_ftex_args f = a;
            if (a.affine && next() % 2)
                ftex_make_pre(&f);
            k->ftex_box(&f, &b, got, BW, &q);
        }
        k->ftex_flush(&q);
        assert_int_equal(q.n, 0);
        assert_memory_equal(want, got, sizeof want);
        runs++;
    }
    print_message("simd %s: ftex boxes held: %d runs, %d pixels\n", k->name, runs, held);
    assert_true(held > 50000);
}

/* The kernels' ftex_quad (where they have one) against hgl_prepare_attrs's
 * planes and the plain C setup's constants (ftex_make_pre), bit for bit,
 * lane by lane: random edges and texture coordinates, some of them zero,
 * huge or beyond the float range once scaled. */
static void check_ftex_quad(const struct hgl_kernels *k)
{
    if (!k->ftex_quad)
        return;
    static uint8_t texels[128 * 64 * 4];
    int lanes = 0;
    for (int it = 0; it < 20000; it++) {
        const struct hgl_sampler sm = ftex_sampler(texels);
        double es[3][3][4];
        float tcv[4][3][4];
        const float *tc[4][3];
        for (int lane = 0; lane < 4; lane++)
            for (int i = 0; i < 3; i++) {
                for (int c = 0; c < 3; c++)
                    es[i][c][lane] = next() % 20 ? (urand() * 2 - 1) * (c == 2 ? 400.0 : 4.0) : val(1e30);
                for (int c = 0; c < 4; c++)
                    tcv[lane][i][c] = next() % 20 ? (float)((urand() * 2 - 1) * 3.0) : (float)val(1e6);
                if (next() % 4 == 0)
                    tcv[lane][i][3] = 1.0f;
                tc[lane][i] = tcv[lane][i];
            }
        struct hgl_ftex_quad out;
        k->ftex_quad(&sm, (const double(*)[3][4])es, (const float *const(*)[3])tc, &out);
        for (int lane = 0; lane < 4; lane++) {
            double P[3][3]; /* S, T, Q as hgl_prepare_attrs sums them */
            static const int at[3] = {0, 1, 3};
            for (int c = 0; c < 3; c++)
                for (int e = 0; e < 3; e++) {
                    P[c][e] = 0.0;
                    for (int i = 0; i < 3; i++)
                        P[c][e] += (double)tcv[lane][i][at[c]] * es[i][e][lane];
                }
            const double(*const got[3])[4] = {out.S, out.T, out.Q};
            for (int c = 0; c < 3; c++)
                for (int e = 0; e < 3; e++)
                    assert_memory_equal(&P[c][e], &got[c][e][lane], sizeof(double));
            struct hgl_ftex_args f = {.sm = &sm, .smooth = true, .affine = true};
            f.S[0] = P[0][0], f.S[1] = P[0][1], f.T[0] = P[1][0], f.T[1] = P[1][1];
            f.Q[0] = P[2][0], f.Q[1] = P[2][1], f.qa = P[2][2];
            f.ea = (es[0][2][lane] + es[1][2][lane]) + es[2][2][lane];
            for (int e = 0; e < 3; e++)
                f.a[e] = es[e][0][lane];
            ftex_make_pre(&f);
            assert_memory_equal(&f.vq, &out.vq[lane], sizeof(double));
            assert_memory_equal(&f.ve, &out.ve[lane], sizeof(double));
            for (int v = 0; v < 9; v++)
                assert_memory_equal(&f.pv[v], &out.pv[v][lane], sizeof(float));
            assert_memory_equal(&f.plam, &out.lam[lane], sizeof(float));
            lanes++;
        }
    }
    print_message("simd %s: ftex_quad: %d triangles\n", k->name, lanes);
}

/* The plain C single-precision texture stage against the exact formulas
 * computed here in long double, where its float arithmetic may differ by
 * at most one step: GL_LINEAR in one level (continuous in s and t, so a
 * small coordinate error is a small color error), smooth color
 * perspective-correct, MODULATE.  And its log2 against the C library's. */
static void test_c_ftex_formula(void **state)
{
    (void)state;
    static uint8_t tx[32 * 16 * 4];
    for (size_t i = 0; i < sizeof tx; i++)
        tx[i] = (uint8_t)next();
    struct hgl_sampler sm;
    memset(&sm, 0, sizeof sm);
    sm.dims = 2;
    sm.base = HGL_BASE_RGBA;
    sm.level[0] = (struct hgl_teximage){32, 16, 0, tx};
    sm.min_filter = sm.mag_filter = HGL_FILTER_LINEAR;
    sm.min_lod = -1000.0;
    sm.max_lod = 1000.0;
    sm.pot_repeat = true;
    long checked = 0, exact = 0;
    for (int it = 0; it < 3000; it++) {
        /* every third one a triangle of constant w and q (a.affine): then
         * q and the edges' sum are constant along the row, as there */
        const bool affine = it % 3 == 0;
        struct hgl_ftex_args a = {.sm = &sm, .smooth = true, .replace = false, .affine = affine};
        /* planes of a triangle in front of the eye: q > 0 over the chunk */
        a.S[0] = (urand() * 2 - 1) * 0.05;
        a.S[1] = (urand() * 2 - 1) * 0.05;
        a.T[0] = (urand() * 2 - 1) * 0.05;
        a.T[1] = (urand() * 2 - 1) * 0.05;
        a.Q[0] = affine ? 0.0 : (urand() * 2 - 1) * 0.002;
        a.Q[1] = 0.0;
        a.rs = (urand() * 2 - 1) * 20;
        a.rt = (urand() * 2 - 1) * 20;
        a.rq = 2.0 + urand();
        for (int e = 0; e < 3; e++) {
            a.a[e] = (urand() * 2 - 1) * 0.001;
            a.r[e] = 0.2 + urand();
        }
        if (affine) {
            a.a[2] = -a.a[0] - a.a[1]; /* (to a rounding: the check takes the sum as it is) */
            a.qa = a.rq; /* (q and the edges' sum at x = 0) */
            a.ea = a.r[0] + a.r[1] + a.r[2];
        }
        for (int k = 0; k < 4; k++) {
            a.c0[k] = (float)urand();
            a.d1[k] = (float)(urand() - a.c0[k]);
            a.d2[k] = (float)(urand() - a.c0[k]);
        }
        const int x0 = HGL_CHUNK * (int)(next() % 10);
        uint8_t cov[HGL_CHUNK], out[HGL_CHUNK * 4];
        memset(cov, 1, sizeof cov);
        hgl_kernels_c.ftex(&a, x0, HGL_CHUNK, cov, out);
        for (int i = 0; i < HGL_CHUNK; i++) {
            const long double px = x0 + i + 0.5L;
            const long double q = a.Q[0] * px + a.rq;
            const long double ss = (a.S[0] * px + a.rs) / q, tt = (a.T[0] * px + a.rt) / q;
            const long double u = (ss - floorl(ss)) * 32 - 0.5L, v = (tt - floorl(tt)) * 16 - 0.5L;
            const long double fu = u - floorl(u), fv = v - floorl(v);
            const long iu = (long)floorl(u), iv = (long)floorl(v);
            long double E[3], sum = 0;
            for (int e = 0; e < 3; e++)
                sum += E[e] = a.a[e] * px + a.r[e];
            for (int ch = 0; ch < 4; ch++) {
                long double T = 0;
                for (int dy = 0; dy < 2; dy++)
                    for (int dx = 0; dx < 2; dx++) {
                        const long tx_ = ((iu + dx) % 32 + 32) % 32, ty_ = ((iv + dy) % 16 + 16) % 16;
                        T += (dx ? fu : 1 - fu) * (dy ? fv : 1 - fv) * tx[(ty_ * 32 + tx_) * 4 + ch];
                    }
                const long double cf = a.c0[ch] + E[1] / sum * a.d1[ch] + E[2] / sum * a.d2[ch];
                long double want = cf * T;
                want = want < 0 ? 0 : want > 255 ? 255 : want;
                const int d = abs((int)out[4 * i + ch] - (int)floorl(want + 0.5L));
                assert_true(d <= 1);
                exact += d == 0;
                checked++;
            }
        }
    }
    print_message("simd: float texture stage: %.3f%% of %ld channels exact, the rest off by 1\n",
                  100.0 * exact / checked, checked);
    assert_true(exact > checked * 99 / 100);
    for (int it = 0; it < 100000; it++) {
        const float m = (float)ldexp(0.5 + urand(), (int)(next() % 250) - 125);
        /* the series' error, and the rounding of e + series to float */
        const double l = log2((double)m);
        assert_true(fabs(hgl_ftex_log2(m) - l) <= 2e-7 + 6e-8 * fabs(l));
    }
    assert_true(hgl_ftex_log2(0.0f) == -INFINITY);
    assert_true(hgl_ftex_log2(1e-40f) == -INFINITY); /* subnormal */
    assert_true(hgl_ftex_log2(INFINITY) == INFINITY);
    assert_true(hgl_ftex_log2(NAN) == INFINITY);
    assert_true(hgl_ftex_log2(1.0f) == 0.0f);
}

static void test_kernels_identical(void **state)
{
    (void)state;
    int tried = 0;
    for (size_t i = 1; i < sizeof names / sizeof names[0]; i++) {
        if (!hgl_kernels_force(names[i]))
            continue; /* this CPU lacks it */
        const struct hgl_kernels *k = hgl_kernels();
        assert_string_equal(k->name, names[i]);
        check_coverage(k);
        check_depth(k);
        check_color(k);
        check_tiny(k);
        check_texture(k);
        check_ftex(k);
        check_ftex_box(k);
        check_ftex_quad(k);
        tried++;
    }
    print_message("simd: compared %d SIMD implementation(s) with the plain C one\n", tried);
    check_ftex_box(&hgl_kernels_c);
#if defined(__x86_64__)
    assert_true(tried >= 1); /* SSE2 is part of x86-64 */
#endif
    assert_false(hgl_kernels_force("no-such-simd"));
    assert_true(hgl_kernels_force("c"));
}

/* The plain C kernels against the formulas of kernels.h, computed here. */
static void test_c_kernels_formulas(void **state)
{
    (void)state;
    const struct hgl_kernels *c = &hgl_kernels_c;
    for (int it = 0; it < 20000; it++) {
        struct hgl_cov_args a;
        for (int e = 0; e < 3; e++) {
            a.a[e] = (urand() * 2 - 1) * 4;
            a.r[e] = (urand() * 2 - 1) * 400;
            a.band[e] = urand() * 1e-6;
        }
        int x0 = (int)(next() % 400), n = HGL_CHUNK;
        uint8_t cov[HGL_CHUNK];
        c->coverage(&a, x0, n, cov);
        for (int i = 0; i < n; i++) {
            int in = 0, out = 0;
            bool sure = true;
            for (int e = 0; e < 3; e++) {
                long double E = (long double)a.a[e] * (x0 + i + 0.5L) + a.r[e];
                if (fabsl(E) < a.band[e] + 1e-9L)
                    sure = false; /* too close to the band to judge here */
                in += E > a.band[e];
                out += E < -a.band[e];
            }
            if (sure)
                assert_int_equal(cov[i], in == 3 ? 1 : out ? 0 : 2);
        }
    }
    /* depth: pixel values chosen exactly representable; the stored value
     * and the function decide, compared as integers here */
    for (unsigned f = 0; f < 8; f++)
        for (int it = 0; it < 2000; it++) {
            struct hgl_depth_args d = {0.0, 0.0, 1.0, 0.0, 0.0, 65535.0, 65535u, f, true};
            uint32_t zv = (uint32_t)(next() % 65536);
            d.rz = zv / 65536.0; /* v * 65535 + 0.5 truncates to the value below */
            uint32_t expect = (uint32_t)floor(d.rz * 65535.0 + 0.5);
            uint32_t zrow[1] = {(uint32_t)(next() % 65536)};
            if (next() % 3 == 0)
                zrow[0] = expect;
            uint32_t stored = zrow[0];
            uint8_t cov[1] = {1};
            int pass = c->depth(&d, 0, 1, cov, zrow);
            bool want = (f & 1 && expect < stored) || (f & 2 && expect == stored) ||
                        (f & 4 && expect > stored);
            assert_int_equal(pass, want);
            assert_int_equal(cov[0], want);
            assert_int_equal(zrow[0], want ? expect : stored);
        }
}

/* The plain C filter against bilinear interpolation computed here, on a
 * 2 x 2 level (every sample mixes all four texels, wrapped). */
static void test_c_bilinear_formula(void **state)
{
    (void)state;
    uint8_t tx[16];
    for (int i = 0; i < 16; i++)
        tx[i] = (uint8_t)next();
    struct hgl_teximage im = {2, 2, 0, tx};
    for (int it = 0; it < 10000; it++) {
        double s = (urand() * 2 - 1) * 3, t = (urand() * 2 - 1) * 3, out[4];
        hgl_kernels_c.bilinear(&im, s, t, out);
        long double u = (s - floorl(s)) * 2 - 0.5L, v = (t - floorl(t)) * 2 - 0.5L;
        long double fu = u - floorl(u), fv = v - floorl(v);
        int i0 = ((int)floorl(u) % 2 + 2) % 2, j0 = ((int)floorl(v) % 2 + 2) % 2;
        for (int ch = 0; ch < 4; ch++) {
            long double t00 = tx[(j0 * 2 + i0) * 4 + ch] / 255.0L;
            long double t10 = tx[(j0 * 2 + (i0 ^ 1)) * 4 + ch] / 255.0L;
            long double t01 = tx[((j0 ^ 1) * 2 + i0) * 4 + ch] / 255.0L;
            long double t11 = tx[((j0 ^ 1) * 2 + (i0 ^ 1)) * 4 + ch] / 255.0L;
            long double want = (1 - fu) * (1 - fv) * t00 + fu * (1 - fv) * t10 +
                               (1 - fu) * fv * t01 + fu * fv * t11;
            assert_true(fabsl(want - out[ch]) < 1e-12L);
        }
    }
}

/* ---- scenes --------------------------------------------------------------- */

/* Several screen tiles across and down, the last ones cut, so that the
 * threads' binning into 2D tiles is exercised (raster/raster.h). */
#define W (2 * HGL_TILE_W + 61)
#define H (7 * HGL_TILE_H + 9)

static void texture(void)
{
    static unsigned char img[64 * 64 * 4];
    for (int lv = 0, s = 64; s >= 1; lv++, s /= 2) {
        for (int y = 0; y < s; y++)
            for (int x = 0; x < s; x++) {
                unsigned char *p = img + 4 * (y * s + x);
                p[0] = (unsigned char)(((x * 64 / s) ^ (y * 64 / s)) * 4);
                p[1] = (unsigned char)(40 * lv + x);
                p[2] = (unsigned char)(255 - y * 3);
                p[3] = (unsigned char)(128 + x);
            }
        glTexImage2D(GL_TEXTURE_2D, lv, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static float lcg(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (float)((*s >> 8) / 16777216.0);
}

static void random_tris(unsigned seed, int n, float size, bool wild)
{
    unsigned s = seed;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        float cx = lcg(&s) * 2.4f - 1.2f, cy = lcg(&s) * 2.4f - 1.2f, cz = lcg(&s) * 1.6f - 0.8f;
        for (int k = 0; k < 3; k++) {
            float c[4], t[2];
            for (int j = 0; j < 4; j++)
                c[j] = lcg(&s);
            for (int j = 0; j < 2; j++)
                t[j] = lcg(&s) * 3.0f - 1.0f;
            glColor4fv(c);
            glTexCoord2fv(t);
            float w = wild ? lcg(&s) * 2.0f - 0.5f : 1.0f + lcg(&s);
            float x = (cx + (lcg(&s) - 0.5f) * size) * w;
            float y = (cy + (lcg(&s) - 0.5f) * size) * w;
            float z = (cz + (lcg(&s) - 0.5f) * 0.8f) * w;
            glVertex4f(x, y, z, w);
        }
    }
    glEnd();
}

/* n triangles of about px pixels across, every big_every-th one of 60 (in
 * one glBegin: parts drawn at once between the small ones), with texture
 * coordinates of varying spread (so that the levels of detail of
 * neighbours differ) and, with vary_w, a w of its own at each vertex; in
 * every third triangle of one in three seeds, one of the vertices after
 * the first takes the first one's color (two colors equal, the third not). */
static void mixed_tris(unsigned seed, int n, float px, int big_every, bool vary_w)
{
    float first[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    unsigned s = seed;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        const float cx = lcg(&s) * 2.0f - 1.0f, cy = lcg(&s) * 2.0f - 1.0f, cz = lcg(&s) * 1.6f - 0.8f;
        const float size = i % big_every == 0 ? 60.0f : px;
        const float u0 = lcg(&s) * 3.0f - 1.0f, v0 = lcg(&s) * 3.0f - 1.0f, sp = lcg(&s);
        const float ts = 0.005f + 0.3f * sp * sp;
        for (int k = 0; k < 3; k++) {
            float c[4];
            for (int j = 0; j < 4; j++)
                c[j] = lcg(&s);
            if (k == 0)
                memcpy(first, c, sizeof c);
            else if (seed % 3 == 0 && i % 3 == 0 && k == 1 + i / 3 % 2)
                memcpy(c, first, sizeof c);
            glColor4fv(c);
            glTexCoord2f(u0 + (lcg(&s) - 0.5f) * ts, v0 + (lcg(&s) - 0.5f) * ts);
            const float x = cx + (lcg(&s) - 0.5f) * size * 2.0f / W;
            const float y = cy + (lcg(&s) - 0.5f) * size * 2.0f / H;
            const float z = cz + (lcg(&s) - 0.5f) * 0.1f, w = vary_w ? 1.0f + lcg(&s) : 1.0f;
            glVertex4f(x * w, y * w, z * w, w);
        }
    }
    glEnd();
}

/* n triangles each parallel to the image plane (one z for its vertices). */
static void facing_tris(unsigned seed, int n)
{
    unsigned s = seed;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        const float cx = lcg(&s) * 1.6f - 0.8f;
        const float cy = lcg(&s) * 1.2f - 0.6f;
        const float z = lcg(&s) - 0.5f;
        for (int k = 0; k < 3; k++) {
            float r[8];
            for (int j = 0; j < 8; j++)
                r[j] = lcg(&s);
            glColor4fv(r);
            glTexCoord2f(r[4] * 3.0f - 1.0f, r[5] * 3.0f - 1.0f);
            glVertex3f(cx + (r[6] - 0.5f) * 0.8f, cy + (r[7] - 0.5f) * 0.8f, z);
        }
    }
    glEnd();
}

static void quads(void)
{
    glBegin(GL_QUADS);
    for (int q = 0; q < 8; q++) {
        float z = (q % 2 ? 0.7f - q * 0.05f : -0.3f + q * 0.1f);
        glColor4f(0.1f * q, 1.0f - 0.1f * q, 0.5f, 0.6f);
        glTexCoord2f(0, 0);
        glVertex3f(-1.2f, -1.2f, z);
        glColor4f(0.9f, 0.2f, 0.1f * q, 0.9f);
        glTexCoord2f(2, 0);
        glVertex3f(1.2f, -1.1f, z + 0.2f);
        glTexCoord2f(2, 2);
        glVertex3f(1.1f, 1.2f, z);
        glTexCoord2f(0, 2);
        glVertex3f(-1.2f, 1.2f, z - 0.1f);
    }
    glEnd();
}

/* n small triangles from float arrays (glDrawArrays from element first:
 * the one-step transform, and in bands the clip y and w first; a draw of
 * more than a batch in one call), x, y, z
 * positions a few pixels apart, RGB or RGBA colors (rgba) and s, t
 * coordinates, interleaved (one stride) or each array packed; some
 * vertices behind the eye under a perspective. */
static void array_tris(unsigned seed, int first, int n, bool rgba, bool interleaved)
{
    enum { NA = 3 * 9900 };
    static GLfloat v[NA][9], p[NA][3], c[NA][4], t[NA][2];
    unsigned s = seed;
    for (int i = first / 3; i < first / 3 + n && 3 * i + 2 < NA; i++) {
        const float cx = lcg(&s) * 2.4f - 1.2f, cy = lcg(&s) * 2.4f - 1.2f, cz = lcg(&s) * 2.6f - 1.0f;
        for (int k = 0; k < 3; k++) {
            GLfloat *e = v[3 * i + k];
            e[0] = cx + (lcg(&s) - 0.5f) * 0.04f;
            e[1] = cy + (lcg(&s) - 0.5f) * 0.15f;
            e[2] = cz + (lcg(&s) - 0.5f) * 0.05f;
            for (int j = 3; j < 7; j++)
                e[j] = lcg(&s) * 1.2f - 0.1f;
            e[7] = lcg(&s) * 3.0f - 1.0f;
            e[8] = lcg(&s) * 3.0f - 1.0f;
            memcpy(p[3 * i + k], e, 3 * sizeof *e);
            memcpy(c[3 * i + k], e + 3, 4 * sizeof *e);
            memcpy(t[3 * i + k], e + 7, 2 * sizeof *e);
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    if (interleaved) {
        glVertexPointer(3, GL_FLOAT, sizeof v[0], v[0]);
        glColorPointer(rgba ? 4 : 3, GL_FLOAT, sizeof v[0], v[0] + 3);
        glTexCoordPointer(2, GL_FLOAT, sizeof v[0], v[0] + 7);
    } else {
        glVertexPointer(3, GL_FLOAT, 0, p);
        glColorPointer(rgba ? 4 : 3, GL_FLOAT, rgba ? 0 : sizeof c[0], c);
        glTexCoordPointer(2, GL_FLOAT, 0, t);
    }
    glDrawArrays(GL_TRIANGLES, first, 3 * n);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

/* Texturing on, with the perspective hint, seen in perspective tilted by
 * `tilt` degrees. */
static void textured_view(GLenum hint, float tilt)
{
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, hint);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -1.5f);
    glRotatef(tilt, 1, 0, 0);
}

/* Scene k: returns after drawing (state left set; the caller resets). */
static void scene(int k)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    switch (k) {
    case 0: /* smooth, depth LESS: the color kernel */
        random_tris(1, 300, 0.5f, false);
        break;
    case 1: /* textured, perspective, nicest */
    case 2: /* the same, fastest */
        textured_view(k == 1 ? GL_NICEST : GL_FASTEST, 60.0f);
        random_tris(2, 200, 0.9f, false);
        quads();
        break;
    case 3: /* every depth function over stacked quads, depth writes on and off */
        for (int f = 0; f < 8; f++) {
            glDepthFunc(GL_NEVER + (GLenum)f);
            glDepthMask(f % 3 ? GL_TRUE : GL_FALSE);
            glPushMatrix();
            glTranslatef(0.02f * f, 0, 0);
            quads();
            random_tris(30 + (unsigned)f, 40, 0.7f, false);
            glPopMatrix();
        }
        break;
    case 4: /* reversed depth range, polygon offset, flat shading, color mask */
        glDepthRange(1.0, 0.0);
        glDepthFunc(GL_GREATER);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5f, 3.0f);
        glShadeModel(GL_FLAT);
        random_tris(4, 200, 0.6f, false);
        glShadeModel(GL_SMOOTH);
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
        random_tris(5, 200, 0.6f, false);
        break;
    case 5: /* stencil, blending, alpha test, fog */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_GEQUAL, 2, 0xff);
        glStencilOp(GL_INCR, GL_DECR, GL_INCR);
        random_tris(6, 150, 0.8f, false);
        glDisable(GL_STENCIL_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.3f);
        random_tris(7, 150, 0.8f, false);
        glDisable(GL_ALPHA_TEST);
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 2.0f);
        random_tris(8, 150, 0.8f, false);
        break;
    case 6: { /* triangles crossing w = 0 and a user clip plane */
        const GLdouble plane[4] = {1.0, 0.5, 0.0, 0.2};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        random_tris(9, 300, 1.5f, true);
        glDisable(GL_CLIP_PLANE0);
        random_tris(10, 100, 1.5f, true);
        break;
    }
    case 8: { /* GL_FASTEST's float texture stage with other filters, flat, REPLACE */
        static const GLint mins[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                      GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR};
        textured_view(GL_FASTEST, 70.0f);
        for (int m = 0; m < 4; m++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mins[m]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, m % 2 ? GL_LINEAR : GL_NEAREST);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, m == 1 ? GL_REPLACE : GL_MODULATE);
            glShadeModel(m == 0 ? GL_FLAT : GL_SMOOTH);
            glPushMatrix();
            glTranslatef(0.1f * (float)m - 0.15f, 0, 0);
            if (m == 2)
                quads();
            random_tris(40 + (unsigned)m, 120, 0.9f, false);
            glPopMatrix();
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        /* and triangles facing the eye, each at one depth (constant w: the
         * stage's no-divide case), smooth and trilinear */
        glLoadIdentity();
        glTranslatef(0, 0, -1.5f);
        facing_tris(48, 150);
        break;
    }
    case 9: /* small textured triangles (the tiny stage, then the texture
             * stage, which holds their pixels back) among big ones, GL_FASTEST */
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
        glEnable(GL_TEXTURE_2D);
        mixed_tris(60, 2000, 7.0f, 40, false);
        glDepthFunc(GL_ALWAYS); /* (the order of overlapping ones shows) */
        mixed_tris(61, 1500, 6.0f, 25, true);
        glDepthFunc(GL_LEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glShadeModel(GL_FLAT);
        mixed_tris(62, 1000, 5.0f, 30, false);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glShadeModel(GL_SMOOTH);
        /* the same with faces culled (front ones, then back ones with
         * clockwise fronts), and lit on both sides: back faces in the back
         * material's colors (the small boxes drawn straight from a group
         * of set-ups choose them there) */
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        mixed_tris(63, 800, 6.0f, 50, false);
        glCullFace(GL_BACK);
        glFrontFace(GL_CW);
        mixed_tris(64, 800, 6.0f, 50, false);
        glFrontFace(GL_CCW);
        glDisable(GL_CULL_FACE);
        {
            const GLfloat front[4] = {0.9f, 0.6f, 0.2f, 1.0f}, back[4] = {0.1f, 0.4f, 0.9f, 0.7f};
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
            glMaterialfv(GL_BACK, GL_DIFFUSE, back);
            glNormal3f(0.3f, 0.2f, 0.9f);
            mixed_tris(65, 1000, 6.0f, 50, false);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
            glDisable(GL_LIGHT0);
            glDisable(GL_LIGHTING);
        }
        /* with a polygon offset; and boxes past the small size in one
         * direction (some as wide as eleven pixels but low enough) */
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(2.0f, 4.0f);
        mixed_tris(66, 600, 6.0f, 50, false);
        glDisable(GL_POLYGON_OFFSET_FILL);
        mixed_tris(67, 600, 11.0f, 1000, false);
        break;
    case 10: /* small textured triangles from float arrays, then more in
              * perspective, some behind the eye */
        glEnable(GL_TEXTURE_2D);
        array_tris(70, 0, 8500, true, false); /* (more than a batch) */
        array_tris(71, 3 * 8600, 1250, false, true); /* (from element 25800) */
        glDisable(GL_TEXTURE_2D);
        glMatrixMode(GL_PROJECTION);
        glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(0, 0, -1.2f);
        array_tris(72, 3 * 100, 900, true, true);
        break;
    default: /* stacked textured quads: whole chunks hidden */
        glEnable(GL_TEXTURE_2D);
        glDepthFunc(GL_LEQUAL);
        quads();
        glDepthFunc(GL_LESS);
        quads();
        break;
    }
}
#define NSCENES 11

static void reset(void)
{
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
}

/* Render every scene with depth buffer `bits` in a context made now (so
 * that HGL_NUM_THREADS is read anew); images and depth buffers to out. */
static void render_all(int bits, unsigned char *color, uint32_t *depth, size_t *depth_bytes)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 8, 0, NULL);
    assert_non_null(ctx);
    static unsigned char buf[W * H * 4];
    assert_true(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    texture();
    for (int k = 0; k < NSCENES; k++) {
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearStencil(1);
        glClearDepth(k == 4 ? 0.0 : 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        scene(k);
        glFinish();
        reset();
        memcpy(color + (size_t)k * W * H * 4, buf, sizeof buf);
        /* (read back, not through OSMesaGetDepthBuffer, which would stop
         * the tiles' depth bounds for the scenes after it: each stored
         * value reads back as its own 32-bit one) */
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth + (size_t)k * W * H);
        assert_int_equal(glGetError(), GL_NO_ERROR);
        *depth_bytes = (size_t)W * H * 4;
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

static void test_scenes_identical(void **state)
{
    (void)state;
    const size_t csize = (size_t)NSCENES * W * H * 4;
    unsigned char *ref = malloc(csize), *img = malloc(csize);
    uint32_t *zref = malloc(csize), *zimg = malloc(csize);
    assert_true(ref && img && zref && zimg);
    const int bits[] = {16, 24, 32};
    int compared = 0;
    for (int b = 0; b < 3; b++) {
        size_t zbytes = 0;
        setenv("HGL_NUM_THREADS", "1", 1);
        assert_true(hgl_kernels_force("c"));
        memset(zref, 0, csize);
        render_all(bits[b], ref, zref, &zbytes);
        /* every scene draws a good share of the window */
        for (int k = 0; k < NSCENES; k++) {
            size_t drawn = 0;
            for (size_t p = 0; p < (size_t)W * H; p++)
                drawn += memcmp(ref + ((size_t)k * W * H + p) * 4, "\0\0\0\0", 4) != 0;
            if (!(drawn > (size_t)W * H / 10)) fail_msg("scene %d drew %zu", k, drawn);
        }
        /* with threads, the batches shared as their counts say, in tiles
         * and in bands of rows (draw.c) */
        static const enum hgl_bands modes[] = {HGL_BANDS_AUTO, HGL_BANDS_NEVER, HGL_BANDS_ALWAYS};
        static const char *const mode_names[] = {"as counted", "tiles", "bands"};
        for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
            for (int threads = 1; threads <= 3; threads++)
                for (int m = 0; m < (threads > 1 ? 3 : 1); m++) {
                    if (!hgl_kernels_force(names[i]))
                        continue;
                    char t[8];
                    snprintf(t, sizeof t, "%d", threads);
                    setenv("HGL_NUM_THREADS", t, 1);
                    hgl_pool_bands = modes[m];
                    memset(zimg, 0, csize);
                    render_all(bits[b], img, zimg, &zbytes);
                    hgl_pool_bands = HGL_BANDS_AUTO;
                    for (int k = 0; k < NSCENES; k++) {
                        size_t off = (size_t)k * W * H * 4;
                        if (memcmp(ref + off, img + off, (size_t)W * H * 4) != 0 ||
                            memcmp((unsigned char *)zref + off, (unsigned char *)zimg + off,
                                   zbytes) != 0)
                            fail_msg("scene %d, %d-bit depth: %s at %d threads (%s) differs from c",
                                     k, bits[b], names[i], threads, mode_names[m]);
                    }
                    compared++;
                }
    }
    print_message("simd: %d renders compared byte for byte\n", compared);
    assert_true(hgl_kernels_force("c"));
    free(ref);
    free(img);
    free(zref);
    free(zimg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_c_kernels_formulas),
        cmocka_unit_test(test_c_bilinear_formula),
        cmocka_unit_test(test_c_ftex_formula),
        cmocka_unit_test(test_kernels_identical),
        cmocka_unit_test(test_scenes_identical),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
