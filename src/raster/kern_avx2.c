/*
 * The AVX2 implementation of the pixel loop's stages (kernels.h): four
 * doubles at a time, the same operations in the same order as kern_ref.h
 * (AVX2 has no fused multiply-add; FMA is a separate extension, not used).
 * The functions carry the target attribute, so this file builds with the
 * project's ordinary flags and runs only where the CPU says it can
 * (simd.c).  On other CPUs this file is empty.
 */
#include "kern_ref.h"
#include "kern_ftex.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#define AVX2 __attribute__((target("avx2")))
#define AVX512 __attribute__((target("avx2,avx512f,avx512vl,avx512dq")))

/* Four 64-bit lane masks as four 32-bit lane masks. */
AVX2 static inline __m128i mask32(__m256d m)
{
    const __m256i idx = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
    return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(m), idx));
}

/* Four int32 lanes (each 0..255) as four bytes at p. */
AVX2 static inline void store4(uint8_t *p, __m128i v)
{
    const __m128i b = _mm_packus_epi16(_mm_packs_epi32(v, v), v);
    const int w = _mm_cvtsi128_si32(b);
    memcpy(p, &w, 4);
}

AVX2 static unsigned cov_avx2(const struct hgl_cov_args *c, int x0, int n, uint8_t *cov)
{
    const __m256d a0 = _mm256_set1_pd(c->a[0]), a1 = _mm256_set1_pd(c->a[1]),
                  a2 = _mm256_set1_pd(c->a[2]);
    const __m256d r0 = _mm256_set1_pd(c->r[0]), r1 = _mm256_set1_pd(c->r[1]),
                  r2 = _mm256_set1_pd(c->r[2]);
    const __m256d b0 = _mm256_set1_pd(c->band[0]), b1 = _mm256_set1_pd(c->band[1]),
                  b2 = _mm256_set1_pd(c->band[2]);
    const __m256d n0 = _mm256_set1_pd(-c->band[0]), n1 = _mm256_set1_pd(-c->band[1]),
                  n2 = _mm256_set1_pd(-c->band[2]);
    const __m256d step = _mm256_setr_pd(0.5, 1.5, 2.5, 3.5);
    const __m128i one = _mm_set1_epi32(1), two = _mm_set1_epi32(2);
    __m128i acc = _mm_setzero_si128();
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        const __m256d px = _mm256_add_pd(_mm256_set1_pd((double)(x0 + i)), step);
        const __m256d E0 = _mm256_add_pd(_mm256_mul_pd(a0, px), r0);
        const __m256d E1 = _mm256_add_pd(_mm256_mul_pd(a1, px), r1);
        const __m256d E2 = _mm256_add_pd(_mm256_mul_pd(a2, px), r2);
        const __m256d in = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(E0, b0, _CMP_GT_OQ),
                                                       _mm256_cmp_pd(E1, b1, _CMP_GT_OQ)),
                                         _mm256_cmp_pd(E2, b2, _CMP_GT_OQ));
        const __m256d out = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(E0, n0, _CMP_LT_OQ),
                                                      _mm256_cmp_pd(E1, n1, _CMP_LT_OQ)),
                                         _mm256_cmp_pd(E2, n2, _CMP_LT_OQ));
        const __m128i mi = mask32(in), mo = mask32(out);
        /* 1 inside, 0 outside, 2 neither */
        const __m128i v = _mm_or_si128(_mm_and_si128(mi, one), _mm_andnot_si128(_mm_or_si128(mi, mo), two));
        store4(cov + i, v);
        acc = _mm_or_si128(acc, v);
    }
    acc = _mm_or_si128(acc, _mm_shuffle_epi32(acc, 0x4e));
    acc = _mm_or_si128(acc, _mm_shuffle_epi32(acc, 0xb1));
    unsigned any = (unsigned)_mm_cvtsi128_si32(acc);
    for (; i < n; i++)
        any |= cov[i] = hgl_ref_cov(c, x0 + i);
    return any;
}

/* The stored depth values of four pixels whose window depth is
 * ((zx + rz) scale + offset) + toffset (zx: za times their x), as
 * hgl_depth_stored makes them (max < 2^31, so the signed conversion holds). */
AVX2 static inline __m128i depth_values4(const struct hgl_depth_args *d, __m256d zx, double rz)
{
    const __m256d v = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(zx, _mm256_set1_pd(rz)), _mm256_set1_pd(d->scale)),
                      _mm256_set1_pd(d->offset)),
        _mm256_set1_pd(d->toffset));
    const __m128i t = _mm256_cvttpd_epi32(
        _mm256_add_pd(_mm256_mul_pd(v, _mm256_set1_pd(d->dmax)), _mm256_set1_pd(0.5)));
    const __m128i gt0 = mask32(_mm256_cmp_pd(v, _mm256_setzero_pd(), _CMP_GT_OQ));
    const __m128i ge1 = mask32(_mm256_cmp_pd(v, _mm256_set1_pd(1.0), _CMP_GE_OQ));
    return _mm_blendv_epi8(_mm_and_si128(t, gt0), _mm_set1_epi32((int)d->max), ge1);
}

/* The lanes where value z passes against the stored one under d->func
 * (1 less, 2 equal, 4 greater), compared unsigned. */
AVX2 static inline __m128i depth_pass4(const struct hgl_depth_args *d, __m128i z, __m128i stored)
{
    const __m128i bias = _mm_set1_epi32((int)0x80000000u);
    const __m128i zs = _mm_xor_si128(z, bias), ss = _mm_xor_si128(stored, bias);
    const __m128i lt = _mm_cmpgt_epi32(ss, zs), eq = _mm_cmpeq_epi32(zs, ss),
                  gt = _mm_cmpgt_epi32(zs, ss);
    return _mm_or_si128(_mm_or_si128(_mm_and_si128(lt, _mm_set1_epi32(d->func & 1 ? -1 : 0)),
                                     _mm_and_si128(eq, _mm_set1_epi32(d->func & 2 ? -1 : 0))),
                        _mm_and_si128(gt, _mm_set1_epi32(d->func & 4 ? -1 : 0)));
}

AVX2 static int depth_avx2(const struct hgl_depth_args *d, int x0, int n, uint8_t *cov,
                           uint32_t *zrow)
{
    const __m256d za = _mm256_set1_pd(d->za);
    const __m256d step = _mm256_setr_pd(0.5, 1.5, 2.5, 3.5);
    const __m128i one = _mm_set1_epi32(1);
    int pass = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        int c4;
        memcpy(&c4, cov + i, 4);
        if (c4 == 0)
            continue;
        const int x = x0 + i;
        const __m256d px = _mm256_add_pd(_mm256_set1_pd((double)x), step);
        const __m128i z = depth_values4(d, _mm256_mul_pd(za, px), d->rz);
        const __m128i stored = _mm_loadu_si128((const __m128i *)(zrow + x));
        const __m128i ok = depth_pass4(d, z, stored);
        const __m128i cm = _mm_cmpeq_epi32(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(c4)), one);
        const __m128i keep = _mm_and_si128(ok, cm);
        const int m = _mm_movemask_ps(_mm_castsi128_ps(keep));
        if (m) {
            /* (the four pixels are the chunk's, so this thread's to write
             * back as they were where nothing passes: a plain store, as a
             * masked one is slow on some CPUs) */
            if (d->write)
                _mm_storeu_si128((__m128i *)(zrow + x), _mm_blendv_epi8(stored, z, keep));
            pass += __builtin_popcount((unsigned)m);
        }
        store4(cov + i, _mm_and_si128(keep, one));
    }
    for (; i < n; i++)
        if (cov[i]) {
            cov[i] = hgl_ref_depth(d, x0 + i, zrow);
            pass += cov[i];
        }
    return pass;
}

AVX2 static inline __m128i unorm8_avx2(__m256d c)
{
    const __m128i t = _mm256_cvttpd_epi32(
        _mm256_add_pd(_mm256_mul_pd(c, _mm256_set1_pd(255.0)), _mm256_set1_pd(0.5)));
    const __m128i gt0 = mask32(_mm256_cmp_pd(c, _mm256_setzero_pd(), _CMP_GT_OQ));
    const __m128i ge1 = mask32(_mm256_cmp_pd(c, _mm256_set1_pd(1.0), _CMP_GE_OQ));
    return _mm_blendv_epi8(_mm_and_si128(t, gt0), _mm_set1_epi32(255), ge1);
}

AVX2 static void color_avx2(const struct hgl_color_args *c, int x0, int n, const uint8_t *cov,
                            uint8_t *rgba)
{
    const __m256d a0 = _mm256_set1_pd(c->a[0]), a1 = _mm256_set1_pd(c->a[1]),
                  a2 = _mm256_set1_pd(c->a[2]);
    const __m256d r0 = _mm256_set1_pd(c->r[0]), r1 = _mm256_set1_pd(c->r[1]),
                  r2 = _mm256_set1_pd(c->r[2]);
    const __m256d c0 = _mm256_loadu_pd(c->c0), d1 = _mm256_loadu_pd(c->d1),
                  d2 = _mm256_loadu_pd(c->d2);
    const __m256d step = _mm256_setr_pd(0.5, 1.5, 2.5, 3.5);
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        int c4;
        memcpy(&c4, cov + i, 4);
        if (c4 == 0)
            continue;
        const __m256d px = _mm256_add_pd(_mm256_set1_pd((double)(x0 + i)), step);
        const __m256d E0 = _mm256_add_pd(_mm256_mul_pd(a0, px), r0);
        const __m256d E1 = _mm256_add_pd(_mm256_mul_pd(a1, px), r1);
        const __m256d E2 = _mm256_add_pd(_mm256_mul_pd(a2, px), r2);
        const __m256d inv = c->inv != 0.0 ? _mm256_set1_pd(c->inv)
                                          : _mm256_div_pd(_mm256_set1_pd(1.0),
                                                          _mm256_add_pd(_mm256_add_pd(E0, E1), E2));
        double l1[4], l2[4];
        _mm256_storeu_pd(l1, _mm256_mul_pd(E1, inv));
        _mm256_storeu_pd(l2, _mm256_mul_pd(E2, inv));
        for (int j = 0; j < 4; j++) {
            if (!cov[i + j])
                continue;
            const __m256d L1 = _mm256_broadcast_sd(&l1[j]), L2 = _mm256_broadcast_sd(&l2[j]);
            const __m256d v = _mm256_add_pd(_mm256_add_pd(c0, _mm256_mul_pd(L1, d1)), _mm256_mul_pd(L2, d2));
            store4(rgba + 4 * (i + j), unorm8_avx2(v));
        }
    }
    for (; i < n; i++)
        if (cov[i])
            hgl_ref_color(c, x0 + i, rgba + 4 * i);
}

AVX2 static void zrange_avx2(const uint32_t *z, int n, uint32_t *lo, uint32_t *hi)
{
    if (n < 16) {
        hgl_ref_zrange(z, n, lo, hi);
        return;
    }
    __m256i mn = _mm256_loadu_si256((const __m256i *)z), mx = mn;
    int i = 8;
    for (; i + 8 <= n; i += 8) {
        const __m256i v = _mm256_loadu_si256((const __m256i *)(z + i));
        mn = _mm256_min_epu32(mn, v);
        mx = _mm256_max_epu32(mx, v);
    }
    __m128i m = _mm_min_epu32(_mm256_castsi256_si128(mn), _mm256_extracti128_si256(mn, 1));
    __m128i x = _mm_max_epu32(_mm256_castsi256_si128(mx), _mm256_extracti128_si256(mx, 1));
    m = _mm_min_epu32(m, _mm_shuffle_epi32(m, 0x4e));
    m = _mm_min_epu32(m, _mm_shuffle_epi32(m, 0xb1));
    x = _mm_max_epu32(x, _mm_shuffle_epi32(x, 0x4e));
    x = _mm_max_epu32(x, _mm_shuffle_epi32(x, 0xb1));
    uint32_t l = (uint32_t)_mm_cvtsi128_si32(m), h = (uint32_t)_mm_cvtsi128_si32(x);
    for (; i < n; i++) {
        l = z[i] < l ? z[i] : l;
        h = z[i] > h ? z[i] : h;
    }
    *lo = l;
    *hi = h;
}

/* The four texels of GL_LINEAR in one level, weighted: lane k is channel k
 * of ((w00 t00 + w10 t10) + w01 t01) + w11 t11 (see hgl_ref_bilinear).
 * i, j: the texel below (u - 1/2, v - 1/2); al, be: the fractions. */
AVX2 static inline __m256d bilinear_sum(const struct hgl_teximage *im, int i, int j, double al,
                                        double be)
{
    const unsigned mw = (unsigned)im->width - 1u, mh = (unsigned)im->height - 1u;
    const size_t x0 = (unsigned)i & mw, x1 = ((unsigned)i + 1u) & mw;
    const size_t y0 = ((unsigned)j & mh) * (size_t)im->width;
    const size_t y1 = (((unsigned)j + 1u) & mh) * (size_t)im->width;
    const uint8_t *tx = im->texels;
    int q00, q10, q01, q11;
    memcpy(&q00, tx + (y0 + x0) * 4, 4);
    memcpy(&q10, tx + (y0 + x1) * 4, 4);
    memcpy(&q01, tx + (y1 + x0) * 4, 4);
    memcpy(&q11, tx + (y1 + x1) * 4, 4);
    const double *u8 = hgl_ref_unorm8_to_double;
    const __m256d t00 = _mm256_i32gather_pd(u8, _mm_cvtepu8_epi32(_mm_cvtsi32_si128(q00)), 8);
    const __m256d t10 = _mm256_i32gather_pd(u8, _mm_cvtepu8_epi32(_mm_cvtsi32_si128(q10)), 8);
    const __m256d t01 = _mm256_i32gather_pd(u8, _mm_cvtepu8_epi32(_mm_cvtsi32_si128(q01)), 8);
    const __m256d t11 = _mm256_i32gather_pd(u8, _mm_cvtepu8_epi32(_mm_cvtsi32_si128(q11)), 8);
    const __m256d w00 = _mm256_set1_pd((1.0 - al) * (1.0 - be)), w10 = _mm256_set1_pd(al * (1.0 - be));
    const __m256d w01 = _mm256_set1_pd((1.0 - al) * be), w11 = _mm256_set1_pd(al * be);
    return _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(w00, t00), _mm256_mul_pd(w10, t10)),
                                       _mm256_mul_pd(w01, t01)),
                         _mm256_mul_pd(w11, t11));
}

/* The coordinates of both levels at once, lanes (s, t) of a and of b: false
 * when some lane is outside the range where hgl_ifloor is floor. */
AVX2 static inline bool pair_coords(const struct hgl_teximage *a, const struct hgl_teximage *b,
                                    double s, double t, int idx[4], double fr[4])
{
    const __m256d st = _mm256_setr_pd(s, t, s, t);
    const __m256d size = _mm256_setr_pd(a->width, a->height, b->width, b->height);
    const __m256d u = _mm256_mul_pd(_mm256_sub_pd(st, _mm256_floor_pd(st)), size);
    const __m256d c = _mm256_sub_pd(u, _mm256_set1_pd(0.5));
    const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(c, _mm256_set1_pd(-1e9), _CMP_GT_OQ),
                                     _mm256_cmp_pd(c, _mm256_set1_pd(1e9), _CMP_LE_OQ));
    if (_mm256_movemask_pd(ok) != 15)
        return false;
    const __m256d fl = _mm256_floor_pd(c);
    _mm_storeu_si128((__m128i *)idx, _mm256_cvttpd_epi32(fl));
    _mm256_storeu_pd(fr, _mm256_sub_pd(c, fl));
    return true;
}

