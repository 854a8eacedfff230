/*
 * The lit scenes of the Mesa comparison (see lit_scenes.h).
 *
 * Choices that keep the comparison about lighting:
 *  - only triangles (GL_TRIANGLES / strips): quads may be split either way;
 *  - smooth objects are drawn in patches, each with an id of its own, so
 *    that an object hiding part of itself does so across a patch boundary,
 *    which the comparison skips;
 *  - one scene (backlit_sphere) lights a sphere from behind and to the side
 *    with a broad highlight: where n . VP < 0 but n . h > 0 the spec's f_i
 *    (1 only where the clamped n . VP is not 0) leaves no specular term, as
 *    Mesa has it (with the term, 15352 of the pixels compared differ from
 *    Mesa's, by up to 157 steps of 8 bits);
 *  - spotlights fade out (exponent) before their cutoff, or have cutoff 90,
 *    so that a vertex classified differently at the edge of the cone would
 *    change nothing visible.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lit_scenes.h"

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A
#endif

#define PI 3.14159265358979323846

static int id_pass;

/* ---- wrappers: in the id pass, no lighting state but the ids' ------------ */

static void sc_enable(GLenum cap)
{
    if (!id_pass || cap == GL_DEPTH_TEST)
        glEnable(cap);
}

static void sc_light(GLenum l, GLenum p, float a, float b, float c, float d)
{
    const float v[4] = {a, b, c, d};
    glLightfv(l, p, v);
}

static void sc_light1(GLenum l, GLenum p, float a)
{
    glLightf(l, p, a);
}

static void sc_material(GLenum f, GLenum p, float a, float b, float c, float d)
{
    if (id_pass && p != GL_SHININESS)
        return;
    const float v[4] = {a, b, c, d};
    glMaterialfv(f, p, v);
}

/* The id of what follows: a front and a back emission of its own. */
static void sc_id(int k)
{
    if (!id_pass)
        return;
    const float front[4] = {(float)(k & 255) / 255.0f, (float)(40 + (k >> 8)) / 255.0f, 0.2f, 1};
    const float back[4] = {(float)(k & 255) / 255.0f, (float)(140 + (k >> 8)) / 255.0f, 0.6f, 1};
    glMaterialfv(GL_FRONT, GL_EMISSION, front);
    glMaterialfv(GL_BACK, GL_EMISSION, back);
}

static void begin_scene(void)
{
    glViewport(0, 0, LIT_W, LIT_H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    if (id_pass) {
        static const float zero[4] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
        glShadeModel(GL_FLAT);
    }
}

/* ---- geometry --------------------------------------------------------------- */

/* A vertex on the unit sphere at (u, v) in [0, 1]^2; color by position when
 * colored. */
static void sphere_vertex(double u, double v, int colored)
{
    double th = 2.0 * PI * u, ph = PI * (v - 0.5);
    double x = cos(ph) * cos(th), y = sin(ph), z = cos(ph) * sin(th);
    if (colored)
        glColor4f((float)(0.5 + 0.4 * x), (float)(0.5 + 0.4 * y), (float)(0.5 - 0.3 * z),
                  (float)(0.6 + 0.3 * y));
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
}

/* A unit sphere in nu x nv patches of su x sv quads (two triangles each). */
static void sphere(int id0, int nu, int nv, int su, int sv, int colored)
{
    int U = nu * su, Vn = nv * sv;
    for (int pv = 0; pv < nv; pv++)
        for (int pu = 0; pu < nu; pu++) {
            sc_id(id0 + pv * nu + pu);
            glBegin(GL_TRIANGLES);
            for (int j = pv * sv; j < (pv + 1) * sv; j++)
                for (int i = pu * su; i < (pu + 1) * su; i++) {
                    double u0 = (double)i / U, u1 = (double)(i + 1) / U;
                    double v0 = (double)j / Vn, v1 = (double)(j + 1) / Vn;
                    sphere_vertex(u0, v0, colored);
                    sphere_vertex(u1, v1, colored);
                    sphere_vertex(u1, v0, colored);
                    sphere_vertex(u0, v0, colored);
                    sphere_vertex(u0, v1, colored);
                    sphere_vertex(u1, v1, colored);
                }
            glEnd();
        }
}

/* An open cylinder of radius 1 along y from -1 to 1, outward normals, in
 * strips; patches around. */
static void tube(int id0, int patches, int per)
{
    int n = patches * per;
    for (int p = 0; p < patches; p++) {
        sc_id(id0 + p);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = p * per; i <= (p + 1) * per; i++) {
            double a = 2.0 * PI * i / n, x = cos(a), z = sin(a);
            glNormal3d(x, 0.0, z);
            glVertex3d(x, -1.0, z);
            glVertex3d(x, 1.0, z);
        }
        glEnd();
    }
}

