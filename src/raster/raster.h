/*
 * Triangle rasterization in 2D homogeneous coordinates (Olano and Greer,
 * "Triangle scan conversion using 2D homogeneous coordinates", 1997).
 *
 * Each vertex arrives in clip space.  The viewport is folded into it,
 * X = x*sx + w*ox, Y = y*sy + w*oy, so that (X/w, Y/w) is the window
 * position, and the vertex is the homogeneous 2D point (X, Y, w).  With the
 * three points as the rows of M:
 *
 *   e_i = v_(i+1) x v_(i+2)   edge functions, the columns of adj(M)
 *   det = v0 . (v1 x v2)      facing (sign) and "nothing to draw" (zero)
 *   E_i(p) = e_i . (px, py, 1) at a pixel centre p
 *
 * A pixel is covered, in front of the eye, where s*E_i > 0 for all i with
 * s = sign(det); all s*E_i < 0 is the part of the plane behind the eye.  The
 * perspective-correct barycentrics are E_i / (E_0 + E_1 + E_2), and
 * z/w = sum z_i E_i / det is affine in window space.  There is no clipping
 * stage and no per-vertex division: triangles that cross w = 0 need nothing
 * special, and the near and far planes are two more linear tests per pixel,
 * sum (w_i +- z_i) E_i >= 0, and so is each user clip plane (glClipPlane),
 * sum (p . v_i) E_i >= 0 with p the plane in clip coordinates: no clipping
 * stage for those either.  Texture coordinates are perspective-correct
 * the same way: s/q = (sum s_i E_i) / (sum q_i E_i), a ratio of two affine
 * functions of the pixel position, whose exact derivatives give the level
 * of detail.
 *
 * Precision: folded vertices and edge coefficients are in double.  An edge
 * shared by two triangles gets exactly negated coefficients (IEEE products
 * commute and a - b = -(b - a)), and every edge is evaluated with the same
 * expression a*px + (b*py + c) at the same pixel centre, so its value is
 * exactly negated too.  That alone makes each shared edge consistent, but
 * not a vertex shared by many triangles (a fan's centre on a pixel centre):
 * there several edges are near 0 at once, and rounded values can put the
 * pixel in two triangles or none.  So where a double edge value is too close
 * to 0 for its sign to be certain, hgl computes the sign exactly (with
 * floating-point expansions, raster/exact.h) from the folded vertices: every
 * decision then agrees with one exact geometry.  Exact ties
 * (E == 0) go to the side that holds the point (px + eps, py + eps^2): the
 * edge owns the pixel when s*a > 0, or s*a == 0 and s*b > 0.  So no pixel is
 * taken twice or left out by triangles that share edges and vertices.
 * (-ffp-contract=off keeps the compiler from fusing these expressions
 * differently in different places.)
 */
#ifndef HGL_RASTER_RASTER_H
#define HGL_RASTER_RASTER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "fb/framebuffer.h"
#include "raster/kernels.h"

#include "fragment/texture.h"

/* Floats per vertex: RGBA (0-3), s t r q (4-7), the back-face RGBA of
 * two-sided lighting (8-11; chosen at setup by facing), and the eye-space
 * position for fog (12-14). */
#define HGL_MAX_VARYINGS 16
#define HGL_VARYING_EYE 12

/* A vertex as the rasterizer sees it. */
struct hgl_rvertex {
    float clip[4];                 /* x, y, z, w clip coordinates */
    float attr[HGL_MAX_VARYINGS];  /* see HGL_MAX_VARYINGS */
};

enum hgl_depth_func {
    HGL_DEPTH_NEVER, HGL_DEPTH_LESS, HGL_DEPTH_EQUAL, HGL_DEPTH_LEQUAL,
    HGL_DEPTH_GREATER, HGL_DEPTH_NOTEQUAL, HGL_DEPTH_GEQUAL, HGL_DEPTH_ALWAYS
};

