/*
 * Vertex transformation and texture coordinate generation (see transform.h).
 */
#include "transform.h"

#include <math.h>
#include <string.h>

#include "math/convert.h"
#include "math/matrix.h"
#include "raster/kernels.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#if !defined(__SSE2__)
static float clamp01(float c)
{
    c = c > 0.0f ? c : 0.0f; /* NaN -> 0 (the forms of maxss and minss) */
    return c < 1.0f ? c : 1.0f;
}
#endif

/* The sphere map coordinates of spec 2.10.4 from eye position and normal:
 * r = u - 2 n (n . u), m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx/m + 1/2,
 * t = ry/m + 1/2. */
static void sphere_map(const double eye[4], const double n[3], double *s, double *t)
{
    double u[3] = {eye[0], eye[1], eye[2]};
    double len = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (len > 0.0)
        for (int k = 0; k < 3; k++)
            u[k] /= len;
    double d = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
    double r[3] = {u[0] - 2.0 * n[0] * d, u[1] - 2.0 * n[1] * d, u[2] - 2.0 * n[2] * d};
    double m = 2.0 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0));
    *s = m > 0.0 ? r[0] / m + 0.5 : 0.5;
    *t = m > 0.0 ? r[1] / m + 0.5 : 0.5;
}

/* The identity texture matrix applied to finite coordinates tc as
 * hgl_mat_transform computes it, without its 16 products: row k is
 * ((1 tc[k] + 0 tc[j1]) + 0 tc[j2]) + 0 tc[j3], which is tc[k] itself
 * unless tc[k] is a zero, and then -0 exactly when all four terms are -0
 * (tc[k] = -0 and every other coordinate negative or -0: 0 y has y's
 * sign).  The result is a float already, as hgl_to_float would leave it.
 * False for a coordinate that is not finite (0 inf is NaN: the full
 * product then). */
#if defined(__SSE2__)
/* Two floats at p (any alignment) in the low lanes, zeros above; one float
 * in the lowest lane.  (A copy: a dereference of a misaligned pointer is
 * undefined, and the compiler makes each one load all the same.) */
static inline __m128 load2f(const void *p)
{
    double d;
    memcpy(&d, p, sizeof d);
    return _mm_castpd_ps(_mm_set_sd(d));
}

static inline __m128 load1f(const void *p)
{
    float f;
    memcpy(&f, p, sizeof f);
    return _mm_set_ss(f);
}

/* identity_texcoords of the four lanes of t */
static inline bool identity_texcoords_sse2(__m128 t, float out[4])
{
    /* the same tests four lanes at once: t - t is 0 for each finite t */
    const __m128 zero = _mm_setzero_ps();
    if (_mm_movemask_ps(_mm_cmpneq_ps(_mm_sub_ps(t, t), zero)))
        return false;
    _mm_storeu_ps(out, _mm_movemask_ps(t) == 15 ? t : _mm_add_ps(t, zero));
    return true;
}
#endif

static bool identity_texcoords(const float tc[4], float out[4])
{
#if defined(__SSE2__)
    return identity_texcoords_sse2(_mm_loadu_ps(tc), out);
#else
    if (!hgl_finite4f(tc))
        return false;
    /* all four signs set: each coordinate as it is (a zero is -0); else
     * x + 0, which is x, or +0 for a zero of either sign */
    if (signbit(tc[0]) && signbit(tc[1]) && signbit(tc[2]) && signbit(tc[3])) {
        memcpy(out, tc, 4 * sizeof *out);
        return true;
    }
    for (int k = 0; k < 4; k++)
        out[k] = tc[k] + 0.0f;
    return true;
#endif
}

