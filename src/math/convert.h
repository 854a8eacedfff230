/*
 * Numeric conversions with GL's saturating behaviour made explicit, so that
 * no out-of-range conversion (undefined in C) can happen.
 */
#ifndef HGL_MATH_CONVERT_H
#define HGL_MATH_CONVERT_H

#include <float.h>
#include <math.h>
#include <stdbool.h>

/* Are the four finite?  x - x is +0 for a finite x and NaN for an infinity
 * or a NaN, so the sum is 0 exactly when all four are finite (cheaper than
 * four isfinite on the way of every vertex). */
static inline bool hgl_finite4f(const float c[4])
{
    return (c[0] - c[0]) + (c[1] - c[1]) + (c[2] - c[2]) + (c[3] - c[3]) == 0.0f;
}

/* double to float; values beyond the float range become +-infinity. */
static inline float hgl_to_float(double d)
{
    if (d > FLT_MAX)
        return INFINITY;
    if (d < -FLT_MAX)
        return -INFINITY;
    return (float)d;
}

/* floor() of a double as an int in a safe range: -1e9 below it and for
 * NaN, 1e9 above it (the texture filters' texel indices). */
static inline int hgl_ifloor(double v)
{
    if (!(v > -1e9))
        return -1000000000;
    if (v > 1e9)
        return 1000000000;
    return (int)floor(v);
}

/* double to the nearest GLint-sized integer, saturating; NaN gives 0. */
static inline int hgl_round_to_int(double d)
{
    if (!(d == d))
        return 0;
    if (d >= 2147483647.0)
        return 2147483647;
    if (d <= -2147483648.0)
        return -2147483647 - 1;
    return (int)(d < 0 ? d - 0.5 : d + 0.5);
}

/* GL's linear map between integer and floating-point colors (spec 2.13.1,
 * 6.1.2): [-2^31, 2^31 - 1] onto [-1, 1] and back, the way back rounded
 * half away from zero and saturating. */
static inline double hgl_int_to_color(int c)
{
    return (2.0 * c + 1.0) / 4294967295.0;
}

static inline int hgl_color_to_int(double c)
{
    return hgl_round_to_int((c * 4294967295.0 - 1.0) / 2.0);
}

#endif