enum hgl_stencil_op {
    HGL_STENCIL_KEEP, HGL_STENCIL_ZERO, HGL_STENCIL_REPLACE, HGL_STENCIL_INCR,
    HGL_STENCIL_DECR, HGL_STENCIL_INVERT
};

/* Blend factors (GL 1.1 table 4.1/4.2, GL 1.2 imaging constants). */
enum hgl_blend_factor {
    HGL_BF_ZERO, HGL_BF_ONE, HGL_BF_SRC_COLOR, HGL_BF_ONE_MINUS_SRC_COLOR, HGL_BF_DST_COLOR,
    HGL_BF_ONE_MINUS_DST_COLOR, HGL_BF_SRC_ALPHA, HGL_BF_ONE_MINUS_SRC_ALPHA, HGL_BF_DST_ALPHA,
    HGL_BF_ONE_MINUS_DST_ALPHA, HGL_BF_SRC_ALPHA_SATURATE, HGL_BF_CONSTANT_COLOR,
    HGL_BF_ONE_MINUS_CONSTANT_COLOR, HGL_BF_CONSTANT_ALPHA, HGL_BF_ONE_MINUS_CONSTANT_ALPHA
};

enum hgl_blend_eq { HGL_EQ_ADD, HGL_EQ_SUBTRACT, HGL_EQ_REVERSE_SUBTRACT, HGL_EQ_MIN, HGL_EQ_MAX };

#define HGL_MAX_CLIP_PLANES 6

enum hgl_fog_mode { HGL_FOG_LINEAR, HGL_FOG_EXP, HGL_FOG_EXP2 };

enum hgl_cull {
    HGL_CULL_NONE = 0,
    HGL_CULL_FRONT = 1,
    HGL_CULL_BACK = 2,
    HGL_CULL_BOTH = 3
};

/* Everything the rasterizer needs from GL state, derived once per draw. */
struct hgl_raster_state {
    double sx, sy, ox, oy;       /* viewport: window = ndc*s + o */
    double depth_scale;          /* window z = ndc z * scale + offset (glDepthRange) */
    double depth_offset;
    struct hgl_rect clip;        /* pixels that may be written: viewport n framebuffer */
    unsigned cull;               /* enum hgl_cull bits */
    bool front_is_ccw;           /* glFrontFace(GL_CCW) */
    bool depth_test;             /* GL_DEPTH_TEST enabled and a depth buffer exists */
    bool depth_write;            /* glDepthMask, only meaningful with depth_test */
    enum hgl_depth_func depth_func;
    unsigned color_mask;         /* 1 R, 2 G, 4 B, 8 A */
    bool flat;                   /* GL_FLAT: the provoking vertex's color */
    bool two_sided;              /* back faces take the back color (attr 8..11) */
    double point_size, line_width; /* as glPointSize and glLineWidth set them */
    bool point_smooth, line_smooth; /* GL_POINT_SMOOTH, GL_LINE_SMOOTH: coverage in alpha */
    bool polygon_smooth;         /* GL_POLYGON_SMOOTH: raster/smooth.c draws triangles */
    bool polygon_stipple;        /* GL_POLYGON_STIPPLE: triangles keep only ... */
    uint32_t stipple_mask[32];   /* ... pixels whose bit x & 31 of row y & 31 is set */
    bool line_stipple;           /* GL_LINE_STIPPLE (spec 3.4.2) */
    unsigned stipple_pattern;    /* 16 bits */
    unsigned stipple_factor;     /* 1..256 */
    unsigned *stipple_counter;   /* the context's s: lines are drawn one by one, in order */
    int nclip;                   /* enabled user clip planes, in clip coordinates */
    double clip_plane[HGL_MAX_CLIP_PLANES][4];
    bool offset_fill, offset_line, offset_point; /* GL_POLYGON_OFFSET_* */
    double offset_factor, offset_units_z;         /* units already times r */
    double line_offset_z, point_offset_z; /* the offset of the polygon whose
                                             edges or vertices are drawn (0 else) */
    const struct hgl_sampler *sampler; /* the texture, or NULL without texturing */
    enum hgl_texenv texenv;
    double texenv_color[4];
    bool tex_fastest;            /* GL_PERSPECTIVE_CORRECTION_HINT is GL_FASTEST */
    bool tex_float;              /* GL_FASTEST or GL_DONT_CARE: the float stage (kern_ftex.h) */

