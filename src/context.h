/*
 * struct hgl_context: all GL state of one context, the per-thread current
 * context, and GL error recording.
 *
 * Only the entry points in src/api (and the OSMesa layer) touch the current
 * context; everything below them takes explicit pointers.  Every entry
 * point has one shape: get the context (no context: the call does
 * nothing), refuse calls between glBegin and glEnd that GL forbids there,
 * validate (record the GL error and return), store.
 */
#ifndef HGL_CONTEXT_H
#define HGL_CONTEXT_H

#include <GL/gl.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>

#include "fb/framebuffer.h"
#include "fragment/texture.h"
#include "prim/assemble.h"
#include "raster/pool.h"
#include "raster/raster.h"
#include "vertex/light.h"
#include "api/eval.h"

#define HGL_MAX_MODELVIEW_DEPTH 32
#define HGL_MAX_PROJECTION_DEPTH 32
#define HGL_MAX_TEXTURE_DEPTH 10
#define HGL_PIXEL_MAPS 10               /* GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A */
#define HGL_MAX_PIXEL_MAP 256           /* GL_MAX_PIXEL_MAP_TABLE */

struct hgl_matrix_stack {
    double (*m)[16]; /* m[0 .. depth-1]; m[depth-1] is the current matrix */
    int depth;
    int max_depth;
};

/* A client vertex array (GL 1.1 spec 2.8). */
struct hgl_array {
    bool enabled;
    GLint size;
    GLenum type;
    GLsizei stride;    /* as given; 0 means tightly packed */
    const void *ptr;
};

/* A vertex as glVertex submits it, with the current attributes. */
struct hgl_vertex {
    double obj[4];
    float color[4];
    float texcoord[4];
    float normal[3];
    float back_color[4];  /* two-sided lighting's back-face color */
    bool edge_flag;       /* starts a boundary edge (polygon modes LINE, POINT) */
};

/* One mipmap array of a texture object (or of a proxy, with no texels). */
struct hgl_texture_level {
    bool defined;
    int width, height, border;   /* width and height without the border */
    GLint internal_format;       /* as the application gave it */
    enum hgl_base_format base;
    uint8_t *texels;             /* RGBA8, see fragment/texture.h; NULL for proxies */
};

/* A texture object (GL 1.1 spec 3.8.11). */
struct hgl_texture {
    GLuint name;
    GLenum target;               /* 0 until first bound: not yet a texture object */
    struct hgl_texture_level level[HGL_MAX_TEXTURE_LEVELS];
    GLenum min_filter, mag_filter, wrap_s, wrap_t;
    GLfloat border_color[4];
    GLfloat min_lod, max_lod;
    GLint base_level, max_level;
    GLfloat priority;
};

/* Texture coordinate generation for one of s, t, r, q (spec 2.10.4). */
struct hgl_texgen {
    bool enabled;
    GLenum mode;
    double object_plane[4];
    double eye_plane[4];         /* as stored: p * inverse(modelview at glTexGen time) */
};

struct hgl_pixelstore {
    GLint alignment, row_length, skip_pixels, skip_rows;
    GLboolean swap_bytes, lsb_first;
};

/* Selection and feedback (api/select.c). */
#define HGL_MAX_NAME_STACK 64
struct hgl_select {
    GLuint *buffer;                 /* glSelectBuffer */
    size_t size, pos;
    GLint hits;                     /* hit records written */
    bool overflow, hit;             /* hit: a hit since the last record */
    double zmin, zmax;              /* window depths of the pending hit */
    GLuint names[HGL_MAX_NAME_STACK];
    int depth;
};
struct hgl_feedback {
    GLfloat *buffer;                /* glFeedbackBuffer */
    size_t size, pos;
    GLenum type;
    bool overflow;
};