AVX2 static void bilinear_avx2(const struct hgl_teximage *im, double s, double t, double out[4])
{
    int idx[4];
    double fr[4];
    if (!pair_coords(im, im, s, t, idx, fr)) {
        hgl_ref_bilinear(im, s, t, out);
        return;
    }
    _mm256_storeu_pd(out, bilinear_sum(im, idx[0], idx[1], fr[0], fr[1]));
}

AVX2 static void trilinear_avx2(const struct hgl_teximage *a, const struct hgl_teximage *b,
                                double s, double t, double f, double out[4])
{
    int idx[4];
    double fr[4];
    if (!pair_coords(a, b, s, t, idx, fr)) {
        hgl_ref_trilinear(a, b, s, t, f, out);
        return;
    }
    const __m256d A = bilinear_sum(a, idx[0], idx[1], fr[0], fr[1]);
    const __m256d B = bilinear_sum(b, idx[2], idx[3], fr[2], fr[3]);
    _mm256_storeu_pd(out, _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(1.0 - f), A),
                                        _mm256_mul_pd(_mm256_set1_pd(f), B)));
}


/* --- the single-precision texture stage (kern_ftex.h), eight pixels at once */

AVX2 static inline __m256 sel_ps(__m256 m, __m256 a, __m256 b) /* m ? a : b */
{
    return _mm256_blendv_ps(b, a, m);
}

/* hgl_ftex_log2, lane by lane. */
AVX2 static inline __m256 ftex_log2_avx2(__m256 m)
{
    const __m256i b = _mm256_castps_si256(m);
    __m256i e = _mm256_sub_epi32(_mm256_and_si256(_mm256_srli_epi32(b, 23), _mm256_set1_epi32(0xff)),
                                 _mm256_set1_epi32(127));
    __m256 x = _mm256_castsi256_ps(_mm256_or_si256(_mm256_and_si256(b, _mm256_set1_epi32(0x7fffff)),
                                                   _mm256_set1_epi32(0x3f800000)));
    const __m256 big = _mm256_cmp_ps(x, _mm256_set1_ps(HGL_FTEX_SQRT2), _CMP_GT_OQ);
    x = sel_ps(big, _mm256_mul_ps(x, _mm256_set1_ps(0.5f)), x);
    e = _mm256_sub_epi32(e, _mm256_castps_si256(big)); /* + 1 where big (-1 lanes) */
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 z = _mm256_div_ps(_mm256_sub_ps(x, one), _mm256_add_ps(x, one));
    const __m256 z2 = _mm256_mul_ps(z, z);
    __m256 p = _mm256_add_ps(_mm256_set1_ps(HGL_FTEX_L5), _mm256_mul_ps(z2, _mm256_set1_ps(HGL_FTEX_L7)));
    p = _mm256_add_ps(_mm256_set1_ps(HGL_FTEX_L3), _mm256_mul_ps(z2, p));
    p = _mm256_add_ps(_mm256_set1_ps(HGL_FTEX_L1), _mm256_mul_ps(z2, p));
    __m256 l = _mm256_add_ps(_mm256_cvtepi32_ps(e), _mm256_mul_ps(z, p));
    const __m256 inf = _mm256_set1_ps(INFINITY), ninf = _mm256_set1_ps(-INFINITY);
    const __m256 nan = _mm256_cmp_ps(m, m, _CMP_UNORD_Q);
    l = sel_ps(_mm256_cmp_ps(m, _mm256_set1_ps(FLT_MIN), _CMP_GE_OQ), l, sel_ps(nan, inf, ninf));
    return sel_ps(_mm256_cmp_ps(m, inf, _CMP_EQ_OQ), inf, l);
}

/* The least (max false) or the greatest (max true) of eight ints. */
AVX2 static inline int extreme8(__m256i v, bool max)
{
    __m128i a = _mm256_castsi256_si128(v), b = _mm256_extracti128_si256(v, 1);
    a = max ? _mm_max_epi32(a, b) : _mm_min_epi32(a, b);
    b = _mm_shuffle_epi32(a, 0x4e);
    a = max ? _mm_max_epi32(a, b) : _mm_min_epi32(a, b);
    b = _mm_shuffle_epi32(a, 0xb1);
    a = max ? _mm_max_epi32(a, b) : _mm_min_epi32(a, b);
    return _mm_cvtsi128_si32(a);
}

/* GL_LINEAR's lattice in a level for eight (s, t), as hgl_ftex_sample has
 * it: the texel below (u - 1/2, v - 1/2), column i0 and row j0 (jm
 * wrapped), and the four texels' weights from the fractions al and be
 * (w[0] .. w[3]: 00, 10, 01, 11). */
struct ftex_lattice {
    __m256i i0, j0, jm;
    __m256 w[4];
};

/* The lattice in levels of sizes W x H (heights less one mh), lane by lane. */
AVX2 __attribute__((always_inline)) static inline void
ftex_lattice_v(__m256 W, __m256 H, __m256i mh, __m256 s, __m256 t, struct ftex_lattice *L)
{
    const __m256 u = _mm256_mul_ps(_mm256_sub_ps(s, _mm256_floor_ps(s)), W);
    const __m256 v = _mm256_mul_ps(_mm256_sub_ps(t, _mm256_floor_ps(t)), H);
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 a = _mm256_sub_ps(u, half), b = _mm256_sub_ps(v, half);
    const __m256 fa = _mm256_floor_ps(a), fb = _mm256_floor_ps(b);
    L->i0 = _mm256_cvttps_epi32(fa);
    L->j0 = _mm256_cvttps_epi32(fb);
    L->jm = _mm256_and_si256(L->j0, mh);
    const __m256 al = _mm256_sub_ps(a, fa), be = _mm256_sub_ps(b, fb);
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 nal = _mm256_sub_ps(one, al), nbe = _mm256_sub_ps(one, be);
    L->w[0] = _mm256_mul_ps(nal, nbe);
    L->w[1] = _mm256_mul_ps(al, nbe);
    L->w[2] = _mm256_mul_ps(nal, be);
    L->w[3] = _mm256_mul_ps(al, be);
}

AVX2 __attribute__((always_inline)) static inline void
ftex_lattice(const struct hgl_teximage *im, __m256 s, __m256 t, struct ftex_lattice *L)
{
    ftex_lattice_v(_mm256_set1_ps((float)im->width), _mm256_set1_ps((float)im->height),
                   _mm256_set1_epi32(im->height - 1), s, t, L);
}

/* The offsets in the level of the lattice's four texels: columns i0 and
 * i0 + 1 of rows j0 and j0 + 1, wrapped (at[0] .. at[3]: 00, 10, 01, 11),
 * in levels whose sides less one are mw and mh and whose width is 1 << sh,
 * lane by lane. */
AVX2 __attribute__((always_inline)) static inline void
ftex_lattice_at_v(const struct ftex_lattice *L, __m256i mw, __m256i mh, __m256i sh, __m256i at[4])
{
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i x0 = _mm256_and_si256(L->i0, mw), x1 = _mm256_and_si256(_mm256_add_epi32(L->i0, one), mw);
    const __m256i y0 = _mm256_sllv_epi32(L->jm, sh);
    const __m256i y1 = _mm256_sllv_epi32(_mm256_and_si256(_mm256_add_epi32(L->j0, one), mh), sh);
    at[0] = _mm256_add_epi32(y0, x0);
    at[1] = _mm256_add_epi32(y0, x1);
    at[2] = _mm256_add_epi32(y1, x0);
    at[3] = _mm256_add_epi32(y1, x1);
}

AVX2 __attribute__((always_inline)) static inline void
ftex_lattice_at(const struct hgl_teximage *im, const struct ftex_lattice *L, __m256i at[4])
{
    ftex_lattice_at_v(L, _mm256_set1_epi32(im->width - 1), _mm256_set1_epi32(im->height - 1),
                      _mm256_set1_epi32(__builtin_ctz((unsigned)im->width)), at);
}

/* GL_NEAREST's texel offset in levels of sizes W x H (sides less one mw,
 * mh; width 1 << sh) at (s, t), lane by lane, as hgl_ftex_sample has it. */
AVX2 __attribute__((always_inline)) static inline __m256i
ftex_nearest_at_v(__m256 W, __m256 H, __m256i mw, __m256i mh, __m256i sh, __m256 s, __m256 t)
{
    const __m256 u = _mm256_mul_ps(_mm256_sub_ps(s, _mm256_floor_ps(s)), W);
    const __m256 v = _mm256_mul_ps(_mm256_sub_ps(t, _mm256_floor_ps(t)), H);
    const __m256i x = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_floor_ps(u)), mw);
    const __m256i y = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_floor_ps(v)), mh);
    return _mm256_add_epi32(_mm256_sllv_epi32(y, sh), x);
}

/* The four channels (0..255) of eight texels g, a vector each. */
AVX2 __attribute__((always_inline)) static inline void ftex_channels(__m256i g, __m256 out[4])
{
    for (int k = 0; k < 4; k++)
        out[k] = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(g, 8 * k), _mm256_set1_epi32(0xff)));
}

/* ((w00 t00 + w10 t10) + w01 t01) + w11 t11 channel by channel, from the
 * four texels g (0..255 per channel, a byte each) with weights w. */
AVX2 __attribute__((always_inline)) static inline void ftex_weigh(const __m256i g[4], const __m256 w[4],
                                                                 __m256 out[4])
{
    const __m256i m8 = _mm256_set1_epi32(0xff);
    for (int k = 0; k < 4; k++) {
        __m256 sum = _mm256_setzero_ps();
        for (int n = 0; n < 4; n++) {
            const __m256 t = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(g[n], 8 * k), m8));
            const __m256 wt = _mm256_mul_ps(w[n], t);
            sum = n ? _mm256_add_ps(sum, wt) : wt;
        }
        out[k] = sum;
    }
}

/* Eight lanes' texel pairs, lanes 0 .. 3 in a and 4 .. 7 in b (a lane's
 * column i0 in its low half, i0 + 1 in its high half), as the eight first
 * texels (*lo) and the eight second (*hi). */
AVX2 __attribute__((always_inline)) static inline void ftex_pairs_split(__m256i a, __m256i b, __m256i *lo,
                                                                       __m256i *hi)
{
    const __m256 fa = _mm256_castsi256_ps(a), fb = _mm256_castsi256_ps(b);
    *lo = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(fa, fb, 0x88)), 0xD8);
    *hi = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(fa, fb, 0xDD)), 0xD8);
}

/* The four texels of GL_LINEAR for eight pixels at the lattice L.
 * Where all eight lanes are pixels to draw (full), share one row j0 and
 * have their columns within eight texels of each other, away from the
 * level's right edge, as along a row of a magnified or nearly one-to-one
 * texture: from two loads of nine texels per row and a permutation each.
 * Else gathered (and at once for a vector not full: a short span, where
 * the test would cost more than it saves): where no lane's column i0 is
 * the level's last (whose neighbour wraps to column 0), a row's two
 * texels as one 64-bit element, half as many elements to gather. */
AVX2 static inline void ftex_texels4(const struct hgl_teximage *im, bool full,
                                     const struct ftex_lattice *L, __m256i g[4])
{
    const int *tx = (const int *)(const void *)im->texels;
    if (full) {
        const int ilo = extreme8(L->i0, false), imax = extreme8(L->i0, true);
        const int jlo = extreme8(L->jm, false), jmax = extreme8(L->jm, true);
        if (jlo == jmax && ilo >= 0 && imax - ilo < 8 && ilo <= im->width - 9) {
            const size_t w = (size_t)im->width;
            const int *r0 = tx + (size_t)jlo * w + (size_t)ilo;
            const int *r1 = tx + (size_t)(((unsigned)jlo + 1u) & ((unsigned)im->height - 1u)) * w +
                            (size_t)ilo;
            const __m256i rel = _mm256_sub_epi32(L->i0, _mm256_set1_epi32(ilo));
            const int *rows[4] = {r0, r0 + 1, r1, r1 + 1};
            for (int k = 0; k < 4; k++)
                g[k] = _mm256_permutevar8x32_epi32(
                    _mm256_loadu_si256((const __m256i *)(const void *)rows[k]), rel);
            return;
        }
    }
    __m256i at[4];
    ftex_lattice_at(im, L, at);
    const __m256i mw = _mm256_set1_epi32(im->width - 1);
    if (_mm256_testz_si256(_mm256_cmpeq_epi32(_mm256_and_si256(L->i0, mw), mw), _mm256_set1_epi32(-1))) {
        const long long *t64 = (const long long *)(const void *)tx;
        for (int r = 0; r < 2; r++) {
            const __m256i a = _mm256_i32gather_epi64(t64, _mm256_castsi256_si128(at[2 * r]), 4);
            const __m256i b = _mm256_i32gather_epi64(t64, _mm256_extracti128_si256(at[2 * r], 1), 4);
            ftex_pairs_split(a, b, &g[2 * r], &g[2 * r + 1]);
        }
        return;
    }
    for (int k = 0; k < 4; k++)
        g[k] = _mm256_i32gather_epi32(tx, at[k], 4);
}

/* hgl_ftex_sample for eight (s, t) in one level (inline: a call would pass
 * the vectors through memory).  few: the lanes to fetch one by one, when
 * at most two have a pixel (GL_NEAREST only: under GL_LINEAR such a vector
 * goes to ftex_sparse). */
AVX2 __attribute__((always_inline)) static inline void
ftex_sample_avx2(const struct hgl_teximage *im, bool lin, __m256 s, __m256 t, bool full,
                 unsigned few, __m256 out[4])
{
    if (!lin) {
        const int *tx = (const int *)(const void *)im->texels;
        const __m256i at = ftex_nearest_at_v(
            _mm256_set1_ps((float)im->width), _mm256_set1_ps((float)im->height), _mm256_set1_epi32(im->width - 1),
            _mm256_set1_epi32(im->height - 1), _mm256_set1_epi32(__builtin_ctz((unsigned)im->width)), s, t);
        __m256i g;
        if (few) { /* (a few lanes: one by one, as a gather costs as much for a
                    * lane as for eight on some CPUs, and takes longer) */
            int ix[8];
            _mm256_storeu_si256((__m256i *)(void *)ix, at);
            g = _mm256_setzero_si256();
            for (unsigned q = few; q; q &= q - 1) {
                const int j = __builtin_ctz(q);
                const __m256i lane = _mm256_cmpeq_epi32(_mm256_set1_epi32(j), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
                g = _mm256_blendv_epi8(g, _mm256_set1_epi32(tx[ix[j]]), lane);
            }
        } else {
            g = _mm256_i32gather_epi32(tx, at, 4);
        }
        ftex_channels(g, out);
        return;
    }
    struct ftex_lattice L;
    ftex_lattice(im, s, t, &L);
    __m256i g[4];
    ftex_texels4(im, full, &L, g);
    ftex_weigh(g, L.w, out);
}

/* GL_LINEAR in one level for the lanes of mask few: lane j's filtered
 * texel, its four channels a vector, in out[j].  The lattice and weights
 * eight lanes at once as ftex_sample_avx2 has them,
 * then each pixel's four texels and their weighted sum channel by channel
 * in the same order, ((w00 t00 + w10 t10) + w01 t01) + w11 t11. */
AVX2 __attribute__((always_inline)) static inline void
ftex_lin_pixels(const struct hgl_teximage *im, __m256 s, __m256 t, unsigned few, __m128 out[8])
{
    struct ftex_lattice L;
    ftex_lattice(im, s, t, &L);
    __m256i at[4];
    ftex_lattice_at(im, &L, at);
    int ix[4][8];
    float w[4][8];
    for (int k = 0; k < 4; k++)
        _mm256_storeu_si256((__m256i *)(void *)ix[k], at[k]);
    for (int k = 0; k < 4; k++)
        _mm256_storeu_ps(w[k], L.w[k]);
    const int *tx = (const int *)(const void *)im->texels;
    for (unsigned q = few; q; q &= q - 1) {
        const int j = __builtin_ctz(q);
        __m128 sum = _mm_setzero_ps();
        for (int k = 0; k < 4; k++) {
            const __m128 tk = _mm_cvtepi32_ps(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(tx[ix[k][j]])));
            const __m128 wt = _mm_mul_ps(_mm_set1_ps(w[k][j]), tk);
            sum = k ? _mm_add_ps(sum, wt) : wt;
        }
        out[j] = sum;
    }
}

