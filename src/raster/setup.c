/*
 * Triangle setup for homogeneous rasterization: the 3x3 matrix of the
 * folded vertices (X, Y, w), its adjugate (edge functions), its determinant
 * (facing and culling), the near/far plane tests, the depth plane, and
 * Blinn's bounding box.  See raster.h for the method and its precision.
 */
#include "raster.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "exact.h"
#include "math/convert.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

void hgl_fold_vertex(const struct hgl_raster_state *st, const float clip[4], double out[3])
{
    double w = clip[3];
#if defined(__SSE2__)
    /* X and Y in one store, the same operations: blinn_inside_box loads
     * them as one vector, which a store of each would keep waiting */
    double x_y; /* (the two floats, copied: clip may not be aligned for a double) */
    memcpy(&x_y, clip, sizeof x_y);
    const __m128d xy = _mm_cvtps_pd(_mm_castpd_ps(_mm_set_sd(x_y)));
    _mm_storeu_pd(out, _mm_add_pd(_mm_mul_pd(xy, _mm_setr_pd(st->sx, st->sy)),
                                  _mm_mul_pd(_mm_set1_pd(w), _mm_setr_pd(st->ox, st->oy))));
#else
    out[0] = (double)clip[0] * st->sx + w * st->ox;
    out[1] = (double)clip[1] * st->sy + w * st->oy;
#endif
    out[2] = w;
}

/* hgl_cross3, and the sums of the magnitudes of each component's two
 * products (|a1 b2| + |a2 b1|, ...), which bound its rounding: from the same
 * products. */
static inline void cross3_mag(const double a[3], const double b[3], double out[3], double mag[3])
{
    const double p0 = a[1] * b[2], q0 = a[2] * b[1];
    const double p1 = a[2] * b[0], q1 = a[0] * b[2];
    const double p2 = a[0] * b[1], q2 = a[1] * b[0];
    out[0] = p0 - q0;
    out[1] = p1 - q1;
    out[2] = p2 - q2;
    mag[0] = fabs(p0) + fabs(q0);
    mag[1] = fabs(p1) + fabs(q1);
    mag[2] = fabs(p2) + fabs(q2);
}

void hgl_cross3(const double a[3], const double b[3], double out[3])
{
    double mag[3]; /* (not needed here: the compiler drops it) */
    cross3_mag(a, b, out, mag);
}

/* One axis of Blinn's box: the window range [lo, hi] of the visible part of
 * the triangle along coordinate k (0: X, 1: Y), within [bmin, bmax].
 * f = P - bound*w is the signed plane function of a boundary: P/w < bound
 * on the visible side (w > 0) exactly where f < 0.  The classification uses
 * a relative margin so that rounding can only widen the box, never shrink it
 * (a "maybe outside" vertex pushes), and can only fail to reject, never
 * reject wrongly.  Returns false when every vertex is strictly outside one
 * boundary: then every point of the triangle is, and nothing is visible. */
static bool blinn_axis(const double v[3][3], const double iw[3], int k, double bmin, double bmax,
                       double *lo, double *hi)
{
    int out_min = 0, out_max = 0;
    bool push_min = false, push_max = false;
    double mn = INFINITY, mx = -INFINITY;
    for (int i = 0; i < 3; i++) {
        double p = v[i][k], w = v[i][2];
        double fmin = p - bmin * w, tmin = 1e-12 * (fabs(p) + fabs(bmin * w));
        double fmax = p - bmax * w, tmax = 1e-12 * (fabs(p) + fabs(bmax * w));
        if (fmin < -tmin)
            out_min++;
        if (fmax > tmax)
            out_max++;
        if (fmin < tmin)
            push_min = true;
        if (fmax > -tmax)
            push_max = true;
        if (w > 0.0) {
            double q = p * iw[i]; /* within 2 ulps of P/w: pixel_span's margin holds */
            mn = q < mn ? q : mn;
            mx = q > mx ? q : mx;
        }
    }
    if (out_min == 3 || out_max == 3)
        return false;
    *lo = push_min ? bmin : mn;
    *hi = push_max ? bmax : mx;
    return true;
}

/* ceil v and floor v clamped to [lo, hi] (NaN: lo), without the C
 * library's ceil and floor (calls, before SSE4.1): outside the range the
 * bound, inside it v truncated to an int and moved by one where that
 * truncation went the wrong way. */
static inline int ceil_within(double v, int lo, int hi)
{
    if (!(v > lo))
        return lo;
    if (v >= hi)
        return hi;
    const int i = (int)v;
    return i + (i < v);
}

static inline int floor_within(double v, int lo, int hi)
{
    if (!(v >= lo))
        return lo;
    if (v >= hi)
        return hi;
    const int i = (int)v;
    return i - (i > v);
}

/* Pixels whose centre x + 0.5 may lie in [lo, hi], clamped to [cmin, cmax).
 * lo and hi are vertex positions P/w, each P times a correctly rounded 1/w
 * (or a boundary, an integer): off from the exact value by at most
 * |P/w| 2^-52, so a margin of 1e-12 |value| + 1e-9 pixels
 * keeps every centre the exact triangle may hold.  (A triangle smaller than
 * a pixel between centres gets an empty span: nothing to draw.) */
