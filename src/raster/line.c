/*
 * Points and line segments (GL 1.1 spec 3.3, 3.4): aliased, of integer size
 * and width, through the same per-fragment stages as triangles.
 *
 * Unlike triangles, points and lines are clipped (spec 2.11): a point is
 * kept when its vertex is inside the view volume (and then drawn whole,
 * even where its square crosses the window's edge, clipped only to the
 * viewport and scissor rectangle); a segment is clipped against the six
 * planes -w <= x, y, z <= w in clip space (Liang-Barsky), so vertices
 * behind the eye give the visible part and nothing else.  Attributes of a
 * clipped end are interpolated linearly in clip space, which is exact.
 *
 * A segment produces a fragment for each pixel whose diamond
 * |x - xc| + |y - yc| < 1/2 it leaves: it meets the diamond and its end
 * point is not inside (the diamond-exit rule of 3.4.1), so segments sharing
 * an end point in a strip draw that pixel once.  Wide lines repeat each
 * fragment across the minor axis (3.4.2).  Attributes are perspective-
 * correct along the segment; depth is linear in window space.  The line
 * stipple (3.4.2) counts fragments in the segment's direction, each
 * column (or row) of a wide line once, with a counter the caller resets
 * where a line starts.
 *
 * Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH, spec
 * 3.3.1, 3.4.3) use the size and width as given, not rounded: a fragment
 * for each pixel whose square meets the point's disc or the line's
 * rectangle (the segment as its centre line, width wide), with its alpha
 * multiplied by the area of that intersection, computed exactly (the
 * disc's in closed form, the rectangle's by clipping the square).
 */
#include "raster.h"

#include <math.h>
#include <string.h>

#include "fragment/fragment.h"

/* One end of a segment (or a point) in window space, with what it carries. */
struct wvert {
    double x, y, z;      /* window coordinates, z in [0, 1] */
    double iw;           /* 1 / w_clip, for perspective-correct attributes */
    float attr[HGL_MAX_VARYINGS];
};

static void to_window(const struct hgl_raster_state *st, const float clip[4], const float *attr,
                      struct wvert *o)
{
    double w = clip[3];
    o->iw = 1.0 / w;
    o->x = clip[0] * o->iw * st->sx + st->ox;
    o->y = clip[1] * o->iw * st->sy + st->oy;
    o->z = clip[2] * o->iw * st->depth_scale + st->depth_offset;
    memcpy(o->attr, attr, sizeof o->attr);
}

static bool in_clip_rect(const struct hgl_raster_state *st, int x, int y)
{
    return x >= st->clip.x0 && x < st->clip.x1 && y >= st->clip.y0 && y < st->clip.y1;
}

void hgl_raster_fragment(const struct hgl_raster_state *st, struct hgl_framebuffer *fb, int x,
                         int y, double z, double c[4], const double tc[3], const double eye[3])
{
    if (!in_clip_rect(st, x, y))
        return;
    /* (points, lines, pixel rectangles and antialiased polygons' edges:
     * drawn on the calling thread, with no worker running) */
    if (fb->pend_any)
        hgl_fb_resolve(fb, HGL_PEND_ALL);
    if (st->sampler) {
        double texel[4];
        hgl_texture_sample(st->sampler, tc[0], tc[1], tc[2], texel);
        hgl_texenv_apply(st->texenv, st->sampler->base, st->texenv_color, c, texel, c);
    }
    if (st->fog)
        hgl_frag_fog(st, eye, c);
    if (st->alpha_test && !hgl_frag_alpha(st, c[3]))
        return;
    size_t idx = (size_t)y * (size_t)fb->width + (size_t)x;
    const bool depth = st->depth_test && fb->depth;
    if (!hgl_frag_stencil_depth(st, fb, idx, depth, depth ? hgl_fb_depth_value(fb, z) : 0))
        return;
    hgl_frag_blend_write(st, fb->color + 4 * idx, c);
}

/* The area of the disc of radius r at the origin inside [0, x] x [0, y],
 * for x, y >= 0: the integral over u in [0, min(x, r)] of
 * min(y, sqrt(r^2 - u^2)). */
