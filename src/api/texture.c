/*
 * Texture objects and images (GL 1.1 spec 3.8.1-3.8.4, 3.8.11, 6.1.4, with
 * GL 1.2's BGR/BGRA client formats, LOD clamps and base/max level, GL 1.2's
 * GL_CLAMP_TO_EDGE and GL 1.4's GL_MIRRORED_REPEAT):
 * glGenTextures, glBindTexture, glDeleteTextures, glIsTexture,
 * glAreTexturesResident, glPrioritizeTextures, glTexImage1D/2D (and their
 * proxies), glTexSubImage1D/2D, glCopyTexImage1D/2D, glCopyTexSubImage1D/2D,
 * glGetTexImage, glTexParameter*, glGetTexParameter*, glGetTexLevelParameter*.
 *
 * Images are stored as RGBA8 with the base format's components expanded
 * (fragment/texture.h); whatever the sized internal format asks for, hgl
 * keeps 8 bits a component and reports that in the *_SIZE queries, as the
 * spec lets it.  Image sizes must be 2^n + 2*border (GL 1.x has no
 * non-power-of-two textures).
 */
#include "api/api.h"
#include "api/dlist.h"
#include "api/pixels.h"
#include "math/convert.h"

#include <stdlib.h>
#include <string.h>

#define MAX_TEXTURE_SIZE (1 << (HGL_MAX_TEXTURE_LEVELS - 1))

/* --- texture objects ------------------------------------------------------ */

void hgl_texture_init(struct hgl_texture *t, GLuint name, GLenum target)
{
    memset(t, 0, sizeof *t);
    t->name = name;
    t->target = target;
    t->min_filter = GL_NEAREST_MIPMAP_LINEAR;
    t->mag_filter = GL_LINEAR;
    t->wrap_s = t->wrap_t = GL_REPEAT;
    t->min_lod = -1000.0f;
    t->max_lod = 1000.0f;
    t->max_level = 1000;
    t->priority = 1.0f;
}

void hgl_texture_free_images(struct hgl_texture *t)
{
    for (int i = 0; i < HGL_MAX_TEXTURE_LEVELS; i++) {
        free(t->level[i].texels);
        t->level[i].texels = NULL;
        t->level[i].defined = false;
    }
}

/* Open addressing on the name, linear probing; deleted slots are rebuilt
 * away, so a probe stops at the first empty slot. */
static size_t slot_of(const struct hgl_context *ctx, GLuint name)
{
    size_t mask = ctx->texture_slot_count - 1;
    size_t i = (name * 2654435761u) & mask;
    while (ctx->texture_slots[i] && ctx->texture_slots[i]->name != name)
        i = (i + 1) & mask;
    return i;
}

static struct hgl_texture *lookup(const struct hgl_context *ctx, GLuint name)
{
    if (name == 0 || ctx->texture_count == 0)
        return NULL;
    return ctx->texture_slots[slot_of(ctx, name)];
}

static bool grow_table(struct hgl_context *ctx)
{
    size_t n = ctx->texture_slot_count ? ctx->texture_slot_count * 2 : 64;
    struct hgl_texture **old = ctx->texture_slots;
    size_t oldn = ctx->texture_slot_count;
    struct hgl_texture **slots = calloc(n, sizeof *slots);
    if (!slots)
        return false;
    ctx->texture_slots = slots;
    ctx->texture_slot_count = n;
    for (size_t i = 0; i < oldn; i++)
        if (old[i])
            slots[slot_of(ctx, old[i]->name)] = old[i];
    free(old);
    return true;
}

/* A new (not yet bound) object with this name; NULL when out of memory. */
static struct hgl_texture *insert(struct hgl_context *ctx, GLuint name)
{
    if ((ctx->texture_count + 1) * 2 > ctx->texture_slot_count && !grow_table(ctx))
        return NULL;
    struct hgl_texture *t = malloc(sizeof *t);
    if (!t)
        return NULL;
    hgl_texture_init(t, name, 0);
    ctx->texture_slots[slot_of(ctx, name)] = t;
    ctx->texture_count++;
    return t;
}

static void remove_name(struct hgl_context *ctx, GLuint name)
{
    size_t mask = ctx->texture_slot_count - 1, i = slot_of(ctx, name);
    struct hgl_texture *t = ctx->texture_slots[i];
    if (!t)
        return;
    hgl_texture_free_images(t);
    free(t);
    ctx->texture_slots[i] = NULL;
    ctx->texture_count--;
    /* Re-insert the rest of the probe run so lookups stay correct. */
    for (size_t j = (i + 1) & mask; ctx->texture_slots[j]; j = (j + 1) & mask) {
        struct hgl_texture *m = ctx->texture_slots[j];
        ctx->texture_slots[j] = NULL;
        ctx->texture_slots[slot_of(ctx, m->name)] = m;
    }
}

struct hgl_texture *hgl_texture_by_name(struct hgl_context *ctx, int target_index, GLuint name)
{
    if (name == 0)
        return &ctx->default_texture[target_index];
    struct hgl_texture *t = lookup(ctx, name);
    GLenum target = target_index ? GL_TEXTURE_2D : GL_TEXTURE_1D;
    return t && t->target == target ? t : NULL;
}