/* Display lists (api/dlist.c). */
struct hgl_dlist;
struct hgl_dl_entry;
struct hgl_dl_state {
    struct hgl_dl_entry *entries;   /* every list name, sorted */
    size_t count, cap;
    struct hgl_dlist *building;     /* the list glNewList began, or NULL */
    GLuint name;                    /* its name */
    GLenum mode;                    /* GL_COMPILE or GL_COMPILE_AND_EXECUTE */
    GLenum group_mode;              /* mode, while a group is recorded */
    bool saving;                    /* commands are recorded, not (only) run */
    bool oom;                       /* a command could not be recorded */
    GLuint base;                    /* glListBase (GL_LIST_BIT) */
    int depth;                      /* lists running inside each other */
    /* the current attributes around a compiled vertex-array draw */
    GLfloat kept_color[4], kept_texcoord[4], kept_normal[3];
    GLboolean kept_edge_flag;
};

/* A counter of the items a thread has taken of its share of a run's (one to
 * a cache line). */
struct hgl_claim {
    atomic_uint next;
    char pad[60];
};

/* What a thread counts of the triangles of a batch that it set up and that
 * draw something (draw.c): how many, and their boxes' pixels (one to a
 * cache line). */
struct hgl_band_count {
    _Alignas(64) uint64_t drawn;
    uint64_t area;
    uint64_t ns; /* in bands: the time it took to draw them (else 0) */
};

struct hgl_context {
    GLenum error;                   /* first unread error, GL_NO_ERROR if none */

    /* Framebuffer and the OSMesa client buffer it is shown in. */
    struct hgl_framebuffer fb;
    GLenum format;                  /* OSMESA_RGBA, ... */
    void *user_buffer;              /* NULL until OSMesaMakeCurrent */
    bool color_unflushed;           /* the color buffer was drawn into since it last went
                                       to the client's (hgl_flush_to_client) */
    GLint user_width, user_height;
    GLint user_row_length;          /* OSMESA_ROW_LENGTH, 0 = width */
    bool user_y_up;                 /* OSMESA_Y_UP */
    bool viewport_set;              /* first bind initialises viewport */
    int stencil_bits_requested, accum_bits_requested;
    float *accum;                   /* accumulation buffer (api/accum.c), RGBA floats */
    int accum_w, accum_h;           /* its size; 0 until first used */
    GLfloat accum_clear[4];         /* GL_ACCUM_CLEAR_VALUE */

    /* Enables */
    bool cull_face, depth_test, dither;
    bool scissor_test, alpha_test, stencil_test, blend, color_logic_op;
    bool index_logic_op;            /* GL_INDEX_LOGIC_OP: color-index mode only, no effect */

    /* Lighting */
    bool lighting_enabled, normalize, rescale_normal, color_material;
    struct hgl_lighting lighting;
    GLenum color_material_face, color_material_mode;
    double normal_matrix[9];        /* see light.c; valid when !normal_matrix_dirty */
    bool normal_matrix_dirty;

    /* Fog */
    bool fog;
    GLenum fog_mode;
    GLfloat fog_density, fog_start, fog_end, fog_index;
    GLfloat fog_color[4];

    /* Per-fragment operations */
    GLint scissor[4];               /* x, y, width, height */
    GLenum alpha_func;
    GLfloat alpha_ref;
    GLenum stencil_func, stencil_fail, stencil_zfail, stencil_zpass;
    GLint stencil_ref;
    GLuint stencil_value_mask, stencil_writemask;
    GLint clear_stencil;
    GLenum blend_src, blend_dst, blend_equation;
    GLfloat blend_color[4];
    GLenum logic_op;

