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

void hgl_light_vertex_prep(const struct hgl_lighting *l, const struct hgl_light_prep *p, int face,
                           const double eye[4], const double normal[3], float out[4])
{
    const struct hgl_material *m = &l->material[face];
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

    double c[3];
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
            spot = cosang >= p->cutoff[j] ? pow(cosang > 0.0 ? cosang : 0.0, li->spot_exponent)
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
                spec = m->shininess == 0.0 ? 1.0 : pow(nh, m->shininess);
        }
        for (int k = 0; k < 3; k++)
            c[k] += f * (m->ambient[k] * li->ambient[k] + diff * m->diffuse[k] * li->diffuse[k] +
                         spec * m->specular[k] * li->specular[k]);
    }
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(c[k]);
    out[3] = clamp01(m->diffuse[3]);
}