void hgl_textures_fini(struct hgl_context *ctx)
{
    for (size_t i = 0; i < ctx->texture_slot_count; i++)
        if (ctx->texture_slots[i]) {
            hgl_texture_free_images(ctx->texture_slots[i]);
            free(ctx->texture_slots[i]);
        }
    free(ctx->texture_slots);
    ctx->texture_slots = NULL;
    ctx->texture_slot_count = ctx->texture_count = 0;
}

static int target_index(GLenum target)
{
    return target == GL_TEXTURE_1D ? 0 : target == GL_TEXTURE_2D ? 1 : -1;
}

GLAPI void GLAPIENTRY glGenTextures(GLsizei n, GLuint *textures)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(n < 0, GL_INVALID_VALUE, HGL_NOTHING);
    for (GLsizei i = 0; i < n; i++) {
        GLuint name = ctx->next_texture_name;
        while (name == 0 || lookup(ctx, name))
            name++;
        /* Generated names are reserved as objects that are not bound yet. */
        if (!insert(ctx, name)) {
            hgl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        ctx->next_texture_name = name + 1;
        textures[i] = name;
    }
}

GLAPI void GLAPIENTRY glBindTexture(GLenum target, GLuint texture)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(ee, glBindTexture, target, texture);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    int ti = target_index(target);
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, HGL_NOTHING);
    struct hgl_texture *t;
    if (texture == 0) {
        t = &ctx->default_texture[ti];
    } else {
        t = lookup(ctx, texture);
        if (!t && !(t = insert(ctx, texture))) {
            hgl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        HGL_CHECK(t->target != 0 && t->target != target, GL_INVALID_OPERATION, HGL_NOTHING);
        t->target = target;
    }
    ctx->bound_texture[ti] = t;
}

GLAPI void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint *textures)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(n < 0, GL_INVALID_VALUE, HGL_NOTHING);
    for (GLsizei i = 0; i < n; i++) {
        struct hgl_texture *t = lookup(ctx, textures[i]);
        if (!t)
            continue; /* 0 and unused names are silently ignored */
        for (int k = 0; k < 2; k++)
            if (ctx->bound_texture[k] == t)
                ctx->bound_texture[k] = &ctx->default_texture[k];
        remove_name(ctx, textures[i]);
    }
}

GLAPI GLboolean GLAPIENTRY glIsTexture(GLuint texture)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(GL_FALSE);
    struct hgl_texture *t = lookup(ctx, texture);
    return t && t->target != 0 ? GL_TRUE : GL_FALSE;
}

GLAPI GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint *textures,
                                                 GLboolean *residences)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(GL_FALSE);
    HGL_CHECK(n < 0, GL_INVALID_VALUE, GL_FALSE);
    for (GLsizei i = 0; i < n; i++) {
        struct hgl_texture *t = lookup(ctx, textures[i]);
        HGL_CHECK(!t || t->target == 0, GL_INVALID_VALUE, GL_FALSE);
    }
    /* Every texture lives in the memory hgl renders from: all resident, in
     * which case the spec leaves `residences` untouched. */
    (void)residences;
    return GL_TRUE;
}

GLAPI void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint *textures,
                                           const GLclampf *priorities)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_prioritize(ctx, n, textures, priorities);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    HGL_CHECK(n < 0, GL_INVALID_VALUE, HGL_NOTHING);
    for (GLsizei i = 0; i < n; i++) {
        struct hgl_texture *t = lookup(ctx, textures[i]);
        if (t && t->target != 0) {
            float p = priorities[i];
            t->priority = p > 0.0f ? (p < 1.0f ? p : 1.0f) : 0.0f;
        }
    }
}

/* --- images ----------------------------------------------------------------- */

/* The base format of an internal format (spec table 3.15/3.16), or -1. */
static int base_format(GLint internal)
{
    switch (internal) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
        return HGL_BASE_ALPHA;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12:
    case GL_LUMINANCE16:
        return HGL_BASE_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8: case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
        return HGL_BASE_LUMINANCE_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12:
    case GL_INTENSITY16:
        return HGL_BASE_INTENSITY;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8:
    case GL_RGB10: case GL_RGB12: case GL_RGB16:
        return HGL_BASE_RGB;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8:
    case GL_RGB10_A2: case GL_RGBA12: case GL_RGBA16:
        return HGL_BASE_RGBA;
    default:
        return -1;
    }
}

static uint8_t unorm8(float v)
{
    return (uint8_t)(v * 255.0f + 0.5f); /* v in [0, 1] */
}

/* RGBA in [0, 1] to the stored texel of base format `base`. */
static void store_texel(enum hgl_base_format base, const float c[4], uint8_t *t)
{
    switch (base) {
    case HGL_BASE_ALPHA: t[0] = t[1] = t[2] = 0; t[3] = unorm8(c[3]); break;
    case HGL_BASE_LUMINANCE: t[0] = t[1] = t[2] = unorm8(c[0]); t[3] = 255; break;
    case HGL_BASE_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = unorm8(c[0]); t[3] = unorm8(c[3]); break;
    case HGL_BASE_INTENSITY: t[0] = t[1] = t[2] = t[3] = unorm8(c[0]); break;
    case HGL_BASE_RGB: t[0] = unorm8(c[0]); t[1] = unorm8(c[1]); t[2] = unorm8(c[2]); t[3] = 255; break;
    case HGL_BASE_RGBA:
        for (int k = 0; k < 4; k++)
            t[k] = unorm8(c[k]);
        break;
    }
}