static double disc_quadrant(double x, double y, double r)
{
    x = fmin(x, r);
    y = fmin(y, r);
    if (x <= 0.0 || y <= 0.0)
        return 0.0;
    /* where the arc crosses v = y: u_c = sqrt(r^2 - y^2); below u_c the
     * strip is y high, beyond it the arc bounds it */
    double uc = sqrt(fmax(r * r - y * y, 0.0));
    if (x <= uc)
        return x * y;
    /* the integral of sqrt(r^2 - u^2) from uc to x */
    double F1 = 0.5 * (x * sqrt(fmax(r * r - x * x, 0.0)) + r * r * asin(fmin(x / r, 1.0)));
    double F0 = 0.5 * (uc * sqrt(fmax(r * r - uc * uc, 0.0)) + r * r * asin(fmin(uc / r, 1.0)));
    return uc * y + (F1 - F0);
}

/* Signed version over [0, x] x [0, y] for any signs (by symmetry). */
static double disc_corner(double x, double y, double r)
{
    double s = (x < 0.0) != (y < 0.0) ? -1.0 : 1.0;
    return s * disc_quadrant(fabs(x), fabs(y), r);
}

/* The area of the disc of radius r at (cx, cy) inside pixel (px, py). */
static double disc_coverage(double cx, double cy, double r, int px, int py)
{
    double x0 = px - cx, x1 = px + 1 - cx, y0 = py - cy, y1 = py + 1 - cy;
    return disc_corner(x1, y1, r) - disc_corner(x0, y1, r) - disc_corner(x1, y0, r) +
           disc_corner(x0, y0, r);
}

double hgl_convex_coverage(const double (*q)[2], int nq, int px, int py)
{
    double a[12][2] = {{px, py}, {px + 1, py}, {px + 1, py + 1}, {px, py + 1}}, b[12][2];
    int n = 4;
    /* orientation of q */
    double area2 = 0.0;
    for (int i = 0; i < nq; i++)
        area2 += q[i][0] * q[(i + 1) % nq][1] - q[(i + 1) % nq][0] * q[i][1];
    double o = area2 >= 0.0 ? 1.0 : -1.0;
    for (int e = 0; e < nq && n > 0; e++) {
        const double *p0 = q[e], *p1 = q[(e + 1) % nq];
        double ex = p1[0] - p0[0], ey = p1[1] - p0[1];
        int m = 0;
        for (int i = 0; i < n; i++) {
            const double *u = a[i], *v = a[(i + 1) % n];
            double du = o * (ex * (u[1] - p0[1]) - ey * (u[0] - p0[0]));
            double dv = o * (ex * (v[1] - p0[1]) - ey * (v[0] - p0[0]));
            if (du >= 0.0 && m < 12) {
                b[m][0] = u[0];
                b[m][1] = u[1];
                m++;
            }
            if ((du >= 0.0) != (dv >= 0.0) && m < 12) {
                double t = du / (du - dv);
                b[m][0] = u[0] + t * (v[0] - u[0]);
                b[m][1] = u[1] + t * (v[1] - u[1]);
                m++;
            }
        }
        memcpy(a, b, sizeof a);
        n = m;
    }
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += a[i][0] * a[(i + 1) % n][1] - a[(i + 1) % n][0] * a[i][1];
    return fabs(s) * 0.5;
}

static int round_size(double s)
{
    double r = floor(s + 0.5);
    return r < 1.0 ? 1 : (r > 1024.0 ? 1024 : (int)r);
}