/* The clip coordinates m * obj, rounded by hgl_to_float, and the color and
 * back color clamped to [0, 1] (clamp01).  With SSE2 (every x86-64) two
 * rows at a time: each row is the same ((m0 x + m1 y) + m2 z) + m3 w of
 * hgl_mat_transform, the conversion the same correctly rounded one, and
 * maxps / minps are clamp01's comparisons, so the results are the same bit
 * for bit (tests/raster/test_matrix.c).  A coordinate beyond the float
 * range, which the conversion would round to FLT_MAX rather than to
 * infinity, goes through hgl_to_float. */
#if defined(__SSE2__)
/* The clip coordinates of clip_and_colors from the object coordinates x,
 * y, z, w, each in both lanes. */
static inline void clip_sse2(const double m[16], __m128d x, __m128d y, __m128d z, __m128d w,
                             struct hgl_rvertex *out)
{
    const __m128d lo = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(m + 0), x), _mm_mul_pd(_mm_loadu_pd(m + 4), y)),
                   _mm_mul_pd(_mm_loadu_pd(m + 8), z)),
        _mm_mul_pd(_mm_loadu_pd(m + 12), w));
    const __m128d hi = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(m + 2), x), _mm_mul_pd(_mm_loadu_pd(m + 6), y)),
                   _mm_mul_pd(_mm_loadu_pd(m + 10), z)),
        _mm_mul_pd(_mm_loadu_pd(m + 14), w));
    const __m128d fmax = _mm_set1_pd(FLT_MAX), sign = _mm_set1_pd(-0.0);
    const __m128d big = _mm_or_pd(_mm_cmpgt_pd(_mm_andnot_pd(sign, lo), fmax),
                                  _mm_cmpgt_pd(_mm_andnot_pd(sign, hi), fmax));
    if (_mm_movemask_pd(big)) {
        double c[4];
        _mm_storeu_pd(c, lo);
        _mm_storeu_pd(c + 2, hi);
        for (int k = 0; k < 4; k++)
            out->clip[k] = hgl_to_float(c[k]);
    } else {
        _mm_storeu_ps(out->clip, _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi)));
    }
}
#endif

static inline void clip_and_colors(const double m[16], const struct hgl_vertex_in *in,
                                   struct hgl_rvertex *out)
{
#if defined(__SSE2__)
    const double *o = in->obj;
    clip_sse2(m, _mm_set1_pd(o[0]), _mm_set1_pd(o[1]), _mm_set1_pd(o[2]), _mm_set1_pd(o[3]), out);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    _mm_storeu_ps(out->attr, _mm_min_ps(_mm_max_ps(_mm_loadu_ps(in->color), zero), one));
    _mm_storeu_ps(out->attr + 8, _mm_min_ps(_mm_max_ps(_mm_loadu_ps(in->back_color), zero), one));
#else
    double clip[4];
    hgl_mat_transform(m, in->obj, clip);
    for (int k = 0; k < 4; k++) {
        out->clip[k] = hgl_to_float(clip[k]);
        out->attr[k] = clamp01(in->color[k]);
        out->attr[8 + k] = clamp01(in->back_color[k]);
    }
#endif
}

void hgl_transform_vertex(const struct hgl_vertex_state *vs, const struct hgl_vertex_in *in,
                          struct hgl_rvertex *out)
{
    clip_and_colors(vs->mvp, in, out);
    if (vs->eye_position) {
        double e[4];
        hgl_mat_transform(vs->modelview, in->obj, e);
        double iw = e[3] != 0.0 ? 1.0 / e[3] : 1.0;
        for (int k = 0; k < 3; k++)
            out->attr[HGL_VARYING_EYE + k] = hgl_to_float(e[k] * iw);
    }
    if (!vs->texturing)
        return;
    if (!vs->texgen && vs->texture_identity && identity_texcoords(in->texcoord, out->attr + 4))
        return;