/* The RGBA view of a stored texel that glGetTexImage returns (spec table
 * 6.1: missing colors 0, missing alpha 1). */
static void texel_view(enum hgl_base_format base, const uint8_t *t, uint8_t out[4])
{
    out[0] = t[0];
    out[1] = out[2] = 0;
    out[3] = 255;
    switch (base) {
    case HGL_BASE_ALPHA: out[0] = 0; out[3] = t[3]; break;
    case HGL_BASE_LUMINANCE: case HGL_BASE_INTENSITY: break;
    case HGL_BASE_LUMINANCE_ALPHA: out[3] = t[3]; break;
    case HGL_BASE_RGB: out[1] = t[1]; out[2] = t[2]; break;
    case HGL_BASE_RGBA: out[1] = t[1]; out[2] = t[2]; out[3] = t[3]; break;
    }
}

static bool is_pow2_plus_border(GLsizei size, GLint border)
{
    GLsizei n = size - 2 * border;
    return n >= 1 && (n & (n - 1)) == 0;
}

/* Validation shared by glTexImage1D/2D and glCopyTexImage1D/2D; records the
 * error and returns false.  dims: 1 or 2. */
static bool check_image(struct hgl_context *ctx, int dims, GLint level, GLint internal,
                        GLsizei width, GLsizei height, GLint border, bool copy)
{
    if (level < 0 || level >= HGL_MAX_TEXTURE_LEVELS || border < 0 || border > 1 ||
        base_format(internal) < 0 || (copy && internal >= 1 && internal <= 4) ||
        !is_pow2_plus_border(width, border) ||
        (dims == 2 && !is_pow2_plus_border(height, border))) {
        hgl_error(ctx, GL_INVALID_VALUE);
        return false;
    }
    return true;
}

static bool fits(int level, GLsizei width, GLsizei height, GLint border, int dims)
{
    /* The level-0 size this image implies must fit GL_MAX_TEXTURE_SIZE. */
    int64_t w = (int64_t)(width - 2 * border) << level;
    int64_t h = dims == 1 ? 1 : (int64_t)(height - 2 * border) << level; /* 1D: no height border */
    return w <= MAX_TEXTURE_SIZE && (dims == 1 || h <= MAX_TEXTURE_SIZE);
}

/* Replace level `level` of t with an image of the given size; texels are
 * allocated (zeroed) unless the target is a proxy. Returns the level, or
 * NULL with GL_OUT_OF_MEMORY recorded. */
static struct hgl_texture_level *define_level(struct hgl_context *ctx, struct hgl_texture *t,
                                              int dims, bool proxy, int level, GLint internal,
                                              int w, int h, int border)
{
    struct hgl_texture_level *l = &t->level[level];
    uint8_t *texels = NULL;
    if (!proxy) {
        /* 1D images have a border at both ends only. */
        size_t n = (size_t)(w + 2 * border) * (size_t)(dims == 1 ? 1 : h + 2 * border);
        texels = calloc(n, 4);
        if (!texels) {
            hgl_error(ctx, GL_OUT_OF_MEMORY);
            return NULL;
        }
    }
    free(l->texels);
    l->texels = texels;
    l->defined = true;
    l->width = w;
    l->height = h;
    l->border = border;
    l->internal_format = internal;
    l->base = (enum hgl_base_format)base_format(internal);
    return l;
}

/* Row stride in texels of a level (the border included). */
static size_t level_stride(const struct hgl_texture_level *l)
{
    return (size_t)(l->width + 2 * l->border);
}

/* Copy client pixels into the rectangle (x0, y0) .. of a level; x0, y0 in
 * the level's coordinates with the border at -border. */
static bool upload(struct hgl_context *ctx, struct hgl_texture_level *l, int dims, int x0, int y0,
                   int w, int h, GLenum format, GLenum type, const void *pixels)
{
    if (!pixels || w == 0 || h == 0)
        return true;
    float *rgba = malloc((size_t)w * (size_t)h * 4 * sizeof *rgba);
    if (!rgba) {
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        return false;
    }
    if (!hgl_unpack_color(ctx, format, type, w, h, pixels, rgba)) {
        free(rgba);
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        return false;
    }
    int yb = dims == 1 ? 0 : l->border;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            size_t at = ((size_t)(y0 + j + yb) * level_stride(l) + (size_t)(x0 + i + l->border)) * 4;
            store_texel(l->base, rgba + ((size_t)j * (size_t)w + (size_t)i) * 4, l->texels + at);
        }
    free(rgba);
    return true;
}