void hgl_draw_point(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                    const struct hgl_rvertex *v)
{
    const float *p = v->clip;
    for (int k = 0; k < 4; k++)
        if (!isfinite(p[k]))
            return;
    /* Clipping: the point survives when inside -w <= x, y, z <= w and the
     * user clip planes. */
    if (!(p[3] > 0.0f) || fabsf(p[0]) > p[3] || fabsf(p[1]) > p[3] || fabsf(p[2]) > p[3])
        return;
    for (int i = 0; i < st->nclip; i++) {
        const double *pl = st->clip_plane[i];
        if (!(pl[0] * p[0] + pl[1] * p[1] + pl[2] * p[2] + pl[3] * p[3] >= 0.0))
            return;
    }
    struct wvert w;
    to_window(st, p, v->attr, &w);
    w.z += st->point_offset_z;
    if (st->point_smooth) {
        /* a disc of the given diameter, its coverage in alpha */
        double r = fmax(st->point_size, 0x1p-10) * 0.5;
        double q = w.attr[7];
        double tc[3] = {w.attr[4] / q, w.attr[5] / q,
                        st->sampler ? hgl_texture_lod(st->sampler, 0.0) : 0.0};
        double eye[3] = {w.attr[HGL_VARYING_EYE], w.attr[HGL_VARYING_EYE + 1],
                         w.attr[HGL_VARYING_EYE + 2]};
        int x0 = (int)floor(w.x - r), x1 = (int)floor(w.x + r), y0 = (int)floor(w.y - r),
            y1 = (int)floor(w.y + r);
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                double cov = disc_coverage(w.x, w.y, r, x, y);
                if (!(cov > 0.0))
                    continue;
                double c[4] = {w.attr[0], w.attr[1], w.attr[2], w.attr[3] * fmin(cov, 1.0)};
                hgl_raster_fragment(st, fb, x, y, w.z, c, tc, eye);
            }
        return;
    }
    int s = round_size(st->point_size);
    /* Odd sizes centre on the pixel holding the point, even ones on the
     * nearest pixel corner (spec 3.3). */
    int x0 = s & 1 ? (int)floor(w.x) - (s - 1) / 2 : (int)floor(w.x + 0.5) - s / 2;
    int y0 = s & 1 ? (int)floor(w.y) - (s - 1) / 2 : (int)floor(w.y + 0.5) - s / 2;
    double q = w.attr[7];
    double tc[3] = {w.attr[4] / q, w.attr[5] / q, st->sampler ? hgl_texture_lod(st->sampler, 0.0) : 0.0};
    double eye[3] = {w.attr[HGL_VARYING_EYE], w.attr[HGL_VARYING_EYE + 1],
                     w.attr[HGL_VARYING_EYE + 2]};
    for (int y = y0; y < y0 + s; y++)
        for (int x = x0; x < x0 + s; x++) {
            double c[4] = {w.attr[0], w.attr[1], w.attr[2], w.attr[3]};
            hgl_raster_fragment(st, fb, x, y, w.z, c, tc, eye);
        }
}

bool hgl_clip_narrow(double da, double db, double *t0, double *t1)
{
    if (da < 0.0 && db < 0.0)
        return false;
    if (da < 0.0)
        *t0 = fmax(*t0, da / (da - db));
    else if (db < 0.0)
        *t1 = fmin(*t1, da / (da - db));
    return true;
}

/* Clip the segment a-b against -w <= x, y, z <= w and the user clip
 * planes; false when nothing is left.  t0, t1: the kept parameter range. */
static bool clip_segment(const struct hgl_raster_state *st, const float a[4], const float b[4],
                         double *t0, double *t1)
{
    *t0 = 0.0;
    *t1 = 1.0;
    for (int plane = 0; plane < 6; plane++) {
        int k = plane / 2;
        double s = plane & 1 ? -1.0 : 1.0; /* w + x >= 0, w - x >= 0, ... */
        if (!hgl_clip_narrow((double)a[3] + s * a[k], (double)b[3] + s * b[k], t0, t1))
            return false;
    }
    for (int i = 0; i < st->nclip; i++) {
        const double *p = st->clip_plane[i];
        if (!hgl_clip_narrow(p[0] * a[0] + p[1] * a[1] + p[2] * a[2] + p[3] * a[3],
                     p[0] * b[0] + p[1] * b[1] + p[2] * b[2] + p[3] * b[3], t0, t1))
            return false;
    }
    return *t0 < *t1;
}

static void lerp_vertex(const struct hgl_rvertex *a, const struct hgl_rvertex *b, double t,
                        float clip[4], float attr[HGL_MAX_VARYINGS])
{
    for (int k = 0; k < 4; k++)
        clip[k] = (float)(a->clip[k] + t * ((double)b->clip[k] - a->clip[k]));
    for (int k = 0; k < HGL_MAX_VARYINGS; k++)
        attr[k] = (float)(a->attr[k] + t * ((double)b->attr[k] - a->attr[k]));
}

/* Does the segment a-b leave the diamond of pixel centre (cx, cy)?  It must
 * meet the open diamond, and b must not be inside it. */
static bool diamond_exit(double ax, double ay, double bx, double by, double cx, double cy)
{
    if (fabs(bx - cx) + fabs(by - cy) < 0.5)
        return false;
    /* The L1 distance from the centre is convex and piecewise linear along
     * the segment: its minimum is at an end or where x or y crosses the
     * centre. */
    double dx = bx - ax, dy = by - ay, best = fabs(ax - cx) + fabs(ay - cy);
    double ts[2] = {dx != 0.0 ? (cx - ax) / dx : -1.0, dy != 0.0 ? (cy - ay) / dy : -1.0};
    for (int i = 0; i < 2; i++)
        if (ts[i] > 0.0 && ts[i] < 1.0) {
            double d = fabs(ax + ts[i] * dx - cx) + fabs(ay + ts[i] * dy - cy);
            best = d < best ? d : best;
        }
    return best < 0.5;
}

