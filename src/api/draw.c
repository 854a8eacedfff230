/*
 * The draw path shared by glEnd, glDrawArrays and glDrawElements:
 * derive the raster state from GL state once per draw, transform the
 * vertices to clip space (GL 1.1 spec 2.10), and hand the assembled
 * triangles to the rasterizer.
 */
#include "api/api.h"

#include <limits.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "math/matrix.h"
#include "raster/pool.h"
#include "vertex/transform.h"

bool hgl_prim_from_gl(GLenum mode, enum hgl_prim *out)
{
    switch (mode) {
    case GL_TRIANGLES: *out = HGL_PRIM_TRIANGLES; return true;
    case GL_TRIANGLE_STRIP: *out = HGL_PRIM_TRIANGLE_STRIP; return true;
    case GL_TRIANGLE_FAN: *out = HGL_PRIM_TRIANGLE_FAN; return true;
    case GL_QUADS: *out = HGL_PRIM_QUADS; return true;
    case GL_QUAD_STRIP: *out = HGL_PRIM_QUAD_STRIP; return true;
    case GL_POLYGON: *out = HGL_PRIM_POLYGON; return true;
    case GL_POINTS: *out = HGL_PRIM_POINTS; return true;
    case GL_LINES: *out = HGL_PRIM_LINES; return true;
    case GL_LINE_STRIP: *out = HGL_PRIM_LINE_STRIP; return true;
    case GL_LINE_LOOP: *out = HGL_PRIM_LINE_LOOP; return true;
    default: return false;
    }
}

static enum hgl_depth_func depth_func_from_gl(GLenum f)
{
    return (enum hgl_depth_func)(f - GL_NEVER); /* GL_NEVER..GL_ALWAYS are consecutive */
}

static enum hgl_stencil_op stencil_op_from_gl(GLenum op)
{
    switch (op) {
    case GL_ZERO: return HGL_STENCIL_ZERO;
    case GL_REPLACE: return HGL_STENCIL_REPLACE;
    case GL_INCR: return HGL_STENCIL_INCR;
    case GL_DECR: return HGL_STENCIL_DECR;
    case GL_INVERT: return HGL_STENCIL_INVERT;
    default: return HGL_STENCIL_KEEP;
    }
}

static enum hgl_blend_factor blend_factor_from_gl(GLenum f)
{
    switch (f) {
    case GL_ONE: return HGL_BF_ONE;
    case GL_SRC_COLOR: return HGL_BF_SRC_COLOR;
    case GL_ONE_MINUS_SRC_COLOR: return HGL_BF_ONE_MINUS_SRC_COLOR;
    case GL_DST_COLOR: return HGL_BF_DST_COLOR;
    case GL_ONE_MINUS_DST_COLOR: return HGL_BF_ONE_MINUS_DST_COLOR;
    case GL_SRC_ALPHA: return HGL_BF_SRC_ALPHA;
    case GL_ONE_MINUS_SRC_ALPHA: return HGL_BF_ONE_MINUS_SRC_ALPHA;
    case GL_DST_ALPHA: return HGL_BF_DST_ALPHA;
    case GL_ONE_MINUS_DST_ALPHA: return HGL_BF_ONE_MINUS_DST_ALPHA;
    case GL_SRC_ALPHA_SATURATE: return HGL_BF_SRC_ALPHA_SATURATE;
    case GL_CONSTANT_COLOR: return HGL_BF_CONSTANT_COLOR;
    case GL_ONE_MINUS_CONSTANT_COLOR: return HGL_BF_ONE_MINUS_CONSTANT_COLOR;
    case GL_CONSTANT_ALPHA: return HGL_BF_CONSTANT_ALPHA;
    case GL_ONE_MINUS_CONSTANT_ALPHA: return HGL_BF_ONE_MINUS_CONSTANT_ALPHA;
    default: return HGL_BF_ZERO;
    }
}

void hgl_derive_raster_state(struct hgl_context *ctx, struct hgl_raster_state *st)
{
    ctx->color_unflushed = true; /* (every draw derives its state here first) */
    const GLint *vp = ctx->viewport;
    st->sx = vp[2] * 0.5;
    st->sy = vp[3] * 0.5;
    st->ox = vp[0] + vp[2] * 0.5;
    st->oy = vp[1] + vp[3] * 0.5;
    st->depth_scale = (ctx->depth_range[1] - ctx->depth_range[0]) * 0.5;
    st->depth_offset = (ctx->depth_range[1] + ctx->depth_range[0]) * 0.5;

    struct hgl_rect r = {vp[0], vp[1], vp[0] + vp[2], vp[1] + vp[3]};
    r.x0 = r.x0 < 0 ? 0 : r.x0;
    r.y0 = r.y0 < 0 ? 0 : r.y0;
    r.x1 = r.x1 > ctx->fb.width ? ctx->fb.width : r.x1;
    r.y1 = r.y1 > ctx->fb.height ? ctx->fb.height : r.y1;
    if (ctx->scissor_test) /* the scissor test, as a smaller clip rectangle */
        r = hgl_scissor_rect(ctx, r);
    st->clip = r;

    st->cull = HGL_CULL_NONE;
    if (ctx->cull_face)
        st->cull = ctx->cull_mode == GL_FRONT  ? HGL_CULL_FRONT
                   : ctx->cull_mode == GL_BACK ? HGL_CULL_BACK
                                               : HGL_CULL_BOTH;
    st->front_is_ccw = ctx->front_face == GL_CCW;
    st->depth_test = ctx->depth_test && ctx->fb.depth != NULL;
    st->depth_write = ctx->depth_mask != GL_FALSE;
    st->depth_func = depth_func_from_gl(ctx->depth_func);
    /* A draw whose depth test can raise a depth value (GREATER, NOTEQUAL,
     * GEQUAL, ALWAYS) leaves the tiles' bounds at the largest value
     * (fb/framebuffer.h, zmax): every draw derives its state here first. */
    if (st->depth_test && st->depth_write && st->depth_func >= HGL_DEPTH_GREATER)
        hgl_fb_hiz_reset(&ctx->fb);
    st->color_mask = (ctx->color_mask[0] ? 1u : 0u) | (ctx->color_mask[1] ? 2u : 0u) |
                     (ctx->color_mask[2] ? 4u : 0u) | (ctx->color_mask[3] ? 8u : 0u);
    if (ctx->fb.no_alpha)
        st->color_mask &= ~8u; /* no alpha buffer: alpha stays 1 (255) */
    if (ctx->draw_buffer == GL_NONE)
        st->color_mask = 0; /* glDrawBuffer(GL_NONE): no color buffer is written */
    st->flat = ctx->shade_model == GL_FLAT;
    st->two_sided = ctx->lighting_enabled && ctx->lighting.two_side;
    st->point_size = ctx->point_size;
    st->line_width = ctx->line_width;
    st->point_smooth = ctx->point_smooth;
    st->polygon_smooth = ctx->polygon_smooth;
    st->polygon_stipple = ctx->polygon_stipple;
    memcpy(st->stipple_mask, ctx->stipple_mask, sizeof st->stipple_mask);
    st->line_smooth = ctx->line_smooth;
    st->line_stipple = ctx->line_stipple;
    st->stipple_pattern = ctx->line_stipple_pattern;
    st->stipple_factor = (unsigned)ctx->line_stipple_factor;
    st->stipple_counter = &ctx->line_stipple_counter;

    /* User clip planes in clip coordinates: p_eye P^-1 (the projection of
     * this draw). */
    st->nclip = 0;
    double pinv[16];
    const struct hgl_matrix_stack *ps = &ctx->stacks[1];
    bool have_inv = hgl_mat_invert(pinv, ps->m[ps->depth - 1]);
    for (int i = 0; i < HGL_MAX_CLIP_PLANES; i++) {
        if (!ctx->clip_plane_enabled[i])
            continue;
        const double *p = ctx->clip_plane[i];
        double *q = st->clip_plane[st->nclip++];
        for (int k = 0; k < 4; k++)
            q[k] = have_inv ? p[0] * pinv[k * 4] + p[1] * pinv[k * 4 + 1] + p[2] * pinv[k * 4 + 2] +
                                  p[3] * pinv[k * 4 + 3]
                            : 0.0;
    }
    /* Polygon offset: r, the smallest resolvable depth difference, is one
     * step of the depth buffer. */
    st->offset_fill = ctx->offset_fill;
    st->offset_line = ctx->offset_line;
    st->offset_point = ctx->offset_point;
    st->offset_factor = ctx->offset_factor;
    st->offset_units_z = ctx->fb.depth ? ctx->offset_units / (double)ctx->fb.depth_max : 0.0;
    st->line_offset_z = st->point_offset_z = 0.0;
    st->sampler = hgl_active_sampler(ctx);
    switch (ctx->texenv_mode) {
    case GL_REPLACE: st->texenv = HGL_ENV_REPLACE; break;
    case GL_DECAL: st->texenv = HGL_ENV_DECAL; break;
    case GL_BLEND: st->texenv = HGL_ENV_BLEND; break;
    case GL_ADD: st->texenv = HGL_ENV_ADD; break;
    default: st->texenv = HGL_ENV_MODULATE; break;
    }
    for (int k = 0; k < 4; k++)
        st->texenv_color[k] = ctx->texenv_color[k];
    st->tex_fastest = ctx->hint_perspective == GL_FASTEST;
    st->tex_float = ctx->hint_perspective != GL_NICEST;

    st->fog = ctx->fog;
    st->fog_mode = ctx->fog_mode == GL_LINEAR ? HGL_FOG_LINEAR
                   : ctx->fog_mode == GL_EXP2 ? HGL_FOG_EXP2
                                              : HGL_FOG_EXP;
    st->fog_radial = ctx->hint_fog == GL_NICEST;
    st->fog_density = ctx->fog_density;
    st->fog_start = ctx->fog_start;
    st->fog_end = ctx->fog_end;
    for (int k = 0; k < 4; k++)
        st->fog_color[k] = ctx->fog_color[k];

    st->alpha_test = ctx->alpha_test;
    st->alpha_func = depth_func_from_gl(ctx->alpha_func);
    st->alpha_ref = ctx->alpha_ref;
    st->stencil_test = ctx->stencil_test && ctx->fb.stencil != NULL;
    st->stencil_func = depth_func_from_gl(ctx->stencil_func);
    GLint ref = ctx->stencil_ref; /* clamped to [0, 2^s - 1] (spec 4.1.4) */
    st->stencil_ref = (uint8_t)(ref < 0 ? 0 : (ref > 255 ? 255 : ref));
    st->stencil_value_mask = (uint8_t)ctx->stencil_value_mask;
    st->stencil_writemask = (uint8_t)ctx->stencil_writemask;
    st->stencil_fail = stencil_op_from_gl(ctx->stencil_fail);
    st->stencil_zfail = stencil_op_from_gl(ctx->stencil_zfail);
    st->stencil_zpass = stencil_op_from_gl(ctx->stencil_zpass);
    st->logic_op = ctx->color_logic_op;
    st->logic_opcode = ctx->logic_op - GL_CLEAR;
    st->blend = ctx->blend && !ctx->color_logic_op;
    st->blend_src = blend_factor_from_gl(ctx->blend_src);
    st->blend_dst = blend_factor_from_gl(ctx->blend_dst);
    switch (ctx->blend_equation) {
    case GL_FUNC_SUBTRACT: st->blend_eq = HGL_EQ_SUBTRACT; break;
    case GL_FUNC_REVERSE_SUBTRACT: st->blend_eq = HGL_EQ_REVERSE_SUBTRACT; break;
    case GL_MIN: st->blend_eq = HGL_EQ_MIN; break;
    case GL_MAX: st->blend_eq = HGL_EQ_MAX; break;
    default: st->blend_eq = HGL_EQ_ADD; break;
    }
    for (int k = 0; k < 4; k++)
        st->blend_color[k] = ctx->blend_color[k];
}

