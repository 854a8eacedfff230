/*
 * The SSE2 implementation of the pixel loop's stages (kernels.h): two
 * doubles at a time, the same operations in the same order as kern_ref.h.
 * SSE2 is part of every x86-64 CPU; on other CPUs this file is empty.
 */
#include "kern_ref.h"
#include "kern_ftex.h"

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>

#if defined(__i386__) && !defined(__SSE2__)
#define HGL_SSE2_ATTR __attribute__((target("sse2")))
#else
#define HGL_SSE2_ATTR
#endif

HGL_SSE2_ATTR static unsigned cov_sse2(const struct hgl_cov_args *c, int x0, int n, uint8_t *cov)
{
    const __m128d a0 = _mm_set1_pd(c->a[0]), a1 = _mm_set1_pd(c->a[1]), a2 = _mm_set1_pd(c->a[2]);
    const __m128d r0 = _mm_set1_pd(c->r[0]), r1 = _mm_set1_pd(c->r[1]), r2 = _mm_set1_pd(c->r[2]);
    const __m128d b0 = _mm_set1_pd(c->band[0]), b1 = _mm_set1_pd(c->band[1]),
                  b2 = _mm_set1_pd(c->band[2]);
    const __m128d n0 = _mm_set1_pd(-c->band[0]), n1 = _mm_set1_pd(-c->band[1]),
                  n2 = _mm_set1_pd(-c->band[2]);
    int i = 0;
    unsigned any = 0;
    for (; i + 2 <= n; i += 2) {
        const double x = x0 + i;
        const __m128d px = _mm_set_pd(x + 1.5, x + 0.5);
        const __m128d E0 = _mm_add_pd(_mm_mul_pd(a0, px), r0);
        const __m128d E1 = _mm_add_pd(_mm_mul_pd(a1, px), r1);
        const __m128d E2 = _mm_add_pd(_mm_mul_pd(a2, px), r2);
        const __m128d in = _mm_and_pd(_mm_and_pd(_mm_cmpgt_pd(E0, b0), _mm_cmpgt_pd(E1, b1)),
                                      _mm_cmpgt_pd(E2, b2));
        const __m128d out = _mm_or_pd(_mm_or_pd(_mm_cmplt_pd(E0, n0), _mm_cmplt_pd(E1, n1)),
                                      _mm_cmplt_pd(E2, n2));
        const int mi = _mm_movemask_pd(in), mo = _mm_movemask_pd(out);
        cov[i] = (mi & 1) ? 1 : (mo & 1) ? 0 : 2;
        cov[i + 1] = (mi & 2) ? 1 : (mo & 2) ? 0 : 2;
        any |= cov[i] | cov[i + 1];
    }
    for (; i < n; i++)
        any |= cov[i] = hgl_ref_cov(c, x0 + i);
    return any;
}