/* A floor grid in the xz plane, [-s, s]^2, n x n cells, normal +y, in
 * patches of 8 x 8 cells. */
static void floor_grid(int id0, double s, int n)
{
    for (int pj = 0; pj < n / 8; pj++)
        for (int pi = 0; pi < n / 8; pi++) {
            sc_id(id0 + pj * (n / 8) + pi);
            glBegin(GL_TRIANGLES);
            for (int j = pj * 8; j < pj * 8 + 8; j++)
                for (int i = pi * 8; i < pi * 8 + 8; i++) {
                    double x0 = -s + 2.0 * s * i / n, x1 = -s + 2.0 * s * (i + 1) / n;
                    double z0 = -s + 2.0 * s * j / n, z1 = -s + 2.0 * s * (j + 1) / n;
                    glNormal3d(0, 1, 0);
                    glVertex3d(x0, 0, z0);
                    glVertex3d(x0, 0, z1);
                    glVertex3d(x1, 0, z1);
                    glVertex3d(x0, 0, z0);
                    glVertex3d(x1, 0, z1);
                    glVertex3d(x1, 0, z0);
                }
            glEnd();
        }
}

/* ---- scenes ------------------------------------------------------------------ */

/* Three lights (directional, positional with attenuation, a spotlight), a
 * shiny material, the infinite viewer. */