/* A vector's values of hgl_ftex_chunk, lane by lane: a chunk's own in every
 * lane (ftex_avx2), or each lane its own row's (ftex_box_avx2). */
struct ftex_lanes {
    __m256 sp, tp, qp, S0, S1, T0, T1, Q0, Q1, lam;
    __m256 e[3], a[3];
};

/* hgl_ftex_finish's l1 and l2 at steps fi (smooth color): the edges over
 * their sum, which is 1 throughout when affine. */
AVX2 __attribute__((always_inline)) static inline void
ftex_bary_avx2(const struct ftex_lanes *v, bool affine, __m256 fi, __m256 *l1, __m256 *l2)
{
    const __m256 E1 = _mm256_add_ps(v->e[1], _mm256_mul_ps(v->a[1], fi));
    const __m256 E2 = _mm256_add_ps(v->e[2], _mm256_mul_ps(v->a[2], fi));
    *l1 = E1;
    *l2 = E2;
    if (!affine) {
        const __m256 E0 = _mm256_add_ps(v->e[0], _mm256_mul_ps(v->a[0], fi));
        const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_add_ps(_mm256_add_ps(E0, E1), E2));
        *l1 = _mm256_mul_ps(E1, inv);
        *l2 = _mm256_mul_ps(E2, inv);
    }
}

/* hgl_ftex_finish's fragment color, channel by channel: c0, or (smooth)
 * c0 + l1 d1 + l2 d2. */
AVX2 __attribute__((always_inline)) static inline void
ftex_color_avx2(const struct hgl_ftex_args *f, __m256 l1, __m256 l2, __m256 cf[4])
{
    for (int k = 0; k < 4; k++) {
        cf[k] = _mm256_set1_ps(f->c0[k]);
        if (f->smooth)
            cf[k] = _mm256_add_ps(_mm256_add_ps(cf[k], _mm256_mul_ps(l1, _mm256_set1_ps(f->d1[k]))),
                                  _mm256_mul_ps(l2, _mm256_set1_ps(f->d2[k])));
    }
}

/* hgl_ftex_env for eight pixels: the filtered texels T and fragment colors
 * cf (not read with replace) as eight RGBA8 pixels. */
AVX2 __attribute__((always_inline)) static inline __m256i ftex_env_avx2(bool replace, const __m256 T[4],
                                                                       const __m256 cf[4])
{
    __m256i ch[4];
    for (int k = 0; k < 4; k++) {
        __m256 y = replace ? T[k] : _mm256_mul_ps(cf[k], T[k]);
        y = _mm256_add_ps(y, _mm256_set1_ps(0.5f));
        y = _mm256_max_ps(y, _mm256_setzero_ps());
        y = _mm256_min_ps(y, _mm256_set1_ps(255.0f));
        ch[k] = _mm256_cvttps_epi32(y);
    }
    return _mm256_or_si256(_mm256_or_si256(ch[0], _mm256_slli_epi32(ch[1], 8)),
                           _mm256_or_si256(_mm256_slli_epi32(ch[2], 16), _mm256_slli_epi32(ch[3], 24)));
}

/* T = (1 - fr) T + fr U channel by channel: between two levels. */
AVX2 __attribute__((always_inline)) static inline void ftex_mix_avx2(__m256 T[4], const __m256 U[4],
                                                                    __m256 fr)
{
    const __m256 nf = _mm256_sub_ps(_mm256_set1_ps(1.0f), fr);
    for (int k = 0; k < 4; k++)
        T[k] = _mm256_add_ps(_mm256_mul_ps(nf, T[k]), _mm256_mul_ps(fr, U[k]));
}

/* The rest of a vector for the lanes of mask few (at most two) under
 * GL_LINEAR within the levels, pixel by pixel, each pixel's four channels a
 * vector: the same operations per channel as the eight-lane code, from its
 * coordinates ss, tt, its fractions fv between the levels and its
 * barycentrics l1, l2 (smooth); lane j to out + 4 j. */
AVX2 static void ftex_sparse(const struct hgl_ftex_args *f, struct hgl_ftex_levels L, __m256 ss,
                             __m256 tt, __m256 fv, __m256 v1, __m256 v2, unsigned few,
                             uint8_t *out)
{
    const struct hgl_sampler *sm = f->sm;
    const __m256 one = _mm256_set1_ps(1.0f);
    __m128 A[8], B[8];
    ftex_lin_pixels(&sm->level[L.la], ss, tt, few, A);
    float fr[8], nf[8], l1[8], l2[8];
    if (L.la != L.lb) {
        ftex_lin_pixels(&sm->level[L.lb], ss, tt, few, B);
        _mm256_storeu_ps(fr, fv);
        _mm256_storeu_ps(nf, _mm256_sub_ps(one, fv));
    }
    if (f->smooth) {
        _mm256_storeu_ps(l1, v1);
        _mm256_storeu_ps(l2, v2);
    }
    const __m128 c0 = _mm_loadu_ps(f->c0), d1 = _mm_loadu_ps(f->d1), d2 = _mm_loadu_ps(f->d2);
    for (unsigned q = few; q; q &= q - 1) {
        const int j = __builtin_ctz(q);
        __m128 y = A[j];
        if (L.la != L.lb)
            y = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(nf[j]), y), _mm_mul_ps(_mm_set1_ps(fr[j]), B[j]));
        if (!f->replace) {
            __m128 cf = c0;
            if (f->smooth)
                cf = _mm_add_ps(_mm_add_ps(cf, _mm_mul_ps(_mm_set1_ps(l1[j]), d1)),
                                _mm_mul_ps(_mm_set1_ps(l2[j]), d2));
            y = _mm_mul_ps(cf, y);
        }
        y = _mm_add_ps(y, _mm_set1_ps(0.5f));
        y = _mm_max_ps(y, _mm_setzero_ps());
        y = _mm_min_ps(y, _mm_set1_ps(255.0f));
        store4(out + 4 * j, _mm_cvttps_epi32(y));
    }
}

/* hgl_to_float of four doubles: beyond the float range the infinity of
 * its sign (where the conversion itself would round to FLT_MAX), NaN as
 * NaN, the rest rounded to nearest as the conversion of one double is. */
AVX2 static inline __m128 ftex_to_float4(__m256d d)
{
    const __m256d big = _mm256_set1_pd(FLT_MAX), nbig = _mm256_set1_pd(-FLT_MAX);
    d = _mm256_blendv_pd(d, _mm256_set1_pd(INFINITY), _mm256_cmp_pd(d, big, _CMP_GT_OQ));
    d = _mm256_blendv_pd(d, _mm256_set1_pd(-INFINITY), _mm256_cmp_pd(d, nbig, _CMP_LT_OQ));
    return _mm256_cvtpd_ps(d);
}

/* o[k] = ftex_to_float4(d[k]) for k < n: by the conversion itself unless a
 * value is beyond the float range (rare), where it rounds as
 * ftex_to_float4 does. */
AVX2 static inline void ftex_to_float4_n(const __m256d *d, int n, __m128 *o)
{
    const __m256d abs = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
    __m256d big = _mm256_setzero_pd();
    for (int k = 0; k < n; k++)
        big = _mm256_or_pd(big, _mm256_cmp_pd(_mm256_and_pd(d[k], abs), _mm256_set1_pd(FLT_MAX), _CMP_GT_OQ));
    if (_mm256_movemask_pd(big)) {
        for (int k = 0; k < n; k++)
            o[k] = ftex_to_float4(d[k]);
    } else {
        for (int k = 0; k < n; k++)
            o[k] = _mm256_cvtpd_ps(d[k]);
    }
}

/* A chunk's float values from v: sp, tp, qp, S0, S1, T0, T1, Q0, Q1, then
 * (smooth, else 0) e[0 .. 2] and a[0 .. 2]. */
AVX2 static inline void ftex_chunk_values(const struct hgl_ftex_args *f, const float v[15],
                                          struct hgl_ftex_chunk *c)
{
    c->sp = v[0];
    c->tp = v[1];
    c->qp = v[2];
    c->S0 = v[3];
    c->S1 = v[4];
    c->T0 = v[5];
    c->T1 = v[6];
    c->Q0 = v[7];
    c->Q1 = v[8];
    for (int k = 0; k < 3; k++) {
        c->e[k] = f->smooth ? v[9 + k] : 0.0f;
        c->a[k] = f->smooth ? v[12 + k] : 0.0f;
    }
}

/* hgl_ftex_setup: the same double operations, four at a time, and the
 * same conversions. */
AVX2 static inline void ftex_setup_avx2(const struct hgl_ftex_args *f, int x0,
                                        struct hgl_ftex_chunk *c)
{
    const int base = x0 & ~(HGL_CHUNK - 1);
    c->off = x0 - base;
    const double pxs = base + 0.5;
    const __m256d px = _mm256_set1_pd(pxs);
    /* the planes S, T, Q and the first edge at the group's first pixel */
    const __m256d p = _mm256_add_pd(_mm256_mul_pd(_mm256_setr_pd(f->S[0], f->T[0], f->Q[0], f->a[0]), px),
                                    _mm256_setr_pd(f->rs, f->rt, f->rq, f->r[0]));
    const double E1 = f->a[1] * pxs + f->r[1], E2 = f->a[2] * pxs + f->r[2];
    const __m128d hi = _mm256_extractf128_pd(p, 1);
    const double qp = _mm_cvtsd_f64(hi), E0 = _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
    const double nq = hgl_ftex_scale(f->affine ? f->qa : qp);
    const double ne = f->smooth ? hgl_ftex_scale(f->affine ? f->ea : E0 + E1 + E2) : 1.0;
    const __m256d vq = _mm256_set1_pd(nq), ve = _mm256_set1_pd(ne);
    float v[16];
    /* sp, tp, qp, S0; S1, T0, T1, Q0; Q1, e0, e1, e2; a0, a1, a2 */
    _mm_storeu_ps(v, ftex_to_float4(_mm256_mul_pd(_mm256_blend_pd(p, _mm256_set1_pd(f->S[0]), 8), vq)));
    _mm_storeu_ps(v + 4, ftex_to_float4(_mm256_mul_pd(_mm256_setr_pd(f->S[1], f->T[0], f->T[1], f->Q[0]), vq)));
    _mm_storeu_ps(v + 8, ftex_to_float4(_mm256_mul_pd(_mm256_setr_pd(f->Q[1], E0, E1, E2),
                                                      _mm256_setr_pd(nq, ne, ne, ne))));
    _mm_storeu_ps(v + 12, ftex_to_float4(_mm256_mul_pd(_mm256_setr_pd(f->a[0], f->a[1], f->a[2], 0.0), ve)));
    ftex_chunk_values(f, v, c);
    hgl_ftex_setup_sampler(f, c);
}

/* What ftex_vector did with its vector. */
enum ftex_done {
    FTEX_PX,   /* the eight pixels' colors are in *px */
    FTEX_OUT,  /* the active lanes went one by one to out + 4 j (ftex_sparse) */
    FTEX_EACH, /* nothing: the active lanes sample different levels (see
                * hgl_ftex_agree), and are to be done pixel by pixel */
};

/* hgl_ftex_lambda, lane by lane. */
AVX2 static inline __m256 ftex_lambda_avx2(const struct hgl_ftex_chunk *c, __m256 ux, __m256 uy, __m256 vx,
                                          __m256 vy)
{
    const __m256 A = _mm256_add_ps(_mm256_mul_ps(ux, ux), _mm256_mul_ps(vx, vx));
    const __m256 B = _mm256_add_ps(_mm256_mul_ps(uy, uy), _mm256_mul_ps(vy, vy));
    const __m256 l = _mm256_mul_ps(_mm256_set1_ps(0.5f), ftex_log2_avx2(_mm256_max_ps(A, B)));
    return _mm256_min_ps(_mm256_max_ps(l, _mm256_set1_ps(c->lmin)), _mm256_set1_ps(c->lmax));
}

/* hgl_ftex_coords at steps fi: s/q, t/q and the clamped level of detail. */
AVX2 __attribute__((always_inline)) static inline void
ftex_coords_avx2(const struct hgl_ftex_chunk *c, const struct ftex_lanes *v, __m256 fi, __m256 *s,
                 __m256 *t, __m256 *lam)
{
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 sp = _mm256_add_ps(v->sp, _mm256_mul_ps(v->S0, fi));
    const __m256 tp = _mm256_add_ps(v->tp, _mm256_mul_ps(v->T0, fi));
    __m256 ss = sp, tt = tp, l = v->lam;
    if (!c->affine) {
        const __m256 W = _mm256_set1_ps(c->w), H = _mm256_set1_ps(c->h);
        const __m256 qp = _mm256_add_ps(v->qp, _mm256_mul_ps(v->Q0, fi));
        const __m256 iq = _mm256_div_ps(one, qp);
        ss = _mm256_mul_ps(sp, iq);
        tt = _mm256_mul_ps(tp, iq);
        const __m256 ux = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(v->S0, _mm256_mul_ps(ss, v->Q0)), iq), W);
        const __m256 uy = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(v->S1, _mm256_mul_ps(ss, v->Q1)), iq), W);
        const __m256 vx = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(v->T0, _mm256_mul_ps(tt, v->Q0)), iq), H);
        const __m256 vy = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(v->T1, _mm256_mul_ps(tt, v->Q1)), iq), H);
        l = ftex_lambda_avx2(c, ux, uy, vx, vy);
    }
    *s = ss;
    *t = tt;
    *lam = l;
}

/* The stage for the active lanes am (coverage bytes cv) of a vector of
 * steps fi whose chunk values are v, lane by lane; c has the sampler's
 * values and affine (the same in every lane).  full: all eight lanes are
 * active and v the same in each (ftex_texels4). */