static bool check_client_format(struct hgl_context *ctx, GLenum format, GLenum type)
{
    /* color indices (also as GL_BITMAP) become colors through the pixel maps */
    bool ok = format == GL_COLOR_INDEX
                  ? type == GL_BITMAP || hgl_pixel_type_size(type) != 0
                  : hgl_color_format_components(format) != 0 && hgl_pixel_type_size(type) != 0;
    if (!ok)
        hgl_error(ctx, GL_INVALID_ENUM);
    return ok;
}

static void tex_image(struct hgl_context *ctx, int dims, GLenum target, GLint level,
                      GLint internal, GLsizei width, GLsizei height, GLint border, GLenum format,
                      GLenum type, const GLvoid *pixels)
{
    GLenum real = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    GLenum proxyt = dims == 1 ? GL_PROXY_TEXTURE_1D : GL_PROXY_TEXTURE_2D;
    HGL_CHECK(target != real && target != proxyt, GL_INVALID_ENUM, HGL_NOTHING);
    if (!check_client_format(ctx, format, type) ||
        !check_image(ctx, dims, level, internal, width, height, border, false))
        return;
    bool proxy = target == proxyt;
    struct hgl_texture *t = proxy ? &ctx->proxy_texture[dims - 1] : ctx->bound_texture[dims - 1];
    int w = width - 2 * border, h = dims == 1 ? 1 : height - 2 * border;
    if (!fits(level, width, dims == 1 ? 1 : height, border, dims)) {
        if (proxy) { /* a proxy that does not fit reads back as all zero */
            memset(&t->level[level], 0, sizeof t->level[level]);
            return;
        }
        hgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct hgl_texture_level *l = define_level(ctx, t, dims, proxy, level, internal, w, h, border);
    if (l && !proxy)
        upload(ctx, l, dims, -border, dims == 1 ? 0 : -border, width, dims == 1 ? 1 : height,
               format, type, pixels);
}

GLAPI void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat,
                                   GLsizei width, GLint border, GLenum format, GLenum type,
                                   const GLvoid *pixels)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving && target != GL_PROXY_TEXTURE_1D) { /* proxies are never compiled */
        hgl_dl_save_tex_image(ctx, 1, target, level, internalFormat, width, 1, border, format, type,
                              pixels);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_image(ctx, 1, target, level, internalFormat, width, 1, border, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat,
                                   GLsizei width, GLsizei height, GLint border, GLenum format,
                                   GLenum type, const GLvoid *pixels)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving && target != GL_PROXY_TEXTURE_2D) {
        hgl_dl_save_tex_image(ctx, 2, target, level, internalFormat, width, height, border, format,
                              type, pixels);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_image(ctx, 2, target, level, internalFormat, width, height, border, format, type,
              pixels);
}

/* The defined level for glTexSubImage/glCopyTexSubImage/glGetTexImage, or
 * NULL with the error recorded. */