static void pixel_span(double lo, double hi, int cmin, int cmax, int *p0, int *p1)
{
    const double tl = 1e-12 * fabs(lo) + 1e-9, th = 1e-12 * fabs(hi) + 1e-9;
    /* ceil(lo - 0.5 - tl) and floor(hi - 0.5 + th) + 1, clamped to [cmin, cmax] */
    *p0 = ceil_within(lo - 0.5 - tl, cmin, cmax);
    *p1 = floor_within(hi - 0.5 + th, cmin - 1, cmax - 1) + 1;
}

/* What both axes of Blinn's box start from: false when nothing can be
 * visible (an empty clip, or every point with w <= 0, all behind the eye);
 * else iw, the reciprocals of the positive w (0 for the others). */
static bool blinn_start(const double v[3][3], struct hgl_rect clip, double iw[3])
{
    if (clip.x0 >= clip.x1 || clip.y0 >= clip.y1)
        return false;
    if (!(v[0][2] > 0.0 || v[1][2] > 0.0 || v[2][2] > 0.0))
        return false;
    if (v[0][2] == v[1][2] && v[1][2] == v[2][2] && v[0][2] > 0.0) {
        iw[0] = iw[1] = iw[2] = 1.0 / v[0][2]; /* one division for a constant w */
        return true;
    }
    for (int i = 0; i < 3; i++)
        iw[i] = v[i][2] > 0.0 ? 1.0 / v[i][2] : 0.0;
    return true;
}

/* Blinn's box of a triangle in front of the eye well inside the clip
 * rectangle, when it is one: every w > 0 and every vertex at least a pixel
 * inside each boundary.  Then no vertex can push the box to a boundary nor
 * be outside one (blinn_axis's margins are 1e-12 relative, far below a
 * pixel), and blinn_axis would return the vertices' extent, found directly:
 * false when the triangle is not such a one. */
#if defined(__SSE2__)
/* With SSE2 the extent's pixels too (pixel_span), X in the low lane and Y
 * in the high one: minpd and maxpd make the plain build's min3 and max3
 * comparisons.  An extent a pixel inside the clip rectangle leaves
 * pixel_span's bounds unclamped (lo - 0.5 - tl is above cmin and below
 * cmax, tl being far below half a pixel there, and so is hi - 0.5 + th),
 * so each is the truncation moved by one where it went the wrong way. */
static bool blinn_inside_box(const double v[3][3], const double iw[3], struct hgl_rect clip,
                             struct hgl_rect *box)
{
    if (!(v[0][2] > 0.0 && v[1][2] > 0.0 && v[2][2] > 0.0))
        return false;
    const __m128d p0 = _mm_mul_pd(_mm_loadu_pd(v[0]), _mm_set1_pd(iw[0]));
    const __m128d p1 = _mm_mul_pd(_mm_loadu_pd(v[1]), _mm_set1_pd(iw[1]));
    const __m128d p2 = _mm_mul_pd(_mm_loadu_pd(v[2]), _mm_set1_pd(iw[2]));
    const __m128d mn = _mm_min_pd(_mm_min_pd(p0, p1), p2), mx = _mm_max_pd(_mm_max_pd(p0, p1), p2);
    const __m128d in = _mm_and_pd(_mm_cmpge_pd(mn, _mm_setr_pd(clip.x0 + 1.0, clip.y0 + 1.0)),
                                  _mm_cmple_pd(mx, _mm_setr_pd(clip.x1 - 1.0, clip.y1 - 1.0)));
    if (_mm_movemask_pd(in) != 3)
        return false; /* (NaN too) */
    const __m128d sign = _mm_set1_pd(-0.0), rel = _mm_set1_pd(1e-12), abs_ = _mm_set1_pd(1e-9);
    const __m128d half = _mm_set1_pd(0.5);
    const __m128d tl = _mm_add_pd(_mm_mul_pd(rel, _mm_andnot_pd(sign, mn)), abs_);
    const __m128d th = _mm_add_pd(_mm_mul_pd(rel, _mm_andnot_pd(sign, mx)), abs_);
    const __m128d a = _mm_sub_pd(_mm_sub_pd(mn, half), tl), b = _mm_add_pd(_mm_sub_pd(mx, half), th);
    const __m128i ia = _mm_cvttpd_epi32(a), ib = _mm_cvttpd_epi32(b);
    /* (the comparisons' 64-bit masks, their low halves in lanes 0 and 1) */
    const __m128i up = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmplt_pd(_mm_cvtepi32_pd(ia), a)), 0x08);
    const __m128i down = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmpgt_pd(_mm_cvtepi32_pd(ib), b)), 0x08);
    int lo[4], hi[4];
    _mm_storeu_si128((__m128i *)(void *)lo, _mm_sub_epi32(ia, up));
    _mm_storeu_si128((__m128i *)(void *)hi, _mm_add_epi32(ib, down));
    *box = (struct hgl_rect){lo[0], lo[1], hi[0] + 1, hi[1] + 1};
    return true;
}
#else
/* [*xlo, *xhi] x [*ylo, *yhi] */
static inline double min3(double a, double b, double c)
{
    const double m = a < b ? a : b;
    return m < c ? m : c;
}

static inline double max3(double a, double b, double c)
{
    const double m = a > b ? a : b;
    return m > c ? m : c;
}