    GLenum cull_mode;               /* GL_FRONT, GL_BACK, GL_FRONT_AND_BACK */
    GLenum front_face;              /* GL_CCW, GL_CW */
    GLenum shade_model;             /* GL_SMOOTH, GL_FLAT */
    GLfloat point_size, line_width;
    bool line_stipple;              /* GL_LINE_STIPPLE */
    bool point_smooth, line_smooth; /* GL_POINT_SMOOTH, GL_LINE_SMOOTH */
    bool polygon_stipple;           /* GL_POLYGON_STIPPLE */
    bool polygon_smooth;            /* GL_POLYGON_SMOOTH */
    uint32_t stipple_mask[32];      /* row y & 31: bit x & 31 set where fragments are kept */
    GLint line_stipple_factor;      /* glLineStipple: 1..256 */
    GLushort line_stipple_pattern;
    unsigned line_stipple_counter;  /* the spec's s, reset as each line starts */
    GLenum polygon_mode[2];         /* front, back: GL_POINT, GL_LINE, GL_FILL */
    bool offset_fill, offset_line, offset_point;
    GLfloat offset_factor, offset_units;
    bool clip_plane_enabled[HGL_MAX_CLIP_PLANES];
    double clip_plane[HGL_MAX_CLIP_PLANES][4]; /* eye coordinates, as stored */
    GLboolean current_edge_flag;

    /* The raster position (spec 2.12) and pixel transfer (spec 3.6.3) */
    bool raster_valid;
    double raster_pos[4];           /* window x, y, z and clip w */
    float raster_color[4], raster_texcoord[4];
    float raster_index;             /* the current index at glRasterPos (state only) */
    double raster_eye[3], raster_distance;
    GLfloat zoom[2];
    GLfloat transfer_scale[4], transfer_bias[4], transfer_depth_scale, transfer_depth_bias;
    GLint transfer_index_shift, transfer_index_offset;
    bool map_color, map_stencil;    /* GL_MAP_COLOR, GL_MAP_STENCIL */
    GLint pixel_map_size[HGL_PIXEL_MAPS];   /* GL_PIXEL_MAP_I_TO_I + i (api/pixelmap.c) */
    GLfloat pixel_map[HGL_PIXEL_MAPS][HGL_MAX_PIXEL_MAP];
    bool transfer_identity;         /* color scale 1 and bias 0: nothing to do */
    GLenum depth_func;
    GLboolean depth_mask;
    GLboolean color_mask[4];
    GLfloat clear_color[4];
    GLdouble clear_depth;
    GLint viewport[4];              /* x, y, width, height */
    GLdouble depth_range[2];        /* near, far */
    GLenum hint_perspective, hint_point_smooth, hint_line_smooth, hint_polygon_smooth,
        hint_fog;
    struct hgl_pixelstore pack, unpack;

    /* Transform */
    GLenum matrix_mode;
    struct hgl_matrix_stack stacks[3]; /* modelview, projection, texture */
    double mvp[16];                 /* projection * modelview, when !mvp_dirty */
    bool mvp_dirty;

    /* Current attributes */
    GLfloat current_color[4];
    GLfloat current_texcoord[4];
    GLfloat current_normal[3];
    GLfloat current_index;          /* glIndex: state only in an RGBA GL */
    GLfloat clear_index;            /* glClearIndex */
    GLuint index_writemask;         /* glIndexMask */
    GLenum draw_buffer, read_buffer; /* glDrawBuffer, glReadBuffer: the one buffer, or none */

    /* Texturing: one texture unit, 1D and 2D targets (index 0 and 1). */
    struct hgl_texture default_texture[2];  /* texture name 0 */
    struct hgl_texture proxy_texture[2];
    struct hgl_texture *bound_texture[2];
    bool texture_enabled[2];
    struct hgl_texture **texture_slots;     /* open-addressed table of named objects */
    size_t texture_slot_count, texture_count;
    GLuint next_texture_name;
    GLenum texenv_mode;
    GLfloat texenv_color[4];
    struct hgl_texgen texgen[4];
    struct hgl_sampler sampler;             /* derived at draw time */

    /* Immediate mode */
    bool in_begin_end;
    enum hgl_prim prim;
    struct hgl_vertex *verts;       /* vertices since glBegin */
    size_t nverts, cap_verts;
    bool verts_oom;                 /* an allocation failed inside this Begin/End */