static const double *mvp(struct hgl_context *ctx)
{
    if (ctx->mvp_dirty) {
        hgl_mat_mul(ctx->mvp, ctx->stacks[1].m[ctx->stacks[1].depth - 1],
                    ctx->stacks[0].m[ctx->stacks[0].depth - 1]);
        ctx->mvp_dirty = false;
    }
    return ctx->mvp;
}

/* The vertex stage's inputs from GL state; texturing decided by the caller. */
static void derive_vertex_state(struct hgl_context *ctx, bool texturing,
                                struct hgl_vertex_state *vs)
{
    memcpy(vs->mvp, mvp(ctx), sizeof vs->mvp);
    const struct hgl_matrix_stack *mv = &ctx->stacks[0], *tm = &ctx->stacks[2];
    memcpy(vs->modelview, mv->m[mv->depth - 1], sizeof vs->modelview);
    memcpy(vs->texture_matrix, tm->m[tm->depth - 1], sizeof vs->texture_matrix);
    vs->texturing = texturing;
    vs->eye_position = ctx->fog;
    double identity[16];
    hgl_mat_identity(identity);
    vs->texture_identity = memcmp(vs->texture_matrix, identity, sizeof identity) == 0;
    vs->texgen = false;
    bool sphere = false;
    for (int c = 0; c < 4; c++) {
        const struct hgl_texgen *g = &ctx->texgen[c];
        vs->gen[c].enabled = g->enabled;
        vs->gen[c].mode = g->mode == GL_OBJECT_LINEAR ? HGL_TEXGEN_OBJECT_LINEAR
                          : g->mode == GL_EYE_LINEAR  ? HGL_TEXGEN_EYE_LINEAR
                                                      : HGL_TEXGEN_SPHERE_MAP;
        memcpy(vs->gen[c].plane, g->mode == GL_OBJECT_LINEAR ? g->object_plane : g->eye_plane,
               sizeof vs->gen[c].plane);
        sphere |= g->enabled && g->mode == GL_SPHERE_MAP;
        vs->texgen |= g->enabled;
    }
    if (sphere) /* (the normals' matrix, as lighting takes it) */
        memcpy(vs->normal_matrix, hgl_normal_matrix(ctx), sizeof vs->normal_matrix);
}

/* Triangles go through in batches: the assembler's index triples are
 * collected, then the threads draw the batch in two steps.
 *  1. The threads take chunks of SETUP_CHUNK triangles as they come free,
 *     each from its own share of them first (so that its vertices follow
 *     each other in the arrays), and set them up into ctx->batch_prep,
 *     noting the tiles (HGL_TILE_W x HGL_TILE_H) that each triangle's box
 *     meets.  Out of chunks, each thread makes its own list per tile of
 *     the triangles it set up, in the chunks' order, in a part of bin_list
 *     of its own.
 *  2. After a barrier, the threads take tiles one at a time and draw in
 *     each the tile's triangles: the threads' lists for it merged by slot,
 *     which is primitive order.  Each thread has a share of the tiles, the
 *     same in every batch, and takes the next one nobody has taken yet of
 *     its own share first, then of the others' (claim_next): so a tile's
 *     pixels stay in one thread's cache from batch to batch, where the
 *     threads run on cores that do not share one.
 *     The set-ups a thread draws were mostly made by the others: it asks
 *     for them PREP_AHEAD triangles ahead, and in step 1 asks for the slots
 *     it is about to write as for writing.
 * A thread that is slowed down (by the machine, or by a tile full of work)
 * takes fewer chunks and tiles; the others take more.
 * So every triangle is set up once, by one thread, and every pixel is
 * written by one thread, in primitive order, with the same arithmetic as
 * with one thread: the image is bit-identical whatever the thread count.
 * Or, where the batch before was a field of small triangles that nearly
 * all draw something (choose_bands), the threads draw in bands of rows of
 * tiles instead: each sets up the whole batch in order, as one thread
 * does, and draws the triangles that meet its band there (draw_each).
 * Each pixel is again written by one thread in primitive order, and no
 * setup goes from one thread's cache to another's. */
#define BATCH 8192
#define SETUP_CHUNK 128           /* triangles a thread takes at a time to set up */
#define PARALLEL_MIN_TRIS 256     /* fewer, and a small area: draw on the calling thread */
#define PARALLEL_MIN_AREA 16384   /* box pixels */
#define PREP_AHEAD 4              /* a tile's triangles asked for ahead of drawing */

struct draw_job {
    struct hgl_context *ctx;
    const struct hgl_raster_state *st;
    const struct hgl_vertex_state *vs;
    const struct hgl_vertex *v;   /* transform: n input vertices */
    hgl_vertex_fn src;            /* or, with no v, vertices made by src(src_arg, lo, hi, out) */
    const struct hgl_plain_source *plain; /* and transformed by plain, if not NULL
                                             (hgl_draw_sourced) */
    void *src_arg;
    size_t n;
    size_t ntris;                 /* the batch */
    const uint32_t *remap;        /* the assembler's vertex k is rverts[remap[k]] (or k) */
    bool stipple_each;            /* GL_LINES: the stipple restarts at each segment */
    bool fused;                   /* seq without remap, untransformed: each chunk's
                                     vertices are transformed as it is set up */
    bool seq;                     /* GL_TRIANGLES: triangle t is vertices f + 3t, f + 3t + 1
                                     and f + 3t + 2 (through remap; f is seq_first), the
                                     last provoking, as hgl_assemble makes them;
                                     batch_idx is not used */
    size_t seq_first;
    bool bands;                   /* the threads draw in bands of rows (choose_bands):
                                     thread i from pixel row band_y[i] up to band_y[i + 1] */
    int band_y[HGL_POOL_MAX_THREADS + 1];
};

static struct hgl_pool *pool(struct hgl_context *ctx)
{
    return hgl_pool_get(&ctx->pool, &ctx->pool_threads);
}

