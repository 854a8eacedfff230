/*
 * GLU quadrics (GLU 1.3 spec 6): quadric objects and their state, and
 * gluSphere, gluCylinder, gluDisk, gluPartialDisk drawn with glBegin/glEnd.
 *
 * Every quadric is a grid of (slices + 1) columns u by (rings + 1) rows v
 * over a parameterization of its surface, evaluated by surface_at():
 *  - sphere: u around the z axis, v from the -z pole (v = 0) to the +z
 *    pole; vertex (r sin(phi) sin(theta), r sin(phi) cos(theta), -r cos(phi))
 *    with theta = 2 pi u / slices (0 on +y, pi / 2 on +x), phi = pi v /
 *    stacks; texture (1 - u / slices, v / stacks);
 *  - cylinder: the same theta, v along z from 0 to height, the radius going
 *    linearly from base to top; texture (1 - u / slices, v / stacks);
 *  - disk: theta = start + sweep u / slices, v from the outer (v = 0) to
 *    the inner radius, in z = 0; texture (1/2 + x / 2 outer, 1/2 + y / 2
 *    outer).
 * s = 1 - u / slices is what SGI's reference GLU (and so Mesa's libGLU)
 * generates: s = 0 (and 1) on +y, 0.25 on -x, 0.5 on -y, 0.75 on +x, increasing
 * counter-clockwise seen from +z, so that an image (a map of the earth) is
 * not mirrored seen from outside.  The GLU man pages describe the opposite
 * direction (0.25 on +x); hgl follows the implementation programs were
 * written against.
 * Smooth normals are the surface's: the position over r for the sphere,
 * (h sin(theta), h cos(theta), base - top) normalized for the cylinder,
 * +z for the disk.  GLU_FLAT gives each facet (grid cell) one normal, the
 * smooth normal at the cell's parametric centre, on all four of its
 * vertices (GL_QUADS), so facets look flat under either shade model; lines
 * and points take the smooth normals then.  GLU_INSIDE negates the
 * normals and reverses the winding.
 *
 * Winding: the rows are ordered so that a quad strip taking, at each u,
 * row v and then row v + 1 is counter-clockwise seen from the outside
 * (GLU_OUTSIDE front-facing under glFrontFace(GL_CCW)).  Derivation for the
 * sphere at theta = 0, seen from +y (screen right = -x, up = +z): u + 1
 * lies left of u and row v + 1 above row v, so the strip quad ((u, v),
 * (u, v+1), (u+1, v+1), (u+1, v)) runs bottom-right, top-right, top-left,
 * bottom-left: counter-clockwise.  The cylinder is the same picture; the
 * disk, seen from +z, has u + 1 to the right and row v + 1 (inner) below.
 *
 * Draw styles: GLU_FILL draws one quad strip per row pair; GLU_LINE every
 * row (a line strip around, skipping rows shrunk to a point) and every
 * column; GLU_SILHOUETTE drops the lines between coplanar facets (the
 * interior rows of a cylinder; everything but the boundary of a disk,
 * whose radial edges are drawn only when the sweep is below 360 degrees)
 * and is GLU_LINE for the sphere; GLU_POINT draws each distinct vertex.
 */
#include <GL/glu.h>

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef void(GLAPIENTRY *quadric_error_fn)(GLenum);

struct GLUquadric {
    GLenum draw_style;        /* GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT */
    GLenum normals;           /* GLU_SMOOTH, GLU_FLAT, GLU_NONE */
    GLenum orientation;       /* GLU_OUTSIDE, GLU_INSIDE */
    GLboolean texture;        /* emit texture coordinates */
    quadric_error_fn error;   /* GLU_ERROR callback, or NULL */
};

GLAPI GLUquadric *GLAPIENTRY gluNewQuadric(void)
{
    GLUquadric *q = malloc(sizeof *q);
    if (!q)
        return NULL;
    q->draw_style = GLU_FILL;
    q->normals = GLU_SMOOTH;
    q->orientation = GLU_OUTSIDE;
    q->texture = GL_FALSE;
    q->error = NULL;
    return q;
}

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric *quad)
{
    free(quad);
}

/* A GLU error on a quadric goes to its callback; nothing is recorded. */
static void quadric_error(const GLUquadric *q, GLenum error)
{
    if (q->error)
        q->error(error);
}

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric *quad, GLenum which,
                                         _GLUfuncptr CallBackFunc)
{
    if (!quad)
        return;
    if (which != GLU_ERROR) {
        quadric_error(quad, GLU_INVALID_ENUM);
        return;
    }
    quad->error = (quadric_error_fn)CallBackFunc;
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *quad, GLenum draw)
{
    if (!quad)
        return;
    switch (draw) {
    case GLU_FILL: case GLU_LINE: case GLU_SILHOUETTE: case GLU_POINT:
        quad->draw_style = draw;
        break;
    default: quadric_error(quad, GLU_INVALID_ENUM); break;
    }
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric *quad, GLenum normal)
{
    if (!quad)
        return;
    switch (normal) {
    case GLU_SMOOTH: case GLU_FLAT: case GLU_NONE: quad->normals = normal; break;
    default: quadric_error(quad, GLU_INVALID_ENUM); break;
    }
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric *quad, GLenum orientation)
{
    if (!quad)
        return;
    switch (orientation) {
    case GLU_OUTSIDE: case GLU_INSIDE: quad->orientation = orientation; break;
    default: quadric_error(quad, GLU_INVALID_ENUM); break;
    }
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric *quad, GLboolean texture)
{
    if (quad)
        quad->texture = texture ? GL_TRUE : GL_FALSE;
}