HGL_SSE2_ATTR static int depth_sse2(const struct hgl_depth_args *d, int x0, int n, uint8_t *cov,
                                    uint32_t *zrow)
{
    const __m128d za = _mm_set1_pd(d->za), rz = _mm_set1_pd(d->rz), sc = _mm_set1_pd(d->scale),
                  of = _mm_set1_pd(d->offset), to = _mm_set1_pd(d->toffset),
                  dm = _mm_set1_pd(d->dmax), half = _mm_set1_pd(0.5), zero = _mm_setzero_pd(),
                  one = _mm_set1_pd(1.0);
    const __m128i maxv = _mm_set1_epi32((int)d->max), bias = _mm_set1_epi32((int)0x80000000u);
    const __m128i fl = _mm_set1_epi32(d->func & 1 ? -1 : 0), fe = _mm_set1_epi32(d->func & 2 ? -1 : 0),
                  fg = _mm_set1_epi32(d->func & 4 ? -1 : 0);
    int pass = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        uint32_t c4;
        memcpy(&c4, cov + i, 4);
        if (c4 == 0)
            continue;
        const int x = x0 + i;
        const double xd = x;
        const __m128d pa = _mm_set_pd(xd + 1.5, xd + 0.5), pb = _mm_set_pd(xd + 3.5, xd + 2.5);
        const __m128d va = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_add_pd(_mm_mul_pd(za, pa), rz), sc), of), to);
        const __m128d vb = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_add_pd(_mm_mul_pd(za, pb), rz), sc), of), to);
        const __m128i ta = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(va, dm), half));
        const __m128i tb = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(vb, dm), half));
        const __m128i t = _mm_unpacklo_epi64(ta, tb);
        /* 64-bit lane masks to 32-bit lanes: the low dword of each */
        const __m128i gta = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpgt_pd(va, zero)), 0x08);
        const __m128i gtb = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpgt_pd(vb, zero)), 0x08);
        const __m128i gea = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpge_pd(va, one)), 0x08);
        const __m128i geb = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpge_pd(vb, one)), 0x08);
        const __m128i gt0 = _mm_unpacklo_epi64(gta, gtb), ge1 = _mm_unpacklo_epi64(gea, geb);
        __m128i z = _mm_and_si128(t, gt0);
        z = _mm_or_si128(_mm_andnot_si128(ge1, z), _mm_and_si128(ge1, maxv));
        const __m128i stored = _mm_loadu_si128((const __m128i *)(zrow + x));
        const __m128i zs = _mm_xor_si128(z, bias), ss = _mm_xor_si128(stored, bias);
        const __m128i lt = _mm_cmplt_epi32(zs, ss), eq = _mm_cmpeq_epi32(zs, ss),
                      gt = _mm_cmpgt_epi32(zs, ss);
        const __m128i ok = _mm_or_si128(_mm_or_si128(_mm_and_si128(lt, fl), _mm_and_si128(eq, fe)),
                                        _mm_and_si128(gt, fg));
        const int m = _mm_movemask_ps(_mm_castsi128_ps(ok));
        uint32_t zv[4];
        _mm_storeu_si128((__m128i *)zv, z);
        for (int j = 0; j < 4; j++) {
            if (!cov[i + j])
                continue;
            if (m & (1 << j)) {
                pass++;
                if (d->write)
                    zrow[x + j] = zv[j];
            } else {
                cov[i + j] = 0;
            }
        }
    }
    for (; i < n; i++)
        if (cov[i]) {
            cov[i] = hgl_ref_depth(d, x0 + i, zrow);
            pass += cov[i];
        }
    return pass;
}

/* hgl_ref_unorm8 of two doubles, as two int32 in the low lanes. */
HGL_SSE2_ATTR static inline __m128i unorm8_sse2(__m128d c)
{
    const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
    const __m128i t = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(c, _mm_set1_pd(255.0)), _mm_set1_pd(0.5)));
    const __m128i gt0 = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpgt_pd(c, zero)), 0x08);
    const __m128i ge1 = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpge_pd(c, one)), 0x08);
    const __m128i v = _mm_and_si128(t, gt0);
    return _mm_or_si128(_mm_andnot_si128(ge1, v), _mm_and_si128(ge1, _mm_set1_epi32(255)));
}