static bool blinn_inside(const double v[3][3], const double iw[3], struct hgl_rect clip,
                         double *xlo, double *xhi, double *ylo, double *yhi)
{
    if (!(v[0][2] > 0.0 && v[1][2] > 0.0 && v[2][2] > 0.0))
        return false;
    const double x0 = v[0][0] * iw[0], x1 = v[1][0] * iw[1], x2 = v[2][0] * iw[2];
    const double y0 = v[0][1] * iw[0], y1 = v[1][1] * iw[1], y2 = v[2][1] * iw[2];
    /* (all finite: fold3 refused the rest, and w > 0) */
    const double mnx = min3(x0, x1, x2), mxx = max3(x0, x1, x2);
    const double mny = min3(y0, y1, y2), mxy = max3(y0, y1, y2);
    if (!(mnx >= clip.x0 + 1.0 && mxx <= clip.x1 - 1.0 && mny >= clip.y0 + 1.0 &&
          mxy <= clip.y1 - 1.0))
        return false; /* (NaN too) */
    *xlo = mnx;
    *xhi = mxx;
    *ylo = mny;
    *yhi = mxy;
    return true;
}
#endif

bool hgl_blinn_box(const double v[3][3], struct hgl_rect clip, struct hgl_rect *box)
{
    double xlo, xhi, ylo, yhi, iw[3];
    if (!blinn_start(v, clip, iw))
        return false;
#if defined(__SSE2__)
    if (blinn_inside_box(v, iw, clip, box))
        return box->x0 < box->x1 && box->y0 < box->y1;
    if (!blinn_axis(v, iw, 0, clip.x0, clip.x1, &xlo, &xhi) ||
        !blinn_axis(v, iw, 1, clip.y0, clip.y1, &ylo, &yhi))
        return false;
#else
    if (!blinn_inside(v, iw, clip, &xlo, &xhi, &ylo, &yhi) &&
        (!blinn_axis(v, iw, 0, clip.x0, clip.x1, &xlo, &xhi) ||
         !blinn_axis(v, iw, 1, clip.y0, clip.y1, &ylo, &yhi)))
        return false;
#endif
    pixel_span(xlo, xhi, clip.x0, clip.x1, &box->x0, &box->x1);
    pixel_span(ylo, yhi, clip.y0, clip.y1, &box->y0, &box->y1);
    return box->x0 < box->x1 && box->y0 < box->y1;
}

/* The three vertices folded (hgl_fold_vertex); false when one is not
 * finite. */
static bool fold3(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                  const struct hgl_rvertex *v1, const struct hgl_rvertex *v2, double V[3][3])
{
    const struct hgl_rvertex *vs[3] = {v0, v1, v2};
    for (int i = 0; i < 3; i++) {
        if (!hgl_finite4f(vs[i]->clip))
            return false;
        hgl_fold_vertex(st, vs[i]->clip, V[i]);
    }
    return true;
}

bool hgl_setup_triangle(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                        const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                        struct hgl_tri_setup *tri)
{
    return hgl_setup_box(st, v0, v1, v2, tri) && hgl_setup_finish(st, v0, v1, v2, tri);
}

static bool setup_edges(const struct hgl_raster_state *st, struct hgl_tri_setup *tri);

/* The facing from tri->det, which is not 0; false when culled. */
static bool facing_kept(const struct hgl_raster_state *st, struct hgl_tri_setup *tri)
{
    return hgl_facing_kept(st, tri->det, &tri->front);
}

bool hgl_setup_box(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                   const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                   struct hgl_tri_setup *tri)
{
    double (*V)[3] = tri->v;
    if (!fold3(st, v0, v1, v2, V))
        return false;

    /* the box first: most of a sub-pixel triangle's setup ends here */
    if (!hgl_blinn_box(V, st->clip, &tri->box))
        return false;
    return setup_edges(st, tri);
}

/* The end of setup_edges, with the edges in tri->e and their products'
 * magnitudes mag (cross3_mag's): the determinant det, the facing and
 * culling (false when culled), and the band of doubt of each edge.  Its
 * double value differs from the exact one by at most ~5 ulps of M = Ax |px|
 * + Ay |py| + Az, the sums of the magnitudes of its products; 1e-15 M (8
 * ulps) at the box's far corner bounds that.  Inside the band the pixel
 * loop decides exactly. */
static bool edges_kept(const struct hgl_raster_state *st, struct hgl_tri_setup *tri, double det,
                       const double mag[3][3])
{
    tri->det = det;
    if (!facing_kept(st, tri))
        return false;
    const double bx = tri->box.x1 + 0.5, by = tri->box.y1 + 0.5;
    for (int i = 0; i < 3; i++) {
        const double *m = mag[i];
        tri->band[i] = 1e-15 * (m[0] * bx + m[1] * by + m[2]) + 1e-300;
    }
    return true;
}

/* The rest of hgl_setup_box, from the folded vertices tri->v and the box:
 * the edge functions, the determinant, the facing and culling, the bands. */
