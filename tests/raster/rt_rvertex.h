/*
 * rt_rvertex.h - a vertex as the rasterizer sees it (struct hgl_rvertex),
 * and a raster state for a viewport, for the raster tests that call the
 * rasterizer directly.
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

/* The raster state of viewport (vx, vy, vw, vh) on an fw x fh framebuffer:
 * the viewport folded into sx, sy, ox, oy, depth range [0, 1], the clip
 * rectangle the viewport's part of the framebuffer, counter-clockwise
 * front faces, GL_LESS with depth writes (the depth test itself off), all
 * color channels; everything else zero. */
static inline struct hgl_raster_state rt_viewport_state(int vx, int vy, int vw, int vh, int fw,
                                                        int fh)
{
    struct hgl_raster_state st;
    memset(&st, 0, sizeof st);
    st.sx = vw * 0.5;
    st.sy = vh * 0.5;
    st.ox = vx + vw * 0.5;
    st.oy = vy + vh * 0.5;
    st.depth_scale = 0.5;
    st.depth_offset = 0.5;
    st.clip = (struct hgl_rect){vx < 0 ? 0 : vx, vy < 0 ? 0 : vy, vx + vw > fw ? fw : vx + vw,
                                vy + vh > fh ? fh : vy + vh};
    st.front_is_ccw = true;
    st.depth_func = HGL_DEPTH_LESS;
    st.depth_write = true;
    st.color_mask = 15;
    return st;
}

#endif