HGL_SSE2_ATTR static void color_sse2(const struct hgl_color_args *c, int x0, int n,
                                     const uint8_t *cov, uint8_t *rgba)
{
    const __m128d a0 = _mm_set1_pd(c->a[0]), a1 = _mm_set1_pd(c->a[1]), a2 = _mm_set1_pd(c->a[2]);
    const __m128d r0 = _mm_set1_pd(c->r[0]), r1 = _mm_set1_pd(c->r[1]), r2 = _mm_set1_pd(c->r[2]);
    const __m128d c0l = _mm_loadu_pd(c->c0), c0h = _mm_loadu_pd(c->c0 + 2);
    const __m128d d1l = _mm_loadu_pd(c->d1), d1h = _mm_loadu_pd(c->d1 + 2);
    const __m128d d2l = _mm_loadu_pd(c->d2), d2h = _mm_loadu_pd(c->d2 + 2);
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        if (!cov[i] && !cov[i + 1])
            continue;
        const double x = x0 + i;
        const __m128d px = _mm_set_pd(x + 1.5, x + 0.5);
        const __m128d E0 = _mm_add_pd(_mm_mul_pd(a0, px), r0);
        const __m128d E1 = _mm_add_pd(_mm_mul_pd(a1, px), r1);
        const __m128d E2 = _mm_add_pd(_mm_mul_pd(a2, px), r2);
        const __m128d inv = c->inv != 0.0 ? _mm_set1_pd(c->inv)
                                          : _mm_div_pd(_mm_set1_pd(1.0),
                                                       _mm_add_pd(_mm_add_pd(E0, E1), E2));
        const __m128d l1 = _mm_mul_pd(E1, inv), l2 = _mm_mul_pd(E2, inv);
        for (int j = 0; j < 2; j++) {
            if (!cov[i + j])
                continue;
            const __m128d L1 = j ? _mm_unpackhi_pd(l1, l1) : _mm_unpacklo_pd(l1, l1);
            const __m128d L2 = j ? _mm_unpackhi_pd(l2, l2) : _mm_unpacklo_pd(l2, l2);
            const __m128d lo = _mm_add_pd(_mm_add_pd(c0l, _mm_mul_pd(L1, d1l)), _mm_mul_pd(L2, d2l));
            const __m128d hi = _mm_add_pd(_mm_add_pd(c0h, _mm_mul_pd(L1, d1h)), _mm_mul_pd(L2, d2h));
            const __m128i v = _mm_unpacklo_epi64(unorm8_sse2(lo), unorm8_sse2(hi));
            const __m128i b = _mm_packus_epi16(_mm_packs_epi32(v, v), _mm_setzero_si128());
            const int word = _mm_cvtsi128_si32(b);
            memcpy(rgba + 4 * (i + j), &word, 4);
        }
    }
    for (; i < n; i++)
        if (cov[i])
            hgl_ref_color(c, x0 + i, rgba + 4 * i);
}

/* SSE2 has no unsigned 32-bit min and max: compare with the sign bit
 * flipped and select. */
HGL_SSE2_ATTR static void zrange_sse2(const uint32_t *z, int n, uint32_t *lo, uint32_t *hi)
{
    if (n < 8) {
        hgl_ref_zrange(z, n, lo, hi);
        return;
    }
    const __m128i bias = _mm_set1_epi32((int)0x80000000u);
    __m128i mn = _mm_xor_si128(_mm_loadu_si128((const __m128i *)z), bias), mx = mn;
    int i = 4;
    for (; i + 4 <= n; i += 4) {
        const __m128i v = _mm_xor_si128(_mm_loadu_si128((const __m128i *)(z + i)), bias);
        const __m128i lt = _mm_cmplt_epi32(v, mn), gt = _mm_cmpgt_epi32(v, mx);
        mn = _mm_or_si128(_mm_and_si128(lt, v), _mm_andnot_si128(lt, mn));
        mx = _mm_or_si128(_mm_and_si128(gt, v), _mm_andnot_si128(gt, mx));
    }
    uint32_t a[4], b[4];
    _mm_storeu_si128((__m128i *)a, _mm_xor_si128(mn, bias));
    _mm_storeu_si128((__m128i *)b, _mm_xor_si128(mx, bias));
    uint32_t l = a[0], h = b[0];
    for (int k = 1; k < 4; k++) {
        l = a[k] < l ? a[k] : l;
        h = b[k] > h ? b[k] : h;
    }
    for (; i < n; i++) {
        l = z[i] < l ? z[i] : l;
        h = z[i] > h ? z[i] : h;
    }
    *lo = l;
    *hi = h;
}


/* --- the single-precision texture stage (kern_ftex.h), four pixels at once */