    /* glDrawElements' vertex cache: the slot in verts of each index's first use */
    uint32_t *elem_slot;
    size_t cap_elem_slot;
    uint32_t *elem_remap;           /* glDrawElements: each element's vertex, then the
                                     * element of each vertex (2 * cap_elem_remap) */
    size_t cap_elem_remap;
    /* the indices elem_remap was last made from (a copy: the client may
     * change its array between calls), and the vertices it names */
    void *elem_seen;
    size_t cap_elem_seen, elem_seen_count, elem_seen_nv;
    GLenum elem_seen_type;

    /* Vertex arrays */
    struct hgl_array vertex_array, color_array, texcoord_array, normal_array, edge_flag_array;
    struct hgl_array index_array;   /* glIndexPointer: feeds the current index only */

    /* Draw-time scratch, kept between draws: no allocation per frame. */
    struct hgl_rvertex *rverts;
    size_t cap_rverts;
    size_t (*batch_idx)[4];         /* a batch's triangles: vertex indices, provoking vertex */
    /* the threads' batches (src/api/draw.c): each triangle set up, and the
     * screen tiles' lists of triangles */
    struct hgl_prepared *batch_prep;
    /* per thread: its triangles' tiles (bin_span, BATCH), where each
     * tile's list starts in bin_list (bin_start, a row of bin_stride per
     * thread), scratch for making them (bin_pos, the same), a tile's
     * triangles in order (bin_order, BATCH); the lists of all (bin_list,
     * BATCH per tile), taken in parts as they come (bin_used) */
    struct tile_span *bin_span;
    uint32_t *bin_start, *bin_pos, *bin_list, *bin_order;
    size_t bin_stride;
    atomic_uint bin_used;
    int bin_tiles, bin_threads;     /* the tiles and threads these are allocated for */
    bool bin_prefetchw;             /* the CPU has PREFETCHW (hgl_cpu_prefetchw) */
    /* the next chunk and the next tile of each thread's share of them,
     * taken by that thread first and by the others once theirs are done */
    struct hgl_claim claim_chunk[HGL_POOL_MAX_THREADS], claim_tile[HGL_POOL_MAX_THREADS];
    /* each thread's counts of the last batch the threads drew (draw.c,
     * choose_bands): the triangles it set up that draw something, their
     * boxes' pixels, and per row of tiles those whose part starts there
     * (band_rows, a row of bin_stride per thread); band_tris, the batch's
     * triangles */
    struct hgl_band_count band_count[HGL_POOL_MAX_THREADS];
    uint32_t *band_rows;
    /* in bands, from float position arrays: per band (BATCH each), the
     * triangles of each chunk of the batch that may meet it, by their
     * numbers in the chunk, and (band_kept, BATCH / 128 per band) how many,
     * each chunk's found by one thread for every band */
    uint8_t *band_keep;
    uint16_t *band_kept;
    size_t band_tris;
    double band_share[HGL_POOL_MAX_THREADS]; /* each thread's share of the last bands */
    bool band_timed;                /* band_share from the threads' times */
    /* the last batch's bands (band_y of draw.c's job), where it was drawn
     * in bands by band_last_count threads over band_last_rows rows of
     * tiles (else band_last_count 0) */
    int band_last[HGL_POOL_MAX_THREADS + 1];
    int band_last_count, band_last_rows;
    size_t *poly_idx;               /* vertex indices of an unfilled GL_POLYGON */
    size_t cap_poly_idx;

    struct hgl_dl_state dl;

    GLenum render_mode;             /* GL_RENDER, GL_SELECT, GL_FEEDBACK */
    struct hgl_select select;
    struct hgl_feedback feedback;
    void *feedback_scratch;         /* clipping space of api/select.c */
    size_t feedback_cap;
    struct hgl_eval_state eval;     /* evaluators (api/eval.c) */

    /* Attribute stacks (api/attrib.c), allocated at the first push. */
    struct hgl_attrib_entry *attrib_stack;
    int attrib_depth;
    struct hgl_client_attrib_entry *client_attrib_stack;
    int client_attrib_depth;