/* Transform vertices lo .. hi - 1 of the job into out[0 .. hi - lo - 1]. */
static void transform_range(const struct draw_job *j, size_t lo, size_t hi,
                            struct hgl_rvertex *out)
{
    struct hgl_vertex made[HGL_SOURCE_RUN];
    if (j->plain) {
        for (size_t i = lo; i < hi; i += HGL_SOURCE_RUN)
            j->plain->run(j->src_arg, j->vs, i, hi - i < HGL_SOURCE_RUN ? hi : i + HGL_SOURCE_RUN,
                          out + (i - lo));
        return;
    }
    for (size_t i = lo; i < hi;) {
        const size_t end = !j->src || hi - i < HGL_SOURCE_RUN ? hi : i + HGL_SOURCE_RUN;
        const struct hgl_vertex *v = made;
        if (j->src)
            j->src(j->src_arg, i, end, made);
        else
            v = j->v + i; /* (no v with a source: no offset from NULL) */
        for (; i < end; i++, v++) {
            struct hgl_vertex_in in = {v->obj, v->color, v->texcoord, v->normal, v->back_color};
            hgl_transform_vertex(j->vs, &in, &out[i - lo]);
        }
    }
}

static void transform_job(void *arg, int index, int count)
{
    const struct draw_job *j = arg;
    size_t lo, hi;
    hgl_pool_range(j->n, index, count, &lo, &hi);
    transform_range(j, lo, hi, j->ctx->rverts + lo);
}

/* fused: the vertices of triangles t0 .. t1 - 1 (at most SETUP_CHUNK),
 * which no other triangle shares, transformed by the thread that sets them
 * up, just before, into out: triangle t's are out[3 (t - t0) ..], the
 * provoking one last.  (Nothing reads them after the setup: a chunk's
 * vertices stay in the thread's cache, and rverts is not written.) */
static void transform_tris(const struct draw_job *j, size_t t0, size_t t1,
                           struct hgl_rvertex *out)
{
    const size_t lo = j->seq_first + 3 * t0; /* (the batch's triangles are all within n) */
    transform_range(j, lo, j->seq_first + 3 * t1, out);
}

/* The vertices of triangle t of the batch, the provoking one last (seq:
 * made in seq). */
static inline const size_t *tri_vertices(const struct draw_job *j, size_t t, size_t seq[4])
{
    if (!j->seq)
        return j->ctx->batch_idx[t];
    const size_t v = j->seq_first + 3 * t;
    for (size_t k = 0; k < 3; k++)
        seq[k] = j->remap ? j->remap[v + k] : v + k;
    seq[3] = seq[2];
    return seq;
}

/* The vertices of triangle t of the batch, the provoking one in vs[3]
 * (fused: v holds the vertices of the chunk of t, from triangle t0 on,
 * as transform_tris made them). */
static inline void tri_rverts(const struct draw_job *j, size_t t, size_t t0,
                              const struct hgl_rvertex *v, const struct hgl_rvertex *vs[4])
{
    if (j->fused) {
        vs[0] = v + 3 * (t - t0);
        vs[1] = vs[0] + 1;
        vs[2] = vs[3] = vs[0] + 2;
        return;
    }
    const struct hgl_rvertex *rv = j->ctx->rverts;
    size_t seq[4];
    const size_t *i = tri_vertices(j, t, seq);
    for (int k = 0; k < 4; k++)
        vs[k] = &rv[i[k]];
}

/* Ask for the vertices of triangles t .. t + 3 (below t1) where they are
 * read through an index: a mesh's triangles jump about its vertices,
 * which were all transformed before the first was set up. */
HGL_PREFETCHES void prefetch_tris(const struct draw_job *j, size_t t, size_t t1)
{
    const struct hgl_rvertex *rv = j->ctx->rverts;
    for (size_t u = t; u < t + 4 && u < t1; u++) {
        size_t seq[4];
        const size_t *i = tri_vertices(j, u, seq);
        for (int k = 0; k < 3; k++) {
            __builtin_prefetch(&rv[i[k]]);
            __builtin_prefetch((const char *)&rv[i[k]] + sizeof rv[0] - 1);
        }
    }
}

/* How prefetch_slot asks for a line. */
enum slot_use {
    SLOT_READ,   /* to be read */
    SLOT_WRITE,  /* to be written, as the CPU's plain prefetch does it */
    SLOT_WRITE_W /* to be written, with PREFETCHW (which this CPU has) */
};

/* Ask for the line at a. */
HGL_PREFETCHES void prefetch_line(const char *a, enum slot_use use)
{
#if defined(__x86_64__) || defined(__i386__)
    if (use == SLOT_WRITE_W)
        __asm__ volatile("prefetchw %0" ::"m"(*a));
    else
        __builtin_prefetch(a); /* (x86's prefetch has no write form) */
#else
    if (use == SLOT_READ)
        __builtin_prefetch(a);
    else
        __builtin_prefetch(a, 1);
#endif
}

/* The cache lines of prepared triangle p that the batch writes and reads
 * (its first `bytes`, slot_bytes).  To be read: another thread may have
 * set it up, so that it is in that thread's cache, not this one's.  To be
 * written: the thread that drew it last may be another, and until this one
 * holds its lines its stores wait, and with them the loads that they
 * cannot answer. */
HGL_PREFETCHES void prefetch_slot(const struct hgl_prepared *p, size_t bytes, enum slot_use use)
{
    for (size_t o = 0; o < bytes; o += 64)
        prefetch_line((const char *)p + o, use);
    prefetch_line((const char *)p + bytes - 1, use);
}

/* The bytes of a prepared triangle that a batch under st writes and reads. */
static size_t slot_bytes(const struct hgl_raster_state *st)
{
    return st->nclip || st->fog ? HGL_PREPARED_SHARED : HGL_PREPARED_PLAIN;
}

/* Do rows y0 up to y1 meet rows b0 up to b1 (a band)? */
static inline bool rows_meet(int y0, int y1, int b0, int b1)
{
    return y1 > b0 && y0 < b1;
}

/* A thread's counts of the batch it draws (choose_bands reads them). */
struct tally {
    struct hgl_band_count *c;
    uint32_t *rows;
};

static struct tally thread_tally(struct hgl_context *ctx, int index)
{
    return (struct tally){&ctx->band_count[index], ctx->band_rows + (size_t)index * ctx->bin_stride};
}

/* A triangle of box `box` that draws something, its part from row y0 on. */
static inline void tally_add(struct tally t, const struct hgl_rect *box, int y0)
{
    t.c->drawn++;
    t.c->area += (uint64_t)(box->x1 - box->x0) * (uint64_t)(box->y1 - box->y0);
    t.rows[(box->y0 > y0 ? box->y0 : y0) / HGL_TILE_H]++;
}

/* A chunk's triangles in groups of four from its first (quad: with the
 * boxes of a group found at once, hgl_blinn_quad). */
struct setup_group {
    bool quad;
    int band_y0, band_y1;                /* only triangles whose box meets these rows */
    const uint8_t *keep;                 /* (fused, in bands: triangle t's vertices are
                                            those of t0 + keep[t - t0]) */
    const struct hgl_rvertex *vs[4][4]; /* each triangle's tri_rverts */
    struct hgl_box_quad q;
    /* the kernels' ftex_quad, where the texture planes and the float
     * texture stage's constants are made a group at a time (else NULL),
     * and what it made of the group */
    void (*ftex_quad)(const struct hgl_sampler *sm, const double es[3][3][4],
                      const float *const tc[4][3], struct hgl_ftex_quad *out);
    struct hgl_ftex_quad tq;
    /* with ftex_quad, the finished lanes that are small boxes drawn at
     * once from the group (hgl_raster_quad) with plan in rect, each
     * counted in tl as draw_each counts it */
    const struct hgl_raster_plan *plan;
    struct hgl_rect rect;
    struct tally tl;
};

/* The number in the batch of the chunk's t-th triangle to set up (t from
 * t0): t itself, or in bands the one band_tris kept in that place. */
static inline size_t group_tri(const struct setup_group *g, size_t t, size_t t0)
{
    return g->keep ? t0 + g->keep[t - t0] : t;
}

/* Set up triangle t of the chunk from t0 to t1 into p, in order (g: the
 * group it is in, made when t is the group's first); false when it draws
 * nothing in g's rows. */