/* --- surfaces ---------------------------------------------------------------- */

enum shape { SPHERE, CYLINDER, DISK };

struct surface {
    enum shape shape;
    int slices, rings;          /* columns u = 0 .. slices, rows v = 0 .. rings */
    bool closed;                /* column `slices` is column 0 again */
    double radius;              /* sphere */
    double base, top, height;   /* cylinder */
    double inner, outer;        /* disk */
    double start, sweep;        /* disk angles, radians */
};

struct qvertex {
    double pos[3], normal[3], tex[2];
};

/* The grid point (u, v); u and v may be fractional (a facet's centre). */
static void surface_at(const struct surface *s, double u, double v, struct qvertex *out)
{
    /* A closed surface's last column takes the first's angle exactly, so
     * that the seam's vertices coincide (watertight). */
    memset(out, 0, sizeof *out); /* (every shape sets every field; this says so) */
    double uu = s->closed && u >= (double)s->slices ? 0.0 : u;
    double fu = u / s->slices, fv = v / s->rings;
    switch (s->shape) {
    case SPHERE: {
        double th = 2.0 * PI * uu / s->slices, ph = PI * fv;
        double st = sin(th), ct = cos(th), sp = sin(ph), cp = cos(ph);
        if (v >= (double)s->rings) { /* exactly the +z pole */
            sp = 0.0;
            cp = -1.0;
        }
        out->normal[0] = sp * st;
        out->normal[1] = sp * ct;
        out->normal[2] = -cp;
        for (int i = 0; i < 3; i++)
            out->pos[i] = s->radius * out->normal[i];
        out->tex[0] = 1.0 - fu;
        out->tex[1] = fv;
        break;
    }
    case CYLINDER: {
        double th = 2.0 * PI * uu / s->slices, st = sin(th), ct = cos(th);
        double r = v >= (double)s->rings ? s->top : s->base + (s->top - s->base) * fv;
        out->pos[0] = r * st;
        out->pos[1] = r * ct;
        out->pos[2] = v >= (double)s->rings ? s->height : s->height * fv;
        double nz = s->base - s->top, h = s->height, len = sqrt(h * h + nz * nz);
        if (len == 0.0) { /* base = top = height = 0: nothing to face */
            h = 1.0;
            len = 1.0;
        }
        out->normal[0] = h * st / len;
        out->normal[1] = h * ct / len;
        out->normal[2] = nz / len;
        out->tex[0] = 1.0 - fu;
        out->tex[1] = fv;
        break;
    }
    case DISK: {
        double a = s->start + s->sweep * uu / s->slices;
        double r = v >= (double)s->rings ? s->inner : s->outer - (s->outer - s->inner) * fv;
        out->pos[0] = r * sin(a);
        out->pos[1] = r * cos(a);
        out->pos[2] = 0.0;
        out->normal[0] = out->normal[1] = 0.0;
        out->normal[2] = 1.0;
        out->tex[0] = 0.5 + out->pos[0] / (2.0 * s->outer);
        out->tex[1] = 0.5 + out->pos[1] / (2.0 * s->outer);
        break;
    }
    }
}

/* Row v has shrunk to a point (a pole, a cone's apex, a disk's centre). */
static bool row_is_point(const struct surface *s, int v)
{
    switch (s->shape) {
    case SPHERE: return v == 0 || v == s->rings;
    case CYLINDER: return (v == 0 ? s->base : v == s->rings ? s->top : 1.0) == 0.0;
    case DISK: return v == s->rings && s->inner == 0.0;
    }
    return false;
}

/* Emit a vertex; `normal` overrides the vertex's own (a facet normal). */
static void emit(const GLUquadric *q, const struct qvertex *p, const double *normal)
{
    if (q->normals != GLU_NONE) {
        const double *n = normal ? normal : p->normal;
        double sign = q->orientation == GLU_INSIDE ? -1.0 : 1.0;
        glNormal3d(sign * n[0], sign * n[1], sign * n[2]);
    }
    if (q->texture)
        glTexCoord2d(p->tex[0], p->tex[1]);
    glVertex3d(p->pos[0], p->pos[1], p->pos[2]);
}

static void emit_at(const GLUquadric *q, const struct surface *s, int u, int v)
{
    struct qvertex p;
    surface_at(s, u, v, &p);
    emit(q, &p, NULL);
}

