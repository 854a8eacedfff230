/*
 * 4x4 matrices for the transform stage (GL 1.1 spec, section 2.10.2).
 *
 * Matrices are column-major arrays of 16 doubles, as glLoadMatrixd takes
 * them: element (row r, column c) is m[c*4 + r].  hgl keeps its matrix
 * stacks in double so that a chain of glRotate/glTranslate calls loses far
 * less than GL's float minimum; vertices are transformed by the product in
 * double and rounded once to float clip coordinates.
 *
 * These functions know nothing of GL state or errors: the API layer
 * validates arguments first (e.g. glFrustum's near > 0).
 */
#ifndef HGL_MATH_MATRIX_H
#define HGL_MATH_MATRIX_H

#include <stdbool.h>

void hgl_mat_identity(double m[16]);
/* out = a * b (out may alias a or b). */
void hgl_mat_mul(double out[16], const double a[16], const double b[16]);
void hgl_mat_translate(double out[16], double x, double y, double z);
void hgl_mat_scale(double out[16], double x, double y, double z);
/* Rotation by angle_deg about (x, y, z), normalised here; a zero axis
 * gives the identity. */
void hgl_mat_rotate(double out[16], double angle_deg, double x, double y, double z);
void hgl_mat_ortho(double out[16], double l, double r, double b, double t, double n, double f);
void hgl_mat_frustum(double out[16], double l, double r, double b, double t, double n, double f);
/* out = m^-1; returns false (out untouched) when m is singular. */
bool hgl_mat_invert(double out[16], const double m[16]);
/* out = m * (x, y, z, w) (inline: it runs for every vertex; out may be in). */
static inline void hgl_mat_transform(const double m[16], const double in[4], double out[4])
{
    double t[4];
    for (int r = 0; r < 4; r++)
        t[r] = m[0 * 4 + r] * in[0] + m[1 * 4 + r] * in[1] + m[2 * 4 + r] * in[2] +
               m[3 * 4 + r] * in[3];
    for (int r = 0; r < 4; r++)
        out[r] = t[r];
}

#endif