AVX2 __attribute__((always_inline)) static inline enum ftex_done
ftex_vector(const struct hgl_ftex_args *f, const struct hgl_ftex_chunk *c, const struct ftex_lanes *v,
            __m256 fi, int am, const uint8_t *cv, bool full, uint8_t *out, __m256i *px)
{
    const struct hgl_sampler *sm = f->sm;
    __m256 ss, tt, l;
    ftex_coords_avx2(c, v, fi, &ss, &tt, &l);
    /* The levels: hgl_ftex_choose's answer for the whole vector when every
     * active lane magnifies, or (*_MIPMAP_LINEAR) every active lane blends
     * the same two levels; else lane by lane, and one vector only when the
     * lanes agree. */
    const __m256 fl = _mm256_floor_ps(l);
    __m256 fv = _mm256_setzero_ps();
    struct hgl_ftex_levels L;
    if ((_mm256_movemask_ps(_mm256_cmp_ps(l, _mm256_set1_ps(c->cmag), _CMP_GT_OQ)) & am) == 0) {
        L = (struct hgl_ftex_levels){sm->base_level, sm->base_level, 0.0f,
                                     sm->mag_filter == HGL_FILTER_LINEAR};
    } else {
        float lam[8], fls[8];
        _mm256_storeu_ps(lam, l);
        _mm256_storeu_ps(fls, fl);
        const int first = __builtin_ctz((unsigned)am);
        const bool mipl = sm->min_filter == HGL_FILTER_NEAREST_MIPMAP_LINEAR ||
                          sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR;
        const __m256 above = _mm256_and_ps(
            _mm256_cmp_ps(l, _mm256_set1_ps(c->cmag), _CMP_GT_OQ),
            _mm256_cmp_ps(l, _mm256_set1_ps((float)(sm->max_level - sm->base_level)), _CMP_LT_OQ));
        const __m256 samefl = _mm256_cmp_ps(fl, _mm256_set1_ps(fls[first]), _CMP_EQ_OQ);
        if (mipl && (_mm256_movemask_ps(_mm256_and_ps(above, samefl)) & am) == am) {
            const int d = sm->base_level + (int)fls[first];
            L = (struct hgl_ftex_levels){d, d + 1, 0.0f, sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR};
            fv = _mm256_sub_ps(l, fl);
        } else {
            float fr[8];
            if (!hgl_ftex_agree(sm, c, lam, cv, 8, first, &L, fr))
                return FTEX_EACH;
            fv = _mm256_loadu_ps(fr);
        }
    }
    __m256 l1 = _mm256_setzero_ps(), l2 = l1;
    if (f->smooth)
        ftex_bary_avx2(v, c->affine, fi, &l1, &l2);
    /* (the lanes to fetch one by one: at most two) */
    const unsigned few = __builtin_popcount((unsigned)am) <= 2 ? (unsigned)am : 0u;
    if (few && L.lin) {
        ftex_sparse(f, L, ss, tt, fv, l1, l2, few, out);
        return FTEX_OUT;
    }
    __m256 T[4];
    ftex_sample_avx2(&sm->level[L.la], L.lin, ss, tt, full, few, T);
    if (L.la != L.lb) {
        __m256 U[4];
        ftex_sample_avx2(&sm->level[L.lb], L.lin, ss, tt, full, few, U);
        ftex_mix_avx2(T, U, fv);
    }
    /* hgl_ftex_finish */
    __m256 cf[4]; /* (not read with replace) */
    if (!f->replace)
        ftex_color_avx2(f, l1, l2, cf);
    *px = ftex_env_avx2(f->replace, T, cf);
    return FTEX_PX;
}

AVX2 static void ftex_avx2(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov,
                           uint8_t *rgba)
{
    struct hgl_ftex_chunk c;
    ftex_setup_avx2(f, x0, &c);
    const struct ftex_lanes v = {_mm256_set1_ps(c.sp),
                                 _mm256_set1_ps(c.tp),
                                 _mm256_set1_ps(c.qp),
                                 _mm256_set1_ps(c.S0),
                                 _mm256_set1_ps(c.S1),
                                 _mm256_set1_ps(c.T0),
                                 _mm256_set1_ps(c.T1),
                                 _mm256_set1_ps(c.Q0),
                                 _mm256_set1_ps(c.Q1),
                                 _mm256_set1_ps(c.lam),
                                 {_mm256_set1_ps(c.e[0]), _mm256_set1_ps(c.e[1]), _mm256_set1_ps(c.e[2])},
                                 {_mm256_set1_ps(c.a[0]), _mm256_set1_ps(c.a[1]), _mm256_set1_ps(c.a[2])}};
    const __m256 lanes = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
    for (int i = 0; i < n; i += 8) {
        uint8_t cv[8];
        hgl_cov_lanes8(cv, cov + i, n - i);
        uint64_t c8;
        memcpy(&c8, cv, 8);
        if (!c8)
            continue;
        const __m256i act = _mm256_cmpgt_epi32(_mm256_cvtepu8_epi32(_mm_loadl_epi64((const __m128i *)cv)),
                                               _mm256_setzero_si256());
        const int am = _mm256_movemask_ps(_mm256_castsi256_ps(act));
        const __m256 fi = _mm256_add_ps(_mm256_set1_ps((float)(c.off + i)), lanes);
        __m256i px;
        const enum ftex_done done = ftex_vector(f, &c, &v, fi, am, cv, am == 0xff, rgba + 4 * i, &px);
        if (done == FTEX_EACH)
            hgl_ftex_each(f, &c, i, cv, 8, rgba);
        if (done != FTEX_PX)
            continue;
        /* (a masked store is slow on some CPUs: eight pixels of the chunk
         * are this thread's to write back as they were where inactive; past
         * the chunk's end, its active pixels one by one) */
        __m256i *dst = (__m256i *)(void *)(rgba + 4 * i);
        if (am == 0xff) {
            _mm256_storeu_si256(dst, px);
        } else if (n - i >= 8) {
            _mm256_storeu_si256(dst, _mm256_blendv_epi8(_mm256_loadu_si256(dst), px, act));
        } else {
            uint32_t w[8];
            _mm256_storeu_si256((__m256i *)(void *)w, px);
            for (unsigned m = (unsigned)am; m; m &= m - 1) {
                const int j = __builtin_ctz(m);
                memcpy(rgba + 4 * (i + j), &w[j], 4);
            }
        }
    }
}

/* hgl_ftex_scale of four doubles. */
AVX2 static inline __m256d ftex_scale4(__m256d v)
{
    const __m256d one = _mm256_set1_pd(1.0), inv = _mm256_div_pd(one, v);
    const __m256d abs = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
    const __m256d big = _mm256_set1_pd(DBL_MAX);
    const __m256d ok = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(v, _mm256_setzero_pd(), _CMP_NEQ_OQ),
                      _mm256_cmp_pd(_mm256_and_pd(v, abs), big, _CMP_LE_OQ)),
        _mm256_cmp_pd(_mm256_and_pd(inv, abs), big, _CMP_LE_OQ));
    return _mm256_blendv_pd(one, inv, ok);
}

/* A plane of x coefficient a, y coefficient yb and constant c at the
 * group's first pixel px of four rows py, as hgl_ftex_rows and
 * hgl_ftex_setup evaluate it: a px + (yb py + c). */
AVX2 static inline __m256d ftex_plane_rows4(double a, double px, double yb, __m256d py, double c)
{
    return _mm256_add_pd(_mm256_set1_pd(a * px),
                         _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(yb), py), _mm256_set1_pd(c)));
}

/* hgl_ftex_setup's values for rows j0 .. j0 + 3 of box b (a triangle not
 * affine: see ftex_box_affine_rows for the others), whose chunks
 * start at the group's first pixel px (see struct ftex_lanes): o[0 .. 8] sp,
 * tp, qp, S0, S1, T0, T1, Q0, Q1, o[9 .. 11] e, o[12 .. 14] a, a row a lane,
 * from the same double operations as hgl_ftex_setup with the row's values
 * of hgl_ftex_rows. */
AVX2 static inline void ftex_box_rows4(const struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                       double px, int j0, __m128 o[15])
{
    const __m256d py = _mm256_add_pd(_mm256_set1_pd((double)(b->y0 + j0)), _mm256_setr_pd(0.5, 1.5, 2.5, 3.5));
    const __m256d sp = ftex_plane_rows4(f->S[0], px, f->S[1], py, b->S2);
    const __m256d tp = ftex_plane_rows4(f->T[0], px, f->T[1], py, b->T2);
    const __m256d qp = ftex_plane_rows4(f->Q[0], px, f->Q[1], py, b->Q2);
    const __m256d nq = ftex_scale4(qp);
    __m256d d[15];
    d[0] = _mm256_mul_pd(sp, nq);
    d[1] = _mm256_mul_pd(tp, nq);
    d[2] = _mm256_mul_pd(qp, nq);
    const double planes[6] = {f->S[0], f->S[1], f->T[0], f->T[1], f->Q[0], f->Q[1]};
    for (int k = 0; k < 6; k++)
        d[3 + k] = _mm256_mul_pd(_mm256_set1_pd(planes[k]), nq);
    int nd = 9;
    if (f->smooth) {
        __m256d E[3];
        for (int k = 0; k < 3; k++)
            E[k] = ftex_plane_rows4(f->a[k], px, b->eb[k], py, b->ec[k]);
        const __m256d ne = ftex_scale4(_mm256_add_pd(_mm256_add_pd(E[0], E[1]), E[2]));
        for (int k = 0; k < 3; k++) {
            d[9 + k] = _mm256_mul_pd(E[k], ne);
            d[12 + k] = _mm256_mul_pd(_mm256_set1_pd(f->a[k]), ne);
        }
        nd = 15;
    }
    ftex_to_float4_n(d, nd, o);
    for (int k = nd; k < 15; k++)
        o[k] = _mm_setzero_ps();
}

/* --- pixels held back (hgl_ftex_queue), textured eight at a time */

/* The 64-bit lanes of the level offsets P0 (levels 0 .. 3 from the base)
 * and P1 (4 .. 7) picked by the levels l (0 .. 7) of four lanes. */
AVX2 static inline __m256i ftex_pick64(__m256i P0, __m256i P1, __m256i l)
{
    const __m256i two = _mm256_slli_epi64(_mm256_and_si256(l, _mm256_set1_epi64x(3)), 1);
    const __m256i idx = _mm256_or_si256(two, _mm256_slli_epi64(_mm256_add_epi64(two, _mm256_set1_epi64x(1)), 32));
    return _mm256_blendv_epi8(_mm256_permutevar8x32_epi32(P0, idx), _mm256_permutevar8x32_epi32(P1, idx),
                              _mm256_cmpgt_epi64(l, _mm256_set1_epi64x(3)));
}

/* The texel at offset at (texels) of each lane's level, whose byte offset
 * from base is rel[0] (lanes 0 .. 3) or rel[1] (4 .. 7). */
AVX2 static inline __m256i ftex_gather_lanes(const int *base, const __m256i rel[2], __m256i at)
{
    const __m256i a0 = _mm256_add_epi64(rel[0], _mm256_slli_epi64(_mm256_cvtepu32_epi64(_mm256_castsi256_si128(at)), 2));
    const __m256i a1 = _mm256_add_epi64(rel[1], _mm256_slli_epi64(_mm256_cvtepu32_epi64(_mm256_extracti128_si256(at, 1)), 2));
    return _mm256_set_m128i(_mm256_i64gather_epi32(base, a1, 1), _mm256_i64gather_epi32(base, a0, 1));
}

/* ftex_sample_avx2 with each lane in its own level, base level + li
 * (0 <= li < q->nlev): the same operations on the lane's level's sizes. */
AVX2 __attribute__((always_inline)) static inline void
ftex_sample_lanes(const struct hgl_ftex_queue *q, bool lin, __m256i li, __m256 s, __m256 t,
                  __m256 out[4])
{
    const __m256 W = _mm256_permutevar8x32_ps(_mm256_loadu_ps(q->lfw), li);
    const __m256 H = _mm256_permutevar8x32_ps(_mm256_loadu_ps(q->lfh), li);
    const __m256i mw = _mm256_permutevar8x32_epi32(_mm256_loadu_si256((const __m256i *)(const void *)q->lmw), li);
    const __m256i mh = _mm256_permutevar8x32_epi32(_mm256_loadu_si256((const __m256i *)(const void *)q->lmh), li);
    const __m256i sh = _mm256_permutevar8x32_epi32(_mm256_loadu_si256((const __m256i *)(const void *)q->lsh), li);
    const __m256i P0 = _mm256_loadu_si256((const __m256i *)(const void *)q->lrel);
    const __m256i P1 = _mm256_loadu_si256((const __m256i *)(const void *)(q->lrel + 4));
    const __m256i rel[2] = {ftex_pick64(P0, P1, _mm256_cvtepi32_epi64(_mm256_castsi256_si128(li))),
                            ftex_pick64(P0, P1, _mm256_cvtepi32_epi64(_mm256_extracti128_si256(li, 1)))};
    const int *base = (const int *)(const void *)q->sm->level[q->sm->base_level].texels;
    if (!lin) {
        ftex_channels(ftex_gather_lanes(base, rel, ftex_nearest_at_v(W, H, mw, mh, sh, s, t)), out);
        return;
    }
    struct ftex_lattice L;
    ftex_lattice_v(W, H, mh, s, t, &L);
    __m256i at[4], g[4];
    ftex_lattice_at_v(&L, mw, mh, sh, at);
    if (_mm256_testz_si256(_mm256_cmpeq_epi32(_mm256_and_si256(L.i0, mw), mw), _mm256_set1_epi32(-1))) {
        /* (as ftex_texels4: a row's two texels in one element) */
        const long long *b64 = (const long long *)(const void *)base;
        for (int r = 0; r < 2; r++) {
            const __m128i lo = _mm256_castsi256_si128(at[2 * r]), hi = _mm256_extracti128_si256(at[2 * r], 1);
            const __m256i a0 = _mm256_add_epi64(rel[0], _mm256_slli_epi64(_mm256_cvtepu32_epi64(lo), 2));
            const __m256i a1 = _mm256_add_epi64(rel[1], _mm256_slli_epi64(_mm256_cvtepu32_epi64(hi), 2));
            ftex_pairs_split(_mm256_i64gather_epi64(b64, a0, 1), _mm256_i64gather_epi64(b64, a1, 1), &g[2 * r],
                             &g[2 * r + 1]);
        }
    } else {
        for (int k = 0; k < 4; k++)
            g[k] = ftex_gather_lanes(base, rel, at[k]);
    }
    ftex_weigh(g, L.w, out);
}

/* How hgl_ftex_choose picks a minified pixel's levels under sm: 0 the base
 * level alone, 1 the nearest level (MIPMAP_NEAREST), 2 the two around the
 * level of detail (MIPMAP_LINEAR); *linmin, whether within a level it
 * filters linearly. */
static inline int ftex_min_kind(const struct hgl_sampler *sm, bool *linmin)
{
    switch (sm->min_filter) {
    case HGL_FILTER_NEAREST:
    case HGL_FILTER_LINEAR:
        *linmin = sm->min_filter == HGL_FILTER_LINEAR;
        return 0;
    case HGL_FILTER_NEAREST_MIPMAP_NEAREST:
    case HGL_FILTER_LINEAR_MIPMAP_NEAREST:
        *linmin = sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_NEAREST;
        return 1;
    default:
        *linmin = sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR;
        return 2;
    }
}

/* The held pixels of q whose lanes are set in am one by one, as
 * hgl_ftex_pixel textures them (levels past the queue's table of eight, or
 * lanes filtered both ways). */
static void ftex_held_each(const struct hgl_ftex_queue *q, unsigned am)
{
    const struct hgl_ftex_chunk c = {.cmag = q->cmag};
    for (unsigned m = am; m; m &= m - 1) {
        const int j = __builtin_ctz(m);
        float A[4];
        const float col[4] = {q->cf[0][j], q->cf[1][j], q->cf[2][j], q->cf[3][j]};
        hgl_ftex_texel(q->sm, &c, q->lam[j], q->s[j], q->t[j], A);
        hgl_ftex_env(q->replace, A, col, q->color + 4 * (size_t)q->at[j]);
    }
}

/* The colors px[j] of the held pixels whose lanes are set in am written,
 * lane by lane in order (a later pixel at the same place after an earlier
 * one). */
static inline void ftex_held_write(const struct hgl_ftex_queue *q, const uint32_t *px, unsigned am)
{
    for (unsigned m = am; m; m &= m - 1) {
        const int j = __builtin_ctz(m);
        memcpy(q->color + 4 * (size_t)q->at[j], &px[j], 4);
    }
}

/* The held pixels 0 .. 7 of q whose lanes are set in am: the rest of
 * hgl_ftex_pixel from their coordinates, levels of detail and colors. */