/* The attributes of the fragment at parameter t of segment a-b (of squared
 * window length len2): color (the provoking vertex's when flat), texture
 * coordinates and level of detail, eye position, depth. */
static double line_attributes(const struct hgl_raster_state *st, const struct wvert *a,
                              const struct wvert *b, double t, double len2,
                              const struct hgl_rvertex *provoking, double c[4], double tc[3],
                              double eye[3])
{
    const struct hgl_sampler *sm = st->sampler;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    double wa = (1.0 - t) * a->iw, wb = t * b->iw, iw = 1.0 / (wa + wb);
    double la = wa * iw, lb = wb * iw; /* perspective-correct weights */
    tc[0] = tc[1] = tc[2] = 0.0;
    for (int k = 0; k < 4; k++)
        c[k] = st->flat ? provoking->attr[k]
                        : a->attr[k] + lb * ((double)b->attr[k] - a->attr[k]); /* exact if equal */
    for (int k = 0; k < 3; k++)
        eye[k] = la * a->attr[HGL_VARYING_EYE + k] + lb * b->attr[HGL_VARYING_EYE + k];
    if (sm) {
        /* s/q = N(t)/D(t) with N, D linear in t' (the perspective weight);
         * the level of detail from its derivative per pixel. */
        double sa = a->attr[4] * a->iw, sb = b->attr[4] * b->iw;
        double ta = a->attr[5] * a->iw, tb = b->attr[5] * b->iw;
        double qa = a->attr[7] * a->iw, qb = b->attr[7] * b->iw;
        double N = (1.0 - t) * sa + t * sb, T = (1.0 - t) * ta + t * tb;
        double D = (1.0 - t) * qa + t * qb;
        tc[0] = N / D;
        tc[1] = T / D;
        double dD = qb - qa, len = sqrt(len2);
        double du = ((sb - sa) * D - N * dD) / (D * D) * sm->level[sm->base_level].width;
        double dv = ((tb - ta) * D - T * dD) / (D * D) *
                    (sm->dims == 2 ? sm->level[sm->base_level].height : 0);
        tc[2] = hgl_texture_lod(sm, sqrt(du * du + dv * dv) / len);
    }
    return (1.0 - t) * a->z + t * b->z + st->line_offset_z;
}

/* An antialiased segment: the rectangle of st->line_width about a-b. */
static void smooth_line(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                        const struct wvert *a, const struct wvert *b,
                        const struct hgl_rvertex *provoking)
{
    const double dx = b->x - a->x, dy = b->y - a->y, len2 = dx * dx + dy * dy;
    if (!(len2 > 0.0) || !isfinite(len2))
        return;
    const double len = sqrt(len2), hw = fmax(st->line_width, 0x1p-10) * 0.5;
    const double nx = -dy / len * hw, ny = dx / len * hw;
    const double q[4][2] = {{a->x + nx, a->y + ny}, {b->x + nx, b->y + ny},
                            {b->x - nx, b->y - ny}, {a->x - nx, a->y - ny}};
    double xlo = q[0][0], xhi = q[0][0], ylo = q[0][1], yhi = q[0][1];
    for (int i = 1; i < 4; i++) {
        xlo = fmin(xlo, q[i][0]);
        xhi = fmax(xhi, q[i][0]);
        ylo = fmin(ylo, q[i][1]);
        yhi = fmax(yhi, q[i][1]);
    }
    int x0 = (int)fmax(floor(xlo), st->clip.x0), x1 = (int)fmin(floor(xhi), st->clip.x1 - 1);
    int y0 = (int)fmax(floor(ylo), st->clip.y0), y1 = (int)fmin(floor(yhi), st->clip.y1 - 1);
    /* the stipple counts along the major axis, as for aliased lines */
    const bool stipple = st->line_stipple && st->stipple_counter;
    const double steps = fmax(fabs(dx), fabs(dy));
    const unsigned s0 = stipple ? *st->stipple_counter : 0;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            double cov = hgl_convex_coverage(q, 4, x, y);
            if (!(cov > 0.0))
                continue;
            double t = ((x + 0.5 - a->x) * dx + (y + 0.5 - a->y) * dy) / len2;
            if (stipple) {
                double tt = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
                unsigned s = s0 + (unsigned)floor(tt * steps);
                if (!((st->stipple_pattern >> (s / st->stipple_factor % 16)) & 1))
                    continue;
            }
            double c[4], tc[3], eye[3];
            double z = line_attributes(st, a, b, t, len2, provoking, c, tc, eye);
            c[3] *= fmin(cov, 1.0);
            hgl_raster_fragment(st, fb, x, y, z, c, tc, eye);
        }
    if (stipple)
        *st->stipple_counter = s0 + (unsigned)ceil(steps);
}

