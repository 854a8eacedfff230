/*
 * Internal interface between the GL entry points of src/api.
 */
#ifndef HGL_API_API_H
#define HGL_API_API_H

#include "context.h"

/* GL_TRIANGLES .. GL_POLYGON to the assembler's type; false for others. */
bool hgl_prim_from_gl(GLenum mode, enum hgl_prim *out);

/* Everything the rasterizer needs, from the context's GL state. */
void hgl_derive_raster_state(struct hgl_context *ctx, struct hgl_raster_state *st);

/* Transform, assemble and rasterize n vertices of one primitive. */
void hgl_draw_vertices(struct hgl_context *ctx, enum hgl_prim prim, const struct hgl_vertex *v,
                       size_t n);

/* Free the threads' batch setups and band lists (allocated at a draw). */
void hgl_free_bins(struct hgl_context *ctx);

/* Can the vertices of a draw of prim be given once each, with the order
 * they are used in (hgl_draw_indexed)?  Filled polygons (of any polygon
 * type) in GL_RENDER mode: what the post-transform vertex cache covers. */
bool hgl_draw_can_index(const struct hgl_context *ctx, enum hgl_prim prim);

/* hgl_draw_vertices of the n vertices v[remap[0]], ..., v[remap[n - 1]]:
 * each of the nv vertices of v is transformed once, however often it is
 * used.  Only where hgl_draw_can_index. */
void hgl_draw_indexed(struct hgl_context *ctx, enum hgl_prim prim, const struct hgl_vertex *v,
                      size_t nv, const uint32_t *remap, size_t n);

/* hgl_draw_indexed of vertices made on demand: vertices lo .. hi - 1 (0 <=
 * lo < hi <= nv, at most HGL_SOURCE_RUN of them) are what fn(arg, lo, hi,
 * out) leaves in out[0 .. hi - lo - 1], called once for each vertex, from
 * any of the context's threads at once (so fn must only read the context),
 * just before they are transformed: only a short run of vertices, still in
 * the cache, in between.  remap NULL: the n vertices are used in order (nv
 * == n). */
#define HGL_SOURCE_RUN 32
typedef void (*hgl_vertex_fn)(void *arg, size_t lo, size_t hi, struct hgl_vertex *out);
/* plain, if not NULL: the same vertices transformed, plain->run(arg, vs,
 * lo, hi, out) giving what fn and hgl_transform_vertex would, called
 * instead of them where hgl_transform_plain_ok(vs).  And where its yw and
 * tris are not NULL too, a sequence of independent triangles (vertex 3 t +
 * i of the sequence is triangle t's vertex i, from lo) may be made in two
 * steps, as the same threads may call them:
 *  - yw(arg, vs, lo, n, y, w): of triangles 0 .. n - 1 (n <= 256) from
 *    vertex lo, the clip y and w alone that run makes of vertex i of
 *    triangle t, into y[i][t] and w[i][t];
 *  - tris(arg, vs, lo, pick, n, out): triangles pick[0], ..., pick[n - 1]
 *    (from vertex lo) as run makes them, pick[k]'s vertex i into out[3 k +
 *    i]. */
struct hgl_vertex_state;
typedef void (*hgl_plain_fn)(void *arg, const struct hgl_vertex_state *vs, size_t lo, size_t hi,
                             struct hgl_rvertex *out);
typedef void (*hgl_plain_yw_fn)(void *arg, const struct hgl_vertex_state *vs, size_t lo, size_t n,
                                float *const y[3], float *const w[3]);
typedef void (*hgl_plain_tris_fn)(void *arg, const struct hgl_vertex_state *vs, size_t lo,
                                  const uint8_t *pick, size_t n, struct hgl_rvertex *out);
struct hgl_plain_source {
    hgl_plain_fn run;
    hgl_plain_yw_fn yw;
    hgl_plain_tris_fn tris;
};
void hgl_draw_sourced(struct hgl_context *ctx, enum hgl_prim prim, hgl_vertex_fn fn,
                      const struct hgl_plain_source *plain, void *arg, size_t nv, const uint32_t *remap, size_t n);