static bool setup_edges(const struct hgl_raster_state *st, struct hgl_tri_setup *tri)
{
    double (*V)[3] = tri->v;
    double mag[3][3];
    cross3_mag(V[1], V[2], tri->e[0], mag[0]);
    cross3_mag(V[2], V[0], tri->e[1], mag[1]);
    cross3_mag(V[0], V[1], tri->e[2], mag[2]);
    double det = V[0][0] * tri->e[0][0] + V[0][1] * tri->e[0][1] + V[0][2] * tri->e[0][2];
    if (!isfinite(det))
        return false;
    /* The determinant's sign exactly where rounding could get it wrong: it
     * is the facing, and 0 means nothing to draw.  (mag[0]: the magnitudes
     * of e_0's products, |V11 V22| + |V12 V21| and so on.) */
    double dbound = 1e-15 * (fabs(V[0][0] * tri->e[0][0]) + fabs(V[0][1] * tri->e[0][1]) +
                             fabs(V[0][2] * tri->e[0][2]) + fabs(V[0][0]) * mag[0][0] +
                             fabs(V[0][1]) * mag[0][1] + fabs(V[0][2]) * mag[0][2]);
    if (!(fabs(det) > dbound)) {
        int sign = hgl_exact_plane_sign(V[1], V[2], V[0][0], V[0][1], V[0][2]);
        if (sign == 0)
            return false;
        if ((det > 0.0) != (sign > 0) || det == 0.0)
            det = sign * (dbound > DBL_MIN ? dbound : DBL_MIN); /* the sign that is right */
    }
    return edges_kept(st, tri, det, (const double(*)[3])mag);
}

/* hgl_band_keep's test of one triangle, from its vertices' clip y and w:
 * 1 to keep it. */
static inline unsigned band_keep1(const struct hgl_raster_state *st, const float y[3], const float w[3],
                                  double lo, double hi)
{
    unsigned below = 1, above = 1; /* (& of each test, not &&: no branches) */
    for (int i = 0; i < 3; i++) {
        const double W = w[i], Y = y[i] * st->sy + W * st->oy;
        const unsigned front = W > 0.0;
        below &= front & (Y < lo * W);
        above &= front & (Y > hi * W);
    }
    return !(below | above);
}

#define BAND_MARGIN 2.0

/* band_keep1 of triangles from .. n - 1 (its vertices v[3 t] .. v[3 t +
 * 2]), the kept ones' numbers from keep[kept] on; returns how many are
 * kept in all. */
static size_t band_keep_c(const struct hgl_raster_state *st, const struct hgl_rvertex *v,
                          size_t from, size_t n, double lo, double hi, size_t kept, uint8_t *keep)
{
    for (size_t t = from; t < n; t++) {
        const struct hgl_rvertex *a = v + 3 * t;
        const float y[3] = {a[0].clip[1], a[1].clip[1], a[2].clip[1]};
        const float w[3] = {a[0].clip[3], a[1].clip[3], a[2].clip[3]};
        keep[kept] = (uint8_t)t;
        kept += band_keep1(st, y, w, lo, hi);
    }
    return kept;
}

/* band_keep_c of vertex i of triangle t at y[i][t] and w[i][t]. */
static size_t band_keep_yw_c(const struct hgl_raster_state *st, const float *const y[3],
                             const float *const w[3], size_t from, size_t n, double lo, double hi,
                             size_t kept, uint8_t *keep)
{
    for (size_t t = from; t < n; t++) {
        const float ty[3] = {y[0][t], y[1][t], y[2][t]}, tw[3] = {w[0][t], w[1][t], w[2][t]};
        keep[kept] = (uint8_t)t;
        kept += band_keep1(st, ty, tw, lo, hi);
    }
    return kept;
}

#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "kernels.h"

#define AVX2 __attribute__((target("avx2")))

/* The kept numbers of four triangles t .. t + 3 from keep[kept] on,
 * written four bytes at a time from a table of the 16 masks (m: bit l for
 * triangle t + l kept); returns how many are kept in all. */
static inline size_t band_keep_write(unsigned m, size_t t, size_t kept, uint8_t *keep)
{
    static const uint32_t packed[16] = {
        0,          0,          1,          0x100,      2,          0x200,      0x201,      0x20100,
        3,          0x300,      0x301,      0x30100,    0x302,      0x30200,    0x30201,    0x3020100};
    const uint32_t at = packed[m] + (uint32_t)t * 0x01010101u;
    memcpy(keep + kept, &at, 4);
    return kept + (size_t)__builtin_popcount(m);
}

/* band_keep1's tests of vertex i of four triangles at once, a triangle a
 * lane (the same bits), y and w its clip y and w: the lanes of below and
 * above left set where it is in front beyond lo, beyond hi. */
AVX2 static inline void band_lanes(__m128 y, __m128 w, __m256d sy, __m256d oy, __m256d vlo, __m256d vhi,
                                   __m256d *below, __m256d *above)
{
    const __m256d W = _mm256_cvtps_pd(w);
    const __m256d Y = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(y), sy), _mm256_mul_pd(W, oy));
    const __m256d front = _mm256_cmp_pd(W, _mm256_setzero_pd(), _CMP_GT_OQ);
    *below = _mm256_and_pd(*below, _mm256_and_pd(front, _mm256_cmp_pd(Y, _mm256_mul_pd(vlo, W), _CMP_LT_OQ)));
    *above = _mm256_and_pd(*above, _mm256_and_pd(front, _mm256_cmp_pd(Y, _mm256_mul_pd(vhi, W), _CMP_GT_OQ)));
}