static void draw_fill(const GLUquadric *q, const struct surface *s)
{
    bool inside = q->orientation == GLU_INSIDE;
    if (q->normals == GLU_FLAT) {
        glBegin(GL_QUADS);
        for (int v = 0; v < s->rings; v++)
            for (int u = 0; u < s->slices; u++) {
                struct qvertex c, p[4];
                surface_at(s, u + 0.5, v + 0.5, &c);
                surface_at(s, u, v, &p[0]);
                surface_at(s, u, v + 1, &p[1]);
                surface_at(s, u + 1, v + 1, &p[2]);
                surface_at(s, u + 1, v, &p[3]);
                for (int k = 0; k < 4; k++)
                    emit(q, &p[inside ? 3 - k : k], c.normal);
            }
        glEnd();
        return;
    }
    for (int v = 0; v < s->rings; v++) {
        glBegin(GL_QUAD_STRIP);
        for (int u = 0; u <= s->slices; u++) {
            emit_at(q, s, u, inside ? v + 1 : v);
            emit_at(q, s, u, inside ? v : v + 1);
        }
        glEnd();
    }
}

static void draw_row(const GLUquadric *q, const struct surface *s, int v)
{
    if (row_is_point(s, v))
        return;
    glBegin(GL_LINE_STRIP);
    for (int u = 0; u <= s->slices; u++)
        emit_at(q, s, u, v);
    glEnd();
}

static void draw_column(const GLUquadric *q, const struct surface *s, int u)
{
    glBegin(GL_LINE_STRIP);
    for (int v = 0; v <= s->rings; v++)
        emit_at(q, s, u, v);
    glEnd();
}

static void draw_lines(const GLUquadric *q, const struct surface *s, bool silhouette)
{
    int last_column = s->closed ? s->slices - 1 : s->slices;
    if (silhouette && s->shape != SPHERE) {
        draw_row(q, s, 0);
        draw_row(q, s, s->rings);
        if (s->shape == CYLINDER)
            for (int u = 0; u <= last_column; u++)
                draw_column(q, s, u);
        else if (!s->closed) {
            draw_column(q, s, 0);
            draw_column(q, s, s->slices);
        }
        return;
    }
    for (int v = 0; v <= s->rings; v++)
        draw_row(q, s, v);
    for (int u = 0; u <= last_column; u++)
        draw_column(q, s, u);
}

static void draw_points(const GLUquadric *q, const struct surface *s)
{
    int last_column = s->closed ? s->slices - 1 : s->slices;
    glBegin(GL_POINTS);
    for (int v = 0; v <= s->rings; v++) {
        if (row_is_point(s, v)) {
            emit_at(q, s, 0, v);
            continue;
        }
        for (int u = 0; u <= last_column; u++)
            emit_at(q, s, u, v);
    }
    glEnd();
}

static void draw_surface(const GLUquadric *q, const struct surface *s)
{
    switch (q->draw_style) {
    case GLU_FILL: draw_fill(q, s); break;
    case GLU_LINE: draw_lines(q, s, false); break;
    case GLU_SILHOUETTE: draw_lines(q, s, true); break;
    default: draw_points(q, s); break;
    }
}

/* --- the quadrics ---------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluSphere(GLUquadric *quad, GLdouble radius, GLint slices, GLint stacks)
{
    if (!quad)
        return;
    if (slices < 2 || stacks < 1 || !(radius >= 0.0)) {
        quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    struct surface s = {.shape = SPHERE, .slices = slices, .rings = stacks, .closed = true,
                        .radius = radius};
    draw_surface(quad, &s);
}

GLAPI void GLAPIENTRY gluCylinder(GLUquadric *quad, GLdouble base, GLdouble top,
                                  GLdouble height, GLint slices, GLint stacks)
{
    if (!quad)
        return;
    if (slices < 2 || stacks < 1 || !(base >= 0.0) || !(top >= 0.0) || !(height >= 0.0)) {
        quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    struct surface s = {.shape = CYLINDER, .slices = slices, .rings = stacks, .closed = true,
                        .base = base, .top = top, .height = height};
    draw_surface(quad, &s);
}

/* Angles in degrees from +y towards +x; a sweep of 360 or more (either
 * sign) is the whole disk, a negative one runs from start + sweep to
 * start. */
GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric *quad, GLdouble inner, GLdouble outer,
                                     GLint slices, GLint loops, GLdouble start,
                                     GLdouble sweep)
{
    if (!quad)
        return;
    if (slices < 2 || loops < 1 || !(inner >= 0.0) || !(outer > 0.0) || inner > outer ||
        !isfinite(start) || isnan(sweep)) {
        quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    if (sweep <= -360.0 || sweep >= 360.0)
        sweep = 360.0;
    if (sweep < 0.0) {
        start += sweep;
        sweep = -sweep;
    }
    struct surface s = {.shape = DISK, .slices = slices, .rings = loops,
                        .closed = sweep == 360.0, .inner = inner, .outer = outer,
                        .start = start * (PI / 180.0), .sweep = sweep * (PI / 180.0)};
    draw_surface(quad, &s);
}

GLAPI void GLAPIENTRY gluDisk(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices,
                              GLint loops)
{
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}