AVX2 static void ftex_held(struct hgl_ftex_queue *q, int am)
{
    const struct hgl_sampler *sm = q->sm;
    const __m256 s = _mm256_loadu_ps(q->s), t = _mm256_loadu_ps(q->t), l = _mm256_loadu_ps(q->lam);
    const __m256 zero = _mm256_setzero_ps();
    /* hgl_ftex_choose lane by lane */
    const int b = sm->base_level, qd = sm->max_level;
    const __m256 minify = _mm256_cmp_ps(l, _mm256_set1_ps(q->cmag), _CMP_GT_OQ);
    __m256i la = _mm256_set1_epi32(b), lb = la;
    __m256 fr = zero;
    bool linmin;
    const int kind = ftex_min_kind(sm, &linmin);
    if (kind == 1) {
        const __m256i dc = _mm256_add_epi32(_mm256_cvttps_epi32(_mm256_ceil_ps(_mm256_sub_ps(l, _mm256_set1_ps(0.5f)))),
                                            _mm256_set1_epi32(b));
        const __m256 within = _mm256_cmp_ps(l, _mm256_set1_ps((float)(qd - b) + 0.5f), _CMP_LE_OQ);
        /* (a lane that minifies has l > 0, so that at l <= 1/2 ceil(l - 1/2)
         * is 0 and dc the base level, as hgl_ftex_choose has it) */
        la = lb = _mm256_blendv_epi8(_mm256_set1_epi32(qd), dc, _mm256_castps_si256(within));
    } else if (kind == 2) {
        const __m256 last = _mm256_cmp_ps(l, _mm256_set1_ps((float)(qd - b)), _CMP_GE_OQ);
        const __m256 fl = _mm256_floor_ps(l);
        const __m256i d = _mm256_add_epi32(_mm256_cvttps_epi32(fl), _mm256_set1_epi32(b));
        la = _mm256_blendv_epi8(d, _mm256_set1_epi32(qd), _mm256_castps_si256(last));
        lb = _mm256_blendv_epi8(_mm256_add_epi32(d, _mm256_set1_epi32(1)), _mm256_set1_epi32(qd),
                                _mm256_castps_si256(last));
        fr = _mm256_andnot_ps(last, _mm256_sub_ps(l, fl));
    }
    const __m256i mini = _mm256_castps_si256(minify);
    la = _mm256_blendv_epi8(_mm256_set1_epi32(b), la, mini);
    lb = _mm256_blendv_epi8(_mm256_set1_epi32(b), lb, mini);
    fr = _mm256_and_ps(fr, minify);
    const bool linmag = sm->mag_filter == HGL_FILTER_LINEAR;
    const int mn = _mm256_movemask_ps(minify) & am;
    const __m256i ia = _mm256_sub_epi32(la, _mm256_set1_epi32(b)), ib = _mm256_sub_epi32(lb, _mm256_set1_epi32(b));
    const __m256i top = _mm256_set1_epi32(q->nlev - 1);
    const int far = _mm256_movemask_ps(_mm256_castsi256_ps(
                        _mm256_or_si256(_mm256_cmpgt_epi32(ia, top), _mm256_cmpgt_epi32(ib, top)))) & am;
    if (far || (mn && mn != am && linmag != linmin)) {
        ftex_held_each(q, (unsigned)am);
        return;
    }
    const bool lin = mn ? linmin : linmag;
    /* one level for every lane where they agree (ftex_sample_avx2), else
     * each its own */
    int la0[8], lb0[8];
    _mm256_storeu_si256((__m256i *)(void *)la0, la);
    _mm256_storeu_si256((__m256i *)(void *)lb0, lb);
    const int first = __builtin_ctz((unsigned)am);
    const int same = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(
        _mm256_cmpeq_epi32(la, _mm256_set1_epi32(la0[first])), _mm256_cmpeq_epi32(lb, _mm256_set1_epi32(lb0[first])))));
    const int two = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(la, lb))) & am;
    __m256 T[4];
    if ((same & am) == am) {
        ftex_sample_avx2(&sm->level[la0[first]], lin, s, t, false, 0u, T);
        if (la0[first] != lb0[first]) {
            __m256 U[4];
            ftex_sample_avx2(&sm->level[lb0[first]], lin, s, t, false, 0u, U);
            ftex_mix_avx2(T, U, fr);
        }
    } else {
        ftex_sample_lanes(q, lin, ia, s, t, T);
        if (two != am) { /* (where a lane has one level, its fraction is 0: A again) */
            __m256 U[4];
            ftex_sample_lanes(q, lin, ib, s, t, U);
            ftex_mix_avx2(T, U, fr);
        }
    }
    /* hgl_ftex_finish's environment */
    __m256 cf[4];
    for (int k = 0; k < 4; k++)
        cf[k] = _mm256_loadu_ps(q->cf[k]);
    const __m256i px = ftex_env_avx2(q->replace, T, cf);
    uint32_t w[8];
    _mm256_storeu_si256((__m256i *)(void *)w, px);
    ftex_held_write(q, w, (unsigned)am);
}

/* The held pixels textured sixteen at a time (the avx512 set's queue). */
AVX512 static void ftex_held16(struct hgl_ftex_queue *q, unsigned am);

/* The pixels q holds, textured and written, by a queue of vectors of
 * lanes (8 or 16) pixels. */
AVX2 __attribute__((always_inline)) static inline void ftex_flush_lanes(struct hgl_ftex_queue *q,
                                                                       const int lanes)
{
    if (q->n > 0) {
        if (lanes == 16)
            ftex_held16(q, (1u << q->n) - 1u);
        else
            ftex_held(q, (1 << q->n) - 1);
    }
    q->n = 0;
}

/* hgl_kernels.ftex_flush. */
AVX2 static void ftex_flush_avx2(struct hgl_ftex_queue *q)
{
    ftex_flush_lanes(q, 8);
}

/* q ready for pixels of f's sampler and environment into color (stride
 * pixels a row): the pixels held for others written first. */
AVX2 __attribute__((always_inline)) static inline void
ftex_queue_for(struct hgl_ftex_queue *q, const struct hgl_ftex_args *f, uint8_t *color,
               size_t stride, const int lanes)
{
    if (q->sm == f->sm && q->replace == f->replace && q->color == color && q->stride == stride)
        return;
    ftex_flush_lanes(q, lanes);
    const struct hgl_sampler *sm = f->sm;
    q->sm = sm;
    q->replace = f->replace;
    q->color = color;
    q->stride = stride;
    q->cmag = (float)hgl_texture_mag_c(sm);
    const int b = sm->base_level;
    q->nlev = sm->max_level - b + 1 < 8 ? sm->max_level - b + 1 : 8;
    for (int i = 0; i < 8; i++) {
        const struct hgl_teximage *im = &sm->level[b + (i < q->nlev ? i : 0)];
        q->lmw[i] = im->width - 1;
        q->lmh[i] = im->height - 1;
        q->lsh[i] = __builtin_ctz((unsigned)im->width);
        q->lfw[i] = (float)im->width;
        q->lfh[i] = (float)im->height;
        q->lrel[i] = (int64_t)((uintptr_t)im->texels - (uintptr_t)sm->level[b].texels);
    }
}

/* Pixels to hold: the cnt lanes of s, t, l, cf at places at; lanes (8 or
 * 16) at a time textured from the first held. */
AVX2 __attribute__((always_inline)) static inline void
ftex_hold(struct hgl_ftex_queue *q, int cnt, __m256 s, __m256 t, __m256 l, const __m256 cf[4],
          __m256i at, const int lanes)
{
    _Static_assert(HGL_FTEX_HELD >= 16 + 8, "fifteen held and eight more");
    const int n = q->n;
    _mm256_storeu_ps(q->s + n, s);
    _mm256_storeu_ps(q->t + n, t);
    _mm256_storeu_ps(q->lam + n, l);
    for (int k = 0; k < 4; k++)
        _mm256_storeu_ps(q->cf[k] + n, cf[k]);
    _mm256_storeu_si256((__m256i *)(void *)(q->at + n), at);
    q->n = n + cnt;
    if (q->n < lanes)
        return;
    if (lanes == 16)
        ftex_held16(q, 0xffffu);
    else
        ftex_held(q, 0xff);
    q->n -= lanes; /* (fewer than 8 left: moved to the front) */
    _mm256_storeu_ps(q->s, _mm256_loadu_ps(q->s + lanes));
    _mm256_storeu_ps(q->t, _mm256_loadu_ps(q->t + lanes));
    _mm256_storeu_ps(q->lam, _mm256_loadu_ps(q->lam + lanes));
    for (int k = 0; k < 4; k++)
        _mm256_storeu_ps(q->cf[k], _mm256_loadu_ps(q->cf[k] + lanes));
    _mm256_storeu_si256((__m256i *)(void *)q->at,
                        _mm256_loadu_si256((const __m256i *)(const void *)(q->at + lanes)));
}

/* An affine triangle's constants (hgl_ftex_args.pre), a triangle a lane,
 * as hgl_ftex_setup makes them: from its planes' x and y coefficients P
 * (S, T, Q: S[0], S[1], T[0], T[1], Q[0], Q[1]), Q's constant term qa, the
 * edges' x coefficients a and their constant terms' sum ea, 1/q (*vq) and
 * 1 over that sum (*ve) by hgl_ftex_scale, the steps over them (pv, in
 * hgl_ftex_args.pv's order) and the level of detail under c's sampler
 * values (*lam). */
AVX2 __attribute__((always_inline)) static inline void
ftex_affine_consts4(const struct hgl_ftex_chunk *c, const __m256d P[6], __m256d qa, const __m256d a[3],
                    __m256d ea, __m256d *vq, __m256d *ve, __m128 pv[9], __m128 *lam)
{
    *vq = ftex_scale4(qa);
    *ve = ftex_scale4(ea);
    for (int k = 0; k < 6; k++)
        pv[k] = ftex_to_float4(_mm256_mul_pd(P[k], *vq));
    for (int k = 0; k < 3; k++)
        pv[6 + k] = ftex_to_float4(_mm256_mul_pd(a[k], *ve));
    /* (hgl_ftex_setup_sampler's level of detail, its operations in a
     * vector: the scalar log2's test of the mantissa would be a branch,
     * which the triangles' random derivatives mispredict) */
    const __m256 W = _mm256_set1_ps(c->w), H = _mm256_set1_ps(c->h), z = _mm256_setzero_ps();
    *lam = _mm256_castps256_ps128(ftex_lambda_avx2(c, _mm256_mul_ps(_mm256_insertf128_ps(z, pv[0], 0), W),
                                                   _mm256_mul_ps(_mm256_insertf128_ps(z, pv[1], 0), W),
                                                   _mm256_mul_ps(_mm256_insertf128_ps(z, pv[2], 0), H),
                                                   _mm256_mul_ps(_mm256_insertf128_ps(z, pv[3], 0), H)));
}

AVX2 static inline void ftex_affine_rows_at(const struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                            double px, __m256d vq, __m256d ve, __m256 o[4]);

/* ftex_box_rows4 of an affine triangle (f->affine): the constant values
 * (the planes' steps over q, the edges' over their sum, the level of
 * detail), as hgl_ftex_setup makes them (or as f has them made ahead,
 * f->pre), into every lane of *va (whose sp, tp and e vary by row and are
 * left 0) and, where c is not NULL, into c once (c's sampler fields are
 * read only where they are not made ahead, and set there); 1/q and 1 over
 * the edges' sum into every lane of *vqo and *veo; and of each row's only
 * those that vary and are read, sp, tp and (smooth) e[1], e[2], rows 0 ..
 * 7 a lane each in o[0 .. 3].  (Made ahead and held, nothing goes through
 * c: small_tris wrote some 25 fewer values a triangle.) */
AVX2 static inline void ftex_box_affine_rows(const struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                             double px, struct hgl_ftex_chunk *c, struct ftex_lanes *va,
                                             __m256 o[4], __m256d *vqo, __m256d *veo)
{
    __m256d vq, ve;
    __m256 pv[9], lam;
    if (f->pre) { /* (made ahead, ftex_quad_avx2) */
        vq = _mm256_set1_pd(f->vq);
        ve = _mm256_set1_pd(f->ve);
        for (int k = 0; k < 9; k++)
            pv[k] = _mm256_broadcast_ss(&f->pv[k]);
        lam = _mm256_broadcast_ss(&f->plam);
    } else { /* (this triangle's in every lane) */
        const __m256d P[6] = {_mm256_set1_pd(f->S[0]), _mm256_set1_pd(f->S[1]), _mm256_set1_pd(f->T[0]),
                              _mm256_set1_pd(f->T[1]), _mm256_set1_pd(f->Q[0]), _mm256_set1_pd(f->Q[1])};
        const __m256d a[3] = {_mm256_set1_pd(f->a[0]), _mm256_set1_pd(f->a[1]), _mm256_set1_pd(f->a[2])};
        __m128 pv4[9], lam4;
        ftex_affine_consts4(c, P, _mm256_set1_pd(f->qa), a, _mm256_set1_pd(f->smooth ? f->ea : 1.0), &vq, &ve,
                            pv4, &lam4);
        for (int k = 0; k < 9; k++)
            pv[k] = _mm256_set1_ps(_mm_cvtss_f32(pv4[k]));
        lam = _mm256_set1_ps(_mm_cvtss_f32(lam4));
    }
    /* (in ftex_chunk_values' order: sp, tp, qp and the edges 0, the rows
     * have them; the edges' steps 0 unless smooth) */
    const __m256 zero = _mm256_setzero_ps();
    *va = (struct ftex_lanes){.sp = zero, .tp = zero, .qp = zero, .S0 = pv[0], .S1 = pv[1], .T0 = pv[2],
                              .T1 = pv[3], .Q0 = pv[4], .Q1 = pv[5], .lam = lam, .e = {zero, zero, zero},
                              .a = {f->smooth ? pv[6] : zero, f->smooth ? pv[7] : zero,
                                    f->smooth ? pv[8] : zero}};
    if (c) {
        float v[16] = {0.0f};
        for (int k = 0; k < 6; k++)
            v[3 + k] = _mm256_cvtss_f32(pv[k]);
        for (int k = 0; k < 3; k++)
            v[12 + k] = _mm256_cvtss_f32(pv[6 + k]);
        ftex_chunk_values(f, v, c);
        c->lam = _mm256_cvtss_f32(lam);
    }
    *vqo = vq;
    *veo = ve;
    ftex_affine_rows_at(f, b, px, vq, ve, o);
}

/* ftex_box_affine_rows's rows (sp, tp and, smooth, e[1], e[2] of rows 0 ..
 * 7 a lane each in o[0 .. 3]) at the group's first pixel px, with 1/q vq
 * and 1 over the edges' sum ve. */
AVX2 static inline void ftex_affine_rows_at(const struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                            double px, __m256d vq, __m256d ve, __m256 o[4])
{
    const int n = f->smooth ? 4 : 2, groups = b->h > 4 ? 2 : 1;
    __m256d d[2][4];
    __m128 h[2][4];
    for (int g = 0; g < groups; g++) {
        const __m256d py =
            _mm256_add_pd(_mm256_set1_pd((double)(b->y0 + 4 * g)), _mm256_setr_pd(0.5, 1.5, 2.5, 3.5));
        d[g][0] = _mm256_mul_pd(ftex_plane_rows4(f->S[0], px, f->S[1], py, b->S2), vq);
        d[g][1] = _mm256_mul_pd(ftex_plane_rows4(f->T[0], px, f->T[1], py, b->T2), vq);
        for (int k = 1; k < 3 && f->smooth; k++)
            d[g][1 + k] = _mm256_mul_pd(ftex_plane_rows4(f->a[k], px, b->eb[k], py, b->ec[k]), ve);
    }
    for (int g = 0; g < groups; g++)
        ftex_to_float4_n(d[g], n, h[g]);
    for (int k = 0; k < n; k++)
        o[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(h[0][k]), h[groups - 1][k], 1);
    for (int k = n; k < 4; k++)
        o[k] = _mm256_setzero_ps();
}

