/*
 * rt_view.h - an OSMesa context on a buffer of its own, current, for the
 * raster tests that look at the framebuffer's internals (test_hiz,
 * test_deferred_clear): made with cmocka's asserts, freed unbound.
 */
#ifndef RT_VIEW_H
#define RT_VIEW_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>

struct rt_view {
    OSMesaContext c;
    unsigned char *buf;
};

/* An RGBA context with a 24-bit depth buffer, an 8-bit stencil buffer and
 * accum_bits of accumulation buffer, current on a w x h buffer of its own. */
static inline struct rt_view rt_view_make(int accum_bits, int w, int h)
{
    struct rt_view v;
    v.c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum_bits, NULL);
    assert_non_null(v.c);
    v.buf = calloc((size_t)w * (size_t)h, 4);
    assert_non_null(v.buf);
    assert_true(OSMesaMakeCurrent(v.c, v.buf, GL_UNSIGNED_BYTE, w, h));
    return v;
}

static inline void rt_view_free(struct rt_view *v)
{
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(v->c);
    free(v->buf);
}

#endif