HGL_SSE2_ATTR static inline __m128 sel_ps(__m128 m, __m128 a, __m128 b) /* m ? a : b */
{
    return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b));
}

/* floorf, lane by lane, without SSE4.1's rounding: through a truncation
 * where |v| < 2^23 (beyond it every float is an integer), with v's sign
 * (floorf(-0.0) is -0.0; NaN stays NaN). */
HGL_SSE2_ATTR static inline __m128 floor_sse2(__m128 v)
{
    const __m128 sign = _mm_set1_ps(-0.0f);
    const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(v));
    const __m128 r = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, v), _mm_set1_ps(1.0f)));
    const __m128 small = _mm_cmplt_ps(_mm_andnot_ps(sign, v), _mm_set1_ps(8388608.0f));
    return sel_ps(small, _mm_or_ps(r, _mm_and_ps(v, sign)), v);
}

/* hgl_ftex_log2, lane by lane. */
HGL_SSE2_ATTR static inline __m128 ftex_log2_sse2(__m128 m)
{
    const __m128i b = _mm_castps_si128(m);
    __m128i e = _mm_sub_epi32(_mm_and_si128(_mm_srli_epi32(b, 23), _mm_set1_epi32(0xff)),
                              _mm_set1_epi32(127));
    __m128 x = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(b, _mm_set1_epi32(0x7fffff)),
                                             _mm_set1_epi32(0x3f800000)));
    const __m128 big = _mm_cmpgt_ps(x, _mm_set1_ps(HGL_FTEX_SQRT2));
    x = sel_ps(big, _mm_mul_ps(x, _mm_set1_ps(0.5f)), x);
    e = _mm_sub_epi32(e, _mm_castps_si128(big)); /* + 1 where big (-1 lanes) */
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 z = _mm_div_ps(_mm_sub_ps(x, one), _mm_add_ps(x, one));
    const __m128 z2 = _mm_mul_ps(z, z);
    __m128 p = _mm_add_ps(_mm_set1_ps(HGL_FTEX_L5), _mm_mul_ps(z2, _mm_set1_ps(HGL_FTEX_L7)));
    p = _mm_add_ps(_mm_set1_ps(HGL_FTEX_L3), _mm_mul_ps(z2, p));
    p = _mm_add_ps(_mm_set1_ps(HGL_FTEX_L1), _mm_mul_ps(z2, p));
    __m128 l = _mm_add_ps(_mm_cvtepi32_ps(e), _mm_mul_ps(z, p));
    const __m128 inf = _mm_set1_ps(INFINITY), ninf = _mm_set1_ps(-INFINITY);
    l = sel_ps(_mm_cmpge_ps(m, _mm_set1_ps(FLT_MIN)), l, sel_ps(_mm_cmpunord_ps(m, m), inf, ninf));
    return sel_ps(_mm_cmpeq_ps(m, inf), inf, l);
}

/* Four texels, at element indices idx (each in the level) of tx. */
HGL_SSE2_ATTR static inline __m128i gather_sse2(const uint8_t *tx, __m128i idx)
{
    int k[4];
    uint32_t t[4];
    _mm_storeu_si128((__m128i *)(void *)k, idx);
    for (int j = 0; j < 4; j++)
        memcpy(&t[j], tx + 4 * (size_t)(unsigned)k[j], 4);
    return _mm_loadu_si128((const __m128i *)(const void *)t);
}

HGL_SSE2_ATTR static inline __m128 channel_sse2(__m128i g, int k)
{
    return _mm_cvtepi32_ps(_mm_and_si128(_mm_srl_epi32(g, _mm_cvtsi32_si128(8 * k)), _mm_set1_epi32(0xff)));
}