/* hgl_band_keep four triangles at a time (band_lanes). */
AVX2 static size_t band_keep_avx2(const struct hgl_raster_state *st, const struct hgl_rvertex *v,
                                  size_t n, double lo, double hi, uint8_t *keep)
{
    const __m256d sy = _mm256_set1_pd(st->sy), oy = _mm256_set1_pd(st->oy);
    const __m256d vlo = _mm256_set1_pd(lo), vhi = _mm256_set1_pd(hi);
    size_t kept = 0, t = 0;
    for (; t + 4 <= n; t += 4) {
        __m256d below = _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), above = below;
        for (int i = 0; i < 3; i++) {
            const struct hgl_rvertex *a = v + 3 * t + i;
            /* y and w of the four triangles' vertex i */
            const __m128 A = _mm_loadu_ps(a[0].clip), B = _mm_loadu_ps(a[3].clip);
            const __m128 C = _mm_loadu_ps(a[6].clip), D = _mm_loadu_ps(a[9].clip);
            band_lanes(_mm_movehl_ps(_mm_unpacklo_ps(C, D), _mm_unpacklo_ps(A, B)),
                       _mm_movehl_ps(_mm_unpackhi_ps(C, D), _mm_unpackhi_ps(A, B)), sy, oy, vlo, vhi,
                       &below, &above);
        }
        kept = band_keep_write(15u & ~(unsigned)_mm256_movemask_pd(_mm256_or_pd(below, above)), t, kept,
                               keep);
    }
    return band_keep_c(st, v, t, n, lo, hi, kept, keep);
}

/* hgl_band_keep_yw four triangles at a time (band_lanes). */
AVX2 static size_t band_keep_yw_avx2(const struct hgl_raster_state *st, const float *const y[3],
                                     const float *const w[3], size_t n, double lo, double hi,
                                     uint8_t *keep)
{
    const __m256d sy = _mm256_set1_pd(st->sy), oy = _mm256_set1_pd(st->oy);
    const __m256d vlo = _mm256_set1_pd(lo), vhi = _mm256_set1_pd(hi);
    size_t kept = 0, t = 0;
    for (; t + 4 <= n; t += 4) {
        __m256d below = _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), above = below;
        for (int i = 0; i < 3; i++)
            band_lanes(_mm_loadu_ps(y[i] + t), _mm_loadu_ps(w[i] + t), sy, oy, vlo, vhi, &below, &above);
        kept = band_keep_write(15u & ~(unsigned)_mm256_movemask_pd(_mm256_or_pd(below, above)), t, kept,
                               keep);
    }
    return band_keep_yw_c(st, y, w, t, n, lo, hi, kept, keep);
}

bool hgl_box_quad_ok(void)
{
    return hgl_kernels()->avx2;
}

/* pixel_span's margin 1e-12 |v| + 1e-9, lane by lane. */
AVX2 static inline __m256d span_margin(__m256d v)
{
    return _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(1e-12), _mm256_andnot_pd(_mm256_set1_pd(-0.0), v)),
                         _mm256_set1_pd(1e-9));
}

/* hgl_blinn_quad: lane k of each vector is triangle k.  fold3's finiteness
 * test (hgl_finite4f's sum, in float), hgl_fold_vertex's products and sum,
 * blinn_start's reciprocals (one division for a constant w gives each of
 * them), then blinn_inside_box's extent, margins and pixels: ceil and floor
 * of values well inside the int range are the truncation moved by one
 * where it went the wrong way. */
