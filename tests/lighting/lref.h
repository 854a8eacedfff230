/*
 * lref.h -- the tests' own model of GL 1.1 fixed-function lighting.
 *
 * An independent evaluation, in double, of the lighting equation of the
 * OpenGL 1.1 specification, section 2.13.1:
 *
 *   c = e_cm + a_cm * a_cs
 *     + SUM_i  att_i * spot_i * ( a_cm * a_cli
 *                                 + max(n . VP_pli, 0) * d_cm * d_cli
 *                                 + f_i * max(n . h_i, 0)^s_rm * s_cm * s_cli )
 *
 * with the spec's definitions (written out below where they are used), the
 * normal transformation of section 2.10.3 (n' = n M^-1, then GL_NORMALIZE)
 * and GL 1.2's GL_RESCALE_NORMAL factor f = 1 / sqrt(m31^2 + m32^2 + m33^2)
 * of the inverse's third row.  Nothing here includes or calls hgl: the
 * header is plain C and is shared by the internal and the public tests.
 *
 * The model also says when an input lies next to one of the equation's
 * discontinuities (the edge of a spotlight's cone, 0^0 for shininess 0 with
 * n . h <= 0, the vertex on a light, ...), where two faithful evaluations
 * may legitimately disagree; the random tests draw a new case instead.
 */
#ifndef HGL_TESTS_LIGHTING_LREF_H
#define HGL_TESTS_LIGHTING_LREF_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#define LR_PI 3.14159265358979323846
#define LR_NLIGHTS 8

struct lr_light {
    int on;
    double amb[4], dif[4], spe[4];
    double pos[4];      /* eye coordinates */
    double dir[3];      /* eye coordinates, not normalised */
    double expo, cut;   /* spot exponent, cutoff in degrees */
    double k[3];        /* constant, linear, quadratic attenuation */
};

struct lr_mat {
    double amb[4], dif[4], spe[4], emi[4];
    double shin;
};

struct lr_model {
    struct lr_light light[LR_NLIGHTS];
    struct lr_mat mat[2]; /* front, back */
    double scene_amb[4];
    int local_viewer, two_side;
};

/* Inputs near a discontinuity of the equation (see the top comment). */
#define LR_NEAR_CUTOFF 1u
#define LR_ZERO_POW_ZERO 2u
#define LR_DEGENERATE 4u