void hgl_draw_line(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                   const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                   const struct hgl_rvertex *provoking)
{
    for (int k = 0; k < 4; k++)
        if (!isfinite(v0->clip[k]) || !isfinite(v1->clip[k]))
            return;
    double t0, t1;
    if (!clip_segment(st, v0->clip, v1->clip, &t0, &t1))
        return;
    float ca[4], cb[4], aa[HGL_MAX_VARYINGS], ab[HGL_MAX_VARYINGS];
    lerp_vertex(v0, v1, t0, ca, aa);
    lerp_vertex(v0, v1, t1, cb, ab);
    if (!(ca[3] > 0.0f) || !(cb[3] > 0.0f))
        return; /* only an end on w = 0 can be left: nothing to draw */
    struct wvert a, b;
    to_window(st, ca, aa, &a);
    to_window(st, cb, ab, &b);
    if (st->line_smooth) {
        smooth_line(st, fb, &a, &b, provoking);
        return;
    }
    /* "To avoid difficulties when an endpoint lies on a boundary of R_f we
     * (in principle) perturb the supplied endpoints by a tiny amount"
     * (spec 3.4.1): a fixed nudge up and to the left, far below any
     * meaningful distance and far above double rounding, so a segment along
     * a pixel boundary draws the row above it or the column left of it (the
     * choice Mesa makes too). */
    a.x -= 0x1p-20;
    b.x -= 0x1p-20;
    a.y += 0x1p-21;
    b.y += 0x1p-21;

    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    if (!(len2 > 0.0) || !isfinite(len2))
        return;
    const bool xmajor = fabs(dx) >= fabs(dy);
    const int width = round_size(st->line_width);
    /* A wide line (spec 3.4.2): the segment moved by -(w - 1)/2 across its
     * minor axis is rasterized as if it were one wide, and each fragment
     * becomes a run of w fragments from there up (or right). */
    const double shift = (width - 1) * 0.5;
    if (xmajor) {
        a.y -= shift;
        b.y -= shift;
    } else {
        a.x -= shift;
        b.x -= shift;
    }

    /* Walk the major axis over the pixels the segment spans, testing the
     * pixels around the segment in each column (or row). */
    double lo = xmajor ? fmin(a.x, b.x) : fmin(a.y, b.y);
    double hi = xmajor ? fmax(a.x, b.x) : fmax(a.y, b.y);
    int m0 = (int)fmax(floor(lo - 0.5), (xmajor ? st->clip.x0 : st->clip.y0) - 1);
    int m1 = (int)fmin(ceil(hi + 0.5), (xmajor ? st->clip.x1 : st->clip.y1) + 1);
    /* from a to b, for the stipple's count; clipping to the window may
     * skip fragments the count should see, so a stippled line walks the
     * whole segment */
    const bool stipple = st->line_stipple && st->stipple_counter;
    if (stipple) {
        m0 = (int)floor(lo - 0.5);
        m1 = (int)ceil(hi + 0.5);
    }
    const bool backward = xmajor ? dx < 0.0 : dy < 0.0;
    for (int mi = 0; mi <= m1 - m0; mi++) {
        int m = backward ? m1 - mi : m0 + mi;
        double cm = m + 0.5;
        double f = xmajor ? (cm - a.x) / dx : (cm - a.y) / dy;
        f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
        double minor = xmajor ? a.y + f * dy : a.x + f * dx;
        int n0 = (int)floor(minor) - 1;
        for (int n = n0; n <= n0 + 2; n++) {
            int px = xmajor ? m : n, py = xmajor ? n : m;
            if (!diamond_exit(a.x, a.y, b.x, b.y, px + 0.5, py + 0.5))
                continue;
            if (stipple) {
                unsigned s = (*st->stipple_counter)++;
                if (!((st->stipple_pattern >> (s / st->stipple_factor % 16)) & 1))
                    continue;
            }
            double c[4], tc[3], eye[3];
            double t = ((px + 0.5 - a.x) * dx + (py + 0.5 - a.y) * dy) / len2;
            double z = line_attributes(st, &a, &b, t, len2, provoking, c, tc, eye);
            for (int k = 0; k < width; k++) {
                double cc[4] = {c[0], c[1], c[2], c[3]};
                hgl_raster_fragment(st, fb, xmajor ? px : px + k, xmajor ? py + k : py, z, cc, tc, eye);
            }
        }
    }
}