static bool prepare(const struct draw_job *j, size_t t, size_t t0, size_t t1,
                    const struct hgl_rvertex *v, struct setup_group *g, struct hgl_prepared *p)
{
    const struct hgl_rvertex *one[4], *const *vs = one;
    if (!g->quad) {
        tri_rverts(j, group_tri(g, t, t0), t0, v, one);
    } else {
        const int lane = (int)((t - t0) & 3u);
        if (lane == 0) {
            if (!j->fused)
                prefetch_tris(j, t + 8, t1); /* (two groups ahead) */
            const size_t n = t1 - t < 4 ? t1 - t : 4;
            const struct hgl_rvertex *tri[4][3];
            for (size_t k = 0; k < n; k++) {
                /* (each pointer stored where it is read, one by one: a copy
                 * of several at once would wait for their stores to land) */
                const struct hgl_rvertex *vk[4];
                tri_rverts(j, group_tri(g, t + k, t0), t0, v, vk);
                for (int i = 0; i < 4; i++)
                    g->vs[k][i] = vk[i];
                for (int i = 0; i < 3; i++)
                    tri[k][i] = vk[i];
            }
            hgl_blinn_quad(j->st, tri, (int)n, &g->q);
            if (g->ftex_quad && g->q.finished) {
                const float *tc[4][3];
                for (int k = 0; k < 4; k++)
                    for (int i = 0; i < 3; i++)
                        tc[k][i] = tri[(size_t)k < n ? k : 0][i]->attr + 4;
                g->ftex_quad(j->st->sampler, (const double(*)[3][4])g->q.es, (const float *const(*)[3])tc,
                             &g->tq);
            }
        }
        vs = g->vs[lane];
        if ((g->q.decided >> lane & 1u) && (g->q.drawn >> lane & 1u) &&
            !rows_meet(g->q.y0[lane], g->q.y1[lane], g->band_y0, g->band_y1))
            return false;
        if (g->q.finished >> lane & 1u) {
            if (g->ftex_quad) {
                /* (drawn here, or culled: nothing left for the caller) */
                const enum hgl_quad_draw d = hgl_raster_quad(g->plan, &g->q, lane, &g->tq, vs, g->rect);
                if (d == HGL_QUAD_DRAWN && g->tl.c) {
                    const struct hgl_rect box = {g->q.x0[lane], g->q.y0[lane], g->q.x1[lane], g->q.y1[lane]};
                    tally_add(g->tl, &box, g->band_y0);
                }
                if (d != HGL_QUAD_SETUP)
                    return false;
            }
            if (!hgl_setup_quad(j->st, &g->q, lane, &p->tri))
                return false;
            hgl_prepare_attrs(j->st, vs[0], vs[1], vs[2], vs[3], p, g->ftex_quad ? &g->tq : NULL, lane);
            return true;
        }
        if (g->q.decided >> lane & 1u) {
            if (!(g->q.drawn >> lane & 1u) || !hgl_setup_box_quad(j->st, &g->q, lane, &p->tri))
                return false;
            return hgl_prepare_finish(j->st, vs[0], vs[1], vs[2], vs[3], p);
        }
    }
    return hgl_prepare_box(j->st, vs[0], vs[1], vs[2], p) &&
           rows_meet(p->tri.box.y0, p->tri.box.y1, g->band_y0, g->band_y1) &&
           hgl_prepare_finish(j->st, vs[0], vs[1], vs[2], vs[3], p);
}

#define BATCH_CHUNKS ((BATCH + SETUP_CHUNK - 1) / SETUP_CHUNK)

/* A monotonic clock, in nanoseconds. */
static uint64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

/* The end of chunk c of the batch (its triangles are c * SETUP_CHUNK on). */
static size_t chunk_end(const struct draw_job *j, size_t c)
{
    return (c + 1) * SETUP_CHUNK < j->ntris ? (c + 1) * SETUP_CHUNK : j->ntris;
}

/* The tiles a prepared triangle's box meets: nx across and ny down from
 * tile `first` (the box is inside the framebuffer); and its slot in
 * batch_prep. */
struct tile_span {
    int first, nx, ny;
    uint32_t slot;
};

static struct tile_span box_tiles(const struct hgl_prepared *p, int tw, size_t slot)
{
    const struct hgl_rect *b = &p->tri.box;
    const unsigned tx0 = (unsigned)b->x0 / HGL_TILE_W, ty0 = (unsigned)b->y0 / HGL_TILE_H;
    return (struct tile_span){(int)(ty0 * (unsigned)tw + tx0),
                              (int)((unsigned)(b->x1 - 1) / HGL_TILE_W - tx0 + 1),
                              (int)((unsigned)(b->y1 - 1) / HGL_TILE_H - ty0 + 1), (uint32_t)slot};
}

/* Every tile b of the n spans, in the spans' order: counted in pos[b]
 * (list NULL), or the span's slot written to list[pos[b]++]. */
static void bin_pass(const struct tile_span *span, size_t n, int tw, uint32_t *pos,
                     uint32_t *list)
{
    for (size_t k = 0; k < n; k++) {
        const int nx = span[k].nx, ny = span[k].ny;
        if (nx == 1 && ny == 1) { /* (a small triangle's, mostly) */
            if (list)
                list[pos[span[k].first]++] = span[k].slot;
            else
                pos[span[k].first]++;
            continue;
        }
        for (int y = 0, b = span[k].first; y < ny; y++, b += tw)
            for (int x = 0; x < nx; x++) {
                if (list)
                    list[pos[b + x]++] = span[k].slot;
                else
                    pos[b + x]++;
            }
    }
}

/* Set up chunk c of the batch into its slots of batch_prep, and put the
 * tiles of its triangles that draw something at span[n] on, in order;
 * returns the new number of spans. */
static size_t setup_chunk(const struct draw_job *j, size_t c, struct tile_span *span, size_t n,
                          struct tally tl)
{
    struct hgl_context *ctx = j->ctx;
    const int tw = ctx->fb.tiles_x;
    const size_t t0 = c * SETUP_CHUNK, t1 = chunk_end(j, c);
    struct hgl_rvertex made[3 * SETUP_CHUNK]; /* (fused: the chunk's vertices) */
    if (j->fused)
        transform_tris(j, t0, t1, made);
    /* The triangles that draw something, packed in order from the chunk's
     * first slot: one that draws nothing leaves its slot to the next, so
     * that a field of triangles mostly refused (sub-pixel ones) writes a
     * few slots over and over, in the cache, rather than a slot each. */
    size_t kept = 0;
    struct setup_group g = {.quad = hgl_box_quad_ok(), .band_y0 = INT_MIN, .band_y1 = INT_MAX};
    const enum slot_use write_use = ctx->bin_prefetchw ? SLOT_WRITE_W : SLOT_WRITE;
    const size_t bytes = slot_bytes(j->st);
    for (size_t k = 0; k < PREP_AHEAD && t0 + k < t1; k++)
        prefetch_slot(&ctx->batch_prep[t0 + k], bytes, write_use);
    for (size_t t = t0; t < t1; t++) {
        struct hgl_prepared *p = &ctx->batch_prep[t0 + kept];
        if (!prepare(j, t, t0, t1, made, &g, p))
            continue;
        span[n++] = box_tiles(p, tw, t0 + kept);
        tally_add(tl, &p->tri.box, 0);
        kept++;
        if (t0 + kept + PREP_AHEAD < t1)
            prefetch_slot(p + PREP_AHEAD, bytes, write_use);
    }
    return n;
}

/* The spans a thread made of chunk `chunk`: span[begin] up to span[end]. */
struct chunk_spans {
    size_t chunk, begin, end;
};

/* Thread index's lists of the tiles, from the spans of the ng chunks it
 * set up (in the order it took them, which the lists are not: they are in
 * the chunks' order): tile b's slots are bin_list[k] for k from start[b]
 * up to start[b + 1], start the thread's row of bin_start, in a part of
 * bin_list of the thread's own. */
static void bin_lists(struct hgl_context *ctx, int index, const struct tile_span *span,
                      struct chunk_spans *group, size_t ng)
{
    const int tw = ctx->fb.tiles_x, nt = ctx->fb.tiles_x * ctx->fb.tiles_y;
    for (size_t i = 1; i < ng; i++) /* (a few runs in order already) */
        for (size_t k = i; k > 0 && group[k - 1].chunk > group[k].chunk; k--) {
            const struct chunk_spans g = group[k];
            group[k] = group[k - 1];
            group[k - 1] = g;
        }
    uint32_t *start = ctx->bin_start + (size_t)index * ctx->bin_stride;
    uint32_t *pos = ctx->bin_pos + (size_t)index * ctx->bin_stride;
    memset(pos, 0, (size_t)nt * sizeof *pos);
    for (size_t i = 0; i < ng; i++)
        bin_pass(span + group[i].begin, group[i].end - group[i].begin, tw, pos, NULL);
    uint32_t total = 0;
    for (int b = 0; b < nt; b++)
        total += pos[b];
    /* (every triangle in every tile at most: BATCH * nt in all) */
    uint32_t at = total ? atomic_fetch_add_explicit(&ctx->bin_used, total, memory_order_relaxed) : 0;
    for (int b = 0; b < nt; b++) {
        start[b] = at;
        at += pos[b];
        pos[b] = start[b];
    }
    start[nt] = at;
    for (size_t i = 0; i < ng; i++)
        bin_pass(span + group[i].begin, group[i].end - group[i].begin, tw, pos, ctx->bin_list);
}

/* Where a thread takes the items of a run from: the share of thread
 * `share` of n items (hgl_pool_range), [lo, hi); `left` shares to go. */
struct claim_state {
    size_t n, lo, hi;
    int share, left, count;
};

static struct claim_state claim_start(size_t n, int index, int count)
{
    struct claim_state s = {.n = n, .share = index, .left = count, .count = count};
    hgl_pool_range(n, index, count, &s.lo, &s.hi);
    return s;
}

/* The next item for the thread: of its own share while any is left, then
 * of the others' in turn; false when none is left anywhere. */