/* hgl_ftex_sample for four (s, t) in one level. */
HGL_SSE2_ATTR static inline void ftex_sample_sse2(const struct hgl_teximage *im, bool lin, __m128 s,
                                                  __m128 t, __m128 out[4])
{
    const __m128i mw = _mm_set1_epi32(im->width - 1), mh = _mm_set1_epi32(im->height - 1);
    const __m128i shift = _mm_cvtsi32_si128(__builtin_ctz((unsigned)im->width));
    const __m128 u = _mm_mul_ps(_mm_sub_ps(s, floor_sse2(s)), _mm_set1_ps((float)im->width));
    const __m128 v = _mm_mul_ps(_mm_sub_ps(t, floor_sse2(t)), _mm_set1_ps((float)im->height));
    if (!lin) {
        const __m128i x = _mm_and_si128(_mm_cvttps_epi32(floor_sse2(u)), mw);
        const __m128i y = _mm_and_si128(_mm_cvttps_epi32(floor_sse2(v)), mh);
        const __m128i g = gather_sse2(im->texels, _mm_add_epi32(_mm_sll_epi32(y, shift), x));
        for (int k = 0; k < 4; k++)
            out[k] = channel_sse2(g, k);
        return;
    }
    const __m128 half = _mm_set1_ps(0.5f), one = _mm_set1_ps(1.0f);
    const __m128 a = _mm_sub_ps(u, half), b = _mm_sub_ps(v, half);
    const __m128 fa = floor_sse2(a), fb = floor_sse2(b);
    const __m128i i0 = _mm_cvttps_epi32(fa), j0 = _mm_cvttps_epi32(fb);
    const __m128 al = _mm_sub_ps(a, fa), be = _mm_sub_ps(b, fb);
    const __m128i i1 = _mm_add_epi32(i0, _mm_set1_epi32(1)), j1 = _mm_add_epi32(j0, _mm_set1_epi32(1));
    const __m128i x0 = _mm_and_si128(i0, mw), x1 = _mm_and_si128(i1, mw);
    const __m128i y0 = _mm_sll_epi32(_mm_and_si128(j0, mh), shift);
    const __m128i y1 = _mm_sll_epi32(_mm_and_si128(j1, mh), shift);
    const __m128i g00 = gather_sse2(im->texels, _mm_add_epi32(y0, x0));
    const __m128i g10 = gather_sse2(im->texels, _mm_add_epi32(y0, x1));
    const __m128i g01 = gather_sse2(im->texels, _mm_add_epi32(y1, x0));
    const __m128i g11 = gather_sse2(im->texels, _mm_add_epi32(y1, x1));
    const __m128 nal = _mm_sub_ps(one, al), nbe = _mm_sub_ps(one, be);
    const __m128 w00 = _mm_mul_ps(nal, nbe), w10 = _mm_mul_ps(al, nbe);
    const __m128 w01 = _mm_mul_ps(nal, be), w11 = _mm_mul_ps(al, be);
    for (int k = 0; k < 4; k++)
        out[k] = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(w00, channel_sse2(g00, k)),
                                                  _mm_mul_ps(w10, channel_sse2(g10, k))),
                                       _mm_mul_ps(w01, channel_sse2(g01, k))),
                            _mm_mul_ps(w11, channel_sse2(g11, k)));
}