AVX2 static void blinn_quad_avx2(const struct hgl_raster_state *st,
                                 const struct hgl_rvertex *const tri[4][3], int n,
                                 struct hgl_box_quad *q)
{
    const __m256d sx = _mm256_set1_pd(st->sx), sy = _mm256_set1_pd(st->sy);
    const __m256d ox = _mm256_set1_pd(st->ox), oy = _mm256_set1_pd(st->oy);
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    __m128 finite = _mm_castsi128_ps(_mm_set1_epi32(-1));
    __m256d front = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    __m256d mnx = zero, mxx = zero, mny = zero, mxy = zero;
    __m256d V[3][3]; /* vertex i's X, Y, w */
    __m128 Zf[3], Wf[3]; /* and its clip z and w */
    for (int i = 0; i < 3; i++) {
        __m128 x = _mm_loadu_ps(tri[0][i]->clip), y = _mm_loadu_ps(tri[n > 1][i]->clip);
        __m128 z = _mm_loadu_ps(tri[n > 2 ? 2 : 0][i]->clip);
        __m128 w = _mm_loadu_ps(tri[n > 3 ? 3 : 0][i]->clip);
        _MM_TRANSPOSE4_PS(x, y, z, w);
        Zf[i] = z;
        Wf[i] = w;
        const __m128 s = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_sub_ps(x, x), _mm_sub_ps(y, y)),
                                               _mm_sub_ps(z, z)),
                                    _mm_sub_ps(w, w));
        finite = _mm_and_ps(finite, _mm_cmpeq_ps(s, _mm_setzero_ps()));
        const __m256d W = _mm256_cvtps_pd(w);
        const __m256d X = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(x), sx), _mm256_mul_pd(W, ox));
        const __m256d Y = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(y), sy), _mm256_mul_pd(W, oy));
        _mm256_storeu_pd(q->v[i][0], X);
        _mm256_storeu_pd(q->v[i][1], Y);
        _mm256_storeu_pd(q->v[i][2], W);
        V[i][0] = X;
        V[i][1] = Y;
        V[i][2] = W;
        front = _mm256_and_pd(front, _mm256_cmp_pd(W, zero, _CMP_GT_OQ));
        const __m256d iw = _mm256_div_pd(one, W);
        const __m256d px = _mm256_mul_pd(X, iw), py = _mm256_mul_pd(Y, iw);
        /* (min and max in blinn_inside_box's order: ((p0, p1), p2)) */
        mnx = i ? _mm256_min_pd(mnx, px) : px;
        mxx = i ? _mm256_max_pd(mxx, px) : px;
        mny = i ? _mm256_min_pd(mny, py) : py;
        mxy = i ? _mm256_max_pd(mxy, py) : py;
    }
    const struct hgl_rect c = st->clip;
    __m256d in = _mm256_and_pd(_mm256_cmp_pd(mnx, _mm256_set1_pd(c.x0 + 1.0), _CMP_GE_OQ),
                               _mm256_cmp_pd(mxx, _mm256_set1_pd(c.x1 - 1.0), _CMP_LE_OQ));
    in = _mm256_and_pd(in, _mm256_cmp_pd(mny, _mm256_set1_pd(c.y0 + 1.0), _CMP_GE_OQ));
    in = _mm256_and_pd(in, _mm256_cmp_pd(mxy, _mm256_set1_pd(c.y1 - 1.0), _CMP_LE_OQ));
    q->decided = (unsigned)(_mm256_movemask_pd(_mm256_and_pd(in, front)) &
                            _mm_movemask_ps(finite)) & ((1u << n) - 1u);
    if (!q->decided)
        return;
    const __m256d sign = _mm256_set1_pd(-0.0), half = _mm256_set1_pd(0.5);
    /* pixel_span: ceil(lo - 0.5 - tl) and floor(hi - 0.5 + th) */
    const __m256d lox = _mm256_ceil_pd(_mm256_sub_pd(_mm256_sub_pd(mnx, half), span_margin(mnx)));
    const __m256d hix = _mm256_floor_pd(_mm256_add_pd(_mm256_sub_pd(mxx, half), span_margin(mxx)));
    const __m256d loy = _mm256_ceil_pd(_mm256_sub_pd(_mm256_sub_pd(mny, half), span_margin(mny)));
    const __m256d hiy = _mm256_floor_pd(_mm256_add_pd(_mm256_sub_pd(mxy, half), span_margin(mxy)));
    /* a pixel centre on both axes: x0 < x1 and y0 < y1 */
    const __m256d some = _mm256_and_pd(_mm256_cmp_pd(lox, hix, _CMP_LE_OQ),
                                       _mm256_cmp_pd(loy, hiy, _CMP_LE_OQ));
    q->drawn = q->decided & (unsigned)_mm256_movemask_pd(some);
    if (!q->drawn)
        return;
    const __m128i ione = _mm_set1_epi32(1);
    _mm_storeu_si128((__m128i *)(void *)q->x0, _mm256_cvttpd_epi32(lox));
    _mm_storeu_si128((__m128i *)(void *)q->y0, _mm256_cvttpd_epi32(loy));
    _mm_storeu_si128((__m128i *)(void *)q->x1, _mm_add_epi32(_mm256_cvttpd_epi32(hix), ione));
    _mm_storeu_si128((__m128i *)(void *)q->y1, _mm_add_epi32(_mm256_cvttpd_epi32(hiy), ione));
    /* setup_edges: cross3_mag of (V1, V2), (V2, V0), (V0, V1), the
     * determinant and its bound, where the bound decides the sign (the
     * other lanes: setup_edges, with its exact test) */
    static const int pair[3][2] = {{1, 2}, {2, 0}, {0, 1}};
    __m256d e[3][3], mag[3][3];
    for (int k = 0; k < 3; k++) {
        const __m256d *a = V[pair[k][0]], *b = V[pair[k][1]];
        const __m256d p[3] = {_mm256_mul_pd(a[1], b[2]), _mm256_mul_pd(a[2], b[0]), _mm256_mul_pd(a[0], b[1])};
        const __m256d m[3] = {_mm256_mul_pd(a[2], b[1]), _mm256_mul_pd(a[0], b[2]), _mm256_mul_pd(a[1], b[0])};
        for (int u = 0; u < 3; u++) {
            e[k][u] = _mm256_sub_pd(p[u], m[u]);
            mag[k][u] = _mm256_add_pd(_mm256_andnot_pd(sign, p[u]), _mm256_andnot_pd(sign, m[u]));
        }
    }
    const __m256d t0 = _mm256_mul_pd(V[0][0], e[0][0]), t1 = _mm256_mul_pd(V[0][1], e[0][1]),
                  t2 = _mm256_mul_pd(V[0][2], e[0][2]);
    const __m256d det = _mm256_add_pd(_mm256_add_pd(t0, t1), t2);
    __m256d bound = _mm256_add_pd(_mm256_andnot_pd(sign, t0), _mm256_andnot_pd(sign, t1));
    bound = _mm256_add_pd(bound, _mm256_andnot_pd(sign, t2));
    for (int u = 0; u < 3; u++)
        bound = _mm256_add_pd(bound, _mm256_mul_pd(_mm256_andnot_pd(sign, V[0][u]), mag[0][u]));
    bound = _mm256_mul_pd(_mm256_set1_pd(1e-15), bound);
    /* (|det| > bound is false for a det not finite, as bound is then
     * infinite or NaN: setup_edges refuses those) */
    const __m256d sure = _mm256_cmp_pd(_mm256_andnot_pd(sign, det), bound, _CMP_GT_OQ);
    _mm256_storeu_pd(q->det, det);
    q->edges = q->drawn & (unsigned)_mm256_movemask_pd(sure);
    q->finished = st->nclip == 0 ? q->edges : 0u;
    if (st->nclip) {
        /* (the edges and their magnitudes are read only by
         * hgl_setup_box_quad of an edges lane that is not finished) */
        for (int k = 0; k < 3; k++)
            for (int u = 0; u < 3; u++) {
                _mm256_storeu_pd(q->e[k][u], e[k][u]);
                _mm256_storeu_pd(q->mag[k][u], mag[k][u]);
            }
    }
    if (!q->finished)
        return;
    /* hgl_setup_finish: the edges times sign(det) (copysign(1, det)); the
     * bands at the box's far corner; whether the vertices are between the
     * planes (in float); the depth plane and the near and far ones, summed
     * from 0 in the vertices' order, the first over |det| */
    const __m256d s = _mm256_or_pd(_mm256_and_pd(det, sign), one);
    for (int k = 0; k < 3; k++)
        for (int u = 0; u < 3; u++) {
            e[k][u] = _mm256_mul_pd(e[k][u], s);
            _mm256_storeu_pd(q->es[k][u], e[k][u]);
        }
    const __m256d bx = _mm256_add_pd(_mm256_add_pd(hix, one), half);
    const __m256d by = _mm256_add_pd(_mm256_add_pd(hiy, one), half);
    for (int k = 0; k < 3; k++) {
        const __m256d m = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(mag[k][0], bx), _mm256_mul_pd(mag[k][1], by)), mag[k][2]);
        _mm256_storeu_pd(q->band[k], _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(1e-15), m),
                                                   _mm256_set1_pd(1e-300)));
    }
    __m128 between = _mm_castsi128_ps(_mm_set1_epi32(-1));
    const __m128 fsign = _mm_set1_ps(-0.0f);
    for (int i = 0; i < 3; i++)
        between = _mm_and_ps(between, _mm_and_ps(_mm_cmpgt_ps(Wf[i], _mm_setzero_ps()),
                                                 _mm_cmple_ps(_mm_andnot_ps(fsign, Zf[i]), Wf[i])));
    q->between = (unsigned)_mm_movemask_ps(between);
    /* (the near and far planes are read only for finished lanes not
     * between them) */
    const bool planes = (q->finished & ~q->between) != 0u;
    __m256d zp[3] = {zero, zero, zero}, np[3] = {zero, zero, zero}, fp[3] = {zero, zero, zero};
    for (int i = 0; i < 3; i++) {
        const __m256d z = _mm256_cvtps_pd(Zf[i]), w = _mm256_cvtps_pd(Wf[i]);
        for (int k = 0; k < 3; k++)
            zp[k] = _mm256_add_pd(zp[k], _mm256_mul_pd(z, e[i][k]));
        if (planes) {
            const __m256d wpz = _mm256_add_pd(w, z), wmz = _mm256_sub_pd(w, z);
            for (int k = 0; k < 3; k++) {
                np[k] = _mm256_add_pd(np[k], _mm256_mul_pd(wpz, e[i][k]));
                fp[k] = _mm256_add_pd(fp[k], _mm256_mul_pd(wmz, e[i][k]));
            }
        }
    }
    const __m256d inv = _mm256_div_pd(one, _mm256_andnot_pd(sign, det));
    for (int k = 0; k < 3; k++)
        _mm256_storeu_pd(q->zplane[k], _mm256_mul_pd(zp[k], inv));
    if (planes)
        for (int k = 0; k < 3; k++) {
            _mm256_storeu_pd(q->near[k], np[k]);
            _mm256_storeu_pd(q->far[k], fp[k]);
        }
}

