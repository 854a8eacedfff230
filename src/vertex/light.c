/*
 * The GL 1.1 lighting equation (spec 2.13.1), in eye space:
 *
 *   c = e_cm + a_cm a_cs
 *     + sum_i att_i spot_i [ a_cm a_cli + (n . VP_i)+ d_cm d_cli
 *                            + f_i (n . h_i)+^s_rm s_cm s_cli ]
 *
 * with VP_i the unit vector from the vertex to light i (or the light's
 * direction for w = 0), h_i = VP_i + (0,0,1) or VP_i + VP_e for a local
 * viewer (normalised), f_i = 1 where (n . VP_i)+ != 0 (so only where
 * n . VP_i > 0), att_i and spot_i as the spec gives them; (x)+ is
 * max(x, 0), the spec's clamped dot product.  The alpha of the result is
 * the diffuse material alpha.
 */
#include "light.h"

#include <math.h>
#include <stdbool.h>

/* The spot and specular exponents are whole numbers mostly (GL takes
 * 0 .. 128): x^n is then found by squaring, at most seven squarings and
 * seven products, each rounded once (a relative error under 1.5e-14,
 * where the color is kept in float, 6e-8), instead of the C library's
 * pow, a tenth of the bunny's lighting. */
static inline bool whole_exponent(double y)
{
    return y >= 0.0 && y <= 128.0 && y == (double)(int)y;
}

static double gl_pow(double x, double y)
{
    if (!whole_exponent(y))
        return pow(x, y);
    double r = 1.0, b = x;
    for (unsigned n = (unsigned)y; n; n >>= 1) {
        if (n & 1u)
            r *= b;
        if (n > 1u)
            b *= b;
    }
    return r;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize3(double v[3])
{
    double l = sqrt(dot3(v, v));
    if (l > 0.0)
        for (int k = 0; k < 3; k++)
            v[k] /= l;
}

static float clamp01(double c)
{
    return c > 0.0 ? (c < 1.0 ? (float)c : 1.0f) : 0.0f;
}

#define PI 3.14159265358979323846

void hgl_light_prepare(const struct hgl_lighting *l, struct hgl_light_prep *p)
{
    p->n = 0;
    for (int i = 0; i < HGL_MAX_LIGHTS; i++) {
        const struct hgl_light *li = &l->light[i];
        if (!li->enabled)
            continue;
        const int j = p->n++;
        p->light[j] = li;
        if (li->position[3] != 0.0) {
            for (int k = 0; k < 3; k++)
                p->p[j][k] = li->position[k] / li->position[3];
        } else {
            for (int k = 0; k < 3; k++)
                p->p[j][k] = li->position[k];
            normalize3(p->p[j]);
            /* (the eye direction (0, 0, 1) of an infinite viewer) */
            for (int k = 0; k < 3; k++)
                p->h[j][k] = p->p[j][k] + (k == 2 ? 1.0 : 0.0);
            normalize3(p->h[j]);
        }
        if (li->spot_cutoff != 180.0) {
            for (int k = 0; k < 3; k++)
                p->sd[j][k] = li->spot_direction[k];
            normalize3(p->sd[j]);
            p->cutoff[j] = cos(li->spot_cutoff * (PI / 180.0));
        }
    }
}

void hgl_light_vertex(const struct hgl_lighting *l, int face, const double eye[4],
                      const double normal[3], float out[4])
{
    struct hgl_light_prep p;
    hgl_light_prepare(l, &p);
    hgl_light_vertex_prep(l, &p, face, eye, normal, out);
}

/* hgl_light_vertex_prep with face's material m, before the clamping: c. */
static void light_sum(const struct hgl_lighting *l, const struct hgl_light_prep *p,
                      const struct hgl_material *m, int face, const double eye[4],
                      const double normal[3], double c[3])
{
    double n[3] = {normal[0], normal[1], normal[2]};
    if (face)
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    double v[3] = {eye[0], eye[1], eye[2]};
    if (eye[3] != 0.0 && eye[3] != 1.0)
        for (int k = 0; k < 3; k++)
            v[k] /= eye[3];
    double ve[3] = {0.0, 0.0, 1.0}; /* to the eye: (0,0,1), or -v for a local viewer */
    if (l->local_viewer) {
        for (int k = 0; k < 3; k++)
            ve[k] = -v[k];
        normalize3(ve);
    }

    for (int k = 0; k < 3; k++)
        c[k] = m->emission[k] + m->ambient[k] * l->model_ambient[k];

    for (int j = 0; j < p->n; j++) {
        const struct hgl_light *li = p->light[j];
        double vp[3], att = 1.0;
        const bool positional = li->position[3] != 0.0;
        if (positional) {
            for (int k = 0; k < 3; k++)
                vp[k] = p->p[j][k] - v[k];
            double d = sqrt(dot3(vp, vp));
            double den = li->constant_attenuation + li->linear_attenuation * d +
                         li->quadratic_attenuation * d * d;
            att = den != 0.0 ? 1.0 / den : 0.0;
            normalize3(vp);
        } else {
            for (int k = 0; k < 3; k++)
                vp[k] = p->p[j][k];
        }
        double spot = 1.0;
        if (li->spot_cutoff != 180.0) {
            double cosang = -dot3(vp, p->sd[j]);
            spot = cosang >= p->cutoff[j] ? gl_pow(cosang > 0.0 ? cosang : 0.0, li->spot_exponent)
                                          : 0.0;
        }
        double f = att * spot;
        if (f == 0.0)
            continue;
        double ndotvp = dot3(n, vp);
        double diff = ndotvp > 0.0 ? ndotvp : 0.0;
        double spec = 0.0;
        /* f_i: a light behind the surface gives it no highlight, even where
         * the half vector is in front of it */
        if (ndotvp > 0.0) {
            double h[3];
            if (positional || l->local_viewer) {
                for (int k = 0; k < 3; k++)
                    h[k] = vp[k] + ve[k];
                normalize3(h);
            } else {
                for (int k = 0; k < 3; k++)
                    h[k] = p->h[j][k];
            }
            double nh = dot3(n, h);
            if (nh > 0.0)
                spec = m->shininess == 0.0 ? 1.0 : gl_pow(nh, m->shininess);
        }
        for (int k = 0; k < 3; k++)
            c[k] += f * (m->ambient[k] * li->ambient[k] + diff * m->diffuse[k] * li->diffuse[k] +
                         spec * m->specular[k] * li->specular[k]);
    }
}

static void light_one(const struct hgl_lighting *l, const struct hgl_light_prep *p,
                      const struct hgl_material *m, int face, const double eye[4],
                      const double normal[3], float out[4])
{
    double c[3];
    light_sum(l, p, m, face, eye, normal, c);
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(c[k]);
    out[3] = clamp01(m->diffuse[3]);
}

void hgl_light_vertex_prep(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                           const double eye[4], const double normal[3], float out[4])
{
    light_one(l, p, &l->material[face], face, eye, normal, out);
}

#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#define HGL_LIGHT_AVX2 1
#include <immintrin.h>

#include "raster/kernels.h"

#define AVX2 __attribute__((target("avx2")))

/* Four vertices in the four lanes of each vector: every operation of
 * light_one in the same order, lane by lane, its branches as masks (a
 * lane's value is the one its own branch would compute); gl_pow's
 * operations as light_one calls it (pow_lanes). */
AVX2 static inline __m256d dot3v(const __m256d a[3], const __m256d b[3])
{
    return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a[0], b[0]), _mm256_mul_pd(a[1], b[1])),
                         _mm256_mul_pd(a[2], b[2]));
}