static struct hgl_texture_level *existing_level(struct hgl_context *ctx, int dims, GLenum target,
                                                GLint level)
{
    GLenum real = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    if (target != real) {
        hgl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    if (level < 0 || level >= HGL_MAX_TEXTURE_LEVELS) {
        hgl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    struct hgl_texture_level *l = &ctx->bound_texture[dims - 1]->level[level];
    if (!l->defined || !l->texels) {
        hgl_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    return l;
}

/* Sub-rectangle bounds of spec 3.8.2: -b <= x, x + w <= width + b. */
static bool sub_in_range(const struct hgl_texture_level *l, int dims, GLint x, GLint y, GLsizei w,
                         GLsizei h)
{
    int b = l->border, yb = dims == 1 ? 0 : b;
    return w >= 0 && h >= 0 && x >= -b && (int64_t)x + w <= (int64_t)l->width + b &&
           y >= -yb && (int64_t)y + h <= (int64_t)l->height + yb;
}

static void tex_sub_image(struct hgl_context *ctx, int dims, GLenum target, GLint level, GLint x,
                          GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,
                          const GLvoid *pixels)
{
    struct hgl_texture_level *l = existing_level(ctx, dims, target, level);
    if (!l || !check_client_format(ctx, format, type))
        return;
    HGL_CHECK(!sub_in_range(l, dims, x, y, w, h), GL_INVALID_VALUE, HGL_NOTHING);
    upload(ctx, l, dims, x, y, w, h, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                      GLenum format, GLenum type, const GLvoid *pixels)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_tex_sub_image(ctx, 1, target, level, xoffset, 0, width, 1, format, type, pixels);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_sub_image(ctx, 1, target, level, xoffset, 0, width, 1, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                      GLsizei width, GLsizei height, GLenum format, GLenum type,
                                      const GLvoid *pixels)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_tex_sub_image(ctx, 2, target, level, xoffset, yoffset, width, height, format,
                                  type, pixels);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_sub_image(ctx, 2, target, level, xoffset, yoffset, width, height, format, type, pixels);
}

/* Copy a framebuffer rectangle into a level at (x0, y0) (level coordinates);
 * framebuffer pixels outside the window read as 0 (GL leaves them undefined). */
static void copy_from_fb(struct hgl_context *ctx, struct hgl_texture_level *l, int dims, int x0,
                         int y0, GLint x, GLint y, GLsizei w, GLsizei h)
{
    hgl_resolve(ctx, HGL_PEND_COLOR);
    const struct hgl_framebuffer *fb = &ctx->fb;
    int yb = dims == 1 ? 0 : l->border;
    for (GLsizei j = 0; j < h; j++)
        for (GLsizei i = 0; i < w; i++) {
            int64_t fx = (int64_t)x + i, fy = (int64_t)y + j;
            float c[4] = {0, 0, 0, 0};
            if (fb->color && fx >= 0 && fy >= 0 && fx < fb->width && fy < fb->height) {
                const uint8_t *p = fb->color + ((size_t)fy * (size_t)fb->width + (size_t)fx) * 4;
                for (int k = 0; k < 4; k++)
                    c[k] = p[k] / 255.0f;
            }
            hgl_pixel_transfer(ctx, c, 1);
            size_t at = ((size_t)(y0 + j + yb) * level_stride(l) + (size_t)(x0 + i + l->border)) * 4;
            store_texel(l->base, c, l->texels + at);
        }
}

static void copy_tex_image(struct hgl_context *ctx, int dims, GLenum target, GLint level,
                           GLenum internal, GLint x, GLint y, GLsizei width, GLsizei height,
                           GLint border)
{
    GLenum real = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    HGL_CHECK(target != real, GL_INVALID_ENUM, HGL_NOTHING);
    if (!check_image(ctx, dims, level, (GLint)internal, width, height, border, true))
        return;
    HGL_CHECK(!fits(level, width, height, border, dims), GL_INVALID_VALUE, HGL_NOTHING);
    struct hgl_texture *t = ctx->bound_texture[dims - 1];
    int w = width - 2 * border, h = dims == 1 ? 1 : height - 2 * border;
    struct hgl_texture_level *l =
        define_level(ctx, t, dims, false, level, (GLint)internal, w, h, border);
    if (l)
        copy_from_fb(ctx, l, dims, -border, dims == 1 ? 0 : -border, x, y, width, height);
}

GLAPI void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                       GLint y, GLsizei width, GLint border)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_copy_tex(ctx, HGL_COPY_TEX_IMAGE_1D, target, level, (GLint)internalformat, x, y,
                             width, border, 0);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    copy_tex_image(ctx, 1, target, level, internalformat, x, y, width, 1, border);
}

GLAPI void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                       GLint y, GLsizei width, GLsizei height, GLint border)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_copy_tex(ctx, HGL_COPY_TEX_IMAGE_2D, target, level, (GLint)internalformat, x, y,
                             width, height, border);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    copy_tex_image(ctx, 2, target, level, internalformat, x, y, width, height, border);
}

GLAPI void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x,
                                          GLint y, GLsizei width)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_copy_tex(ctx, HGL_COPY_TEX_SUB_IMAGE_1D, target, level, xoffset, x, y, width, 0,
                             0);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    struct hgl_texture_level *l = existing_level(ctx, 1, target, level);
    if (!l)
        return;
    HGL_CHECK(!sub_in_range(l, 1, xoffset, 0, width, 1), GL_INVALID_VALUE, HGL_NOTHING);
    copy_from_fb(ctx, l, 1, xoffset, 0, x, y, width, 1);
}

GLAPI void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset,
                                          GLint yoffset, GLint x, GLint y, GLsizei width,
                                          GLsizei height)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    if (ctx->dl.saving) {
        hgl_dl_save_copy_tex(ctx, HGL_COPY_TEX_SUB_IMAGE_2D, target, level, xoffset, yoffset, x, y,
                             width, height);
        return;
    }
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    struct hgl_texture_level *l = existing_level(ctx, 2, target, level);
    if (!l)
        return;
    HGL_CHECK(!sub_in_range(l, 2, xoffset, yoffset, width, height), GL_INVALID_VALUE,
              HGL_NOTHING);
    copy_from_fb(ctx, l, 2, xoffset, yoffset, x, y, width, height);
}

GLAPI void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                                    GLvoid *pixels)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    int ti = target_index(target);
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, HGL_NOTHING);
    HGL_CHECK(level < 0 || level >= HGL_MAX_TEXTURE_LEVELS, GL_INVALID_VALUE, HGL_NOTHING);
    if (!check_client_format(ctx, format == GL_COLOR_INDEX ? 0 : format, type))
        return;
    const struct hgl_texture_level *l = &ctx->bound_texture[ti]->level[level];
    if (!l->defined || !l->texels)
        return; /* nothing to return; not an error */
    int w = l->width + 2 * l->border, h = ti == 0 ? 1 : l->height + 2 * l->border;
    int nc = hgl_color_format_components(format);
    struct hgl_pixel_layout lay = hgl_pixel_layout(&ctx->pack, nc, type, w);
    bool swap = ctx->pack.swap_bytes && lay.type_size > 1;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            uint8_t v[4];
            texel_view(l->base, l->texels + ((size_t)j * (size_t)w + (size_t)i) * 4, v);
            /* glGetTexImage gives luminance as R alone, not R + G + B. */
            if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA)
                v[1] = v[2] = 0;
            hgl_pack_rgba8(format, type,
                           (uint8_t *)pixels + lay.skip + (size_t)j * lay.stride +
                               (size_t)i * lay.group,
                           v, swap);
        }
}