HGL_SSE2_ATTR static void ftex_sse2(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov,
                                    uint8_t *rgba)
{
    struct hgl_ftex_chunk c;
    hgl_ftex_setup(f, x0, &c);
    const struct hgl_sampler *sm = f->sm;
    const __m128 lanes = _mm_setr_ps(0, 1, 2, 3);
    const __m128 S0 = _mm_set1_ps(c.S0), S1 = _mm_set1_ps(c.S1), T0 = _mm_set1_ps(c.T0),
                 T1 = _mm_set1_ps(c.T1), Q0 = _mm_set1_ps(c.Q0), Q1 = _mm_set1_ps(c.Q1);
    const __m128 W = _mm_set1_ps(c.w), H = _mm_set1_ps(c.h), one = _mm_set1_ps(1.0f);
    for (int i = 0; i < n; i += 4) {
        uint8_t cv[8];
        hgl_cov_lanes8(cv, cov + i, n - i < 4 ? n - i : 4);
        uint32_t c4;
        memcpy(&c4, cv, 4);
        if (!c4)
            continue;
        const __m128 fi = _mm_add_ps(_mm_set1_ps((float)(c.off + i)), lanes);
        /* hgl_ftex_coords */
        const __m128 sp = _mm_add_ps(_mm_set1_ps(c.sp), _mm_mul_ps(S0, fi));
        const __m128 tp = _mm_add_ps(_mm_set1_ps(c.tp), _mm_mul_ps(T0, fi));
        __m128 ss = sp, tt = tp, l = _mm_set1_ps(c.lam);
        if (!c.affine) {
            const __m128 qp = _mm_add_ps(_mm_set1_ps(c.qp), _mm_mul_ps(Q0, fi));
            const __m128 iq = _mm_div_ps(one, qp);
            ss = _mm_mul_ps(sp, iq);
            tt = _mm_mul_ps(tp, iq);
            const __m128 ux = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(S0, _mm_mul_ps(ss, Q0)), iq), W);
            const __m128 uy = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(S1, _mm_mul_ps(ss, Q1)), iq), W);
            const __m128 vx = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(T0, _mm_mul_ps(tt, Q0)), iq), H);
            const __m128 vy = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(T1, _mm_mul_ps(tt, Q1)), iq), H);
            const __m128 A = _mm_add_ps(_mm_mul_ps(ux, ux), _mm_mul_ps(vx, vx));
            const __m128 B = _mm_add_ps(_mm_mul_ps(uy, uy), _mm_mul_ps(vy, vy));
            l = _mm_mul_ps(_mm_set1_ps(0.5f), ftex_log2_sse2(_mm_max_ps(A, B)));
            l = _mm_max_ps(l, _mm_set1_ps(c.lmin));
            l = _mm_min_ps(l, _mm_set1_ps(c.lmax));
        }
        /* The levels: as in the AVX2 version, one answer for the whole
         * vector when every active lane magnifies or (*_MIPMAP_LINEAR)
         * blends the same two levels; else lane by lane, and one vector only
         * when the lanes agree. */
        const int am = (cv[0] ? 1 : 0) | (cv[1] ? 2 : 0) | (cv[2] ? 4 : 0) | (cv[3] ? 8 : 0);
        const __m128 fl = floor_sse2(l), above_c = _mm_cmpgt_ps(l, _mm_set1_ps(c.cmag));
        __m128 fv = _mm_setzero_ps();
        struct hgl_ftex_levels L;
        if ((_mm_movemask_ps(above_c) & am) == 0) {
            L = (struct hgl_ftex_levels){sm->base_level, sm->base_level, 0.0f,
                                         sm->mag_filter == HGL_FILTER_LINEAR};
        } else {
            float lam[4], fls[4];
            _mm_storeu_ps(lam, l);
            _mm_storeu_ps(fls, fl);
            const int first = __builtin_ctz((unsigned)am);
            const bool mipl = sm->min_filter == HGL_FILTER_NEAREST_MIPMAP_LINEAR ||
                              sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR;
            const __m128 above = _mm_and_ps(
                above_c, _mm_cmplt_ps(l, _mm_set1_ps((float)(sm->max_level - sm->base_level))));
            const __m128 samefl = _mm_cmpeq_ps(fl, _mm_set1_ps(fls[first]));
            if (mipl && (_mm_movemask_ps(_mm_and_ps(above, samefl)) & am) == am) {
                const int d = sm->base_level + (int)fls[first];
                L = (struct hgl_ftex_levels){d, d + 1, 0.0f,
                                             sm->min_filter == HGL_FILTER_LINEAR_MIPMAP_LINEAR};
                fv = _mm_sub_ps(l, fl);
            } else {
                float fr[4];
                if (!hgl_ftex_agree(sm, &c, lam, cv, 4, first, &L, fr)) {
                    hgl_ftex_each(f, &c, i, cv, 4, rgba);
                    continue;
                }
                fv = _mm_loadu_ps(fr);
            }
        }
        __m128 T[4];
        ftex_sample_sse2(&sm->level[L.la], L.lin, ss, tt, T);
        if (L.la != L.lb) {
            const __m128 nf = _mm_sub_ps(one, fv);
            __m128 U[4];
            ftex_sample_sse2(&sm->level[L.lb], L.lin, ss, tt, U);
            for (int k = 0; k < 4; k++)
                T[k] = _mm_add_ps(_mm_mul_ps(nf, T[k]), _mm_mul_ps(fv, U[k]));
        }
        /* hgl_ftex_finish */
        __m128 l1 = _mm_setzero_ps(), l2 = l1;
        if (f->smooth) {
            const __m128 E1 = _mm_add_ps(_mm_set1_ps(c.e[1]), _mm_mul_ps(_mm_set1_ps(c.a[1]), fi));
            const __m128 E2 = _mm_add_ps(_mm_set1_ps(c.e[2]), _mm_mul_ps(_mm_set1_ps(c.a[2]), fi));
            l1 = E1;
            l2 = E2;
            if (!c.affine) {
                const __m128 E0 = _mm_add_ps(_mm_set1_ps(c.e[0]), _mm_mul_ps(_mm_set1_ps(c.a[0]), fi));
                const __m128 inv = _mm_div_ps(one, _mm_add_ps(_mm_add_ps(E0, E1), E2));
                l1 = _mm_mul_ps(E1, inv);
                l2 = _mm_mul_ps(E2, inv);
            }
        }
        __m128i ch[4];
        for (int k = 0; k < 4; k++) {
            __m128 y = T[k];
            if (!f->replace) {
                __m128 cf = _mm_set1_ps(f->c0[k]);
                if (f->smooth)
                    cf = _mm_add_ps(_mm_add_ps(cf, _mm_mul_ps(l1, _mm_set1_ps(f->d1[k]))),
                                    _mm_mul_ps(l2, _mm_set1_ps(f->d2[k])));
                y = _mm_mul_ps(cf, y);
            }
            y = _mm_add_ps(y, _mm_set1_ps(0.5f));
            y = _mm_max_ps(y, _mm_setzero_ps());
            y = _mm_min_ps(y, _mm_set1_ps(255.0f));
            ch[k] = _mm_cvttps_epi32(y);
        }
        const __m128i px = _mm_or_si128(_mm_or_si128(ch[0], _mm_slli_epi32(ch[1], 8)),
                                        _mm_or_si128(_mm_slli_epi32(ch[2], 16), _mm_slli_epi32(ch[3], 24)));
        uint32_t out[4];
        _mm_storeu_si128((__m128i *)(void *)out, px);
        for (int j = 0; j < 4; j++)
            if (cv[j])
                memcpy(rgba + 4 * (i + j), &out[j], 4);
    }
}

/* A small box's texture stage: ftex_sse2 row by row. */
HGL_SSE2_ATTR static void ftex_box_sse2(struct hgl_ftex_args *f, const struct hgl_ftex_box *b,
                                        uint8_t *color, size_t stride, struct hgl_ftex_queue *q)
{
    (void)q; /* (nothing held: written at once) */
    hgl_ftex_rows(ftex_sse2, f, b, color, stride);
}

/* (the tiny stage: the plain C one; two doubles a vector gain little on
 * boxes of a few pixels) */
const struct hgl_kernels hgl_kernels_sse2 = {"sse2",      cov_sse2,       depth_sse2,
                                             color_sse2,  zrange_sse2,    hgl_bilinear_c,
                                             hgl_trilinear_c, ftex_sse2,  hgl_tiny_c,
                                             ftex_box_sse2, hgl_ftex_flush_none, NULL, false};
#endif