/* The columns of the set bits of each eight-bit mask m, in order, a byte
 * each from the lowest (the rest 0): column i, where bit i is set, in the
 * byte numbered by the count of m's bits below it.  A table of constant
 * expressions, so that nothing is made at run time. */
#define FTEX_BITS_BELOW(m, i) (__builtin_popcount((unsigned)(m) & ((1u << (i)) - 1u)))
#define FTEX_COL(m, i) ((m) >> (i) & 1u ? (uint64_t)(i) << (8 * FTEX_BITS_BELOW(m, i)) : 0u)
#define FTEX_COLS(m)                                                                               \
    (FTEX_COL(m, 0) | FTEX_COL(m, 1) | FTEX_COL(m, 2) | FTEX_COL(m, 3) | FTEX_COL(m, 4) |          \
     FTEX_COL(m, 5) | FTEX_COL(m, 6) | FTEX_COL(m, 7))
#define FTEX_COLS4(m) FTEX_COLS(m), FTEX_COLS((m) + 1), FTEX_COLS((m) + 2), FTEX_COLS((m) + 3)
#define FTEX_COLS16(m) FTEX_COLS4(m), FTEX_COLS4((m) + 4), FTEX_COLS4((m) + 8), FTEX_COLS4((m) + 12)
#define FTEX_COLS64(m) FTEX_COLS16(m), FTEX_COLS16((m) + 16), FTEX_COLS16((m) + 32), FTEX_COLS16((m) + 48)
static const uint64_t ftex_columns[256] = {FTEX_COLS64(0u), FTEX_COLS64(64u), FTEX_COLS64(128u),
                                           FTEX_COLS64(192u)};

/* hgl_kernels.ftex_quad: hgl_prepare_attrs's planes ((0 + s0 e0) + s1 e1)
 * + s2 e2 and ftex_box_affine_rows's constants from them, a triangle a
 * lane: a group's divisions and logarithm are then one each, not four,
 * and off the way from a triangle's box to its pixels (small_tris 0.982
 * of the time at one thread, 0.986 at two, in pairings within one
 * build).  The lanes past the group's last triangle repeat its first. */
AVX2 static void ftex_quad_avx2(const struct hgl_sampler *sm, const double es[3][3][4],
                                const float *const tc[4][3], struct hgl_ftex_quad *out)
{
    __m256d E[3][3], tex[3][3]; /* (tex[c][i]: vertex i's s, t or q) */
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < 3; k++)
            E[i][k] = _mm256_loadu_pd(es[i][k]);
        static const int at[3] = {0, 1, 3};
        for (int c = 0; c < 3; c++)
            tex[c][i] = _mm256_cvtps_pd(
                _mm_setr_ps(tc[0][i][at[c]], tc[1][i][at[c]], tc[2][i][at[c]], tc[3][i][at[c]]));
    }
    double(*const planes[3])[4] = {out->S, out->T, out->Q};
    __m256d P[3][3];
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < 3; k++) {
            __m256d sum = _mm256_add_pd(_mm256_setzero_pd(), _mm256_mul_pd(tex[c][0], E[0][k]));
            sum = _mm256_add_pd(sum, _mm256_mul_pd(tex[c][1], E[1][k]));
            P[c][k] = _mm256_add_pd(sum, _mm256_mul_pd(tex[c][2], E[2][k]));
            _mm256_storeu_pd(planes[c][k], P[c][k]);
        }
    const struct hgl_ftex_args f = {.sm = sm, .affine = true};
    struct hgl_ftex_chunk c;
    hgl_ftex_setup_fields(&f, &c);
    const __m256d steps[6] = {P[0][0], P[0][1], P[1][0], P[1][1], P[2][0], P[2][1]};
    const __m256d a[3] = {E[0][0], E[1][0], E[2][0]};
    __m256d vq, ve;
    __m128 pv[9], lam;
    ftex_affine_consts4(&c, steps, P[2][2], a, _mm256_add_pd(_mm256_add_pd(E[0][2], E[1][2]), E[2][2]), &vq,
                        &ve, pv, &lam);
    _mm256_storeu_pd(out->vq, vq);
    _mm256_storeu_pd(out->ve, ve);
    for (int k = 0; k < 9; k++)
        _mm_storeu_ps(out->pv[k], pv[k]);
    _mm_storeu_ps(out->lam, lam);
}

/* hgl_kernels.ftex_box: the rows' chunk values eight rows at once, a row a
 * lane, and the box's pixels that passed packed eight to a vector, each
 * lane its row's values (no row's vector left mostly empty, as rows of a
 * few pixels would leave it); with a queue, each vector's coordinates,
 * level of detail and color held there (ftex_hold) to be textured with
 * other boxes' pixels.  A box across two groups is held too where it is
 * affine, each pixel with its own group's rows (one box in about forty on
 * small_tris: 0.98 of the time at one and two threads, against row by
 * row); else it goes row by row, after the queue's pixels. */
AVX2 __attribute__((always_inline)) static inline void
ftex_box_lanes(struct hgl_ftex_args *f, const struct hgl_ftex_box *b, uint8_t *color, size_t stride,
               struct hgl_ftex_queue *q, const int lanes)
{
    const int base = b->x0 & ~(HGL_CHUNK - 1);
    /* (a box across two groups: held, its pixels each with its own group's
     * rows, where affine; else row by row, after the queue's pixels) */
    const bool two = ((b->x0 + b->w - 1) & ~(HGL_CHUNK - 1)) != base;
    if (two && !(q && f->affine)) {
        if (q)
            ftex_flush_lanes(q, lanes); /* (what came before is written before) */
        hgl_ftex_rows(ftex_avx2, f, b, color, stride);
        return;
    }
    /* the pixels: row and column, a row's eight bytes at a time (the
     * columns of its mask from those of its two halves), padded to a whole
     * vector with the first */
    _Static_assert(HGL_TINY_W == 8, "a row's columns are eight bytes");
    uint8_t pr[HGL_TINY_W * HGL_TINY_H + 8], pc[HGL_TINY_W * HGL_TINY_H + 8];
    int np = 0;
    for (int j = 0; j < b->h; j++) {
        const unsigned m = b->pass[j];
        const uint64_t cols = ftex_columns[m], rows = (uint64_t)j * 0x0101010101010101u;
        memcpy(pc + np, &cols, 8);
        memcpy(pr + np, &rows, 8);
        np += __builtin_popcount(m);
    }
    if (!np)
        return;
    const uint64_t r0 = pr[0] * 0x0101010101010101u, c0 = pc[0] * 0x0101010101010101u;
    memcpy(pr + np, &r0, 8);
    memcpy(pc + np, &c0, 8);
    /* the rows' values; c, where it is read: by the pixels one by one (no
     * queue), by the constants made here (not ahead), by the rows of a
     * triangle not affine */
    struct hgl_ftex_chunk c;
    c.off = b->x0 - base;
    c.affine = f->affine;
    const bool chunk = !q || !f->pre || !f->affine;
    if (chunk)
        hgl_ftex_setup_fields(f, &c);
    __m256 rv[15], rv2[4];
    struct ftex_lanes va; /* (affine: the values the same in every row) */
    if (c.affine) {
        /* the constants once, and the rows' sp, tp, e[1], e[2] in rv[0 .. 3]
         * (and those of the second group in rv2) */
        __m256d vq, ve;
        ftex_box_affine_rows(f, b, base + 0.5, chunk ? &c : NULL, &va, rv, &vq, &ve);
        if (two)
            ftex_affine_rows_at(f, b, base + HGL_CHUNK + 0.5, vq, ve, rv2);
    } else {
        c.lam = 0.0f; /* (not read: each pixel's is found) */
        __m128 lo[15], hi[15];
        ftex_box_rows4(f, b, base + 0.5, 0, lo);
        if (b->h > 4)
            ftex_box_rows4(f, b, base + 0.5, 4, hi);
        for (int k = 0; k < 15; k++)
            rv[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(lo[k]), b->h > 4 ? hi[k] : lo[k], 1);
    }
    if (q)
        ftex_queue_for(q, f, color, stride, lanes);
    static const uint8_t ones[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    for (int i = 0; i < np; i += 8) {
        const int cnt = np - i < 8 ? np - i : 8;
        const __m256i row = _mm256_cvtepu8_epi32(_mm_loadl_epi64((const __m128i *)(const void *)(pr + i)));
        const __m256i col = _mm256_cvtepu8_epi32(_mm_loadl_epi64((const __m128i *)(const void *)(pc + i)));
        struct ftex_lanes v;
        __m256i step = _mm256_add_epi32(col, _mm256_set1_epi32(c.off));
        if (c.affine) {
            v = va;
            v.sp = _mm256_permutevar8x32_ps(rv[0], row);
            v.tp = _mm256_permutevar8x32_ps(rv[1], row);
            v.e[1] = _mm256_permutevar8x32_ps(rv[2], row);
            v.e[2] = _mm256_permutevar8x32_ps(rv[3], row);
            if (two) { /* (the lanes in the second group: its rows, steps from its first pixel) */
                const __m256i hi = _mm256_cmpgt_epi32(step, _mm256_set1_epi32(HGL_CHUNK - 1));
                const __m256 his = _mm256_castsi256_ps(hi);
                v.sp = _mm256_blendv_ps(v.sp, _mm256_permutevar8x32_ps(rv2[0], row), his);
                v.tp = _mm256_blendv_ps(v.tp, _mm256_permutevar8x32_ps(rv2[1], row), his);
                v.e[1] = _mm256_blendv_ps(v.e[1], _mm256_permutevar8x32_ps(rv2[2], row), his);
                v.e[2] = _mm256_blendv_ps(v.e[2], _mm256_permutevar8x32_ps(rv2[3], row), his);
                step = _mm256_sub_epi32(step, _mm256_and_si256(hi, _mm256_set1_epi32(HGL_CHUNK)));
            }
        } else {
            __m256 *vv[15] = {&v.sp, &v.tp, &v.qp, &v.S0, &v.S1, &v.T0, &v.T1, &v.Q0, &v.Q1,
                              &v.e[0], &v.e[1], &v.e[2], &v.a[0], &v.a[1], &v.a[2]};
            for (int k = 0; k < 15; k++)
                *vv[k] = _mm256_permutevar8x32_ps(rv[k], row);
            v.lam = _mm256_setzero_ps(); /* (not read: each pixel's is found) */
        }
        const __m256 fi = _mm256_cvtepi32_ps(step);
        if (q) { /* the coordinates, the level of detail and the color, held */
            __m256 ss, tt, l, cf[4];
            ftex_coords_avx2(&c, &v, fi, &ss, &tt, &l);
            __m256 l1 = _mm256_setzero_ps(), l2 = l1;
            cf[0] = cf[1] = cf[2] = cf[3] = l1; /* (not read with replace) */
            if (!f->replace) {
                if (f->smooth)
                    ftex_bary_avx2(&v, c.affine, fi, &l1, &l2);
                ftex_color_avx2(f, l1, l2, cf);
            }
            const __m256i at = _mm256_add_epi32(
                _mm256_mullo_epi32(_mm256_add_epi32(row, _mm256_set1_epi32(b->y0)), _mm256_set1_epi32((int)stride)),
                _mm256_add_epi32(col, _mm256_set1_epi32(b->x0)));
            ftex_hold(q, cnt, ss, tt, l, cf, at, lanes);
            continue;
        }
        uint8_t cv[8];
        hgl_cov_lanes8(cv, ones, cnt);
        uint32_t out[8];
        __m256i px;
        const enum ftex_done done =
            ftex_vector(f, &c, &v, fi, (1 << cnt) - 1, cv, false, (uint8_t *)out, &px);
        if (done == FTEX_EACH) {
            /* pixel by pixel, each with its row's chunk */
            const int nr = c.affine ? 4 : 15;
            float rows[15][8];
            for (int k = 0; k < nr; k++)
                _mm256_storeu_ps(rows[k], rv[k]);
            for (int k = 0; k < cnt; k++) {
                const int j = pr[i + k];
                struct hgl_ftex_chunk rc = c;
                float *const fld[15] = {&rc.sp, &rc.tp, &rc.qp, &rc.S0, &rc.S1, &rc.T0, &rc.T1, &rc.Q0,
                                        &rc.Q1, &rc.e[0], &rc.e[1], &rc.e[2], &rc.a[0], &rc.a[1], &rc.a[2]};
                float *const afld[4] = {&rc.sp, &rc.tp, &rc.e[1], &rc.e[2]};
                for (int m = 0; m < nr; m++)
                    *(c.affine ? afld : fld)[m] = rows[m][j];
                hgl_ftex_pixel(f, &rc, pc[i + k], (uint8_t *)&out[k]);
            }
        } else if (done == FTEX_PX) {
            _mm256_storeu_si256((__m256i *)(void *)out, px);
        }
        for (int k = 0; k < cnt; k++)
            memcpy(color + 4 * ((size_t)(b->y0 + pr[i + k]) * stride + (size_t)(b->x0 + pc[i + k])), &out[k], 4);
    }
}

AVX2 static void ftex_box_avx2(struct hgl_ftex_args *f, const struct hgl_ftex_box *b, uint8_t *color,
                               size_t stride, struct hgl_ftex_queue *q)
{
    ftex_box_lanes(f, b, color, stride, q, 8);
}

/* --- the small box's stages (kernels.h, hgl_tiny_args): a row of up to
 * four pixels a vector, the other stages' operations lane by lane */

/* z[0 .. w - 1] (1 <= w <= 4) in lanes 0 .. w - 1, the others 0 (only the
 * box's pixels are read: the rest may be past the buffer's end, or another
 * thread's). */
AVX2 static inline __m128i tiny_load(const uint32_t *z, int w)
{
    /* (masked, the lanes past w 0 and not read: no branch on w, which a
     * field of small triangles makes as good as random) */
    const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
    return _mm_maskload_epi32((const int *)(const void *)z, _mm_cmpgt_epi32(_mm_set1_epi32(w), lanes));
}

/* (a row in one or two vectors of four pixels: half h is columns 4h on;
 * inline for each, so that a box four pixels wide or less has no loop over
 * its halves) */
AVX2 __attribute__((always_inline)) static inline bool
tiny_halves(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
            const struct hgl_color_args *c, uint8_t *rgba, size_t stride, unsigned *pass,
            const int halves)
{
    const __m256d step = _mm256_setr_pd(0.5, 1.5, 2.5, 3.5);
    __m256d px[2], ax[2][3];
    for (int h = 0; h < halves; h++) {
        px[h] = _mm256_add_pd(_mm256_set1_pd((double)(b->x0 + 4 * h)), step);
        for (int k = 0; k < 3; k++)
            ax[h][k] = _mm256_mul_pd(_mm256_set1_pd(hgl_tiny_e(b, k, 0)), px[h]);
    }
    /* the coverage of every row first (each row's values at x = 0 kept:
     * its color's edge values are these again) */
    const unsigned cols = (1u << b->w) - 1u;
    double r[3][HGL_TINY_H]; /* (edge k's at row j, four rows at a time) */
    for (int j0 = 0; j0 < b->h; j0 += 4) {
        const __m256d py = _mm256_add_pd(_mm256_set1_pd((double)(b->y0 + j0)), step);
        for (int k = 0; k < 3; k++)
            _mm256_storeu_pd(r[k] + j0, _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(hgl_tiny_e(b, k, 1)), py),
                                                      _mm256_set1_pd(hgl_tiny_e(b, k, 2))));
    }
    unsigned rows[HGL_TINY_H], any = 0;
    for (int j = 0; j < b->h; j++) {
        unsigned mi = 0, mo = 0;
        for (int h = 0; h < halves; h++) {
            __m256d in = _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), out = _mm256_setzero_pd();
            for (int k = 0; k < 3; k++) {
                const __m256d E = _mm256_add_pd(ax[h][k], _mm256_set1_pd(r[k][j]));
                in = _mm256_and_pd(in, _mm256_cmp_pd(E, _mm256_set1_pd(hgl_tiny_band(b, k)), _CMP_GT_OQ));
                out = _mm256_or_pd(out, _mm256_cmp_pd(E, _mm256_set1_pd(-hgl_tiny_band(b, k)), _CMP_LT_OQ));
            }
            mi |= (unsigned)_mm256_movemask_pd(in) << (4 * h);
            mo |= (unsigned)_mm256_movemask_pd(out) << (4 * h);
        }
        if (~(mi | mo) & cols)
            return false;
        rows[j] = mi & cols;
        any |= rows[j];
    }
    for (int j = 0; j < b->h; j++)
        pass[j] = 0;
    if (!any)
        return true;
    for (int j = 0; j < b->h; j++) {
        unsigned row = rows[j];
        if (!row)
            continue;
        const double py = (b->y0 + j) + 0.5;
        const size_t at = (size_t)(b->y0 + j) * stride + (size_t)b->x0;
        uint32_t *zrow = zbuf + at;
        /* the depth stage (depth_avx2's operations) */
        const double rz = hgl_tiny_z(b, 1) * py + hgl_tiny_z(b, 2);
        uint32_t zv[8];
        __m128i zq[2];
        unsigned ok = 0;
        for (int h = 0; h < halves; h++) {
            zq[h] = _mm_setzero_si128();
            if (!(row >> (4 * h) & 15u))
                continue;
            const __m128i z = depth_values4(d, _mm256_mul_pd(_mm256_set1_pd(hgl_tiny_z(b, 0)), px[h]), rz);
            const int n = b->w - 4 * h < 4 ? b->w - 4 * h : 4;
            const __m128i m = depth_pass4(d, z, tiny_load(zrow + 4 * h, n));
            ok |= (unsigned)_mm_movemask_ps(_mm_castsi128_ps(m)) << (4 * h);
            zq[h] = z;
            if (c)
                _mm_storeu_si128((__m128i *)(void *)(zv + 4 * h), z);
        }
        row &= ok;
        pass[j] = row;
        if (!row)
            continue;
        if (!c) {
            /* (textured: the depth of the passing lanes written from the
             * vectors under a mask, not lane by lane in a loop over the
             * row's pixels, whose count a field of small triangles makes as
             * good as random, from a copy just stored.  Smooth, the color
             * stage's loop below writes them with the colors: written
             * under a mask there too, or the colors a channel a vector, the
             * bunny was no faster.) */
            const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
            if (d->write)
                for (int h = 0; h < halves; h++) {
                    const __m128i sel = _mm_and_si128(_mm_set1_epi32((int)(row >> (4 * h) & 15u)), bit);
                    _mm_maskstore_epi32((int *)(void *)(zrow + 4 * h), _mm_cmpeq_epi32(sel, bit), zq[h]);
                }
            continue;
        }
        /* the color stage (color_avx2's), a pixel's four channels a vector */
        double l1[8], l2[8];
        for (int h = 0; h < halves; h++) {
            __m256d E[3];
            for (int k = 0; k < 3; k++)
                E[k] = _mm256_add_pd(ax[h][k], _mm256_set1_pd(r[k][j]));
            const __m256d inv =
                c->inv != 0.0
                    ? _mm256_set1_pd(c->inv)
                    : _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_add_pd(_mm256_add_pd(E[0], E[1]), E[2]));
            _mm256_storeu_pd(l1 + 4 * h, _mm256_mul_pd(E[1], inv));
            _mm256_storeu_pd(l2 + 4 * h, _mm256_mul_pd(E[2], inv));
        }
        const __m256d c0 = _mm256_loadu_pd(c->c0), d1 = _mm256_loadu_pd(c->d1), d2 = _mm256_loadu_pd(c->d2);
        uint8_t *out = rgba + 4 * at;
        for (unsigned q = row; q; q &= q - 1) {
            const int i = __builtin_ctz(q);
            if (d->write)
                zrow[i] = zv[i];
            const __m256d L1 = _mm256_broadcast_sd(&l1[i]), L2 = _mm256_broadcast_sd(&l2[i]);
            store4(out + 4 * i,
                   unorm8_avx2(_mm256_add_pd(_mm256_add_pd(c0, _mm256_mul_pd(L1, d1)), _mm256_mul_pd(L2, d2))));
        }
    }
    return true;
}