void hgl_blinn_quad(const struct hgl_raster_state *st, const struct hgl_rvertex *const tri[4][3],
                    int n, struct hgl_box_quad *q)
{
    q->decided = q->drawn = q->edges = q->finished = 0;
    if (n > 0 && hgl_box_quad_ok())
        blinn_quad_avx2(st, tri, n > 4 ? 4 : n, q);
}

#else
bool hgl_box_quad_ok(void)
{
    return false;
}

void hgl_blinn_quad(const struct hgl_raster_state *st, const struct hgl_rvertex *const tri[4][3],
                    int n, struct hgl_box_quad *q)
{
    (void)st;
    (void)tri;
    (void)n;
    q->decided = q->drawn = q->edges = q->finished = 0; /* (every lane to hgl_setup_box) */
}
#endif

size_t hgl_band_keep(const struct hgl_raster_state *st, const struct hgl_rvertex *v, size_t n,
                     int b0, int b1, uint8_t *keep)
{
    const double lo = (double)b0 - BAND_MARGIN, hi = (double)b1 + BAND_MARGIN;
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
    if (hgl_box_quad_ok())
        return band_keep_avx2(st, v, n, lo, hi, keep);
#endif
    return band_keep_c(st, v, 0, n, lo, hi, 0, keep);
}

size_t hgl_band_keep_yw(const struct hgl_raster_state *st, const float *const y[3],
                        const float *const w[3], size_t n, int b0, int b1, uint8_t *keep)
{
    const double lo = (double)b0 - BAND_MARGIN, hi = (double)b1 + BAND_MARGIN;
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
    if (hgl_box_quad_ok())
        return band_keep_yw_avx2(st, y, w, n, lo, hi, keep);
#endif
    return band_keep_yw_c(st, y, w, 0, n, lo, hi, 0, keep);
}