static inline void lr_set4(double d[4], double a, double b, double c, double e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

/* The initial state: spec Table 2.8 and the lighting state tables of 6.2. */
static inline void lr_model_defaults(struct lr_model *m)
{
    memset(m, 0, sizeof *m);
    for (int i = 0; i < LR_NLIGHTS; i++) {
        struct lr_light *l = &m->light[i];
        lr_set4(l->amb, 0, 0, 0, 1);
        if (i == 0) {
            lr_set4(l->dif, 1, 1, 1, 1);
            lr_set4(l->spe, 1, 1, 1, 1);
        } else {
            lr_set4(l->dif, 0, 0, 0, 1);
            lr_set4(l->spe, 0, 0, 0, 1);
        }
        lr_set4(l->pos, 0, 0, 1, 0);
        l->dir[0] = 0;
        l->dir[1] = 0;
        l->dir[2] = -1;
        l->expo = 0;
        l->cut = 180;
        l->k[0] = 1;
        l->k[1] = 0;
        l->k[2] = 0;
    }
    for (int f = 0; f < 2; f++) {
        lr_set4(m->mat[f].amb, 0.2, 0.2, 0.2, 1);
        lr_set4(m->mat[f].dif, 0.8, 0.8, 0.8, 1);
        lr_set4(m->mat[f].spe, 0, 0, 0, 1);
        lr_set4(m->mat[f].emi, 0, 0, 0, 1);
        m->mat[f].shin = 0;
    }
    lr_set4(m->scene_amb, 0.2, 0.2, 0.2, 1);
}

static inline double lr_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double lr_len(const double a[3])
{
    return sqrt(lr_dot(a, a));
}

/* The spec's "P1P2": the unit vector from homogeneous point p1 to p2
 * (2.13.1, the paragraph on homogeneous points).  *dist is the distance
 * when both points are finite, else -1.  Returns 0 for a zero vector. */
static inline int lr_unit_between(const double p1[4], const double p2[4], double out[3],
                                  double *dist)
{
    double d[3];
    *dist = -1.0;
    if (p1[3] != 0.0 && p2[3] != 0.0) {
        for (int k = 0; k < 3; k++)
            d[k] = p2[k] / p2[3] - p1[k] / p1[3];
        *dist = lr_len(d);
    } else if (p1[3] != 0.0) { /* p2 at infinity: its direction */
        for (int k = 0; k < 3; k++)
            d[k] = p2[k];
    } else if (p2[3] != 0.0) { /* p1 at infinity: the opposite of its direction */
        for (int k = 0; k < 3; k++)
            d[k] = -p1[k];
    } else {
        for (int k = 0; k < 3; k++)
            d[k] = p2[k] - p1[k];
    }
    double l = lr_len(d);
    if (!(l > 0.0)) {
        out[0] = out[1] = out[2] = 0.0;
        return 0;
    }
    for (int k = 0; k < 3; k++)
        out[k] = d[k] / l;
    return 1;
}

static inline double lr_clamp01(double c)
{
    return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
}

/* The color of a vertex at eye position V (w != 0) with eye normal n (used
 * as given: normalising is the caller's business, as in GL), lit with the
 * front (back = 0) or back (back = 1: the normal is negated) material.
 * out is clamped to [0, 1] (spec 2.13.6 / 2.13.9).  Returns LR_* flags. */
static inline unsigned lr_eval(const struct lr_model *m, int back, const double V[4],
                               const double normal[3], double out[4])
{
    static const double eye_point[4] = {0.0, 0.0, 0.0, 1.0};
    const struct lr_mat *mt = &m->mat[back ? 1 : 0];
    unsigned flags = 0;
    double n[3];
    for (int k = 0; k < 3; k++)
        n[k] = back ? -normal[k] : normal[k];

    double c[3];
    for (int k = 0; k < 3; k++)
        c[k] = mt->emi[k] + mt->amb[k] * m->scene_amb[k];

    for (int i = 0; i < LR_NLIGHTS; i++) {
        const struct lr_light *l = &m->light[i];
        if (!l->on)
            continue;
        double vp[3], dist;
        if (!lr_unit_between(V, l->pos, vp, &dist)) {
            flags |= LR_DEGENERATE; /* the vertex is on the light */
            continue;
        }
        /* att_i: 1 / (k0 + k1 ||VP|| + k2 ||VP||^2) for a finite light, else 1 */
        double att = 1.0;
        if (l->pos[3] != 0.0)
            att = 1.0 / (l->k[0] + l->k[1] * dist + l->k[2] * dist * dist);
        /* spot_i: (PV . s_hat)^srl inside the cone, 0 outside, 1 for cutoff 180 */
        double spot = 1.0;
        if (l->cut != 180.0) {
            double pv[3], sh[3], sl = lr_len(l->dir);
            for (int k = 0; k < 3; k++) {
                pv[k] = -vp[k];
                sh[k] = sl > 0.0 ? l->dir[k] / sl : 0.0;
            }
            double cosang = lr_dot(pv, sh);
            double coscut = cos(l->cut * LR_PI / 180.0);
            if (fabs(cosang - coscut) < 1e-7)
                flags |= LR_NEAR_CUTOFF;
            if (cosang >= coscut)
                spot = pow(cosang > 0.0 ? cosang : 0.0, l->expo);
            else
                spot = 0.0;
        }
        double ndvp = lr_dot(n, vp);
        if (fabs(ndvp) < 1e-12)
            flags |= LR_DEGENERATE;
        double diffuse = ndvp > 0.0 ? ndvp : 0.0;
        /* f_i = 1 where n (.) VP_pli != 0, (.) being the dot product
         * clamped at 0 (as in the diffuse term): where n . VP_pli > 0 */
        double f = ndvp > 0.0 ? 1.0 : 0.0;
        /* h_i = VP_pli + VP_e (local viewer) or VP_pli + (0, 0, 1) */
        double ve[3] = {0.0, 0.0, 1.0}, dummy;
        if (m->local_viewer && !lr_unit_between(V, eye_point, ve, &dummy))
            flags |= LR_DEGENERATE; /* the vertex is at the eye */
        double h[3] = {vp[0] + ve[0], vp[1] + ve[1], vp[2] + ve[2]};
        double hl = lr_len(h);
        double specular = 0.0;
        if (hl < 1e-9) {
            flags |= LR_DEGENERATE;
        } else {
            for (int k = 0; k < 3; k++)
                h[k] /= hl;
            double ndh = lr_dot(n, h);
            if (mt->shin == 0.0) {
                /* (max(n.h, 0))^0: 1 for n.h > 0; 0^0 otherwise, where
                 * implementations differ (both hgl and Mesa give 0) */
                int seen = 0;
                for (int k = 0; k < 3; k++)
                    seen |= mt->spe[k] * l->spe[k] != 0.0;
                if (ndh < 1e-7 && f != 0.0 && seen)
                    flags |= LR_ZERO_POW_ZERO;
                specular = ndh > 0.0 ? 1.0 : 0.0;
            } else {
                specular = ndh > 0.0 ? pow(ndh, mt->shin) : 0.0;
            }
            specular *= f;
        }
        for (int k = 0; k < 3; k++)
            c[k] += att * spot *
                    (mt->amb[k] * l->amb[k] + diffuse * mt->dif[k] * l->dif[k] +
                     specular * mt->spe[k] * l->spe[k]);
    }
    for (int k = 0; k < 3; k++)
        out[k] = lr_clamp01(c[k]);
    out[3] = lr_clamp01(mt->dif[3]); /* alpha: the diffuse material alpha */
    return flags;
}

/* ---- matrices: column-major 4x4 like GL's -------------------------------- */

static inline void lr_identity(double m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

/* out = a * b (out may alias neither) */
static inline void lr_mul(double out[16], const double a[16], const double b[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + r] * b[c * 4 + k];
            out[c * 4 + r] = s;
        }
}

/* m = m * b */
static inline void lr_mul_in(double m[16], const double b[16])
{
    double t[16];
    lr_mul(t, m, b);
    memcpy(m, t, sizeof t);
}

static inline void lr_xform(const double m[16], const double v[4], double out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

/* The inverse by Gauss-Jordan elimination with partial pivoting; 0 when
 * singular. */
static inline int lr_invert(const double m[16], double out[16])
{
    for (int k = 0; k < 16; k++)
        out[k] = 0.0; /* defined even when singular */
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][4 + c] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        if (a[p][c] == 0.0)
            return 0;
        if (p != c)
            for (int k = 0; k < 8; k++) {
                double t = a[c][k];
                a[c][k] = a[p][k];
                a[p][k] = t;
            }
        double d = a[c][c];
        for (int k = 0; k < 8; k++)
            a[c][k] /= d;
        for (int r = 0; r < 4; r++)
            if (r != c && a[r][c] != 0.0) {
                double f = a[r][c];
                for (int k = 0; k < 8; k++)
                    a[r][k] -= f * a[c][k];
            }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out[c * 4 + r] = a[r][4 + c];
    return 1;
}

static inline void lr_translate(double m[16], double x, double y, double z)
{
    double t[16];
    lr_identity(t);
    t[12] = x;
    t[13] = y;
    t[14] = z;
    lr_mul_in(m, t);
}

static inline void lr_scale(double m[16], double x, double y, double z)
{
    double t[16];
    lr_identity(t);
    t[0] = x;
    t[5] = y;
    t[10] = z;
    lr_mul_in(m, t);
}

/* Rotation by deg degrees about the axis (x, y, z) (Rodrigues). */
static inline void lr_rotate(double m[16], double deg, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    x /= l;
    y /= l;
    z /= l;
    double a = deg * LR_PI / 180.0, c = cos(a), s = sin(a), C = 1.0 - c;
    double t[16];
    lr_identity(t);
    t[0] = x * x * C + c;
    t[1] = y * x * C + z * s;
    t[2] = z * x * C - y * s;
    t[4] = x * y * C - z * s;
    t[5] = y * y * C + c;
    t[6] = z * y * C + x * s;
    t[8] = x * z * C + y * s;
    t[9] = y * z * C - x * s;
    t[10] = z * z * C + c;
    lr_mul_in(m, t);
}

/* The inverse of m's upper-left 3x3, row-major (inv[r * 3 + c]), by
 * cofactors; 0 when singular. */
static inline int lr_inverse3(const double m[16], double inv[9])
{
#define LR_A(r, c) m[(c) * 4 + (r)]
    double cof[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[r * 3 + c] = LR_A(r1, c1) * LR_A(r2, c2) - LR_A(r1, c2) * LR_A(r2, c1);
        }
    double det = LR_A(0, 0) * cof[0] + LR_A(0, 1) * cof[1] + LR_A(0, 2) * cof[2];
#undef LR_A
    if (det == 0.0)
        return 0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            inv[r * 3 + c] = cof[c * 3 + r] / det; /* adjugate = cofactor transposed */
    return 1;
}

/* A normal to eye space (spec 2.10.3): n' = n M^-1 (n a row vector), then
 * GL_RESCALE_NORMAL's factor (when on and GL_NORMALIZE is off; with both on
 * normalising makes it moot) and GL_NORMALIZE. */
static inline void lr_eye_normal(const double mv[16], const double n[3], int normalize,
                                 int rescale, double out[3])
{
    double inv[9];
    if (!lr_inverse3(mv, inv)) {
        memcpy(out, n, 3 * sizeof *out);
        return;
    }
    for (int c = 0; c < 3; c++)
        out[c] = n[0] * inv[0 * 3 + c] + n[1] * inv[1 * 3 + c] + n[2] * inv[2 * 3 + c];
    if (rescale && !normalize) {
        double f = 1.0 / sqrt(inv[6] * inv[6] + inv[7] * inv[7] + inv[8] * inv[8]);
        for (int k = 0; k < 3; k++)
            out[k] *= f;
    }
    if (normalize) {
        double l = lr_len(out);
        if (l > 0.0)
            for (int k = 0; k < 3; k++)
                out[k] /= l;
    }
}

/* ---- a seeded generator (splitmix64) -------------------------------------- */

static inline uint64_t lr_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* uniform in [0, 1) */
static inline double lr_u(uint64_t *s)
{
    return (double)(lr_next(s) >> 11) * (1.0 / 9007199254740992.0);
}

/* uniform in [a, b), rounded to float (GL's float entry points) */
static inline double lr_uf(uint64_t *s, double a, double b)
{
    return (double)(float)(a + (b - a) * lr_u(s));
}

static inline int lr_int(uint64_t *s, int n)
{
    return (int)(lr_u(s) * n);
}

/* A random unit vector, times len. */
static inline void lr_rand_dir(uint64_t *s, double len, double out[3])
{
    double l;
    do {
        for (int k = 0; k < 3; k++)
            out[k] = 2.0 * lr_u(s) - 1.0;
        l = lr_len(out);
    } while (l < 0.1 || l > 1.0);
    for (int k = 0; k < 3; k++)
        out[k] = out[k] / l * len;
}

/* 8-bit closeness: the stored byte b is within tol steps of round(255 c). */
static inline int lr_byte_close(int b, double c, int tol)
{
    double e = lr_clamp01(c) * 255.0;
    return fabs((double)b - e) <= tol + 0.5;
}


/* ---- random lighting configurations --------------------------------------- */

static inline void lr_rand_color(uint64_t *s, double lo, double hi, double out[4])
{
    for (int k = 0; k < 3; k++) {
        double r = lr_u(s);
        if (r < 0.05)
            out[k] = lr_uf(s, -0.3, 0.0);   /* colors are not clamped (2.13.2) */
        else if (r < 0.1)
            out[k] = lr_uf(s, 1.0, 1.5);
        else if (r < 0.2)
            out[k] = 0.0;
        else
            out[k] = lr_uf(s, lo, hi);
    }
    out[3] = lr_uf(s, 0.0, 1.0);
}

/* A random light in whatever frame it is given in; aimed, when it is a
 * spotlight, roughly at the point `target` of that frame. */
static inline void lr_rand_light(uint64_t *s, const double target[3], struct lr_light *l)
{
    memset(l, 0, sizeof *l);
    l->on = 1;
    if (lr_u(s) < 0.3)
        lr_set4(l->amb, 0, 0, 0, 1);
    else
        lr_rand_color(s, 0.0, 0.3, l->amb);
    lr_rand_color(s, 0.0, 0.8, l->dif);
    lr_rand_color(s, 0.0, 0.8, l->spe);
    double r = lr_u(s), p[3];
    if (r < 0.35) { /* directional */
        double d[3];
        lr_rand_dir(s, lr_uf(s, 0.5, 3.0), d);
        if (d[2] < 0.0 && lr_u(s) < 0.7)
            d[2] = -d[2]; /* mostly towards the viewer's side */
        lr_set4(l->pos, (float)d[0], (float)d[1], (float)d[2], 0.0);
        for (int k = 0; k < 3; k++)
            p[k] = -1e3 * l->pos[k]; /* "where it comes from", for aiming */
    } else {
        double w = 1.0;
        if (r > 0.8)
            w = lr_u(s) < 0.5 ? lr_uf(s, -2.0, -0.5) : lr_uf(s, 0.5, 2.0);
        p[0] = lr_uf(s, -9.0, 9.0);
        p[1] = lr_uf(s, -9.0, 9.0);
        p[2] = lr_uf(s, -14.0, 8.0);
        lr_set4(l->pos, (float)(p[0] * w), (float)(p[1] * w), (float)(p[2] * w), (float)w);
        for (int k = 0; k < 3; k++)
            p[k] = l->pos[k] / l->pos[3];
    }
    l->cut = 180.0;
    if (lr_u(s) < 0.45) {
        double q = lr_u(s);
        l->cut = q < 0.1 ? 90.0 : (q < 0.13 ? 0.0 : lr_uf(s, 5.0, 90.0));
        q = lr_u(s);
        l->expo = q < 0.2 ? 0.0 : (q < 0.3 ? 128.0 : lr_uf(s, 0.0, 128.0) * lr_u(s));
        double d[3], e[3];
        for (int k = 0; k < 3; k++)
            d[k] = target[k] - p[k];
        double dl = lr_len(d);
        lr_rand_dir(s, dl * lr_uf(s, 0.0, 0.6), e);
        for (int k = 0; k < 3; k++)
            l->dir[k] = (float)((d[k] + e[k]) * lr_uf(s, 0.2, 3.0) / dl);
    } else {
        lr_rand_dir(s, lr_uf(s, 0.2, 3.0), l->dir);
        for (int k = 0; k < 3; k++)
            l->dir[k] = (float)l->dir[k];
    }
    if (lr_u(s) < 0.1) {
        l->k[0] = 0.0;
        l->k[1] = lr_uf(s, 0.1, 0.5);
    } else {
        l->k[0] = lr_uf(s, 0.3, 2.0);
        l->k[1] = lr_u(s) < 0.5 ? lr_uf(s, 0.0, 0.3) : 0.0;
    }
    l->k[2] = lr_u(s) < 0.5 ? lr_uf(s, 0.0, 0.05) : 0.0;
}

static inline void lr_rand_material(uint64_t *s, struct lr_mat *m)
{
    lr_rand_color(s, 0.0, 1.0, m->amb);
    lr_rand_color(s, 0.0, 1.0, m->dif);
    lr_rand_color(s, 0.0, 1.0, m->spe);
    if (lr_u(s) < 0.5)
        lr_set4(m->emi, 0, 0, 0, lr_uf(s, 0.0, 1.0));
    else
        lr_rand_color(s, 0.0, 0.3, m->emi);
    double q = lr_u(s);
    m->shin = q < 0.15 ? 0.0 : (q < 0.25 ? 128.0 : lr_uf(s, 0.0, 128.0) * lr_u(s));
}

/* How many lights a random case enables: mostly few, sometimes all. */
static inline int lr_rand_nlights(uint64_t *s)
{
    static const int table[16] = {1, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 5, 6, 7, 8};
    return table[lr_int(s, 16)];
}

#endif
