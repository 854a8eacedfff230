/*
 * rt_rvertex.h - a vertex as the rasterizer sees it (struct hgl_rvertex),
 * for the raster tests that call the rasterizer directly.
 */
#ifndef RT_RVERTEX_H
#define RT_RVERTEX_H

#include <string.h>

#include "raster/raster.h"

/* Clip coordinates (x, y, z, w), the color rgba, every other varying 0. */
static inline void rt_rvertex_rgba(struct hgl_rvertex *v, double x, double y, double z, double w,
                                   const float rgba[4])
{
    memset(v, 0, sizeof *v);
    v->clip[0] = (float)x;
    v->clip[1] = (float)y;
    v->clip[2] = (float)z;
    v->clip[3] = (float)w;
    memcpy(v->attr, rgba, 4 * sizeof(float));
}

/* The same, white. */
static inline void rt_rvertex(struct hgl_rvertex *v, double x, double y, double z, double w)
{
    static const float white[4] = {1, 1, 1, 1};
    rt_rvertex_rgba(v, x, y, z, w, white);
}

#endif