/* A drawn lane of q: its folded vertices and box into tri. */
static void quad_lane(const struct hgl_box_quad *q, int lane, struct hgl_tri_setup *tri)
{
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            tri->v[i][k] = q->v[i][k][lane];
    tri->box = (struct hgl_rect){q->x0[lane], q->y0[lane], q->x1[lane], q->y1[lane]};
}

bool hgl_setup_box_quad(const struct hgl_raster_state *st, const struct hgl_box_quad *q, int lane,
                        struct hgl_tri_setup *tri)
{
    quad_lane(q, lane, tri);
    if (!(q->edges >> lane & 1u))
        return setup_edges(st, tri);
    double mag[3][3];
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) {
            tri->e[i][k] = q->e[i][k][lane];
            mag[i][k] = q->mag[i][k][lane];
        }
    return edges_kept(st, tri, q->det[lane], (const double(*)[3])mag);
}

/* glPolygonOffset: factor * max(|dz/dx|, |dz/dy|) + r * units, with the
 * slopes of the window depth plane (spec 3.5.5). */
static void set_depth_offset(const struct hgl_raster_state *st, struct hgl_tri_setup *tri)
{
    tri->depth_offset = 0.0;
    if (st->offset_fill) {
        double zx = fabs(tri->zplane[0] * st->depth_scale), zy = fabs(tri->zplane[1] * st->depth_scale);
        tri->depth_offset = st->offset_factor * (zx > zy ? zx : zy) + st->offset_units_z;
    }
}

bool hgl_setup_finish(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                      const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                      struct hgl_tri_setup *tri)
{
    const struct hgl_rvertex *vs[3] = {v0, v1, v2};
    const double det = tri->det;
    /* (det is not 0: setup_box refused that; and the facing of a small
     * triangle is as good as random to a branch predictor) */
    const double s = copysign(1.0, det);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            tri->e[i][k] *= s;
    /* (the bands of doubt are setup_edges') */
    tri->sign = s;

    /* The planes z = -w and z = w, and z itself, as combinations of the
     * edge functions: sum_i u_i E_i / |det| interpolates u linearly in clip
     * space.  All vertices strictly inside means the whole triangle is:
     * w > 0 and |z| <= w (in float, as the coordinates are; false for
     * NaN), found without a branch for each. */
    bool between = true;
    for (int i = 0; i < 3; i++) {
        const float z = vs[i]->clip[2], w = vs[i]->clip[3];
        between &= (w > 0.0f) & (fabsf(z) <= w);
    }
    tri->test_depth_planes = !between;
    for (int k = 0; k < 3; k++)
        tri->near[k] = tri->far[k] = tri->zplane[k] = 0.0;
    for (int i = 0; i < 3; i++) {
        const double z = vs[i]->clip[2], w = vs[i]->clip[3];
        for (int k = 0; k < 3; k++)
            tri->zplane[k] += z * tri->e[i][k];
        if (tri->test_depth_planes) /* (else never read: 0) */
            for (int k = 0; k < 3; k++) {
                tri->near[k] += (w + z) * tri->e[i][k];
                tri->far[k] += (w - z) * tri->e[i][k];
            }
    }
    double inv = 1.0 / fabs(det);
    for (int k = 0; k < 3; k++)
        tri->zplane[k] *= inv;

    /* User clip planes: kept only when they cut the triangle; a triangle
     * wholly outside one is dropped here. */
    tri->nclip = 0;
    for (int p = 0; p < st->nclip; p++) {
        const double *pl = st->clip_plane[p];
        double d[3];
        int inside = 0, outside = 0;
        for (int i = 0; i < 3; i++) {
            const float *c = vs[i]->clip;
            d[i] = pl[0] * c[0] + pl[1] * c[1] + pl[2] * c[2] + pl[3] * c[3];
            inside += d[i] >= 0.0 && vs[i]->clip[3] > 0.0;
            outside += d[i] < 0.0;
        }
        if (outside == 3 && (vs[0]->clip[3] > 0.0f && vs[1]->clip[3] > 0.0f && vs[2]->clip[3] > 0.0f))
            return false; /* a convex triangle in front of the eye, all outside */
        if (inside == 3)
            continue;
        double *q = tri->clip[tri->nclip++];
        for (int k = 0; k < 3; k++)
            q[k] = d[0] * tri->e[0][k] + d[1] * tri->e[1][k] + d[2] * tri->e[2][k];
    }

    set_depth_offset(st, tri);
    return true;
}

bool hgl_setup_quad(const struct hgl_raster_state *st, const struct hgl_box_quad *q, int lane,
                    struct hgl_tri_setup *tri)
{
    quad_lane(q, lane, tri);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            tri->e[i][k] = q->es[i][k][lane];
    tri->det = q->det[lane];
    if (!facing_kept(st, tri))
        return false;
    tri->sign = copysign(1.0, tri->det); /* (as hgl_setup_finish: not 0, and no branch) */
    tri->test_depth_planes = !(q->between >> lane & 1u);
    for (int k = 0; k < 3; k++) {
        tri->band[k] = q->band[k][lane];
        tri->zplane[k] = q->zplane[k][lane];
        tri->near[k] = tri->test_depth_planes ? q->near[k][lane] : 0.0;
        tri->far[k] = tri->test_depth_planes ? q->far[k][lane] : 0.0;
    }
    tri->nclip = 0;
    set_depth_offset(st, tri);
    return true;
}