static bool claim_next(struct hgl_claim *claim, struct claim_state *s, size_t *item)
{
    while (s->left > 0) {
        const size_t k = s->lo + atomic_fetch_add_explicit(&claim[s->share].next, 1u,
                                                           memory_order_relaxed);
        if (k < s->hi) {
            *item = hgl_pool_claim_backward ? s->hi - 1 - (k - s->lo) : k;
            return true;
        }
        s->share = s->share + 1 < s->count ? s->share + 1 : 0;
        s->left--;
        hgl_pool_range(s->n, s->share, s->count, &s->lo, &s->hi);
    }
    return false;
}

/* Tile b's triangles, the slots of the threads' lists for it merged in
 * the order of the slots, which is the order they were drawn in (each
 * thread's list is in it: its chunks come to it in order); returns how
 * many. */
static size_t tile_order(const struct hgl_context *ctx, int b, int count, uint32_t *order)
{
    const uint32_t *list = ctx->bin_list;
    uint32_t e[HGL_POOL_MAX_THREADS], end[HGL_POOL_MAX_THREADS];
    int m = 0; /* (the lists with slots left) */
    for (int i = 0; i < count; i++) {
        const uint32_t *start = ctx->bin_start + (size_t)i * ctx->bin_stride;
        if (start[b] < start[b + 1]) {
            e[m] = start[b];
            end[m++] = start[b + 1];
        }
    }
    size_t n = 0;
    while (m > 1) {
        int first = 0;
        for (int i = 1; i < m; i++)
            if (list[e[i]] < list[e[first]])
                first = i;
        order[n++] = list[e[first]++];
        if (e[first] == end[first]) {
            m--;
            e[first] = e[m];
            end[first] = end[m];
        }
    }
    if (m == 1) {
        memcpy(order + n, list + e[0], (end[0] - e[0]) * sizeof *order);
        n += end[0] - e[0];
    }
    return n;
}

/* In bands, fused, from a source other than plain float arrays: of the
 * triangles of t0 .. t1 - 1 (at most SETUP_CHUNK), those that may draw in
 * rows b0 up to b1 (hgl_band_keep: the others are drawn by the other
 * bands' threads, and this one neither finds their boxes nor sets them
 * up); returns how many.  Every vertex is made whole into out, as
 * transform_tris makes them, and the kept ones' numbers (from t0) are put
 * in keep, in order (g->keep).  (The kept ones are found through keep
 * rather than copied to the front: 0.98.) */
static size_t band_tris(const struct draw_job *j, size_t t0, size_t t1, struct setup_group *g,
                        struct hgl_rvertex *out, uint8_t *keep)
{
    _Static_assert(SETUP_CHUNK <= 256, "hgl_band_keep numbers a chunk's triangles in a byte");
    transform_tris(j, t0, t1, out);
    g->keep = keep;
    return hgl_band_keep(j->st, out, t1 - t0, g->band_y0, g->band_y1, keep);
}

/* In bands, fused, from plain float arrays (j->plain's yw and tris): this
 * thread's share of the batch's chunks (index of count, each a run of
 * them), their vertices' clip y and w alone, and for every band the
 * triangles of each that may draw in it (hgl_band_keep_yw, into
 * ctx->band_keep and band_kept); then, after the threads' barrier, each
 * band's thread makes only its kept triangles whole.  (Each thread made the
 * y and w of every vertex before, about 6% of its time at two threads.
 * Not inline, so that its y and w stay out of draw_each's frame: inlined,
 * small_tris at one thread, where it is not called, once took 1.06 times as
 * long with the same instructions; paired again later, in a slower spell,
 * it did not.) */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void band_keep_shared(const struct draw_job *j, int index, int count)
{
    _Static_assert(SETUP_CHUNK <= 256 && SETUP_CHUNK <= UINT16_MAX,
                   "hgl_band_keep_yw numbers a chunk's triangles in a byte");
    struct hgl_context *ctx = j->ctx;
    const size_t chunks = (j->ntris + SETUP_CHUNK - 1) / SETUP_CHUNK;
    float y[3][SETUP_CHUNK], w[3][SETUP_CHUNK];
    float *const yv[3] = {y[0], y[1], y[2]}, *const wv[3] = {w[0], w[1], w[2]};
    const float *const yc[3] = {y[0], y[1], y[2]}, *const wc[3] = {w[0], w[1], w[2]};
    const size_t c1 = chunks * (size_t)(index + 1) / (size_t)count;
    for (size_t c = chunks * (size_t)index / (size_t)count; c < c1; c++) {
        const size_t t0 = c * SETUP_CHUNK, n = j->ntris - t0 < SETUP_CHUNK ? j->ntris - t0 : SETUP_CHUNK;
        j->plain->yw(j->src_arg, j->vs, j->seq_first + 3 * t0, n, yv, wv);
        for (int b = 0; b < count; b++)
            ctx->band_kept[(size_t)b * BATCH_CHUNKS + c] = (uint16_t)hgl_band_keep_yw(
                j->st, yc, wc, n, j->band_y[b], j->band_y[b + 1], ctx->band_keep + (size_t)b * BATCH + t0);
    }
    hgl_pool_barrier(ctx->pool);
}

/* The batch's triangles set up one after the other, each drawn at once:
 * every one with one thread; with the threads in bands (j->bands), those
 * that meet thread index's band of rows, in it. */
static void draw_each(const struct draw_job *j, const struct hgl_raster_plan *plan, int index,
                      int count)
{
    struct hgl_context *ctx = j->ctx;
    struct hgl_prepared p;
    struct hgl_rvertex made[3 * SETUP_CHUNK]; /* (fused: the chunk's vertices) */
    struct setup_group g = {.quad = hgl_box_quad_ok(), .band_y0 = INT_MIN, .band_y1 = INT_MAX};
    if (plan->tiny_tex) /* (the small boxes' texture stage reads them) */
        g.ftex_quad = plan->k->ftex_quad;
    struct tally tl = {NULL, NULL};
    uint8_t keep[SETUP_CHUNK];
    if (count > 1) {
        g.band_y0 = j->band_y[index];
        g.band_y1 = j->band_y[index + 1];
        tl = thread_tally(ctx, index);
    }
    const struct hgl_rect r = {INT_MIN, g.band_y0, INT_MAX, g.band_y1};
    g.plan = plan;
    g.rect = r;
    g.tl = tl;
    const bool shared = j->fused && count > 1 && j->plain && j->plain->yw && j->plain->tris;
    if (shared)
        band_keep_shared(j, index, count);
    const uint64_t start = count > 1 ? now_ns() : 0; /* (the band's own work) */
    for (size_t t0 = 0; t0 < j->ntris; t0 += SETUP_CHUNK) {
        size_t t1 = t0 + SETUP_CHUNK < j->ntris ? t0 + SETUP_CHUNK : j->ntris;
        if (shared) { /* (the band's kept triangles of the chunk, made whole) */
            const size_t n = ctx->band_kept[(size_t)index * BATCH_CHUNKS + t0 / SETUP_CHUNK];
            j->plain->tris(j->src_arg, j->vs, j->seq_first + 3 * t0,
                           ctx->band_keep + (size_t)index * BATCH + t0, n, made);
            t1 = t0 + n;
        } else if (j->fused && count > 1) /* (in bands: the triangles that may meet the band) */
            t1 = t0 + band_tris(j, t0, t1, &g, made, keep);
        else if (j->fused)
            transform_tris(j, t0, t1, made);
        for (size_t t = t0; t < t1; t++)
            if (prepare(j, t, t0, t1, made, &g, &p)) {
                if (tl.c)
                    tally_add(tl, &p.tri.box, g.band_y0);
                hgl_raster_planned(plan, &p, r);
            }
    }
    if (tl.c)
        tl.c->ns = now_ns() - start;
}