    bool fog;                    /* fog, after texturing (spec 3.9) */
    enum hgl_fog_mode fog_mode;
    bool fog_radial;             /* GL_FOG_HINT GL_NICEST: true eye distance, else |z_eye| */
    double fog_density, fog_start, fog_end;
    double fog_color[4];

    /* The per-fragment operations after texturing (spec 4.1), in order. */
    bool alpha_test;
    enum hgl_depth_func alpha_func; /* the compare functions share one encoding */
    double alpha_ref;
    bool stencil_test;           /* enabled and a stencil buffer exists */
    enum hgl_depth_func stencil_func;
    uint8_t stencil_ref, stencil_value_mask, stencil_writemask;
    enum hgl_stencil_op stencil_fail, stencil_zfail, stencil_zpass;
    bool blend;
    enum hgl_blend_factor blend_src, blend_dst;
    enum hgl_blend_eq blend_eq;
    double blend_color[4];
    bool logic_op;               /* GL_COLOR_LOGIC_OP: replaces blending */
    unsigned logic_opcode;       /* 0..15: GL_CLEAR + n */
};

/* The per-triangle setup: what the pixel loop evaluates.  What every
 * triangle's pixels read comes first, in as few cache lines as it fits:
 * with threads, a triangle is often drawn by another thread than the one
 * that set it up, and each of those lines then comes from the other core. */
struct hgl_tri_setup {
    double e[3][3];     /* edge i: (a, b, c), already multiplied by sign(det) */
    double band[3];     /* |E_i| <= band[i]: the sign is decided exactly from v */
    double zplane[3];   /* ndc z = zplane . (px, py, 1) */
    double depth_offset;    /* glPolygonOffset, in window depth (0 if off) */
    struct hgl_rect box; /* pixels to visit, inside state->clip */
    double det;         /* signed determinant of M */
    double sign;        /* sign(det) */
    bool test_depth_planes; /* false when every point lies between the planes */
    bool front;         /* front-facing per glFrontFace */
    int nclip;              /* user clip planes that cut the triangle */
    double v[3][3];     /* the folded vertices (X, Y, w) */
    double near[3];     /* sum (w_i + z_i) e_i, times sign(det): >= 0 inside */
    double far[3];      /* sum (w_i - z_i) e_i, times sign(det): >= 0 inside */
    double clip[HGL_MAX_CLIP_PLANES][3]; /* sum (plane . v_i) e_i: >= 0 inside */
};

/* The facing of a triangle of determinant det (not 0) under st: *front,
 * and false when that face is culled. */
static inline bool hgl_facing_kept(const struct hgl_raster_state *st, double det, bool *front)
{
    *front = (det > 0.0) == st->front_is_ccw;
    return !(((st->cull & HGL_CULL_FRONT) && *front) || ((st->cull & HGL_CULL_BACK) && !*front));
}

/* Fold the viewport into a clip-space vertex: out = (X, Y, w). */
void hgl_fold_vertex(const struct hgl_raster_state *st, const float clip[4], double out[3]);

/* Cross product a x b of homogeneous 2D points, in the order that makes
 * b x a the exact negation of a x b. */
void hgl_cross3(const double a[3], const double b[3], double out[3]);

/* Blinn's bounding box of the visible part of a triangle of folded vertices,
 * within `clip`, without dividing where w <= 0: a vertex with w <= 0 on the
 * outer side of a viewport boundary plane pushes the box to that boundary.
 * Returns false when the triangle is trivially invisible (all vertices on
 * the outer side of one boundary plane, or all w <= 0) or its box holds no
 * pixel centre.  The box may be larger than the covered pixels (never
 * smaller). */
