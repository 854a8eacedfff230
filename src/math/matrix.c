/*
 * 4x4 matrix arithmetic in double, column-major (see matrix.h).
 * The matrices are those of the GL 1.1 specification, section 2.10.2.
 */
#include "matrix.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define M(m, r, c) ((m)[(c)*4 + (r)])

void hgl_mat_identity(double m[16])
{
    memset(m, 0, 16 * sizeof m[0]);
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

void hgl_mat_mul(double out[16], const double a[16], const double b[16])
{
    double t[16];
    for (int c = 0; c < 4; c++) {
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += M(a, r, k) * M(b, k, c);
            M(t, r, c) = s;
        }
    }
    memcpy(out, t, sizeof t);
}

void hgl_mat_translate(double out[16], double x, double y, double z)
{
    hgl_mat_identity(out);
    M(out, 0, 3) = x;
    M(out, 1, 3) = y;
    M(out, 2, 3) = z;
}

void hgl_mat_scale(double out[16], double x, double y, double z)
{
    hgl_mat_identity(out);
    M(out, 0, 0) = x;
    M(out, 1, 1) = y;
    M(out, 2, 2) = z;
}

/* R = u u^T + cos(a) (I - u u^T) + sin(a) S, with u the unit axis and S its
 * cross-product matrix (GL 1.1 spec, 2.10.2). Exact angles of a quarter turn
 * give exact 0 and 1 entries, so glRotate(90, ...) chains stay exact. */
void hgl_mat_rotate(double out[16], double angle_deg, double x, double y, double z)
{
    hgl_mat_identity(out);
    double len = sqrt(x * x + y * y + z * z);
    if (!(len > 0.0) || !isfinite(len))
        return;
    x /= len;
    y /= len;
    z /= len;

    double turns = fmod(angle_deg, 360.0) / 90.0;
    double s, c;
    if (turns == floor(turns)) {
        static const double qs[4] = {0, 1, 0, -1}, qc[4] = {1, 0, -1, 0};
        int q = ((int)turns % 4 + 4) % 4;
        s = qs[q];
        c = qc[q];
    } else {
        /* sin and cos of the angle reduced to (-360, 360): exact, and it
         * keeps huge angles (30 + 360 * 10^12 degrees) accurate */
        double a = fmod(angle_deg, 360.0) * (3.14159265358979323846 / 180.0);
        s = sin(a);
        c = cos(a);
    }
    double ic = 1.0 - c;

    M(out, 0, 0) = x * x * ic + c;
    M(out, 0, 1) = x * y * ic - z * s;
    M(out, 0, 2) = x * z * ic + y * s;
    M(out, 1, 0) = y * x * ic + z * s;
    M(out, 1, 1) = y * y * ic + c;
    M(out, 1, 2) = y * z * ic - x * s;
    M(out, 2, 0) = x * z * ic - y * s;
    M(out, 2, 1) = y * z * ic + x * s;
    M(out, 2, 2) = z * z * ic + c;
}

void hgl_mat_ortho(double out[16], double l, double r, double b, double t, double n, double f)
{
    hgl_mat_identity(out);
    M(out, 0, 0) = 2.0 / (r - l);
    M(out, 1, 1) = 2.0 / (t - b);
    M(out, 2, 2) = -2.0 / (f - n);
    M(out, 0, 3) = -(r + l) / (r - l);
    M(out, 1, 3) = -(t + b) / (t - b);
    M(out, 2, 3) = -(f + n) / (f - n);
}

void hgl_mat_frustum(double out[16], double l, double r, double b, double t, double n, double f)
{
    memset(out, 0, 16 * sizeof out[0]);
    M(out, 0, 0) = 2.0 * n / (r - l);
    M(out, 0, 2) = (r + l) / (r - l);
    M(out, 1, 1) = 2.0 * n / (t - b);
    M(out, 1, 2) = (t + b) / (t - b);
    M(out, 2, 2) = -(f + n) / (f - n);
    M(out, 2, 3) = -2.0 * f * n / (f - n);
    M(out, 3, 2) = -1.0;
}

/* The inverse by Gauss-Jordan elimination with partial pivoting, in
 * double, on the matrix with each row scaled by a power of two to a largest
 * entry in [1/2, 1) (exact, so exact inverses such as a translation's stay
 * exact, and badly scaled matrices like glScale(2^-70, 2^70, 1) invert).
 * Singular means a zero row, or a pivot no larger than the elimination's
 * rounding noise, 16 ulps: an exactly singular matrix leaves a pivot of
 * that size, not 0.  Non-finite input, or output, is refused. */
bool hgl_mat_invert(double out[16], const double m[16])
{
    double a[4][8];
    int shift[4];
    for (int r = 0; r < 4; r++) {
        double big = 0.0;
        for (int c = 0; c < 4; c++) {
            if (!isfinite(M(m, r, c)))
                return false;
            big = fabs(M(m, r, c)) > big ? fabs(M(m, r, c)) : big;
        }
        if (big == 0.0)
            return false;
        frexp(big, &shift[r]);
        for (int c = 0; c < 4; c++) {
            a[r][c] = ldexp(M(m, r, c), -shift[r]);
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    }
    const double tiny = 16.0 * DBL_EPSILON;
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        double p = a[piv][col];
        if (!(fabs(p) > tiny))
            return false;
        if (piv != col)
            for (int c = 0; c < 8; c++) {
                double t = a[col][c];
                a[col][c] = a[piv][c];
                a[piv][c] = t;
            }
        for (int c = 0; c < 8; c++)
            a[col][c] /= p;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0.0)
                continue;
            double f = a[r][col];
            for (int c = 0; c < 8; c++)
                a[r][c] -= f * a[col][c];
        }
    }
    /* (D m)^-1 = m^-1 D^-1, so m^-1 = (D m)^-1 D: column c times 2^-shift[c]. */
    double inv[16];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            M(inv, r, c) = ldexp(a[r][c + 4], -shift[c]);
            if (!isfinite(M(inv, r, c)))
                return false;
        }
    memcpy(out, inv, sizeof inv);
    return true;
}