static void raster_job(void *arg, int index, int count)
{
    const struct draw_job *j = arg;
    struct hgl_context *ctx = j->ctx;
    (void)index;
    struct hgl_raster_plan plan; /* (the batch's state and framebuffer) */
    hgl_raster_plan(&plan, j->st, &ctx->fb);
    /* (small textured boxes' pixels held back by the texture stage: this
     * thread's, written by the end of the run) */
    struct hgl_ftex_queue held;
    if (plan.tiny_tex) {
        memset(&held, 0, sizeof held);
        plan.queue = &held;
    }
    if (count == 1 || j->bands) {
        draw_each(j, &plan, index, count);
        hgl_raster_flush(&plan);
        return;
    }
    const int tw = ctx->fb.tiles_x, nt = ctx->fb.tiles_x * ctx->fb.tiles_y;
    const size_t chunks = (j->ntris + SETUP_CHUNK - 1) / SETUP_CHUNK;
    /* 1: chunks of the batch, each to the first thread free to take it, its
     * own share first (the vertices of a thread's chunks then follow each
     * other in the arrays) */
    struct tile_span *span = ctx->bin_span + (size_t)index * BATCH;
    struct chunk_spans group[BATCH_CHUNKS];
    const struct tally tl = thread_tally(ctx, index);
    size_t n = 0, ng = 0, c;
    struct claim_state cs = claim_start(chunks, index, count);
    while (claim_next(ctx->claim_chunk, &cs, &c)) {
        group[ng].chunk = c;
        group[ng].begin = n;
        n = setup_chunk(j, c, span, n, tl);
        group[ng++].end = n;
    }
    bin_lists(ctx, index, span, group, ng);
    hgl_pool_barrier(ctx->pool);
    /* 2: the tiles, each to the first thread free to take it, its own share first */
    uint32_t *order = ctx->bin_order + (size_t)index * BATCH; /* (the tile's triangles) */
    struct claim_state ts = claim_start((size_t)nt, index, count);
    const size_t bytes = slot_bytes(j->st);
    for (size_t b; claim_next(ctx->claim_tile, &ts, &b);) {
        const int x0 = (int)b % tw * HGL_TILE_W, y0 = (int)b / tw * HGL_TILE_H;
        const struct hgl_rect r = {x0, y0, x0 + HGL_TILE_W, y0 + HGL_TILE_H};
        const size_t m = tile_order(ctx, (int)b, count, order);
        for (size_t k = 0; k < m; k++) {
            if (k + PREP_AHEAD < m)
                prefetch_slot(&ctx->batch_prep[order[k + PREP_AHEAD]], bytes, SLOT_READ);
            hgl_raster_planned(&plan, &ctx->batch_prep[order[k]], r);
        }
    }
    hgl_raster_flush(&plan);
}

/* GL_TRIANGLES of one batch (seq) in one run of the pool: the vertices
 * transformed, and after a barrier (none when fused: each chunk's own
 * vertices, transformed as it is set up) the triangles set up, binned and
 * drawn as raster_job draws a batch, with no assembling on the calling
 * thread in between (which would leave the workers idle while it runs). */
static void transform_raster_job(void *arg, int index, int count)
{
    const struct draw_job *j = arg;
    if (!j->fused) {
        transform_job(arg, index, count);
        if (count > 1)
            hgl_pool_barrier(j->ctx->pool);
    }
    raster_job(arg, index, count);
}

/* Is a batch too small to be worth waking the workers for? */
static bool small_batch(const struct draw_job *j)
{
    if (j->ntris >= PARALLEL_MIN_TRIS)
        return false;
    const struct hgl_rvertex *rv = j->ctx->rverts;
    size_t area = 0;
    struct hgl_prepared p;
    for (size_t t = 0; t < j->ntris && area < PARALLEL_MIN_AREA; t++) {
        size_t seq[4];
        const size_t *i = tri_vertices(j, t, seq);
        if (hgl_prepare_box(j->st, &rv[i[0]], &rv[i[1]], &rv[i[2]], &p))
            area += (size_t)(p.tri.box.x1 - p.tri.box.x0) * (size_t)(p.tri.box.y1 - p.tri.box.y0);
    }
    return area < PARALLEL_MIN_AREA;
}

void hgl_free_bins(struct hgl_context *ctx)
{
    free(ctx->batch_prep);
    free(ctx->bin_start);
    free(ctx->bin_pos);
    free(ctx->bin_list);
    free(ctx->bin_span);
    free(ctx->bin_order);
    free(ctx->band_rows);
    free(ctx->band_keep);
    free(ctx->band_kept);
    ctx->band_rows = NULL;
    ctx->band_keep = NULL;
    ctx->band_kept = NULL;
    ctx->batch_prep = NULL;
    ctx->bin_start = ctx->bin_pos = ctx->bin_list = ctx->bin_order = NULL;
    ctx->bin_span = NULL;
    ctx->bin_tiles = ctx->bin_threads = 0;
}

/* The setups and tile lists of the threads' batches (for nt tiles and
 * the pool's threads), allocated once (again when the framebuffer grows);
 * false without them. */
static bool bins_ready(struct hgl_context *ctx, int nt)
{
    if (nt <= ctx->bin_tiles && ctx->pool_threads <= ctx->bin_threads && ctx->batch_prep)
        return true;
    const size_t n = (size_t)nt;
    hgl_free_bins(ctx);
    const size_t threads = ctx->pool_threads > 1 ? (size_t)ctx->pool_threads : 1;
    /* (each thread's rows on cache lines of their own) */
    ctx->bin_stride = (n + 1 + 15u) / 16u * 16u;
    ctx->batch_prep = malloc(BATCH * sizeof *ctx->batch_prep);
    ctx->bin_start = aligned_alloc(64, threads * ctx->bin_stride * sizeof *ctx->bin_start);
    ctx->bin_pos = aligned_alloc(64, threads * ctx->bin_stride * sizeof *ctx->bin_pos);
    ctx->bin_list = malloc(BATCH * n * sizeof *ctx->bin_list); /* (every triangle in every tile) */
    ctx->bin_span = malloc(threads * BATCH * sizeof *ctx->bin_span);
    ctx->bin_order = malloc(threads * BATCH * sizeof *ctx->bin_order);
    ctx->band_rows = calloc(threads * ctx->bin_stride, sizeof *ctx->band_rows);
    ctx->band_keep = malloc(threads * BATCH);
    ctx->band_kept = malloc(threads * BATCH_CHUNKS * sizeof *ctx->band_kept);
    ctx->bin_tiles = nt;
    ctx->bin_threads = (int)threads;
    ctx->bin_prefetchw = hgl_cpu_prefetchw();
    if (ctx->batch_prep && ctx->bin_start && ctx->bin_pos && ctx->bin_list && ctx->bin_span &&
        ctx->bin_order && ctx->band_rows && ctx->band_keep && ctx->band_kept)
        return true;
    hgl_free_bins(ctx);
    return false;
}

/* The framebuffer's tile lists ready for the threads' run of a batch
 * (raster_job): false without them. */
static bool bins_for_run(struct hgl_context *ctx)
{
    const int nt = ctx->fb.tiles_x * ctx->fb.tiles_y;
    if (nt <= 0 || !bins_ready(ctx, nt))
        return false;
    atomic_store_explicit(&ctx->bin_used, 0u, memory_order_relaxed);
    for (int i = 0; i < ctx->pool_threads && i < HGL_POOL_MAX_THREADS; i++) {
        atomic_store_explicit(&ctx->claim_chunk[i].next, 0u, memory_order_relaxed);
        atomic_store_explicit(&ctx->claim_tile[i].next, 0u, memory_order_relaxed);
    }
    return true;
}

/* Pixels a box has on average, at most, in a batch that the threads draw
 * in bands; and the share of the triangles set up that must draw
 * something (BAND_DRAWN_NUM / BAND_DRAWN_DEN). */
#define BAND_BOX_PIXELS 64
#define BAND_DRAWN_NUM 3
#define BAND_DRAWN_DEN 4
#define BAND_STAY 1.0       /* rows' triangles a boundary stays within (choose_bands) */

/* The triangles of the batch before, over the threads' rows, that have
 * their part from tile row r on (tally_add). */
static uint64_t band_weight(const struct hgl_context *ctx, int count, int r)
{
    uint64_t w = 0;
    for (int i = 0; i < count; i++)
        w += ctx->band_rows[(size_t)i * ctx->bin_stride + (size_t)r];
    return w;
}

/* Whether the count threads draw batch j in bands of rows rather than in
 * tiles after binning, and the bands; from the counts of the batch the
 * threads drew before (cleared here for this one's).
 * In bands, each thread sets up the whole batch in order and draws what
 * meets its band: no setup is made in one thread's cache and read from
 * another's, for the cost of finding the box (and, fused, transforming the
 * vertices) of every triangle on every thread.  That pays where nearly
 * every triangle draws a few pixels, each set up where it is transformed
 * (fused: a field of small triangles); where most are refused (sub-pixel
 * ones) or big, the boxes and the pixels are the work, and tiles share
 * them better.  The bands are rows of whole tiles (the tiles' depth bounds
 * and deferred clears are then each one thread's), with the batch before's
 * triangles shared out between them as fast as each thread drew. */