bool hgl_blinn_box(const double v[3][3], struct hgl_rect clip, struct hgl_rect *box);

/* Set up the triangle (v0, v1, v2); false when nothing can be drawn
 * (non-finite input, det == 0, culled, or an empty box). */
bool hgl_setup_triangle(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                        const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                        struct hgl_tri_setup *tri);

/* hgl_setup_triangle in two steps: hgl_setup_box folds the vertices,
 * computes the edge functions and the determinant, culls, and finds the box
 * (tri->box, tri->det, tri->front, tri->v; false when nothing can be drawn);
 * after it, hgl_setup_finish completes the setup (false when nothing can be
 * drawn).  So a thread can skip a triangle outside its rows cheaply. */
bool hgl_setup_box(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                   const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                   struct hgl_tri_setup *tri);
bool hgl_setup_finish(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                      const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                      struct hgl_tri_setup *tri);

/* The first step of hgl_setup_box for four triangles at once, where the
 * CPU runs the AVX2 stages (hgl_box_quad_ok): the folded vertices and
 * Blinn's box of each triangle that is in front of the eye and a pixel
 * inside the clip rectangle (blinn_inside_box's case, the usual one), with
 * the same operations, so the same bits, as hgl_setup_box.  Lane k is
 * triangle tri[k] (k < n; the rest are ignored). */
struct hgl_box_quad {
    double v[3][3][4];  /* vertex i's X, Y and w, lane by lane */
    int x0[4], y0[4], x1[4], y1[4]; /* the boxes (drawn lanes) */
    double det[4];      /* hgl_tri_setup's (edges lanes) */
    double e[3][3][4], mag[3][3][4]; /* and its edges (edges lanes, made only
                                        where none is finished) */
    /* hgl_setup_finish's (finished lanes): the edges times the sign of det;
     * near and far made only where a finished lane is not between them */
    double es[3][3][4], band[3][4], zplane[3][4], near[3][4], far[3][4];
    unsigned decided;   /* lanes of that case: their box is known here */
    unsigned drawn;     /* of those, the ones whose box holds a pixel centre */
    unsigned edges;     /* of those, the ones whose edges and determinant are
                           known here too (the sign of det beyond doubt) */
    unsigned finished;  /* of those, the ones whose whole setup is known here
                           (no user clip plane is on) */
    unsigned between;   /* lanes whose vertices are all between the near and
                           far planes (w > 0, |z| <= w) */
};
bool hgl_box_quad_ok(void);
void hgl_blinn_quad(const struct hgl_raster_state *st, const struct hgl_rvertex *const tri[4][3],
                    int n, struct hgl_box_quad *q);
/* Which of n triangles (triangle t's vertices v[3 t .. 3 t + 2], n <= 256)
 * may draw a pixel in rows b0 up to b1, a band: their numbers, in order,
 * into keep[0 ..] (n bytes); returns how many.  A triangle is left out
 * only when its three vertices are all in front of the eye (w > 0) and
 * all more than two rows below b0 or all more than two rows above b1, at
 * window y = Y / w with hgl_blinn_quad's Y = y sy + w oy: its window
 * triangle, and every box found for it, is then outside the band, the
 * margin being far wider than any rounding of these values.  Each path
 * (C, AVX2) keeps the same triangles. */
size_t hgl_band_keep(const struct hgl_raster_state *st, const struct hgl_rvertex *v, size_t n,
                     int b0, int b1, uint8_t *keep);
/* hgl_band_keep of triangles given by their vertices' clip y and w alone:
 * vertex i of triangle t at y[i][t] and w[i][t] (as clip[1] and clip[3]).
 * Each path keeps what hgl_band_keep keeps of such vertices. */
size_t hgl_band_keep_yw(const struct hgl_raster_state *st, const float *const y[3],
                        const float *const w[3], size_t n, int b0, int b1, uint8_t *keep);
/* hgl_setup_box of a drawn lane of q that is not finished, from its folded
 * vertices and box. */