/* Append a vertex with the current color to the glBegin/glEnd buffer. */
void hgl_emit_vertex(struct hgl_context *ctx, double x, double y, double z, double w);

/* The client array of a glEnableClientState capability, or NULL. */
struct hgl_array *hgl_client_array(struct hgl_context *ctx, GLenum cap);

/* After a vertex's attributes are set: lighting (or back color = color). */
void hgl_finish_vertex(struct hgl_context *ctx, struct hgl_vertex *v);

/* Set the current color from a vertex-array element or a glColor call. */
void hgl_set_color(struct hgl_context *ctx, float r, float g, float b, float a);

void hgl_set_texcoord(struct hgl_context *ctx, float s, float t, float r, float q);
void hgl_set_normal(struct hgl_context *ctx, float x, float y, float z);

/* GL 1.1's conversions of integer color components to float (table 2.6). */
float hgl_color_ub(GLubyte c);
float hgl_color_b(GLbyte c);
float hgl_color_us(GLushort c);
float hgl_color_s(GLshort c);
float hgl_color_ui(GLuint c);
float hgl_color_i(GLint c);

/* The sampler of the enabled, complete texture (2D before 1D), derived
 * into ctx->sampler; NULL when texturing is off for this draw. */
const struct hgl_sampler *hgl_active_sampler(struct hgl_context *ctx);

/* r intersected with the scissor box (computed without overflow). */
struct hgl_rect hgl_scissor_rect(const struct hgl_context *ctx, struct hgl_rect r);

/* One vertex through the vertex stage as glRasterPos needs it (texture
 * coordinates computed when a texture is enabled and complete). */
void hgl_transform_for_raster(struct hgl_context *ctx, const struct hgl_vertex *v,
                              struct hgl_rvertex *out);

/* glPixelTransfer's scale and bias on n RGBA pixels, clamped (spec 3.6.3). */
void hgl_pixel_transfer(const struct hgl_context *ctx, float *rgba, size_t n);

/* Pixel maps (api/pixelmap.c): the size of a table (0 for a bad enum);
 * GL_MAP_COLOR's lookup of each component of rgba, clamped first; GL_MAP_STENCIL's
 * lookup of a stencil index; and a color index to RGBA through the I_TO_R ..
 * I_TO_A tables (how an RGBA GL draws GL_COLOR_INDEX pixels). */
GLint hgl_pixel_map_size(const struct hgl_context *ctx, GLenum map);
void hgl_map_color(const struct hgl_context *ctx, float rgba[4]);
unsigned hgl_map_stencil(const struct hgl_context *ctx, unsigned index);
void hgl_index_to_rgba(const struct hgl_context *ctx, unsigned index, float rgba[4]);

/* Selection and feedback (api/select.c): the vertices of one primitive in
 * GL_SELECT or GL_FEEDBACK mode (instead of drawing them); and the raster
 * position's part: its hit in selection (token 0, at glRasterPos), or a
 * GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN in feedback. */
void hgl_select_feedback_vertices(struct hgl_context *ctx, enum hgl_prim prim,
                                  const struct hgl_vertex *v, size_t n);
void hgl_select_feedback_raster(struct hgl_context *ctx, GLenum token);

/* The accumulation buffer (api/accum.c): does the context have one; clear
 * the rectangle r of it to GL_ACCUM_CLEAR_VALUE. */
bool hgl_has_accum(const struct hgl_context *ctx);
void hgl_clear_accum(struct hgl_context *ctx, struct hgl_rect r);

/* The texture object `name` of target 0 (1D) or 1 (2D), or NULL (no such
 * object, or one of the other target); name 0 is the default texture. */
struct hgl_texture *hgl_texture_by_name(struct hgl_context *ctx, int target_index, GLuint name);

/* The window-space pixel rectangle glClear writes. */
struct hgl_rect hgl_clear_rect(struct hgl_context *ctx);

/* Write the deferred clears (fb/framebuffer.h, pending) of the buffers in
 * bits (HGL_PEND_*) everywhere, with the pool's threads: before anything
 * but the triangle rasterizer reads or writes those buffers. */
void hgl_resolve(struct hgl_context *ctx, unsigned bits);

#endif