    /* Worker threads (HGL_NUM_THREADS), started at the first draw. */
    struct hgl_pool *pool;
    int pool_threads;               /* 0 until started */
};

/* The calling thread's current context, or NULL. */
struct hgl_context *hgl_current(void);
void hgl_set_current(struct hgl_context *ctx);

/* Record a GL error: the first one sticks until glGetError reads it. */
void hgl_error(struct hgl_context *ctx, GLenum err);

/* Initialise / release all state of a context (not the OSMesa binding). */
bool hgl_context_init(struct hgl_context *ctx, int depth_bits);
void hgl_context_fini(struct hgl_context *ctx);

/* The current matrix of the current matrix mode. */
double *hgl_current_matrix(struct hgl_context *ctx);

/* Texture objects: the initial state of one, and release of its images. */
void hgl_texture_init(struct hgl_texture *t, GLuint name, GLenum target);
void hgl_texture_free_images(struct hgl_texture *t);
/* Free every named texture object of the context. */
void hgl_textures_fini(struct hgl_context *ctx);
/* Free every display list of the context. */
void hgl_dl_fini(struct hgl_context *ctx);

/* Lighting: initial state, color-material tracking, and the lighting of a
 * vertex as it is specified (color and back_color from the current state). */
void hgl_lighting_init(struct hgl_context *ctx);
void hgl_track_color_material(struct hgl_context *ctx, const float color[4]);
void hgl_light_emitted(struct hgl_context *ctx, struct hgl_vertex *v);
/* hgl_light_emitted with the lighting state ls (a copy of the context's,
 * into which the color material is tracked instead), the normal matrix
 * nm (hgl_normal_matrix) and prep (hgl_light_prepare of ls, which the
 * color material leaves as it is): the context is only read, so threads
 * can light at once, each with its own copy.  A vertex's color depends only
 * on its own elements (the color material takes the vertex's own color),
 * so a copy taken before a draw lights every vertex of it as the context
 * would. */
void hgl_light_with(const struct hgl_context *ctx, struct hgl_lighting *ls, const double *nm,
                    const struct hgl_light_prep *prep, struct hgl_vertex *v);
/* hgl_light_with of v[0] .. v[3] in turn, four at once (hgl_light_vertex4):
 * the same colors, and ls left as the four calls leave it. */
void hgl_light_with4(const struct hgl_context *ctx, struct hgl_lighting *ls, const double *nm,
                     const struct hgl_light_prep *prep, struct hgl_vertex *const v[4]);
/* The matrix that takes normals to eye space (cached in the context). */
const double *hgl_normal_matrix(struct hgl_context *ctx);

/* Push the color buffer out to the client's buffer (OSMesa semantics). */
void hgl_flush_to_client(struct hgl_context *ctx);

/* The entry-point preamble: the current context, or return if none; and the
 * GL_INVALID_OPERATION that commands not allowed inside glBegin/glEnd raise. */
#define HGL_GET_CONTEXT(ret)                                                                       \
    struct hgl_context *ctx = hgl_current();                                                       \
    if (!ctx)                                                                                      \
    return ret

#define HGL_OUTSIDE_BEGIN_END(ret)                                                                 \
    if (ctx->in_begin_end) {                                                                       \
        hgl_error(ctx, GL_INVALID_OPERATION);                                                      \
        return ret;                                                                                \
    }

#define HGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ret)                                                     \
    HGL_GET_CONTEXT(ret);                                                                          \
    HGL_OUTSIDE_BEGIN_END(ret)

/* Validation: record err and return when cond holds. */
#define HGL_CHECK(cond, err, ret)                                                                  \
    do {                                                                                           \
        if (cond) {                                                                                \
            hgl_error(ctx, err);                                                                   \
            return ret;                                                                            \
        }                                                                                          \
    } while (0)

#define HGL_NOTHING /* the "ret" of a void entry point */

#endif