bool hgl_setup_box_quad(const struct hgl_raster_state *st, const struct hgl_box_quad *q, int lane,
                        struct hgl_tri_setup *tri);
/* hgl_setup_box and hgl_setup_finish of a finished lane of q. */
bool hgl_setup_quad(const struct hgl_raster_state *st, const struct hgl_box_quad *q, int lane,
                    struct hgl_tri_setup *tri);

/* Does the edge (a, b, c) (already sign-adjusted) own pixel centre (px, py)? */
static inline bool hgl_edge_inside(const double e[3], double px, double py)
{
    double E = e[0] * px + (e[1] * py + e[2]);
    return E > 0.0 || (E == 0.0 && (e[0] > 0.0 || (e[0] == 0.0 && e[1] > 0.0)));
}

/* A triangle ready for the pixel loop: what it interpolates and its
 * setup (the most read first, as in hgl_tri_setup).  What the user clip
 * planes and fog add (tri.clip, eye) comes last but for the texture
 * stage's constants made ahead: without them a triangle's first
 * HGL_PREPARED_PLAIN bytes are all that is written and read of it, where
 * it is set up for another thread or for later. */
struct hgl_prepared {
    double S[3], T[3], Q[3];       /* texture planes: sum s_i e_i, t_i e_i, q_i e_i */
    float color[3][4];             /* the vertices' colors (smooth) */
    bool smooth;                   /* interpolate color (else flat_*) */
    bool tex_affine;               /* w and q equal at the vertices: S/Q affine on screen */
    uint8_t flat_rgba[4];
    bool ftex_pre;                 /* the float texture stage's affine constants made
                                      (hgl_ftex_args.pre: vq, ve, pv and plam below) */
    double flat_color[4];
    struct hgl_tri_setup tri;
    float eye[3][3];               /* the vertices' eye positions (fog) */
    /* (only where ftex_pre, which a triangle drawn where it is set up
     * alone has: never copied or moved between threads) */
    double vq, ve;
    float pv[9], plam;
};
#define HGL_PREPARED_PLAIN offsetof(struct hgl_prepared, tri.clip)
/* ... and with them, all there is of it then */
#define HGL_PREPARED_SHARED offsetof(struct hgl_prepared, vq)
_Static_assert(offsetof(struct hgl_prepared, tri.clip) + sizeof(double[HGL_MAX_CLIP_PLANES][3]) ==
                   offsetof(struct hgl_prepared, eye),
               "the clip planes and the eye positions come last");

/* The screen is shared out between threads in tiles of HGL_TILE_W x
 * HGL_TILE_H pixels, aligned to multiples of those; a triangle's part in a
 * tile is rejected or accepted whole where the edge and plane functions
 * allow it, else in blocks of HGL_BLOCK_ROWS rows, rejected or accepted
 * whole the same way, then in the pixel loop's chunks (accepted whole from
 * their ends) and pixels.  HGL_TILE_W is a multiple of HGL_CHUNK, so that
 * tiles cut no chunk.  Each tile also keeps a bound on its depth values
 * (fb/framebuffer.h, zmax), which rejects a triangle's part in it whole
 * when the depth test would fail at every pixel. */
/* (HGL_TILE_W and HGL_TILE_H are in fb/framebuffer.h) */
#define HGL_BLOCK_ROWS 8

/* Set up triangle (v0, v1, v2) for drawing; false when nothing can be drawn.
 * `provoking` gives the color under GL_FLAT. */
bool hgl_prepare_triangle(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                          const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                          const struct hgl_rvertex *provoking, struct hgl_prepared *p);

/* hgl_prepare_triangle in two steps, as hgl_setup_box and
 * hgl_setup_finish: after hgl_prepare_box (p->tri.box is then known),
 * hgl_prepare_finish with the same vertices. */