AVX2 static bool tiny_avx2(const struct hgl_tiny_args *b, const struct hgl_depth_args *d,
                           uint32_t *zbuf, const struct hgl_color_args *c, uint8_t *rgba,
                           size_t stride, unsigned *pass)
{
    return b->w > 4 ? tiny_halves(b, d, zbuf, c, rgba, stride, pass, 2)
                    : tiny_halves(b, d, zbuf, c, rgba, stride, pass, 1);
}

/* --- the small box's stage with AVX-512: a row of up to eight pixels a
 * vector of doubles, and the lanes' masks in mask registers (the
 * coverage's, the depth test's, and those of the depth buffer's masked
 * loads and stores), the same operations lane by lane as tiny_halves's;
 * smooth boxes take tiny_halves */

/* A plane's y coefficient yb times each row's y + 1/2 and its constant c
 * added, rows y0 .. y0 + 7 a lane each (the rows' values of every stage,
 * yb (y + 1/2) + c, the same operations lane by lane as each row's). */
AVX512 __attribute__((always_inline)) static inline __m512d tiny_rows_pd(int y0, double yb, double c)
{
    const __m512d py = _mm512_add_pd(
        _mm512_cvtepi32_pd(_mm256_add_epi32(_mm256_set1_epi32(y0), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))),
        _mm512_set1_pd(0.5));
    return _mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(yb), py), _mm512_set1_pd(c));
}

/* The edges' x terms at lane l's pixel, column x0 + off[l] (ax), and all
 * eight rows' values (R). */
AVX512 __attribute__((always_inline)) static inline __m512d tiny_edges_setup8(const struct hgl_tiny_args *b,
                                                                           __m512d off, __m512d ax[3],
                                                                           __m512d R[3])
{
    const __m512d px = _mm512_add_pd(_mm512_set1_pd((double)b->x0), off);
    for (int k = 0; k < 3; k++) {
        ax[k] = _mm512_mul_pd(_mm512_set1_pd(hgl_tiny_e(b, k, 0)), px);
        R[k] = tiny_rows_pd(b->y0, hgl_tiny_e(b, k, 1), hgl_tiny_e(b, k, 2));
    }
    return px;
}

/* The depth plane's x terms at the lanes' pixels px (*zx), and its eight
 * rows' values. */
AVX512 __attribute__((always_inline)) static inline __m512d tiny_depth_setup8(const struct hgl_tiny_args *b,
                                                                           __m512d px, __m512d *zx)
{
    *zx = _mm512_mul_pd(_mm512_set1_pd(hgl_tiny_z(b, 0)), px);
    return tiny_rows_pd(b->y0, hgl_tiny_z(b, 1), hgl_tiny_z(b, 2));
}

/* The three edges' coverage tests at lane l's pixel of row at[l] (of the
 * rows' values R): in, where every edge is beyond its band inside; out,
 * where one is beyond it outside. */
AVX512 __attribute__((always_inline)) static inline void
tiny_edges8(const struct hgl_tiny_args *b, const __m512d ax[3], const __m512d R[3], __m512i at, __mmask8 *in,
            __mmask8 *out)
{
    *in = 0xff;
    *out = 0;
    for (int k = 0; k < 3; k++) {
        const __m512d E = _mm512_add_pd(ax[k], _mm512_permutexvar_pd(at, R[k]));
        *in &= _mm512_cmp_pd_mask(E, _mm512_set1_pd(hgl_tiny_band(b, k)), _CMP_GT_OQ);
        *out |= _mm512_cmp_pd_mask(E, _mm512_set1_pd(-hgl_tiny_band(b, k)), _CMP_LT_OQ);
    }
}

/* The depth stage's values at lane l's pixel of row at[l] (zx: the
 * plane's x terms, RZ the rows' values; depth_values4's operations), and
 * which of them pass against the stored ones. */
AVX512 __attribute__((always_inline)) static inline __m256i
tiny_depth8(const struct hgl_depth_args *d, __m512d zx, __m512d RZ, __m512i at, __m256i stored, __mmask8 *ok)
{
    const __m512d v = _mm512_add_pd(
        _mm512_add_pd(_mm512_mul_pd(_mm512_add_pd(zx, _mm512_permutexvar_pd(at, RZ)), _mm512_set1_pd(d->scale)),
                      _mm512_set1_pd(d->offset)),
        _mm512_set1_pd(d->toffset));
    const __m256i t = _mm512_cvttpd_epi32(_mm512_add_pd(_mm512_mul_pd(v, _mm512_set1_pd(d->dmax)), _mm512_set1_pd(0.5)));
    const __mmask8 gt0 = _mm512_cmp_pd_mask(v, _mm512_setzero_pd(), _CMP_GT_OQ);
    const __mmask8 ge1 = _mm512_cmp_pd_mask(v, _mm512_set1_pd(1.0), _CMP_GE_OQ);
    const __m256i z = _mm256_mask_mov_epi32(_mm256_maskz_mov_epi32(gt0, t), ge1, _mm256_set1_epi32((int)d->max));
    *ok = (__mmask8)((d->func & 1 ? _mm256_cmplt_epu32_mask(z, stored) : 0) |
                     (d->func & 2 ? _mm256_cmpeq_epu32_mask(z, stored) : 0) |
                     (d->func & 4 ? _mm256_cmpgt_epu32_mask(z, stored) : 0));
    return z;
}

/* tiny_avx512_body of a box at most four pixels wide: two rows a vector,
 * row j in lanes 0 .. 3 and row j + 1 in lanes 4 .. 7 (the last row of an
 * odd count alone), each lane's operations those of its row's lane in
 * tiny_avx512_body.  (Most boxes of small_tris are that narrow: a row a
 * vector left half of each vector empty.) */
AVX512 __attribute__((always_inline)) static inline bool
tiny_avx512_pairs(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
                  size_t stride, unsigned *pass)
{
    /* (each row's values, then rows j and j + 1 of them into the halves) */
    __m512d ax[3], R[3];
    const __m512d px = tiny_edges_setup8(b, _mm512_setr_pd(0.5, 1.5, 2.5, 3.5, 0.5, 1.5, 2.5, 3.5), ax, R);
    const unsigned cols = (1u << b->w) - 1u;
    unsigned rows[HGL_TINY_H + 1], any = 0;
    const __m512i two = _mm512_set1_epi64(2);
    __m512i at = _mm512_setr_epi64(0, 0, 0, 0, 1, 1, 1, 1);
    for (int j = 0; j < b->h; j += 2, at = _mm512_add_epi64(at, two)) {
        const unsigned lanes = j + 1 < b->h ? cols | cols << 4 : cols;
        __mmask8 in, out;
        tiny_edges8(b, ax, R, at, &in, &out);
        if (~(unsigned)(in | out) & lanes)
            return false;
        rows[j] = in & cols;
        rows[j + 1] = in >> 4 & cols & lanes >> 4;
        any |= rows[j] | rows[j + 1];
    }
    memset(pass, 0, (size_t)b->h * sizeof *pass);
    if (!any)
        return true;
    __m512d zx;
    const __m512d RZ = tiny_depth_setup8(b, px, &zx);
    at = _mm512_setr_epi64(0, 0, 0, 0, 1, 1, 1, 1);
    for (int j = 0; j < b->h; j += 2, at = _mm512_add_epi64(at, two)) {
        const __mmask8 r0 = (__mmask8)rows[j], r1 = (__mmask8)rows[j + 1];
        if (!(r0 | r1))
            continue;
        uint32_t *z0 = zbuf + (size_t)(b->y0 + j) * stride + (size_t)b->x0;
        uint32_t *z1 = j + 1 < b->h ? z0 + stride : z0; /* (read and written only where r1 has a pixel) */
        const __m256i stored = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_maskz_loadu_epi32(r0, z0)),
                                                       _mm_maskz_loadu_epi32(r1, z1), 1);
        __mmask8 ok;
        const __m256i z = tiny_depth8(d, zx, RZ, at, stored, &ok);
        const __mmask8 p0 = r0 & ok, p1 = r1 & (__mmask8)(ok >> 4);
        pass[j] = p0;
        if (j + 1 < b->h)
            pass[j + 1] = p1;
        if (d->write) {
            _mm_mask_storeu_epi32(z0, p0, _mm256_castsi256_si128(z));
            _mm_mask_storeu_epi32(z1, p1, _mm256_extracti128_si256(z, 1));
        }
    }
    return true;
}

AVX512 __attribute__((always_inline)) static inline bool
tiny_avx512_body(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
                 const struct hgl_color_args *c, uint8_t *rgba, size_t stride, unsigned *pass)
{
    if (c)
        return b->w > 4 ? tiny_halves(b, d, zbuf, c, rgba, stride, pass, 2)
                        : tiny_halves(b, d, zbuf, c, rgba, stride, pass, 1);
    if (b->w <= 4)
        return tiny_avx512_pairs(b, d, zbuf, stride, pass);
    /* (each row's values, row j's into every lane) */
    __m512d ax[3], R[3];
    const __m512d px = tiny_edges_setup8(b, _mm512_setr_pd(0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5), ax, R);
    /* the coverage of every row first: a pixel in doubt sends the box to
     * the rows before anything is written */
    const unsigned cols = (1u << b->w) - 1u;
    unsigned rows[HGL_TINY_H], any = 0;
    for (int j = 0; j < b->h; j++) {
        __mmask8 in, out;
        tiny_edges8(b, ax, R, _mm512_set1_epi64(j), &in, &out);
        if (~(unsigned)(in | out) & cols)
            return false;
        rows[j] = in & cols;
        any |= rows[j];
    }
    memset(pass, 0, (size_t)b->h * sizeof *pass);
    if (!any)
        return true;
    /* the depth stage (depth_values4's and depth_pass4's operations),
     * reading and writing only the row's passing pixels */
    __m512d zx;
    const __m512d RZ = tiny_depth_setup8(b, px, &zx);
    for (int j = 0; j < b->h; j++) {
        const __mmask8 row = (__mmask8)rows[j];
        if (!row)
            continue;
        uint32_t *zrow = zbuf + (size_t)(b->y0 + j) * stride + (size_t)b->x0;
        __mmask8 ok;
        const __m256i z = tiny_depth8(d, zx, RZ, _mm512_set1_epi64(j), _mm256_maskz_loadu_epi32(row, zrow), &ok);
        pass[j] = row & ok;
        if (d->write)
            _mm256_mask_storeu_epi32(zrow, row & ok, z);
    }
    return true;
}

/* zmm16 to zmm31 zeroed, at the end of each function of the avx512 set:
 * the compiler uses them, and the vzeroupper it puts at the end clears
 * only the upper halves of the first sixteen, so that the SSE code the
 * caller runs next paid for their dirty upper halves (in the small box's
 * stage: small_tris took 0.92 to 0.97 of the time at one thread with them
 * zeroed, 0.98 at two, and the caller's share of the samples went from
 * 7.3% to 4.7%). */