    double tc[4] = {in->texcoord[0], in->texcoord[1], in->texcoord[2], in->texcoord[3]};
    bool eye_done = false, sphere_done = false;
    double eye[4] = {0, 0, 0, 0}, sphere[2] = {0, 0}; /* (eye: set before use; 0 for the compiler) */
    for (int c = 0; c < 4 && vs->texgen; c++) {
        if (!vs->gen[c].enabled)
            continue;
        const double *p = vs->gen[c].plane;
        if (vs->gen[c].mode == HGL_TEXGEN_OBJECT_LINEAR) {
            tc[c] = p[0] * in->obj[0] + p[1] * in->obj[1] + p[2] * in->obj[2] + p[3] * in->obj[3];
            continue;
        }
        if (!eye_done) {
            hgl_mat_transform(vs->modelview, in->obj, eye);
            eye_done = true;
        }
        if (vs->gen[c].mode == HGL_TEXGEN_EYE_LINEAR) {
            tc[c] = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3];
            continue;
        }
        if (!sphere_done) {
            const double *nm = vs->normal_matrix;
            double n[3];
            for (int k = 0; k < 3; k++) /* n' = n M^-1, a row vector */
                n[k] = in->normal[0] * nm[0 * 3 + k] + in->normal[1] * nm[1 * 3 + k] +
                       in->normal[2] * nm[2 * 3 + k];
            double e3[4] = {eye[0], eye[1], eye[2], eye[3]};
            if (e3[3] != 0.0 && e3[3] != 1.0)
                for (int k = 0; k < 3; k++)
                    e3[k] /= e3[3];
            sphere_map(e3, n, &sphere[0], &sphere[1]);
            sphere_done = true;
        }
        tc[c] = sphere[c]; /* sphere maps exist for s and t only */
    }
    double t[4];
    hgl_mat_transform(vs->texture_matrix, tc, t);
    for (int k = 0; k < 4; k++)
        out->attr[4 + k] = hgl_to_float(t[k]);
}

/* hgl_transform_vertex of a plain vertex, from copies of its inputs (the
 * plain C build's way, and the SIMD builds' for texture coordinates that
 * are not all finite). */
static void plain_general(const struct hgl_vertex_state *vs, const void *pos, const void *color,
                          bool color4, const void *tex, bool tex4, struct hgl_rvertex *out)
{
    float p[3], c[4] = {0.0f, 0.0f, 0.0f, 1.0f}, t[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    memcpy(p, pos, sizeof p);
    memcpy(c, color, (color4 ? 4 : 3) * sizeof c[0]);
    if (vs->texturing)
        memcpy(t, tex, (tex4 ? 4 : 2) * sizeof t[0]);
    const double obj[4] = {p[0], p[1], p[2], 1.0};
    const struct hgl_vertex_in in = {obj, c, t, NULL, c};
    hgl_transform_vertex(vs, &in, out);
}

#if defined(__SSE2__)
/* The colors, back colors and texture coordinates of a plain vertex whose
 * clip coordinates are done; false where the vertex must take
 * hgl_transform_vertex (texture coordinates not all finite). */
static inline bool plain_attrs(const struct hgl_vertex_state *vs, const char *cp, bool color4,
                               const char *tp, bool tex4, struct hgl_rvertex *out)
{
    const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
    /* r, g, b and a, or r, g, b and 1 */
    const __m128 rg = load2f(cp);
    const __m128 ba = _mm_unpacklo_ps(load1f(cp + 8), color4 ? load1f(cp + 12) : one);
    const __m128 cl = _mm_min_ps(_mm_max_ps(_mm_movelh_ps(rg, ba), zero), one);
    _mm_storeu_ps(out->attr, cl);
    _mm_storeu_ps(out->attr + 8, cl);
    if (!vs->texturing)
        return true;
    const __m128 st = load2f(tp);
    const __m128 rq = tex4 ? load2f(tp + 8) : _mm_setr_ps(0.0f, 1.0f, 0.0f, 0.0f);
    return identity_texcoords_sse2(_mm_movelh_ps(st, rq), out->attr + 4);
}
#endif

#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#define HGL_TRANSFORM_AVX2 1
/* With AVX2 (chosen as the pixel loop's stages are, raster/simd.c), the
 * four rows of the clip coordinates in one vector: each lane the same
 * ((m0 x + m1 y) + m2 z) + m3 of the two-lane code, so the same bits. */
__attribute__((target("avx2"))) static void
transform_plain_avx2(const struct hgl_vertex_state *vs, size_t n, const void *const pos[],
                     const void *const color[], bool color4, const void *const tex[], bool tex4,
                     struct hgl_rvertex *out)
{
    const double *m = vs->mvp;
    const __m256d c0 = _mm256_loadu_pd(m), c1 = _mm256_loadu_pd(m + 4);
    const __m256d c2 = _mm256_loadu_pd(m + 8), c3 = _mm256_loadu_pd(m + 12);
    const __m256d fmax = _mm256_set1_pd(FLT_MAX), sign = _mm256_set1_pd(-0.0);
    for (size_t k = 0; k < n; k++) {
        const char *pp = pos[k];
        const __m128d xy = _mm_cvtps_pd(load2f(pp)), z = _mm_cvtps_pd(load1f(pp + 8));
        const __m256d r = _mm256_add_pd(
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(c0, _mm256_broadcastsd_pd(xy)),
                                        _mm256_mul_pd(c1, _mm256_broadcastsd_pd(_mm_unpackhi_pd(xy, xy)))),
                          _mm256_mul_pd(c2, _mm256_broadcastsd_pd(z))),
            c3);
        if (_mm256_movemask_pd(_mm256_cmp_pd(_mm256_andnot_pd(sign, r), fmax, _CMP_GT_OQ))) {
            double d[4];
            _mm256_storeu_pd(d, r);
            for (int i = 0; i < 4; i++)
                out[k].clip[i] = hgl_to_float(d[i]);
        } else {
            _mm_storeu_ps(out[k].clip, _mm256_cvtpd_ps(r));
        }
        if (!plain_attrs(vs, color[k], color4, tex[k], tex4, &out[k]))
            plain_general(vs, pos[k], color[k], color4, tex[k], tex4, &out[k]);
    }
}
#endif

