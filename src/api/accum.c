/*
 * The accumulation buffer (GL 1.1 spec 4.2.4): glAccum, glClearAccum and
 * its part of glClear.
 *
 * OSMesa contexts created with accumulation bits get one: RGBA, a float a
 * channel (reported as 16 bits, the precision GL programs ask for; floats
 * hold more), allocated at first use and reallocated with the window.
 * Every operation covers the window, or the scissor box when the scissor
 * test is on; GL_RETURN writes the color buffer through the color mask
 * only (no other fragment operation applies to it).
 */
#include "api/api.h"
#include "api/dlist.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The buffer, sized to the window; NULL (and GL_OUT_OF_MEMORY) when it
 * cannot be allocated. */
static float *accum_buffer(struct hgl_context *ctx)
{
    const struct hgl_framebuffer *fb = &ctx->fb;
    if (ctx->accum && ctx->accum_w == fb->width && ctx->accum_h == fb->height)
        return ctx->accum;
    free(ctx->accum);
    ctx->accum = calloc((size_t)fb->width * (size_t)fb->height * 4, sizeof *ctx->accum);
    ctx->accum_w = ctx->accum ? fb->width : 0;
    ctx->accum_h = ctx->accum ? fb->height : 0;
    if (!ctx->accum)
        hgl_error(ctx, GL_OUT_OF_MEMORY);
    return ctx->accum;
}

bool hgl_has_accum(const struct hgl_context *ctx)
{
    return ctx->accum_bits_requested > 0;
}

void hgl_clear_accum(struct hgl_context *ctx, struct hgl_rect r)
{
    if (!hgl_has_accum(ctx) || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    float *a = accum_buffer(ctx);
    if (!a)
        return;
    for (int y = r.y0; y < r.y1; y++)
        for (int x = r.x0; x < r.x1; x++)
            memcpy(a + ((size_t)y * (size_t)ctx->accum_w + (size_t)x) * 4, ctx->accum_clear,
                   sizeof ctx->accum_clear);
}

static float clamp_signed(float v)
{
    return v > -1.0f ? (v < 1.0f ? v : 1.0f) : -1.0f; /* NaN -> -1 */
}

GLAPI void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ffff, glClearAccum, red, green, blue, alpha);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    ctx->accum_clear[0] = clamp_signed(red);
    ctx->accum_clear[1] = clamp_signed(green);
    ctx->accum_clear[2] = clamp_signed(blue);
    ctx->accum_clear[3] = clamp_signed(alpha);
}

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ef, glAccum, op, value);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD,
              GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(!hgl_has_accum(ctx), GL_INVALID_OPERATION, HGL_NOTHING);
    struct hgl_framebuffer *fb = &ctx->fb;
    struct hgl_rect r = hgl_clear_rect(ctx);
    if (!fb->color || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    hgl_resolve(ctx, HGL_PEND_COLOR);
    float *a = accum_buffer(ctx);
    if (!a)
        return;
    if (op == GL_RETURN)
        ctx->color_unflushed = true;
    for (int y = r.y0; y < r.y1; y++)
        for (int x = r.x0; x < r.x1; x++) {
            size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
            float *p = a + i * 4;
            uint8_t *c = fb->color + i * 4;
            for (int k = 0; k < 4; k++) {
                switch (op) {
                case GL_ACCUM: p[k] += value * (c[k] / 255.0f); break;
                case GL_LOAD: p[k] = value * (c[k] / 255.0f); break;
                case GL_ADD: p[k] += value; break;
                case GL_MULT: p[k] *= value; break;
                default: { /* GL_RETURN */
                    if (!ctx->color_mask[k] || (k == 3 && fb->no_alpha) ||
                        ctx->draw_buffer == GL_NONE)
                        break;
                    double v = (double)value * p[k];
                    v = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; /* NaN -> 0 */
                    c[k] = (uint8_t)floor(v * 255.0 + 0.5);
                    break;
                }
                }
            }
        }
}