/* --- parameters ----------------------------------------------------------- */

static bool valid_min_filter(GLint v)
{
    return v == GL_NEAREST || v == GL_LINEAR || v == GL_NEAREST_MIPMAP_NEAREST ||
           v == GL_LINEAR_MIPMAP_NEAREST || v == GL_NEAREST_MIPMAP_LINEAR ||
           v == GL_LINEAR_MIPMAP_LINEAR;
}

static bool valid_wrap(GLint v)
{
    return v == GL_REPEAT || v == GL_CLAMP || v == GL_CLAMP_TO_EDGE || v == GL_MIRRORED_REPEAT;
}

/* glTexParameter with the values as floats (integers converted exactly). */
static void tex_parameter(struct hgl_context *ctx, GLenum target, GLenum pname, const GLfloat *p,
                          bool vector)
{
    int ti = target_index(target);
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, HGL_NOTHING);
    struct hgl_texture *t = ctx->bound_texture[ti];
    GLint iv = hgl_round_to_int(p[0]); /* enum parameters are exact small integers */
    bool is_int = p[0] == (float)iv;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        HGL_CHECK(!is_int || !valid_min_filter(iv), GL_INVALID_ENUM, HGL_NOTHING);
        t->min_filter = (GLenum)iv;
        break;
    case GL_TEXTURE_MAG_FILTER:
        HGL_CHECK(!is_int || (iv != GL_NEAREST && iv != GL_LINEAR), GL_INVALID_ENUM, HGL_NOTHING);
        t->mag_filter = (GLenum)iv;
        break;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
        HGL_CHECK(!is_int || !valid_wrap(iv), GL_INVALID_ENUM, HGL_NOTHING);
        *(pname == GL_TEXTURE_WRAP_S ? &t->wrap_s : &t->wrap_t) = (GLenum)iv;
        break;
    case GL_TEXTURE_BORDER_COLOR:
        HGL_CHECK(!vector, GL_INVALID_ENUM, HGL_NOTHING);
        for (int k = 0; k < 4; k++)
            t->border_color[k] = p[k] > 0.0f ? (p[k] < 1.0f ? p[k] : 1.0f) : 0.0f;
        break;
    case GL_TEXTURE_PRIORITY:
        t->priority = p[0] > 0.0f ? (p[0] < 1.0f ? p[0] : 1.0f) : 0.0f;
        break;
    case GL_TEXTURE_MIN_LOD: t->min_lod = p[0]; break;
    case GL_TEXTURE_MAX_LOD: t->max_lod = p[0]; break;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
        HGL_CHECK(!(p[0] >= 0.0f), GL_INVALID_VALUE, HGL_NOTHING);
        *(pname == GL_TEXTURE_BASE_LEVEL ? &t->base_level : &t->max_level) =
            hgl_round_to_int(p[0]);
        break;
    default:
        hgl_error(ctx, GL_INVALID_ENUM);
        break;
    }
}

/* The values glTexParameter*v reads for pname. */
static int param_count(GLenum pname)
{
    return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
}

GLAPI void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eef, glTexParameterf, target, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_parameter(ctx, target, pname, &param, false);
}

/* GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL from integers, exactly
 * (a float would round levels above 2^24); false for other pnames. */
static bool tex_level_parameter_int(struct hgl_context *ctx, GLenum target, GLenum pname,
                                    GLint v)
{
    if (pname != GL_TEXTURE_BASE_LEVEL && pname != GL_TEXTURE_MAX_LEVEL)
        return false;
    int ti = target_index(target);
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, true);
    HGL_CHECK(v < 0, GL_INVALID_VALUE, true);
    *(pname == GL_TEXTURE_BASE_LEVEL ? &ctx->bound_texture[ti]->base_level
                                     : &ctx->bound_texture[ti]->max_level) = v;
    return true;
}

GLAPI void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eei, glTexParameteri, target, pname, param);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    if (tex_level_parameter_int(ctx, target, pname, param))
        return;
    GLfloat f = (GLfloat)param;
    tex_parameter(ctx, target, pname, &f, false);
}

GLAPI void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eefv, glTexParameterfv, target, pname, params, params ? param_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    tex_parameter(ctx, target, pname, params, true);
}

GLAPI void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    HGL_GET_CONTEXT(HGL_NOTHING);
    HGL_COMPILE(eeiv, glTexParameteriv, target, pname, params, params ? param_count(pname) : 0);
    HGL_OUTSIDE_BEGIN_END(HGL_NOTHING);
    if (tex_level_parameter_int(ctx, target, pname, params[0]))
        return;
    GLfloat f[4];
    if (pname == GL_TEXTURE_BORDER_COLOR) /* integer colors map [-2^31, 2^31-1] to [-1, 1] */
        for (int k = 0; k < 4; k++)
            f[k] = (GLfloat)hgl_int_to_color(params[k]);
    else
        f[0] = (GLfloat)params[0];
    tex_parameter(ctx, target, pname, f, true);
}