static void choose_bands(struct hgl_context *ctx, struct draw_job *j)
{
    const int count = ctx->pool_threads, ty = ctx->fb.tiles_y;
    uint64_t drawn = 0, area = 0;
    for (int i = 0; i < count; i++) {
        drawn += ctx->band_count[i].drawn;
        area += ctx->band_count[i].area;
    }
    const uint64_t tris = ctx->band_tris;
    j->bands = hgl_pool_bands == HGL_BANDS_ALWAYS ||
               (hgl_pool_bands == HGL_BANDS_AUTO && j->fused && tris > 0 &&
                drawn * BAND_DRAWN_DEN >= tris * BAND_DRAWN_NUM && area <= drawn * BAND_BOX_PIXELS);
    if (j->bands) {
        /* Each thread's share of the triangles: as many each, or after a
         * run in bands, in proportion to how many each drew in a
         * nanosecond then (one core of the machine may be slower than the
         * other, for a while), an eighth of it with seven eighths of the
         * share before (a batch's rate is noisy), and at
         * least a quarter of an even share (an empty band's thread has a
         * rate to measure again soon). */
        double share[HGL_POOL_MAX_THREADS], sum = 0.0;
        bool timed = true;
        for (int i = 0; i < count; i++)
            timed = timed && ctx->band_count[i].ns > 0 && ctx->band_count[i].drawn > 0;
        for (int i = 0; i < count; i++) {
            share[i] = timed ? (double)ctx->band_count[i].drawn / (double)ctx->band_count[i].ns : 1.0;
            sum += share[i];
        }
        double floor_sum = 0.0;
        for (int i = 0; i < count; i++) {
            share[i] /= sum;
            if (timed && ctx->band_timed)
                share[i] = 0.125 * share[i] + 0.875 * ctx->band_share[i];
            if (share[i] < 0.25 / count)
                share[i] = 0.25 / count;
            floor_sum += share[i];
        }
        for (int i = 0; i < count; i++)
            ctx->band_share[i] = share[i] /= floor_sum;
        ctx->band_timed = timed;
        /* the bands: rows of tiles, each row to the band that holds most
         * of its triangles at the shares' cumulative sums; but a boundary
         * of the last batch's bands stays where it was while it is within
         * BAND_STAY of a row's triangles of where this batch's would be
         * (a boundary that moves takes its row's pixels from one thread's
         * cache to another's: moved to and fro by the noise of the counts
         * and rates, it cost small_tris 1.4% of its two-thread frame) */
        const bool last = ctx->band_last_count == count && ctx->band_last_rows == ty;
        uint64_t total = 0;
        for (int r = 0; r < ty; r++)
            total += band_weight(ctx, count, r);
        j->band_y[0] = INT_MIN;
        j->band_y[count] = INT_MAX;
        double upto = 0.0, sum_w = 0.0;
        int r = 0;
        for (int k = 1; k < count; k++) {
            upto += share[k - 1];
            if (total == 0) { /* (rows in proportion) */
                j->band_y[k] = (int)(ty * upto + 0.5) * HGL_TILE_H;
                continue;
            }
            const double want = (double)total * upto;
            while (r < ty && sum_w + 0.5 * (double)band_weight(ctx, count, r) < want)
                sum_w += (double)band_weight(ctx, count, r++);
            j->band_y[k] = r * HGL_TILE_H;
            const int rl = last ? ctx->band_last[k] / HGL_TILE_H : -1;
            if (last && rl >= 0 && rl <= ty && rl >= j->band_y[k - 1] / HGL_TILE_H) {
                double below = 0.0; /* (the weight of rows 0 .. rl - 1) */
                for (int q = 0; q < rl; q++)
                    below += (double)band_weight(ctx, count, q);
                const int row = want < below ? rl - 1 : rl; /* (the row it would move past) */
                const double row_w = row >= 0 && row < ty ? (double)band_weight(ctx, count, row) : 0.0;
                if (fabs(want - below) <= BAND_STAY * row_w)
                    j->band_y[k] = rl * HGL_TILE_H;
            }
            if (j->band_y[k] < j->band_y[k - 1])
                j->band_y[k] = j->band_y[k - 1];
        }
    }
    ctx->band_last_count = j->bands ? count : 0;
    ctx->band_last_rows = ty;
    memcpy(ctx->band_last, j->band_y, sizeof ctx->band_last);
    for (int i = 0; i < count; i++) {
        ctx->band_count[i].drawn = ctx->band_count[i].area = ctx->band_count[i].ns = 0;
        memset(ctx->band_rows + (size_t)i * ctx->bin_stride, 0,
               ctx->bin_stride * sizeof *ctx->band_rows);
    }
    ctx->band_tris = j->ntris;
}

/* (not inline: emit_triangle, which calls it once a batch, runs once a
 * triangle, and would save and restore registers for it each time) */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void flush_batch(struct draw_job *j)
{
    struct hgl_context *ctx = j->ctx;
    if (j->ntris == 0)
        return;
    struct hgl_pool *pl = pool(ctx);
    hgl_fb_settle(&ctx->fb); /* (so that a batch after every tile is drawn into checks none) */
    /* (small_batch reads the vertices, which a fused batch has yet to
     * transform) */
    if (pl && (j->fused || !small_batch(j)) && bins_for_run(ctx)) {
        choose_bands(ctx, j);
        hgl_pool_run(pl, raster_job, j);
    } else {
        raster_job(j, 0, 1); /* (also if the bins could not be allocated) */
    }
    j->ntris = 0;
}

static void emit_line(void *user, size_t i0, size_t i1, size_t pv)
{
    struct draw_job *j = user;
    const struct hgl_rvertex *rv = j->ctx->rverts;
    if (j->stipple_each)
        j->ctx->line_stipple_counter = 0;
    hgl_draw_line(j->st, &j->ctx->fb, &rv[i0], &rv[i1], &rv[pv]);
}

void hgl_transform_for_raster(struct hgl_context *ctx, const struct hgl_vertex *v,
                              struct hgl_rvertex *out)
{
    struct hgl_vertex_state vs;
    /* The raster position's texture coordinates are kept whether or not
     * texturing is on (spec 2.12). */
    derive_vertex_state(ctx, true, &vs);
    vs.eye_position = true;
    struct hgl_vertex_in in = {v->obj, v->color, v->texcoord, v->normal, v->back_color};
    hgl_transform_vertex(&vs, &in, out);
}

/* --- polygons drawn as outlines or vertices (glPolygonMode) ------------- */

/* The facing of polygon idx[0..n-1]: the sign of its window-space area when
 * every vertex is in front of the eye (spec 2.13.1), else of the
 * homogeneous determinant of its first triangle. */
static bool polygon_front(const struct hgl_raster_state *st, const struct hgl_rvertex *rv,
                          const size_t *idx, size_t n)
{
    double area = 0.0;
    bool in_front = true;
    for (size_t i = 0; i < n; i++)
        in_front &= rv[idx[i]].clip[3] > 0.0f;
    if (in_front) {
        for (size_t i = 0; i < n; i++) {
            const float *a = rv[idx[i]].clip, *b = rv[idx[(i + 1) % n]].clip;
            double ax = a[0] / a[3] * st->sx, ay = a[1] / a[3] * st->sy;
            double bx = b[0] / b[3] * st->sx, by = b[1] / b[3] * st->sy;
            area += ax * by - bx * ay;
        }
    } else {
        double V[3][3];
        for (int k = 0; k < 3; k++)
            hgl_fold_vertex(st, rv[idx[k]].clip, V[k]);
        double e[3];
        hgl_cross3(V[1], V[2], e);
        area = V[0][0] * e[0] + V[0][1] * e[1] + V[0][2] * e[2];
    }
    return (area > 0.0) == st->front_is_ccw;
}

/* Depth offset of the polygon for its outline or vertices: the slopes of
 * the plane of a triangle of it (spec 3.5.5). */
static double polygon_offset(const struct hgl_raster_state *st, const struct hgl_rvertex *rv,
                             const size_t *idx, size_t n)
{
    for (size_t k = 1; k + 1 < n; k++) {
        struct hgl_tri_setup tri;
        struct hgl_raster_state s = *st;
        s.cull = HGL_CULL_NONE;
        s.offset_fill = true;
        s.nclip = 0;
        s.clip = (struct hgl_rect){-(1 << 30), -(1 << 30), 1 << 30, 1 << 30};
        if (hgl_setup_triangle(&s, &rv[idx[0]], &rv[idx[k]], &rv[idx[k + 1]], &tri))
            return tri.depth_offset;
    }
    return st->offset_units_z;
}

/* One polygon under glPolygonMode: culled by its facing, then filled,
 * outlined along the edges whose first vertex has its edge flag set, or
 * drawn as its flagged vertices. */
static void unfilled_polygon(void *user, const size_t *idx, size_t n, size_t pv, bool flags)
{
    struct draw_job *j = user;
    struct hgl_context *ctx = j->ctx;
    const struct hgl_rvertex *rv = ctx->rverts;
    const struct hgl_raster_state *st = j->st;
    bool front = polygon_front(st, rv, idx, n);
    if ((st->cull & HGL_CULL_FRONT && front) || (st->cull & HGL_CULL_BACK && !front))
        return;
    GLenum mode = ctx->polygon_mode[front ? 0 : 1];
    if (mode == GL_FILL) {
        for (size_t k = 1; k + 1 < n; k++)
            (st->polygon_smooth ? hgl_draw_smooth_triangle : hgl_draw_triangle)(
                st, &ctx->fb, &rv[idx[0]], &rv[idx[k]], &rv[idx[k + 1]], &rv[pv]);
        return;
    }
    struct hgl_raster_state s = *st;
    bool offset = mode == GL_LINE ? st->offset_line : st->offset_point;
    double z = offset ? polygon_offset(st, rv, idx, n) : 0.0;
    s.line_offset_z = s.point_offset_z = z;
    /* A back face under two-sided lighting shows its back colors (spec
     * 2.13.1) on its outline and vertices too. */
    const bool back = st->two_sided && !front;
    ctx->line_stipple_counter = 0; /* an outline is one line to the stipple */
    for (size_t i = 0; i < n; i++) {
        if (flags && !ctx->verts[idx[i]].edge_flag)
            continue;
        struct hgl_rvertex a = rv[idx[i]], b = rv[idx[(i + 1) % n]], p = rv[pv];
        if (back) {
            memcpy(a.attr, rv[idx[i]].attr + 8, 4 * sizeof a.attr[0]);
            memcpy(b.attr, rv[idx[(i + 1) % n]].attr + 8, 4 * sizeof b.attr[0]);
            memcpy(p.attr, rv[pv].attr + 8, 4 * sizeof p.attr[0]);
        }
        /* under GL_FLAT, the polygon's provoking vertex gives the color */
        if (mode == GL_LINE)
            hgl_draw_line(&s, &ctx->fb, &a, &b, &p);
        else {
            if (st->flat)
                memcpy(a.attr, p.attr, 4 * sizeof a.attr[0]);
            hgl_draw_point(&s, &ctx->fb, &a);
        }
    }
}