/* normalize3: divided by the length where it is > 0 */
AVX2 static inline void normalize3v(__m256d v[3])
{
    const __m256d l = _mm256_sqrt_pd(dot3v(v, v));
    const __m256d pos = _mm256_cmp_pd(l, _mm256_setzero_pd(), _CMP_GT_OQ);
    for (int k = 0; k < 3; k++)
        v[k] = _mm256_blendv_pd(v[k], _mm256_div_pd(v[k], l), pos);
}

/* The lanes of x, and of a field of four materials. */
#define LANES(a0, a1, a2, a3) _mm256_setr_pd(a0, a1, a2, a3)
#define MAT4(f) LANES(m[0]->f, m[1]->f, m[2]->f, m[3]->f)

/* gl_pow(x_j, y_j) in the lanes of mask (the others 0), or 1 where y_j is
 * 0 and ones_at_zero: gl_pow's squarings in the four lanes at once where
 * they have one whole exponent (x^0 is 1 either way). */
AVX2 static __m256d pow_lanes(__m256d x, const double y[4], int mask, bool ones_at_zero)
{
    if (y[0] == y[1] && y[1] == y[2] && y[2] == y[3] && whole_exponent(y[0])) {
        __m256d r = _mm256_set1_pd(1.0), b = x;
        for (unsigned n = (unsigned)y[0]; n; n >>= 1) {
            if (n & 1u)
                r = _mm256_mul_pd(r, b);
            if (n > 1u)
                b = _mm256_mul_pd(b, b);
        }
        const __m256i lanes = _mm256_setr_epi64x(1, 2, 4, 8);
        const __m256i in = _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(mask), lanes), lanes);
        return _mm256_and_pd(r, _mm256_castsi256_pd(in));
    }
    double a[4], r[4] = {0.0, 0.0, 0.0, 0.0};
    _mm256_storeu_pd(a, x);
    for (int j = 0; j < 4; j++)
        if (mask >> j & 1)
            r[j] = ones_at_zero && y[j] == 0.0 ? 1.0 : gl_pow(a[j], y[j]);
    return _mm256_loadu_pd(r);
}