/* hgl_transform_plain_yw of one vertex: the sums in the order of every
 * path of hgl_transform_plain (and of hgl_mat_transform, w's product with
 * 1 being the column itself). */
static inline void plain_yw1(const double *m, const char *p, float *y, float *w)
{
    float f[3];
    memcpy(f, p, sizeof f);
    const double x = f[0], u = f[1], z = f[2];
    *y = hgl_to_float(((m[1] * x + m[5] * u) + m[9] * z) + m[13]);
    *w = hgl_to_float(((m[3] * x + m[7] * u) + m[11] * z) + m[15]);
}

#if defined(HGL_TRANSFORM_AVX2)
/* plain_yw1 of four vertices at once, a vertex a lane. */
__attribute__((target("avx2"))) static void plain_yw_avx2(const double *m, size_t n, const char *p,
                                                          size_t stride, float *y, float *w)
{
    const __m256d y0 = _mm256_set1_pd(m[1]), y1 = _mm256_set1_pd(m[5]);
    const __m256d y2 = _mm256_set1_pd(m[9]), y3 = _mm256_set1_pd(m[13]);
    const __m256d w0 = _mm256_set1_pd(m[3]), w1 = _mm256_set1_pd(m[7]);
    const __m256d w2 = _mm256_set1_pd(m[11]), w3 = _mm256_set1_pd(m[15]);
    const __m256d fmax = _mm256_set1_pd(FLT_MAX), sign = _mm256_set1_pd(-0.0);
    size_t k = 0;
    for (; k + 4 <= n; k += 4, p += 4 * stride) {
        const char *b = p + stride, *c = b + stride, *d = c + stride;
        const __m128 ab = _mm_unpacklo_ps(load2f(p), load2f(b)); /* x0 x1 y0 y1 */
        const __m128 cd = _mm_unpacklo_ps(load2f(c), load2f(d));
        const __m128 z = _mm_movelh_ps(_mm_unpacklo_ps(load1f(p + 8), load1f(b + 8)),
                                       _mm_unpacklo_ps(load1f(c + 8), load1f(d + 8)));
        const __m256d X = _mm256_cvtps_pd(_mm_movelh_ps(ab, cd));
        const __m256d U = _mm256_cvtps_pd(_mm_movehl_ps(cd, ab)), Z = _mm256_cvtps_pd(z);
        const __m256d cy = _mm256_add_pd(
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(y0, X), _mm256_mul_pd(y1, U)), _mm256_mul_pd(y2, Z)),
            y3);
        const __m256d cw = _mm256_add_pd(
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(w0, X), _mm256_mul_pd(w1, U)), _mm256_mul_pd(w2, Z)),
            w3);
        const __m256d big = _mm256_or_pd(_mm256_cmp_pd(_mm256_andnot_pd(sign, cy), fmax, _CMP_GT_OQ),
                                         _mm256_cmp_pd(_mm256_andnot_pd(sign, cw), fmax, _CMP_GT_OQ));
        if (_mm256_movemask_pd(big)) {
            double dy[4], dw[4];
            _mm256_storeu_pd(dy, cy);
            _mm256_storeu_pd(dw, cw);
            for (int i = 0; i < 4; i++) {
                y[k + i] = hgl_to_float(dy[i]);
                w[k + i] = hgl_to_float(dw[i]);
            }
        } else {
            _mm_storeu_ps(y + k, _mm256_cvtpd_ps(cy));
            _mm_storeu_ps(w + k, _mm256_cvtpd_ps(cw));
        }
    }
    for (; k < n; k++, p += stride)
        plain_yw1(m, p, &y[k], &w[k]);
}
#endif