/* Polygons of n vertices of type prim drawn with glPolygonMode (see
 * hgl_assemble_polygons). */
static void draw_unfilled(struct draw_job *j, enum hgl_prim prim, size_t n)
{
    hgl_assemble_polygons(prim, n, j->ctx->poly_idx, unfilled_polygon, j);
}

static void emit_triangle(void *user, size_t i0, size_t i1, size_t i2, size_t pv)
{
    struct draw_job *j = user;
    if (j->remap) {
        i0 = j->remap[i0];
        i1 = j->remap[i1];
        i2 = j->remap[i2];
        pv = j->remap[pv];
    }
    if (j->st->polygon_smooth) { /* one by one, in order, on this thread */
        const struct hgl_rvertex *rv = j->ctx->rverts;
        hgl_draw_smooth_triangle(j->st, &j->ctx->fb, &rv[i0], &rv[i1], &rv[i2], &rv[pv]);
        return;
    }
    size_t *i = j->ctx->batch_idx[j->ntris++];
    i[0] = i0;
    i[1] = i1;
    i[2] = i2;
    i[3] = pv;
    if (j->ntris == BATCH)
        flush_batch(j);
}

bool hgl_draw_can_index(const struct hgl_context *ctx, enum hgl_prim prim)
{
    return ctx->render_mode == GL_RENDER && hgl_prim_is_polygon(prim) &&
           ctx->polygon_mode[0] == GL_FILL && ctx->polygon_mode[1] == GL_FILL;
}

/* Room for nv transformed vertices in ctx->rverts; false (and
 * GL_OUT_OF_MEMORY) without it. */
static bool rverts_for(struct hgl_context *ctx, size_t nv)
{
    if (nv <= ctx->cap_rverts)
        return true;
    struct hgl_rvertex *p = nv > SIZE_MAX / sizeof *p ? NULL : realloc(ctx->rverts, nv * sizeof *p);
    if (!p) {
        hgl_error(ctx, GL_OUT_OF_MEMORY);
        return false;
    }
    ctx->rverts = p;
    ctx->cap_rverts = nv;
    return true;
}

/* Transform the nv vertices v (or made by src), then assemble and
 * rasterize n of them (the k-th is v[remap[k]], or v[k] with no remap; a
 * remap or a src only where hgl_draw_can_index, so only the filled
 * polygons' path reads them). */
static void draw_transformed(struct hgl_context *ctx, enum hgl_prim prim,
                             const struct hgl_vertex *v, hgl_vertex_fn src,
                             const struct hgl_plain_source *plain,
                             void *src_arg, size_t nv, const uint32_t *remap, size_t n)
{
    if (n < (prim == HGL_PRIM_POINTS ? 1u : hgl_prim_is_polygon(prim) ? 3u : 2u) || !ctx->fb.color)
        return;
    if (!ctx->batch_idx) {
        ctx->batch_idx = malloc(BATCH * sizeof *ctx->batch_idx);
        if (!ctx->batch_idx) {
            hgl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
    }
    struct hgl_raster_state st;
    hgl_derive_raster_state(ctx, &st);
    struct hgl_vertex_state vs;
    derive_vertex_state(ctx, st.sampler != NULL, &vs);
    struct draw_job job = {.ctx = ctx, .st = &st, .vs = &vs, .v = v, .src = src,
                           .plain = hgl_transform_plain_ok(&vs) ? plain : NULL,
                           .src_arg = src_arg, .n = nv, .remap = remap};
    /* Filled GL_TRIANGLES of one batch, enough of them for the workers:
     * transformed, set up and drawn in one run (transform_raster_job). */
    struct hgl_pool *pl = pool(ctx);
    const bool fill_tris = prim == HGL_PRIM_TRIANGLES && !st.polygon_smooth &&
                           ctx->polygon_mode[0] == GL_FILL && ctx->polygon_mode[1] == GL_FILL;
    /* Without a remap no two triangles share a vertex: each chunk of them
     * is transformed by the thread that sets it up, as it does (fused),
     * with no barrier in between, and from its own cache (and rverts is
     * not used), a batch a run.  (In bands, where nothing is binned, the
     * rest of a long draw in one run was no faster: the threads waited for
     * each other less, but drew more slowly apart than in step.) */
    if (fill_tris && pl && n / 3 >= PARALLEL_MIN_TRIS && nv >= 4 * PARALLEL_MIN_TRIS &&
        (!remap || n / 3 <= BATCH) && bins_for_run(ctx)) {
        if (remap && !rverts_for(ctx, nv))
            return;
        job.seq = true;
        job.fused = !remap;
        for (size_t f = 0; f + 3 <= n; f += 3 * job.ntris) {
            const size_t left = (n - f) / 3;
            job.seq_first = f;
            job.ntris = left < BATCH ? left : BATCH;
            if (f > 0) {
                hgl_fb_settle(&ctx->fb); /* (as flush_batch) */
                bins_for_run(ctx);        /* (the claims of the batch before reset) */
            }
            choose_bands(ctx, &job);
            hgl_pool_run(pl, transform_raster_job, &job);
        }
        return;
    }
    if (fill_tris && !remap && (!pl || n / 3 >= PARALLEL_MIN_TRIS))
        job.fused = true; /* (the batches below transform their chunks, and rverts
                             is not used; with the pool, only for batches worth
                             waking the threads for: flush_batch keeps a small
                             one that is not fused on this thread) */
    else if (!rverts_for(ctx, nv))
        return;
    else if (nv >= 4 * PARALLEL_MIN_TRIS)
        hgl_pool_run(pl, transform_job, &job);
    else
        transform_job(&job, 0, 1);
    if (prim == HGL_PRIM_POINTS) {
        for (size_t i = 0; i < n; i++)
            hgl_draw_point(&st, &ctx->fb, &ctx->rverts[i]);
    } else if (!hgl_prim_is_polygon(prim)) {
        ctx->line_stipple_counter = 0; /* a strip or loop is one line to the stipple */
        job.stipple_each = prim == HGL_PRIM_LINES;
        hgl_assemble_lines(prim, n, emit_line, &job);
    } else if (ctx->polygon_mode[0] != GL_FILL || ctx->polygon_mode[1] != GL_FILL) {
        if (prim == HGL_PRIM_POLYGON && n > ctx->cap_poly_idx) {
            size_t *p = realloc(ctx->poly_idx, n * sizeof *p);
            if (!p) {
                hgl_error(ctx, GL_OUT_OF_MEMORY);
                return;
            }
            ctx->poly_idx = p;
            ctx->cap_poly_idx = n;
        }
        draw_unfilled(&job, prim, n);
    } else if (fill_tris) {
        /* independent triangles: batch after batch straight from the
         * sequence, without assembling them one by one on this thread */
        job.seq = true;
        for (size_t f = 0; f + 3 <= n; f += 3 * (size_t)BATCH) {
            const size_t left = (n - f) / 3;
            job.seq_first = f;
            job.ntris = left < BATCH ? left : BATCH;
            flush_batch(&job);
        }
    } else {
        hgl_assemble(prim, n, emit_triangle, &job);
        flush_batch(&job);
    }
}

void hgl_draw_vertices(struct hgl_context *ctx, enum hgl_prim prim, const struct hgl_vertex *v,
                       size_t n)
{
    if (ctx->render_mode != GL_RENDER) { /* selection or feedback: nothing is drawn */
        hgl_select_feedback_vertices(ctx, prim, v, n);
        return;
    }
    draw_transformed(ctx, prim, v, NULL, NULL, NULL, n, NULL, n);
}

void hgl_draw_indexed(struct hgl_context *ctx, enum hgl_prim prim, const struct hgl_vertex *v,
                      size_t nv, const uint32_t *remap, size_t n)
{
    draw_transformed(ctx, prim, v, NULL, NULL, NULL, nv, remap, n);
}

void hgl_draw_sourced(struct hgl_context *ctx, enum hgl_prim prim, hgl_vertex_fn fn,
                      const struct hgl_plain_source *plain, void *arg, size_t nv,
                      const uint32_t *remap, size_t n)
{
    draw_transformed(ctx, prim, NULL, fn, plain, arg, nv, remap, n);
}