AVX2 static void light4_sum_avx2(const struct hgl_lighting *l, const struct hgl_light_prep *p,
                                 int face, const struct hgl_material *const m[4],
                                 const double eye[4][4], const double nrm[4][3], __m256d c[3])
{
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m256d sign = _mm256_set1_pd(-0.0);
    __m256d n[3], v[3], ve[3];
    for (int k = 0; k < 3; k++) {
        n[k] = LANES(nrm[0][k], nrm[1][k], nrm[2][k], nrm[3][k]);
        if (face)
            n[k] = _mm256_xor_pd(n[k], sign);
        v[k] = LANES(eye[0][k], eye[1][k], eye[2][k], eye[3][k]);
    }
    const __m256d ew = LANES(eye[0][3], eye[1][3], eye[2][3], eye[3][3]);
    const __m256d homog = _mm256_and_pd(_mm256_cmp_pd(ew, zero, _CMP_NEQ_UQ),
                                        _mm256_cmp_pd(ew, one, _CMP_NEQ_UQ));
    for (int k = 0; k < 3; k++)
        v[k] = _mm256_blendv_pd(v[k], _mm256_div_pd(v[k], ew), homog);
    ve[0] = ve[1] = zero;
    ve[2] = one;
    if (l->local_viewer) {
        for (int k = 0; k < 3; k++)
            ve[k] = _mm256_xor_pd(v[k], sign);
        normalize3v(ve);
    }
    __m256d am[3], df[3], sp[3];
    for (int k = 0; k < 3; k++) {
        am[k] = MAT4(ambient[k]);
        df[k] = MAT4(diffuse[k]);
        sp[k] = MAT4(specular[k]);
        c[k] = _mm256_add_pd(MAT4(emission[k]),
                             _mm256_mul_pd(am[k], _mm256_set1_pd(l->model_ambient[k])));
    }
    const double shin[4] = {m[0]->shininess, m[1]->shininess, m[2]->shininess, m[3]->shininess};

    for (int j = 0; j < p->n; j++) {
        const struct hgl_light *li = p->light[j];
        __m256d vp[3], att = one;
        const bool positional = li->position[3] != 0.0;
        if (positional) {
            for (int k = 0; k < 3; k++)
                vp[k] = _mm256_sub_pd(_mm256_set1_pd(p->p[j][k]), v[k]);
            const __m256d d = _mm256_sqrt_pd(dot3v(vp, vp));
            const __m256d den = _mm256_add_pd(
                _mm256_add_pd(_mm256_set1_pd(li->constant_attenuation),
                              _mm256_mul_pd(_mm256_set1_pd(li->linear_attenuation), d)),
                _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(li->quadratic_attenuation), d), d));
            att = _mm256_and_pd(_mm256_cmp_pd(den, zero, _CMP_NEQ_UQ), _mm256_div_pd(one, den));
            normalize3v(vp);
        } else {
            for (int k = 0; k < 3; k++)
                vp[k] = _mm256_set1_pd(p->p[j][k]);
        }
        __m256d spot = one;
        if (li->spot_cutoff != 180.0) {
            const __m256d sd[3] = {_mm256_set1_pd(p->sd[j][0]), _mm256_set1_pd(p->sd[j][1]),
                                   _mm256_set1_pd(p->sd[j][2])};
            const __m256d cosang = _mm256_xor_pd(dot3v(vp, sd), sign);
            const int in = _mm256_movemask_pd(
                _mm256_cmp_pd(cosang, _mm256_set1_pd(p->cutoff[j]), _CMP_GE_OQ));
            const __m256d base =
                _mm256_and_pd(_mm256_cmp_pd(cosang, zero, _CMP_GT_OQ), cosang);
            const double e[4] = {li->spot_exponent, li->spot_exponent, li->spot_exponent,
                                 li->spot_exponent};
            spot = pow_lanes(base, e, in, false);
        }
        const __m256d f = _mm256_mul_pd(att, spot);
        /* (f == 0: the light adds nothing there) */
        const __m256d lit = _mm256_cmp_pd(f, zero, _CMP_NEQ_UQ);
        const int lanes = _mm256_movemask_pd(lit);
        if (!lanes)
            continue;
        const __m256d ndotvp = dot3v(n, vp);
        const __m256d front = _mm256_cmp_pd(ndotvp, zero, _CMP_GT_OQ);
        const __m256d diff = _mm256_and_pd(front, ndotvp);
        __m256d spec = zero;
        const int fr = _mm256_movemask_pd(front) & lanes;
        if (fr) {
            __m256d h[3];
            if (positional || l->local_viewer) {
                for (int k = 0; k < 3; k++)
                    h[k] = _mm256_add_pd(vp[k], ve[k]);
                normalize3v(h);
            } else {
                for (int k = 0; k < 3; k++)
                    h[k] = _mm256_set1_pd(p->h[j][k]);
            }
            const __m256d nh = dot3v(n, h);
            const int hi = _mm256_movemask_pd(_mm256_cmp_pd(nh, zero, _CMP_GT_OQ)) & fr;
            if (hi)
                spec = pow_lanes(nh, shin, hi, true);
        }
        for (int k = 0; k < 3; k++) {
            const __m256d t = _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(am[k], _mm256_set1_pd(li->ambient[k])),
                              _mm256_mul_pd(_mm256_mul_pd(diff, df[k]),
                                            _mm256_set1_pd(li->diffuse[k]))),
                _mm256_mul_pd(_mm256_mul_pd(spec, sp[k]), _mm256_set1_pd(li->specular[k])));
            c[k] = _mm256_blendv_pd(c[k], _mm256_add_pd(c[k], _mm256_mul_pd(f, t)), lit);
        }
    }
}