void hgl_transform_plain_yw(const struct hgl_vertex_state *vs, size_t n, const void *pos,
                            size_t stride, float *y, float *w)
{
    const char *p = pos;
#if defined(HGL_TRANSFORM_AVX2)
    if (hgl_kernels()->avx2) {
        plain_yw_avx2(vs->mvp, n, p, stride, y, w);
        return;
    }
#endif
    for (size_t k = 0; k < n; k++, p += stride)
        plain_yw1(vs->mvp, p, &y[k], &w[k]);
}

/* The same steps as hgl_transform_vertex's, in one loop: with SSE2 the
 * inputs go straight into registers (a vector loaded from a copy just made
 * in pieces would wait for the pieces' stores), and with w = 1 the matrix's
 * last column's products are that column itself (m 1 = m exactly), which
 * the compiler folds.  A vertex whose texture coordinates are not all
 * finite (the identity matrix's product is not its coordinates there)
 * takes hgl_transform_vertex whole. */
void hgl_transform_plain(const struct hgl_vertex_state *vs, size_t n, const void *const pos[],
                         const void *const color[], bool color4, const void *const tex[],
                         bool tex4, struct hgl_rvertex *out)
{
#if defined(HGL_TRANSFORM_AVX2)
    if (hgl_kernels()->avx2) {
        transform_plain_avx2(vs, n, pos, color, color4, tex, tex4, out);
        return;
    }
#endif
    for (size_t k = 0; k < n; k++) {
#if defined(__SSE2__)
        const char *pp = pos[k];
        const __m128d xy = _mm_cvtps_pd(load2f(pp));
        const __m128d z = _mm_cvtps_pd(load1f(pp + 8));
        clip_sse2(vs->mvp, _mm_unpacklo_pd(xy, xy), _mm_unpackhi_pd(xy, xy), _mm_unpacklo_pd(z, z),
                  _mm_set1_pd(1.0), &out[k]);
        if (plain_attrs(vs, color[k], color4, tex[k], tex4, &out[k]))
            continue;
#endif
        plain_general(vs, pos[k], color[k], color4, tex[k], tex4, &out[k]);
    }
}