AVX512 __attribute__((always_inline)) static inline void zmm_high_zero(void)
{
#if defined(__x86_64__)
    __asm__ volatile("vpxord %%zmm16, %%zmm16, %%zmm16\n\tvpxord %%zmm17, %%zmm17, %%zmm17\n\t"
                     "vpxord %%zmm18, %%zmm18, %%zmm18\n\tvpxord %%zmm19, %%zmm19, %%zmm19\n\t"
                     "vpxord %%zmm20, %%zmm20, %%zmm20\n\tvpxord %%zmm21, %%zmm21, %%zmm21\n\t"
                     "vpxord %%zmm22, %%zmm22, %%zmm22\n\tvpxord %%zmm23, %%zmm23, %%zmm23\n\t"
                     "vpxord %%zmm24, %%zmm24, %%zmm24\n\tvpxord %%zmm25, %%zmm25, %%zmm25\n\t"
                     "vpxord %%zmm26, %%zmm26, %%zmm26\n\tvpxord %%zmm27, %%zmm27, %%zmm27\n\t"
                     "vpxord %%zmm28, %%zmm28, %%zmm28\n\tvpxord %%zmm29, %%zmm29, %%zmm29\n\t"
                     "vpxord %%zmm30, %%zmm30, %%zmm30\n\tvpxord %%zmm31, %%zmm31, %%zmm31"
                     ::: "xmm16", "xmm17", "xmm18", "xmm19", "xmm20", "xmm21", "xmm22", "xmm23",
                       "xmm24", "xmm25", "xmm26", "xmm27", "xmm28", "xmm29", "xmm30", "xmm31");
#endif
}

AVX512 static bool tiny_avx512(const struct hgl_tiny_args *b, const struct hgl_depth_args *d,
                               uint32_t *zbuf, const struct hgl_color_args *c, uint8_t *rgba,
                               size_t stride, unsigned *pass)
{
    const bool r = tiny_avx512_body(b, d, zbuf, c, rgba, stride, pass);
    zmm_high_zero();
    return r;
}

/* --- the held pixels of the avx512 set, sixteen a vector: ftex_held's
 * operations lane by lane (the levels' values from the queue's tables,
 * each lane its own level), so the same bits */

/* The texels at offsets at (texels) of each lane's level, whose byte
 * offsets from base are rel[0] (lanes 0 .. 7) and rel[1] (8 .. 15). */
AVX512 __attribute__((always_inline)) static inline __m512i
ftex_gather16(const int *base, const __m512i rel[2], __m512i at, __mmask16 am)
{
    const __m512i a0 = _mm512_add_epi64(rel[0], _mm512_slli_epi64(_mm512_cvtepu32_epi64(_mm512_castsi512_si256(at)), 2));
    const __m512i a1 = _mm512_add_epi64(rel[1], _mm512_slli_epi64(_mm512_cvtepu32_epi64(_mm512_extracti64x4_epi64(at, 1)), 2));
    const __m256i z = _mm256_setzero_si256();
    const __m256i g0 = _mm512_mask_i64gather_epi32(z, (__mmask8)am, a0, base, 1);
    const __m256i g1 = _mm512_mask_i64gather_epi32(z, (__mmask8)(am >> 8), a1, base, 1);
    return _mm512_inserti64x4(_mm512_castsi256_si512(g0), g1, 1);
}

/* ftex_channels of sixteen texels. */
AVX512 __attribute__((always_inline)) static inline void ftex_channels16(__m512i g, __m512 out[4])
{
    for (int k = 0; k < 4; k++)
        out[k] = _mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(g, 8 * k), _mm512_set1_epi32(0xff)));
}

/* ftex_sample_lanes for sixteen lanes, each in level base + li (the active
 * lanes am in 0 .. q->nlev - 1). */
AVX512 __attribute__((always_inline)) static inline void
ftex_sample16(const struct hgl_ftex_queue *q, bool lin, __m512i li, __m512 s, __m512 t, __mmask16 am,
              __m512 out[4])
{
    li = _mm512_and_si512(li, _mm512_set1_epi32(7)); /* (the tables' eight: an inactive lane's any) */
    const __m512 W = _mm512_permutexvar_ps(li, _mm512_castps256_ps512(_mm256_loadu_ps(q->lfw)));
    const __m512 H = _mm512_permutexvar_ps(li, _mm512_castps256_ps512(_mm256_loadu_ps(q->lfh)));
    const __m512i mw = _mm512_permutexvar_epi32(li, _mm512_castsi256_si512(_mm256_loadu_si256((const __m256i *)(const void *)q->lmw)));
    const __m512i mh = _mm512_permutexvar_epi32(li, _mm512_castsi256_si512(_mm256_loadu_si256((const __m256i *)(const void *)q->lmh)));
    const __m512i sh = _mm512_permutexvar_epi32(li, _mm512_castsi256_si512(_mm256_loadu_si256((const __m256i *)(const void *)q->lsh)));
    const __m512i P = _mm512_loadu_si512((const void *)q->lrel);
    const __m512i rel[2] = {_mm512_permutexvar_epi64(_mm512_cvtepi32_epi64(_mm512_castsi512_si256(li)), P),
                            _mm512_permutexvar_epi64(_mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(li, 1)), P)};
    const int *base = (const int *)(const void *)q->sm->level[q->sm->base_level].texels;
    const __m512 u = _mm512_mul_ps(_mm512_sub_ps(s, _mm512_floor_ps(s)), W);
    const __m512 v = _mm512_mul_ps(_mm512_sub_ps(t, _mm512_floor_ps(t)), H);
    if (!lin) {
        const __m512i x = _mm512_and_si512(_mm512_cvttps_epi32(_mm512_floor_ps(u)), mw);
        const __m512i y = _mm512_and_si512(_mm512_cvttps_epi32(_mm512_floor_ps(v)), mh);
        ftex_channels16(ftex_gather16(base, rel, _mm512_add_epi32(_mm512_sllv_epi32(y, sh), x), am), out);
        return;
    }
    /* ftex_lattice_v and ftex_lattice_at_v */
    const __m512 half = _mm512_set1_ps(0.5f), one = _mm512_set1_ps(1.0f);
    const __m512 a = _mm512_sub_ps(u, half), b = _mm512_sub_ps(v, half);
    const __m512 fa = _mm512_floor_ps(a), fb = _mm512_floor_ps(b);
    const __m512i i0 = _mm512_cvttps_epi32(fa), j0 = _mm512_cvttps_epi32(fb);
    const __m512 al = _mm512_sub_ps(a, fa), be = _mm512_sub_ps(b, fb);
    const __m512 nal = _mm512_sub_ps(one, al), nbe = _mm512_sub_ps(one, be);
    const __m512 w[4] = {_mm512_mul_ps(nal, nbe), _mm512_mul_ps(al, nbe), _mm512_mul_ps(nal, be),
                         _mm512_mul_ps(al, be)};
    const __m512i ione = _mm512_set1_epi32(1);
    const __m512i x0 = _mm512_and_si512(i0, mw);
    const __m512i y0 = _mm512_sllv_epi32(_mm512_and_si512(j0, mh), sh);
    const __m512i y1 = _mm512_sllv_epi32(_mm512_and_si512(_mm512_add_epi32(j0, ione), mh), sh);
    __m512i g[4];
    if (!(_mm512_cmpeq_epi32_mask(x0, mw) & am)) {
        /* no lane at its level's last column: each row's two texels in one
         * 64-bit load, gathered */
        const long long *b64 = (const long long *)(const void *)base;
        const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
        const __m512i odd = _mm512_add_epi32(even, ione);
        const __m512i rows[2] = {_mm512_add_epi32(y0, x0), _mm512_add_epi32(y1, x0)};
        for (int r = 0; r < 2; r++) {
            const __m512i a0 = _mm512_add_epi64(rel[0], _mm512_slli_epi64(_mm512_cvtepu32_epi64(_mm512_castsi512_si256(rows[r])), 2));
            const __m512i a1 = _mm512_add_epi64(rel[1], _mm512_slli_epi64(_mm512_cvtepu32_epi64(_mm512_extracti64x4_epi64(rows[r], 1)), 2));
            const __m512i z = _mm512_setzero_si512();
            const __m512i p0 = _mm512_mask_i64gather_epi64(z, (__mmask8)am, a0, b64, 1);
            const __m512i p1 = _mm512_mask_i64gather_epi64(z, (__mmask8)(am >> 8), a1, b64, 1);
            g[2 * r] = _mm512_permutex2var_epi32(p0, even, p1);
            g[2 * r + 1] = _mm512_permutex2var_epi32(p0, odd, p1);
        }
    } else {
        const __m512i x1 = _mm512_and_si512(_mm512_add_epi32(i0, ione), mw);
        g[0] = ftex_gather16(base, rel, _mm512_add_epi32(y0, x0), am);
        g[1] = ftex_gather16(base, rel, _mm512_add_epi32(y0, x1), am);
        g[2] = ftex_gather16(base, rel, _mm512_add_epi32(y1, x0), am);
        g[3] = ftex_gather16(base, rel, _mm512_add_epi32(y1, x1), am);
    }
    /* ftex_weigh */
    const __m512i m8 = _mm512_set1_epi32(0xff);
    for (int k = 0; k < 4; k++) {
        __m512 sum = _mm512_setzero_ps();
        for (int n = 0; n < 4; n++) {
            const __m512 tx = _mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(g[n], 8 * k), m8));
            const __m512 wt = _mm512_mul_ps(w[n], tx);
            sum = n ? _mm512_add_ps(sum, wt) : wt;
        }
        out[k] = sum;
    }
}

/* ftex_held for the held pixels 0 .. 15 of q whose lanes are set in am. */
AVX512 __attribute__((noinline)) static void ftex_held16(struct hgl_ftex_queue *q, unsigned am)
{
    const struct hgl_sampler *sm = q->sm;
    const __m512 s = _mm512_loadu_ps(q->s), t = _mm512_loadu_ps(q->t), l = _mm512_loadu_ps(q->lam);
    const __m512 zero = _mm512_setzero_ps();
    const int b = sm->base_level, qd = sm->max_level;
    const __mmask16 minify = _mm512_cmp_ps_mask(l, _mm512_set1_ps(q->cmag), _CMP_GT_OQ);
    const __m512i vb = _mm512_set1_epi32(b), vqd = _mm512_set1_epi32(qd);
    __m512i la = vb, lb = vb;
    __m512 fr = zero;
    bool linmin;
    const int kind = ftex_min_kind(sm, &linmin);
    if (kind == 1) {
        const __m512i dc = _mm512_add_epi32(
            _mm512_cvttps_epi32(_mm512_ceil_ps(_mm512_sub_ps(l, _mm512_set1_ps(0.5f)))), vb);
        const __mmask16 within = _mm512_cmp_ps_mask(l, _mm512_set1_ps((float)(qd - b) + 0.5f), _CMP_LE_OQ);
        la = lb = _mm512_mask_mov_epi32(vqd, within, dc);
    } else if (kind == 2) {
        const __mmask16 last = _mm512_cmp_ps_mask(l, _mm512_set1_ps((float)(qd - b)), _CMP_GE_OQ);
        const __m512 fl = _mm512_floor_ps(l);
        const __m512i d = _mm512_add_epi32(_mm512_cvttps_epi32(fl), vb);
        la = _mm512_mask_mov_epi32(d, last, vqd);
        lb = _mm512_mask_mov_epi32(_mm512_add_epi32(d, _mm512_set1_epi32(1)), last, vqd);
        fr = _mm512_maskz_sub_ps((__mmask16)~last, l, fl);
    }
    la = _mm512_mask_mov_epi32(vb, minify, la);
    lb = _mm512_mask_mov_epi32(vb, minify, lb);
    fr = _mm512_maskz_mov_ps(minify, fr);
    const bool linmag = sm->mag_filter == HGL_FILTER_LINEAR;
    const unsigned mn = minify & am;
    const __m512i ia = _mm512_sub_epi32(la, vb), ib = _mm512_sub_epi32(lb, vb);
    const __m512i top = _mm512_set1_epi32(q->nlev - 1);
    const unsigned far = (_mm512_cmpgt_epi32_mask(ia, top) | _mm512_cmpgt_epi32_mask(ib, top)) & am;
    if (far || (mn && mn != am && linmag != linmin)) {
        ftex_held_each(q, am);
        zmm_high_zero();
        return;
    }
    const bool lin = mn ? linmin : linmag;
    __m512 T[4];
    ftex_sample16(q, lin, ia, s, t, (__mmask16)am, T);
    if ((_mm512_cmpeq_epi32_mask(la, lb) & am) != am) { /* (a lane of one level has fraction 0) */
        __m512 U[4];
        ftex_sample16(q, lin, ib, s, t, (__mmask16)am, U);
        const __m512 nf = _mm512_sub_ps(_mm512_set1_ps(1.0f), fr);
        for (int k = 0; k < 4; k++)
            T[k] = _mm512_add_ps(_mm512_mul_ps(nf, T[k]), _mm512_mul_ps(fr, U[k]));
    }
    /* ftex_env_avx2 */
    __m512i ch[4];
    for (int k = 0; k < 4; k++) {
        __m512 y = q->replace ? T[k] : _mm512_mul_ps(_mm512_loadu_ps(q->cf[k]), T[k]);
        y = _mm512_add_ps(y, _mm512_set1_ps(0.5f));
        y = _mm512_max_ps(y, zero);
        y = _mm512_min_ps(y, _mm512_set1_ps(255.0f));
        ch[k] = _mm512_cvttps_epi32(y);
    }
    const __m512i px = _mm512_or_si512(_mm512_or_si512(ch[0], _mm512_slli_epi32(ch[1], 8)),
                                       _mm512_or_si512(_mm512_slli_epi32(ch[2], 16), _mm512_slli_epi32(ch[3], 24)));
    /* (ftex_held_write's stores in one scatter: where two pixels are one,
     * the later lane's is written last, as there; the pixels' places are
     * below 2^28, y stride + x of a framebuffer of at most 16384 x 16384:
     * 0.987 of the time at two threads) */
    _Static_assert((uint64_t)HGL_MAX_FB_SIZE * HGL_MAX_FB_SIZE <= INT32_MAX, "a pixel's place a 32-bit index");
    _mm512_mask_i32scatter_epi32(q->color, (__mmask16)am, _mm512_loadu_si512((const void *)q->at), px, 4);
    zmm_high_zero();
}

/* hgl_kernels.ftex_box and ftex_flush of the avx512 set: ftex_box_avx2's,
 * with a queue of sixteen-pixel vectors. */
AVX512 static void ftex_box_avx512(struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                   uint8_t *color, size_t stride, struct hgl_ftex_queue *q)
{
    ftex_box_lanes(f, b, color, stride, q, 16);
    zmm_high_zero();
}

AVX512 static void ftex_flush_avx512(struct hgl_ftex_queue *q)
{
    ftex_flush_lanes(q, 16);
}

const struct hgl_kernels hgl_kernels_avx2 = {"avx2",      cov_avx2,    depth_avx2,
                                             color_avx2,  zrange_avx2, bilinear_avx2,
                                             trilinear_avx2, ftex_avx2, tiny_avx2,
                                             ftex_box_avx2, ftex_flush_avx2, ftex_quad_avx2, true};
const struct hgl_kernels hgl_kernels_avx512 = {"avx512",    cov_avx2,    depth_avx2,
                                               color_avx2,  zrange_avx2, bilinear_avx2,
                                               trilinear_avx2, ftex_avx2, tiny_avx512,
                                               ftex_box_avx512, ftex_flush_avx512, ftex_quad_avx2,
                                               true};
#endif