/* Texture parameters as floats; n values; false for an unknown pname. */
static bool get_tex_parameter(const struct hgl_texture *t, GLenum pname, GLfloat *out, int *n)
{
    *n = 1;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out[0] = (GLfloat)t->min_filter; return true;
    case GL_TEXTURE_MAG_FILTER: out[0] = (GLfloat)t->mag_filter; return true;
    case GL_TEXTURE_WRAP_S: out[0] = (GLfloat)t->wrap_s; return true;
    case GL_TEXTURE_WRAP_T: out[0] = (GLfloat)t->wrap_t; return true;
    case GL_TEXTURE_BORDER_COLOR: memcpy(out, t->border_color, sizeof t->border_color); *n = 4; return true;
    case GL_TEXTURE_PRIORITY: out[0] = t->priority; return true;
    case GL_TEXTURE_RESIDENT: out[0] = 1.0f; return true;
    case GL_TEXTURE_MIN_LOD: out[0] = t->min_lod; return true;
    case GL_TEXTURE_MAX_LOD: out[0] = t->max_lod; return true;
    case GL_TEXTURE_BASE_LEVEL: out[0] = (GLfloat)t->base_level; return true;
    case GL_TEXTURE_MAX_LEVEL: out[0] = (GLfloat)t->max_level; return true;
    default: return false;
    }
}

GLAPI void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    int ti = target_index(target), n;
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, HGL_NOTHING);
    GLfloat v[4];
    HGL_CHECK(!get_tex_parameter(ctx->bound_texture[ti], pname, v, &n), GL_INVALID_ENUM,
              HGL_NOTHING);
    memcpy(params, v, (size_t)n * sizeof *v);
}

GLAPI void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    int ti = target_index(target), n;
    HGL_CHECK(ti < 0, GL_INVALID_ENUM, HGL_NOTHING);
    GLfloat v[4];
    HGL_CHECK(!get_tex_parameter(ctx->bound_texture[ti], pname, v, &n), GL_INVALID_ENUM,
              HGL_NOTHING);
    if (pname == GL_TEXTURE_BASE_LEVEL || pname == GL_TEXTURE_MAX_LEVEL) { /* exactly */
        params[0] = pname == GL_TEXTURE_BASE_LEVEL ? ctx->bound_texture[ti]->base_level
                                                   : ctx->bound_texture[ti]->max_level;
        return;
    }
    /* colors (and the priority, a clamped value) map linearly onto the ints */
    const bool mapped = pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_PRIORITY;
    for (int k = 0; k < n; k++)
        params[k] = mapped ? hgl_color_to_int(v[k]) : hgl_round_to_int(v[k]);
}

/* Level parameters as integers; false for an unknown pname. Component
 * sizes are what hgl stores: 8 bits for each component of the base format. */
static bool get_level_parameter(const struct hgl_texture_level *l, int dims, GLenum pname,
                                GLint *out)
{
    const bool d = l->defined;
    const enum hgl_base_format f = l->base;
    const bool color = d && (f == HGL_BASE_RGB || f == HGL_BASE_RGBA);
    switch (pname) {
    case GL_TEXTURE_WIDTH: *out = d ? l->width + 2 * l->border : 0; return true;
    case GL_TEXTURE_HEIGHT: *out = d ? (dims == 1 ? 1 : l->height + 2 * l->border) : 0; return true;
    case GL_TEXTURE_BORDER: *out = d ? l->border : 0; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: *out = d ? l->internal_format : 1; return true;
    case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE:
        *out = color ? 8 : 0;
        return true;
    case GL_TEXTURE_ALPHA_SIZE:
        *out = d && (f == HGL_BASE_ALPHA || f == HGL_BASE_LUMINANCE_ALPHA || f == HGL_BASE_RGBA) ? 8 : 0;
        return true;
    case GL_TEXTURE_LUMINANCE_SIZE:
        *out = d && (f == HGL_BASE_LUMINANCE || f == HGL_BASE_LUMINANCE_ALPHA) ? 8 : 0;
        return true;
    case GL_TEXTURE_INTENSITY_SIZE:
        *out = d && f == HGL_BASE_INTENSITY ? 8 : 0;
        return true;
    default:
        return false;
    }
}

/* glGetTexLevelParameter's value; false with the error recorded. */
static bool tex_level_parameter(struct hgl_context *ctx, GLenum target, GLint level, GLenum pname,
                                GLint *out)
{
    const struct hgl_texture *t;
    int dims;
    switch (target) {
    case GL_TEXTURE_1D: t = ctx->bound_texture[0]; dims = 1; break;
    case GL_TEXTURE_2D: t = ctx->bound_texture[1]; dims = 2; break;
    case GL_PROXY_TEXTURE_1D: t = &ctx->proxy_texture[0]; dims = 1; break;
    case GL_PROXY_TEXTURE_2D: t = &ctx->proxy_texture[1]; dims = 2; break;
    default: hgl_error(ctx, GL_INVALID_ENUM); return false;
    }
    HGL_CHECK(level < 0 || level >= HGL_MAX_TEXTURE_LEVELS, GL_INVALID_VALUE, false);
    HGL_CHECK(!get_level_parameter(&t->level[level], dims, pname, out), GL_INVALID_ENUM, false);
    return true;
}