bool hgl_prepare_box(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                     const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                     struct hgl_prepared *p);
bool hgl_prepare_finish(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                        const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                        const struct hgl_rvertex *provoking, struct hgl_prepared *p);
struct hgl_ftex_quad;
/* The rest of hgl_prepare_finish once p->tri is set up whole (as
 * hgl_setup_quad sets it up); with tq (not NULL), the texture planes and
 * the float texture stage's constants are lane's of tq (made by the
 * kernels' ftex_quad from the same edges and vertices). */
void hgl_prepare_attrs(const struct hgl_raster_state *st, const struct hgl_rvertex *v0,
                       const struct hgl_rvertex *v1, const struct hgl_rvertex *v2,
                       const struct hgl_rvertex *provoking, struct hgl_prepared *p,
                       const struct hgl_ftex_quad *tq, int lane);

/* Rasterize a prepared triangle in the part of its box inside r.  Threads
 * given disjoint rectangles may run this on the same framebuffer at once;
 * each pixel's result is the same however the screen is shared out. */
void hgl_raster_prepared(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                         const struct hgl_prepared *p, struct hgl_rect r);

/* What hgl_raster_prepared decides from the state and the framebuffer
 * alone, the same for every triangle of a draw: found once
 * (hgl_raster_plan) for a run of hgl_raster_planned calls, which draw as
 * hgl_raster_prepared does.  The state and framebuffer must not change in
 * between (but for what drawing itself changes in the framebuffer). */
struct hgl_raster_plan {
    const struct hgl_raster_state *st;
    struct hgl_framebuffer *fb;
    const struct hgl_kernels *k;
    unsigned variant;   /* the pixel loop's variant but for its smooth bit */
    bool depth;         /* the depth test on, with a depth buffer */
    bool less_equal;    /* the depth test LESS or LEQUAL */
    bool hiz;           /* the tiles' depth bounds in use (for a part not too small) */
    bool lower;         /* ... and lowered by a tile a triangle covers whole */
    bool overwrite;     /* a tile covered whole takes the fragments' colors as they are */
    bool late;          /* the alpha test after texturing */
    bool zk;            /* the depth stage of kernels.h */
    bool color15;       /* all four channels written */
    bool fk;            /* the single-precision texture stage (kern_ftex.h) */
    bool tiny;          /* a small box's smooth color through the kernels' tiny
                           stage (kernels.h, hgl_tiny_args) */
    bool tiny_tex;      /* ... its depth there, then the float texture stage */
    unsigned touch;     /* the buffers whose deferred clears a triangle resolves */
    struct hgl_depth_args da; /* the depth stage's arguments but the triangle's */
    /* Where the texture stage may hold pixels of small boxes back (NULL:
     * none; hgl_raster_plan leaves it so), for one thread whose pixels
     * they are: written by hgl_raster_flush, and before any other part
     * is drawn with the plan. */
    struct hgl_ftex_queue *queue;
};
void hgl_raster_plan(struct hgl_raster_plan *pl, const struct hgl_raster_state *st,
                     struct hgl_framebuffer *fb);
/* Whether plans use the tiny stage where they can (true; the tests turn
 * it off to compare). */
extern bool hgl_raster_tiny_on;
void hgl_raster_planned(const struct hgl_raster_plan *pl, const struct hgl_prepared *p,
                        struct hgl_rect r);
/* What hgl_raster_quad did. */
enum hgl_quad_draw {
    HGL_QUAD_SETUP,  /* nothing: the lane is to be set up and drawn whole */
    HGL_QUAD_CULLED, /* nothing, its facing culled (as hgl_setup_quad refuses it) */
    HGL_QUAD_DRAWN   /* drawn */
};
/* A finished lane of q (hgl_setup_quad's case) whose texture planes and
 * constants are tq's, its vertices vs as hgl_prepare_attrs takes them,
 * drawn in r as hgl_raster_planned draws it set up (the same fragments,
 * the same bits), where it is a small box through the tiny stage and the
 * float texture stage (pl->tiny_tex), from q and tq as they are, without
 * the set-up triangle (hgl_prepared) in between; else nothing is done. */