AVX2 static void light4_avx2(const struct hgl_lighting *l, const struct hgl_light_prep *p,
                             int face, const struct hgl_material *const m[4],
                             const double eye[4][4], const double nrm[4][3], float out[4][4])
{
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    __m256d c[3];
    light4_sum_avx2(l, p, face, m, eye, nrm, c);
    /* clamp01: (float) c inside (0, 1), else 0 or 1 */
    float o[3][4];
    for (int k = 0; k < 3; k++) {
        __m256d x = _mm256_blendv_pd(one, c[k], _mm256_cmp_pd(c[k], one, _CMP_LT_OQ));
        x = _mm256_and_pd(_mm256_cmp_pd(c[k], zero, _CMP_GT_OQ), x);
        _mm_storeu_ps(o[k], _mm256_cvtpd_ps(x));
    }
    for (int j = 0; j < 4; j++) {
        for (int k = 0; k < 3; k++)
            out[j][k] = o[k][j];
        out[j][3] = clamp01(m[j]->diffuse[3]);
    }
}

AVX2 static void light4_sums_avx2(const struct hgl_lighting *l, const struct hgl_light_prep *p,
                                  int face, const struct hgl_material *const m[4],
                                  const double eye[4][4], const double nrm[4][3],
                                  double out[4][3])
{
    __m256d c[3];
    light4_sum_avx2(l, p, face, m, eye, nrm, c);
    double d[3][4];
    for (int k = 0; k < 3; k++)
        _mm256_storeu_pd(d[k], c[k]);
    for (int j = 0; j < 4; j++)
        for (int k = 0; k < 3; k++)
            out[j][k] = d[k][j];
}
#endif

bool hgl_light_vertex4_ok(void)
{
#if defined(HGL_LIGHT_AVX2)
    return hgl_kernels()->avx2;
#else
    return false;
#endif
}

void hgl_light_vertex4(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                       const struct hgl_material *const m[4], const double eye[4][4],
                       const double n[4][3], float out[4][4])
{
#if defined(HGL_LIGHT_AVX2)
    if (hgl_kernels()->avx2) {
        light4_avx2(l, p, face, m, eye, n, out);
        return;
    }
#endif
    for (int j = 0; j < 4; j++)
        light_one(l, p, m[j], face, eye[j], n[j], out[j]);
}

void hgl_light_sums(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                    const struct hgl_material *const m[4], const double eye[4][4],
                    const double n[4][3], bool four, double out[4][3])
{
#if defined(HGL_LIGHT_AVX2)
    if (four && hgl_kernels()->avx2) {
        light4_sums_avx2(l, p, face, m, eye, n, out);
        return;
    }
#endif
    (void)four;
    for (int j = 0; j < 4; j++)
        light_sum(l, p, m[j], face, eye[j], n[j], out[j]);
}