GLAPI void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname,
                                               GLint *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    GLint v;
    if (tex_level_parameter(ctx, target, level, pname, &v))
        *params = v;
}

GLAPI void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                               GLfloat *params)
{
    HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(HGL_NOTHING);
    GLint v;
    if (tex_level_parameter(ctx, target, level, pname, &v))
        *params = (GLfloat)v;
}

/* --- completeness and the sampler ------------------------------------------ */

static enum hgl_filter filter_of(GLenum f)
{
    switch (f) {
    case GL_NEAREST: return HGL_FILTER_NEAREST;
    case GL_LINEAR: return HGL_FILTER_LINEAR;
    case GL_NEAREST_MIPMAP_NEAREST: return HGL_FILTER_NEAREST_MIPMAP_NEAREST;
    case GL_LINEAR_MIPMAP_NEAREST: return HGL_FILTER_LINEAR_MIPMAP_NEAREST;
    case GL_NEAREST_MIPMAP_LINEAR: return HGL_FILTER_NEAREST_MIPMAP_LINEAR;
    default: return HGL_FILTER_LINEAR_MIPMAP_LINEAR;
    }
}

static enum hgl_wrap wrap_of(GLenum w)
{
    switch (w) {
    case GL_CLAMP: return HGL_WRAP_CLAMP;
    case GL_CLAMP_TO_EDGE: return HGL_WRAP_CLAMP_TO_EDGE;
    case GL_MIRRORED_REPEAT: return HGL_WRAP_MIRRORED_REPEAT;
    default: return HGL_WRAP_REPEAT;
    }
}

/* Build the sampler of texture t when it is complete (spec 3.8.10, with
 * GL 1.2's base and max level); false when it is not. */
static bool complete_sampler(const struct hgl_texture *t, int dims, struct hgl_sampler *sm)
{
    int b = t->base_level;
    if (b >= HGL_MAX_TEXTURE_LEVELS || b > t->max_level)
        return false;
    const struct hgl_texture_level *lb = &t->level[b];
    if (!lb->defined || !lb->texels)
        return false;
    bool mipmap = t->min_filter != GL_NEAREST && t->min_filter != GL_LINEAR;
    int q = b;
    if (mipmap) {
        int w = lb->width, h = dims == 1 ? 1 : lb->height, p = b;
        while (w > 1 || h > 1) {
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
            p++;
        }
        q = p < t->max_level ? p : t->max_level;
        if (q >= HGL_MAX_TEXTURE_LEVELS)
            return false;
        w = lb->width;
        h = dims == 1 ? 1 : lb->height;
        for (int i = b + 1; i <= q; i++) {
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
            const struct hgl_texture_level *l = &t->level[i];
            if (!l->defined || !l->texels || l->width != w || (dims == 2 && l->height != h) ||
                l->border != lb->border || l->internal_format != lb->internal_format)
                return false;
        }
    }
    memset(sm, 0, sizeof *sm);
    sm->dims = dims;
    sm->base = lb->base;
    for (int i = b; i <= q; i++)
        sm->level[i] = (struct hgl_teximage){t->level[i].width, t->level[i].height,
                                             t->level[i].border, t->level[i].texels};
    sm->base_level = b;
    sm->max_level = q;
    sm->min_filter = filter_of(t->min_filter);
    sm->mag_filter = filter_of(t->mag_filter);
    sm->wrap_s = wrap_of(t->wrap_s);
    sm->wrap_t = wrap_of(t->wrap_t);
    /* The border color in the texture's base format, expanded like the
     * texels (spec 3.8.5: it is converted as if it were an image's). */
    const GLfloat *bc = t->border_color;
    double r = bc[0];
    double expanded[6][4] = {{0, 0, 0, bc[3]}, {r, r, r, 1}, {r, r, r, bc[3]}, {r, r, r, r},
                             {bc[0], bc[1], bc[2], 1}, {bc[0], bc[1], bc[2], bc[3]}};
    for (int k = 0; k < 4; k++)
        sm->border_color[k] = expanded[lb->base][k];
    sm->min_lod = t->min_lod;
    sm->max_lod = t->max_lod;
    sm->pot_repeat = dims == 2 && sm->wrap_s == HGL_WRAP_REPEAT && sm->wrap_t == HGL_WRAP_REPEAT;
    for (int i = b; i <= q; i++) {
        const struct hgl_teximage *im = &sm->level[i];
        if (im->border || (im->width & (im->width - 1)) || (im->height & (im->height - 1)))
            sm->pot_repeat = false;
    }
    return true;
}

const struct hgl_sampler *hgl_active_sampler(struct hgl_context *ctx)
{
    /* GL_TEXTURE_2D takes precedence over GL_TEXTURE_1D (spec 3.8.13). */
    for (int ti = 1; ti >= 0; ti--)
        if (ctx->texture_enabled[ti])
            return complete_sampler(ctx->bound_texture[ti], ti + 1, &ctx->sampler) ? &ctx->sampler
                                                                                     : NULL;
    return NULL;
}