enum hgl_quad_draw hgl_raster_quad(const struct hgl_raster_plan *pl, const struct hgl_box_quad *q, int lane,
                                   const struct hgl_ftex_quad *tq, const struct hgl_rvertex *const vs[4],
                                   struct hgl_rect r);
/* The pixels pl->queue holds, written. */
void hgl_raster_flush(const struct hgl_raster_plan *pl);
/* The prefetch builtin has no effect GCC knows of: a function of prefetches
 * alone passes for one without effects, and its calls that were not
 * inlined early are deleted.  Such functions are inlined always. */
#define HGL_PREFETCHES static inline __attribute__((always_inline))

/* A small triangle's rows are mostly each a cache line or two of the depth
 * and color buffers, not yet in cache: ask for all of them in r (not
 * empty) at once, so that their misses overlap instead of coming row by
 * row (the depth buffer's where depth). */
HGL_PREFETCHES void hgl_prefetch_rows(const struct hgl_framebuffer *fb, struct hgl_rect r,
                                      bool depth)
{
    for (int y = r.y0; y < r.y1; y++) {
        const size_t a = (size_t)y * (size_t)fb->width + (size_t)r.x0;
        const size_t b = a + (size_t)(r.x1 - r.x0 - 1);
        if (depth) {
            __builtin_prefetch(fb->depth + a, 1);
            __builtin_prefetch(fb->depth + b, 1);
        }
        __builtin_prefetch(fb->color + 4 * a, 1);
        __builtin_prefetch(fb->color + 4 * b, 1);
    }
}

/* The same where r is a small box (at most 16 rows of 32 pixels): a
 * larger one's rows are not read all at once. */
HGL_PREFETCHES void hgl_prefetch_small_rows(const struct hgl_framebuffer *fb, struct hgl_rect r,
                                            bool depth)
{
    if (r.y1 - r.y0 <= 16 && r.x1 - r.x0 <= 32)
        hgl_prefetch_rows(fb, r, depth);
}

/* One fragment at pixel (x, y) with window depth z (in [0, 1]) and color c,
 * through texturing (tc: s/q, t/q and the level of detail), fog (eye: the
 * eye-space position), the alpha, stencil and depth tests, blending and the
 * write; nothing outside state->clip.  Points, lines, bitmaps and pixel
 * rectangles are drawn with it. */
void hgl_raster_fragment(const struct hgl_raster_state *st, struct hgl_framebuffer *fb, int x,
                         int y, double z, double c[4], const double tc[3], const double eye[3]);

/* Liang-Barsky's step: narrow the parameter range [t0, t1] of a segment to
 * where a plane function, da at its start and db at its end, is >= 0;
 * false when no part of the segment is on that side. */
bool hgl_clip_narrow(double da, double db, double *t0, double *t1);

/* The area of pixel square (px, py) inside the convex polygon q of nq <= 4
 * vertices (either orientation): the square clipped by each edge. */
double hgl_convex_coverage(const double (*q)[2], int nq, int px, int py);

/* A triangle under GL_POLYGON_SMOOTH: coverage in alpha (raster/smooth.c);
 * drawn by hgl_draw_triangle where it has no window-space shape. */
void hgl_draw_smooth_triangle(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                              const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                              const struct hgl_rvertex *v2, const struct hgl_rvertex *provoking);

/* A point of state->point_size at v (spec 3.3), if v is in the view volume. */
void hgl_draw_point(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                    const struct hgl_rvertex *v);

/* A segment of state->line_width from v0 to v1 (spec 3.4), clipped to the
 * view volume; `provoking` gives the color under GL_FLAT. */
void hgl_draw_line(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                   const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                   const struct hgl_rvertex *provoking);

/* Rasterize one triangle; `provoking` gives the color under GL_FLAT. */
void hgl_draw_triangle(const struct hgl_raster_state *st, struct hgl_framebuffer *fb,
                       const struct hgl_rvertex *v0, const struct hgl_rvertex *v1,
                       const struct hgl_rvertex *v2, const struct hgl_rvertex *provoking);

#endif