static void scene_sphere_three_lights(void)
{
    begin_scene();
    sc_light(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    sc_light(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.6f, 0.5f, 1);
    sc_light(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    sc_light(GL_LIGHT1, GL_POSITION, -3.0f, -1.0f, 0.0f, 1.0f);
    sc_light(GL_LIGHT1, GL_AMBIENT, 0.05f, 0.05f, 0.1f, 1);
    sc_light(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.8f, 1);
    sc_light(GL_LIGHT1, GL_SPECULAR, 0.3f, 0.3f, 0.6f, 1);
    sc_light1(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
    sc_light1(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    sc_light1(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.02f);
    sc_light(GL_LIGHT2, GL_POSITION, 2.0f, 2.0f, 1.0f, 1.0f);
    sc_light(GL_LIGHT2, GL_SPOT_DIRECTION, -2.0f, -2.0f, -6.0f, 0.0f);
    sc_light1(GL_LIGHT2, GL_SPOT_CUTOFF, 35.0f);
    sc_light1(GL_LIGHT2, GL_SPOT_EXPONENT, 40.0f);
    sc_light(GL_LIGHT2, GL_DIFFUSE, 0.7f, 0.3f, 0.2f, 1);
    sc_light(GL_LIGHT2, GL_SPECULAR, 0.5f, 0.5f, 0.2f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT1);
    sc_enable(GL_LIGHT2);
    const float amb[4] = {0.1f, 0.1f, 0.12f, 1};
    if (!id_pass)
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    sc_material(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.8f, 0.75f, 0.7f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 40.0f, 0, 0, 0);
    glTranslated(0.0, 0.0, -6.0);
    glRotated(20.0, 1.0, 0.0, 0.0);
    glScaled(1.9, 1.9, 1.9);
    sc_enable(GL_RESCALE_NORMAL);
    sphere(1, 8, 4, 6, 5, 0);
}

/* A directional light from the right and behind the sphere, a low
 * shininess: the vertices just past the light's terminator, which face the
 * viewer, have n . VP < 0 and n . h > 0 (see the top of the file). */
static void scene_backlit_sphere(void)
{
    begin_scene();
    sc_light(GL_LIGHT0, GL_POSITION, 1.0f, 0.3f, -0.5f, 0.0f);
    sc_light(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.5f, 1);
    sc_light(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.9f, 0.8f, 1);
    sc_enable(GL_LIGHT0);
    sc_material(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.5f, 0.6f, 0.7f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 2.0f, 0, 0, 0);
    glTranslated(0.0, 0.0, -6.0);
    glScaled(2.0, 2.0, 2.0);
    sc_enable(GL_RESCALE_NORMAL);
    sphere(1, 8, 4, 6, 5, 0);
}

/* A local viewer, two shiny spheres side by side (one occluding the other),
 * two lights; the second sphere's back material is never seen. */
static void scene_local_viewer(void)
{
    begin_scene();
    if (!id_pass)
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    sc_light(GL_LIGHT0, GL_POSITION, 1.5f, 2.0f, 2.0f, 1.0f);
    sc_light(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.9f, 0.8f, 1);
    sc_light(GL_LIGHT3, GL_POSITION, -1.0f, 0.3f, 1.0f, 0.0f);
    sc_light(GL_LIGHT3, GL_DIFFUSE, 0.3f, 0.4f, 0.5f, 1);
    sc_light(GL_LIGHT3, GL_SPECULAR, 0.4f, 0.5f, 0.6f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT3);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.6f, 0.3f, 0.2f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 80.0f, 0, 0, 0);
    sc_material(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.05f, 1);
    glPushMatrix();
    glTranslated(-0.8, 0.3, -5.0);
    sphere(1, 8, 4, 5, 5, 0);
    glPopMatrix();
    sc_material(GL_FRONT, GL_DIFFUSE, 0.2f, 0.5f, 0.3f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 25.0f, 0, 0, 0);
    glTranslated(1.0, -0.4, -6.5);
    glRotated(-30.0, 0.0, 1.0, 0.0);
    sphere(101, 8, 4, 5, 5, 0);
}

/* Two-sided lighting: an open tube seen from above shows its outside
 * (front faces) and, through the opening, its inside (back faces, lit with
 * the back material and the negated normal). */
static void scene_two_sided_tube(void)
{
    begin_scene();
    if (!id_pass)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    sc_light(GL_LIGHT0, GL_POSITION, 0.0f, 3.0f, 2.0f, 1.0f);
    sc_light(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.7f, 1);
    sc_light(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    sc_light1(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    sc_light(GL_LIGHT1, GL_POSITION, 0.3f, 0.2f, 1.0f, 0.0f);
    sc_light(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.4f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT1);
    sc_material(GL_FRONT, GL_AMBIENT, 0.3f, 0.15f, 0.05f, 1);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.1f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.3f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 30.0f, 0, 0, 0);
    sc_material(GL_BACK, GL_AMBIENT, 0.05f, 0.2f, 0.25f, 1);
    sc_material(GL_BACK, GL_DIFFUSE, 0.1f, 0.7f, 0.8f, 1);
    sc_material(GL_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    sc_material(GL_BACK, GL_SHININESS, 60.0f, 0, 0, 0);
    sc_material(GL_BACK, GL_EMISSION, 0.0f, 0.05f, 0.05f, 1);
    glTranslated(0.0, -0.2, -6.0);
    glRotated(35.0, 1.0, 0.0, 0.0);
    glRotated(10.0, 0.0, 0.0, 1.0);
    glScaled(1.6, 1.3, 1.6);
    sc_enable(GL_NORMALIZE);
    tube(1, 12, 4);
}

/* glColorMaterial: per-vertex colors as ambient and diffuse on one sphere;
 * as specular on another, whose emission changes by glMaterial between
 * glBegin and glEnd, vertex by vertex. */
static void scene_color_material(void)
{
    begin_scene();
    sc_light(GL_LIGHT0, GL_POSITION, 0.4f, 0.7f, 1.0f, 0.0f);
    sc_light(GL_LIGHT0, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    sc_light(GL_LIGHT1, GL_POSITION, -2.0f, -1.0f, 1.0f, 1.0f);
    sc_light(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.2f, 0.4f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 20.0f, 0, 0, 0);
    if (!id_pass)
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    sc_enable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslated(-1.1, 0.6, -6.0);
    glRotated(30.0, 0.0, 1.0, 0.0);
    sphere(1, 8, 4, 5, 5, 1);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    if (!id_pass)
        glColorMaterial(GL_FRONT, GL_SPECULAR);
    sc_enable(GL_COLOR_MATERIAL);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.3f, 0.4f, 0.6f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 30.0f, 0, 0, 0);
    glTranslated(1.1, -0.7, -6.5);
    const int U = 36, Vn = 18;
    sc_id(200);
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < Vn; j++)
        for (int i = 0; i < U; i++) {
            static const int corner[6][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {1, 1}};
            for (int c = 0; c < 6; c++) {
                double u = (double)(i + corner[c][0]) / U, v = (double)(j + corner[c][1]) / Vn;
                sc_material(GL_FRONT, GL_EMISSION, (float)(0.15 * v), 0.0f,
                            (float)(0.1 * (1.0 - v)), 1);
                sphere_vertex(u, v, 1);
            }
        }
    glEnd();
}

/* Normals under scaling: GL_NORMALIZE with a non-uniform scale,
 * GL_RESCALE_NORMAL with a uniform one, and neither (non-unit normals). */
static void scene_scaled_normals(void)
{
    begin_scene();
    sc_light(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    sc_light(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    sc_enable(GL_LIGHT0);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.45f, 0.5f, 0.55f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 24.0f, 0, 0, 0);
    glPushMatrix();
    glTranslated(-1.0, 0.8, -4.5);
    glRotated(25.0, 0.0, 0.0, 1.0);
    glScaled(1.3, 0.7, 1.0);
    sc_enable(GL_NORMALIZE);
    sphere(1, 8, 4, 4, 4, 0);
    glPopMatrix();
    glDisable(GL_NORMALIZE);
    glPushMatrix();
    glTranslated(1.0, 0.8, -4.5);
    glScaled(0.8, 0.8, 0.8);
    sc_enable(GL_RESCALE_NORMAL);
    sphere(101, 8, 4, 4, 4, 0);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);
    glTranslated(0.0, -1.0, -4.5);
    glScaled(0.75, 0.75, 0.75); /* normals of length 1/0.75 */
    sphere(201, 8, 4, 4, 4, 0);
}

/* Eight lights on a flat-shaded sphere drawn from arrays. */
static void scene_eight_lights_flat(void)
{
    begin_scene();
    glShadeModel(GL_FLAT);
    static const float col[8][3] = {{0.30f, 0.05f, 0.05f}, {0.05f, 0.30f, 0.05f},
                                    {0.05f, 0.05f, 0.30f}, {0.25f, 0.25f, 0.05f},
                                    {0.05f, 0.25f, 0.25f}, {0.25f, 0.05f, 0.25f},
                                    {0.15f, 0.15f, 0.15f}, {0.20f, 0.10f, 0.00f}};
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        double a = 2.0 * PI * i / 8.0;
        if (i % 2)
            sc_light(l, GL_POSITION, (float)(0.8 * cos(a)), (float)(0.8 * sin(a)), 1.0f, 0.0f);
        else
            sc_light(l, GL_POSITION, (float)(2.0 * cos(a)), (float)(2.0 * sin(a)), -1.0f, 1.0f);
        sc_light(l, GL_AMBIENT, 0.01f, 0.01f, 0.01f, 1);
        sc_light(l, GL_DIFFUSE, 0.6f * col[i][0], 0.6f * col[i][1], 0.6f * col[i][2], 1);
        sc_light(l, GL_SPECULAR, 0.5f * col[i][2], 0.5f * col[i][0], 0.5f * col[i][1], 1);
        if (i == 4) {
            sc_light(l, GL_SPOT_DIRECTION, -0.4f, 0.0f, -1.0f, 0);
            sc_light1(l, GL_SPOT_CUTOFF, 90.0f);
            sc_light1(l, GL_SPOT_EXPONENT, 2.0f);
        }
        if (i == 6)
            sc_light1(l, GL_QUADRATIC_ATTENUATION, 0.05f);
        sc_enable(l);
    }
    sc_material(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
    sc_material(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 20.0f, 0, 0, 0);
    enum { U = 14, VN = 9 };
    static GLfloat pos[(U + 1) * (VN + 1)][3], nrm[(U + 1) * (VN + 1)][3];
    static GLushort idx[U * VN * 6];
    for (int j = 0; j <= VN; j++)
        for (int i = 0; i <= U; i++) {
            double th = 2.0 * PI * i / U, ph = PI * ((double)j / VN - 0.5);
            float x = (float)(cos(ph) * cos(th)), y = (float)sin(ph), z = (float)(cos(ph) * sin(th));
            int k = j * (U + 1) + i;
            pos[k][0] = x;
            pos[k][1] = y;
            pos[k][2] = z;
            nrm[k][0] = x;
            nrm[k][1] = y;
            nrm[k][2] = z;
        }
    int n = 0;
    for (int j = 0; j < VN; j++)
        for (int i = 0; i < U; i++) {
            int a = j * (U + 1) + i, b = a + 1, c = a + U + 1, d = c + 1;
            /* the last vertex of each triangle is its provoking vertex */
            idx[n++] = (GLushort)a;
            idx[n++] = (GLushort)d;
            idx[n++] = (GLushort)b;
            idx[n++] = (GLushort)a;
            idx[n++] = (GLushort)c;
            idx[n++] = (GLushort)d;
        }
    glTranslated(0.0, 0.0, -5.0);
    glRotated(-20.0, 1.0, 0.0, 0.0);
    glScaled(1.8, 1.8, 1.8);
    sc_enable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    if (id_pass) { /* one id per triangle: flat colors change at every edge */
        for (int t = 0; t < n / 3; t++) {
            sc_id(1 + t);
            glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx + 3 * t);
        }
    } else {
        glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, idx);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* Spotlights and attenuation on a floor in perspective. */
static void scene_spot_floor(void)
{
    begin_scene();
    sc_light(GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, -4.0f, 1.0f);
    sc_light(GL_LIGHT0, GL_SPOT_DIRECTION, 0.3f, -1.0f, -0.5f, 0);
    sc_light1(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    sc_light1(GL_LIGHT0, GL_SPOT_EXPONENT, 40.0f);
    sc_light(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.8f, 0.5f, 1);
    sc_light(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    sc_light(GL_LIGHT1, GL_POSITION, 1.5f, 1.0f, -6.0f, 1.0f);
    sc_light(GL_LIGHT1, GL_SPOT_DIRECTION, -0.5f, -1.0f, 0.2f, 0);
    sc_light1(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
    sc_light1(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0f);
    sc_light1(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    sc_light1(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.2f);
    sc_light(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.6f, 1.0f, 1);
    sc_light(GL_LIGHT1, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT1);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
    sc_material(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
    sc_material(GL_FRONT, GL_SHININESS, 20.0f, 0, 0, 0);
    glTranslated(0.0, -1.0, -6.0);
    glRotated(8.0, 1.0, 0.0, 0.0);
    floor_grid(1, 4.0, 48);
}

/* Two-sided lighting with glPolygonMode(GL_BACK, GL_POINT): back-facing
 * triangles drawn as their vertices, big points a quarter pixel off the
 * pixel grid, far enough apart not to overlap.  Polygon mode applies after
 * lighting and facing (spec 3.5.4): the points take the back colors. */
static void scene_two_sided_points(void)
{
    begin_scene();
    if (!id_pass)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    sc_light(GL_LIGHT0, GL_POSITION, 0.2f, 0.4f, 1.0f, 0.0f);
    sc_light(GL_LIGHT1, GL_POSITION, 1.0f, -1.0f, 0.0f, 1.0f);
    sc_light(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.3f, 0.2f, 1);
    sc_enable(GL_LIGHT0);
    sc_enable(GL_LIGHT1);
    sc_material(GL_FRONT, GL_DIFFUSE, 0.9f, 0.6f, 0.2f, 1);
    sc_material(GL_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1);
    sc_material(GL_BACK, GL_AMBIENT, 0.1f, 0.3f, 0.2f, 1);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(6.0f);
    glTranslated(0.0, 0.0, -4.0);
    const int n = 8;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            sc_id(1 + j * n + i);
            /* vertices on window positions (24 + 26 i + 0.25, 24 + 26 j + 0.25):
             * at z = -4 the projection maps x to 128 + 64 x */
            double x0 = (24.0 + 26.0 * i + 0.25 - 128.0) / 64.0, x1 = x0 + 26.0 / 64.0;
            double y0 = (24.0 + 26.0 * j + 0.25 - 128.0) / 64.0, y1 = y0 + 26.0 / 64.0;
            if (i == n - 1 || j == n - 1)
                continue;
            glBegin(GL_TRIANGLES); /* clockwise: back faces */
            glNormal3d(0.3 * (x0 + 0.1), 0.2 * y0, -1.0);
            glVertex3d(x0, y0, 0.0);
            glNormal3d(0.3 * (x0 + 0.1), 0.2 * y1, -1.0);
            glVertex3d(x0, y1, 0.0);
            glNormal3d(0.3 * (x1 + 0.1), 0.2 * y0, -1.0);
            glVertex3d(x1, y0, 0.0);
            glEnd();
        }
}

static const struct {
    const char *name;
    void (*draw)(void);
} table[] = {
    {"sphere_three_lights", scene_sphere_three_lights},
    {"backlit_sphere", scene_backlit_sphere},
    {"local_viewer", scene_local_viewer},
    {"two_sided_tube", scene_two_sided_tube},
    {"color_material", scene_color_material},
    {"scaled_normals", scene_scaled_normals},
    {"eight_lights_flat", scene_eight_lights_flat},
    {"spot_floor", scene_spot_floor},
    {"two_sided_points", scene_two_sided_points},
};

const int lit_nscenes = (int)(sizeof table / sizeof table[0]);

const char *lit_scene_name(int i)
{
    return table[i].name;
}

int lit_render(int i, unsigned char *rgba, int idp)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c)
        return -1;
    unsigned char *buf = calloc((size_t)LIT_W * LIT_H, 4);
    if (!buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, LIT_W, LIT_H)) {
        free(buf);
        OSMesaDestroyContext(c);
        return -1;
    }
    id_pass = idp;
    table[i].draw();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, LIT_W, LIT_H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    int err = glGetError() != GL_NO_ERROR;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    free(buf);
    return err ? -1 : 0;
}
