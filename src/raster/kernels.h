/*
 * The pixel loop's data-parallel stages, in three implementations chosen
 * once at run time: plain C (always present, the reference), SSE2 and AVX2
 * (x86 only; AVX2 when the CPU has it).  Every implementation performs the
 * same IEEE operations (double, and float in the texture stage of
 * GL_FASTEST and GL_DONT_CARE) in the same order as the plain C one (no
 * fused multiply-adds: -ffp-contract=off, and no FMA instructions), so the
 * results are bit-identical whichever runs; tests/simd checks that.
 *
 * HGL_SIMD=c|sse2|avx2 in the environment (read once, at first use) asks
 * for one implementation; one the CPU lacks falls back to the best it has.
 */
#ifndef HGL_RASTER_KERNELS_H
#define HGL_RASTER_KERNELS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Chunks of a row the stages work on at once. */
#define HGL_CHUNK 64

/* Coverage of pixels x0 .. x0 + n - 1 (n <= HGL_CHUNK) of one row by three
 * edges: E_k = a[k] * (x + 0.5) + r[k], the very expression of
 * hgl_edge_inside.  cov[i] = 1 when every E_k > band[k] (certainly inside),
 * 0 when some E_k < -band[k] (certainly outside), 2 otherwise (the caller
 * decides exactly).  NaN is doubtful (2).  Returns the bitwise or of the
 * cov[i]. */
struct hgl_cov_args {
    double a[3], r[3], band[3];
};

/* The depth test of the pixels with cov[i] == 1 among x0 .. x0 + n - 1,
 * without a stencil test: the window depth
 *   d = ((za * (x + 0.5) + rz) * scale + offset) + toffset
 * becomes the stored value 0 (d <= 0 or NaN), max (d >= 1), else
 * (uint32_t)(d * dmax + 0.5) with dmax = max; it passes when func (bits:
 * 1 less, 2 equal, 4 greater than the stored value) says so.  Passing
 * pixels keep cov[i] = 1 and, with write, store their value in zrow[x];
 * failing ones get cov[i] = 0.  Returns how many pass.  max < 2^31. */
struct hgl_depth_args {
    double za, rz, scale, offset, toffset, dmax;
    uint32_t max;
    unsigned func;
    bool write;
};

/* Smooth color at the pixels with cov[i] == 1: with the edge values E_k as
 * above, inv = 1 / (E0 + E1 + E2), l1 = E1 inv, l2 = E2 inv,
 * c_k = a0_k + l1 d1_k + l2 d2_k (d1 = a1 - a0, d2 = a2 - a0, all double),
 * converted as hgl_unorm8 does and written (all four channels) to
 * rgba + 4 * i. */
struct hgl_color_args {
    double a[3], r[3];
    double c0[4], d1[4], d2[4];
    double inv; /* 1 / (E0 + E1 + E2) where that is constant (w equal at the
                   vertices), else 0: then it is divided out per pixel */
};

/* The smallest and largest of z[0 .. n - 1] (n >= 1). */
typedef void (*hgl_zrange_fn)(const uint32_t *z, int n, uint32_t *lo, uint32_t *hi);

/* Texture filtering (fragment/texture.c) in a level without a border
 * whose sides are powers of two, GL_REPEAT on both axes: GL_LINEAR at
 * (s, t) in level im, and between two levels, (1 - f) A + f B (kern_ref.h
 * has the reference). */
struct hgl_teximage;
typedef void (*hgl_bilinear_fn)(const struct hgl_teximage *im, double s, double t, double out[4]);
typedef void (*hgl_trilinear_fn)(const struct hgl_teximage *a, const struct hgl_teximage *b,
                                 double s, double t, double f, double out[4]);

/* The single-precision textured stage of GL_FASTEST and GL_DONT_CARE (kern_ftex.h): the
 * pixels with cov[i] == 1 among x0 .. x0 + n - 1 of one row (all in one
 * aligned group: x0 / HGL_CHUNK == (x0 + n - 1) / HGL_CHUNK), textured
 * from a 2D sampler whose levels all repeat and have power-of-two sides
 * without a border, the texture environment MODULATE (or REPLACE of an RGBA
 * texture), written to rgba + 4 * i with nothing after it.  The planes and
 * edges are in double as the triangle's setup has them; each chunk starts
 * from their double values at its first pixel, and everything per pixel
 * is float. */
struct hgl_sampler;
struct hgl_ftex_args {
    const struct hgl_sampler *sm;
    double S[2], T[2], Q[2];  /* x and y coefficients of the texture planes */
    double rs, rt, rq;        /* their value at (0, y + 1/2) */
    double a[3], r[3];        /* the edges, as in hgl_color_args (smooth color) */
    bool smooth;              /* c0 + l1 d1 + l2 d2, else c0 */
    bool replace;             /* REPLACE, else MODULATE */
    bool affine;              /* w and q equal at the three vertices (kern_ftex.h) */
    double qa, ea;            /* affine: q and the edges' sum, constant over the
                                 triangle (Q and the edges' sum at the window's
                                 origin), which every chunk is scaled by */
    float c0[4], d1[4], d2[4];
    /* Affine, every chunk's constants made ahead (pre true; else not
     * read): 1/q and 1 over the edges' sum (hgl_ftex_scale of qa and ea;
     * ve read only when smooth), the planes' steps S0, S1, T0, T1, Q0, Q1
     * over q and the edges' a[0 .. 2] over their sum (pv, in that order)
     * and the level of detail, as hgl_ftex_setup makes them. */
    bool pre;
    double vq, ve;
    float pv[9], plam;
};

/* Four triangles' texture planes and the constants of hgl_ftex_args.pre
 * made from them, each value a lane's (hgl_kernels.ftex_quad). */
struct hgl_ftex_quad {
    double S[3][4], T[3][4], Q[3][4]; /* as hgl_prepared's */
    double vq[4], ve[4];
    float pv[9][4], lam[4];
};

/* The float texture stage (hgl_ftex_args) over a small triangle's box: the
 * pixels (x0 + i, y0 + j) with bit i of pass[j] set, for rows 0 <= j < h
 * and columns 0 <= i < w (w <= HGL_TINY_W, h <= HGL_TINY_H), each textured
 * exactly as ftex textures it in its row's chunk (the part of the row in
 * one aligned group of HGL_CHUNK pixels), with the row's values rs = S[1]
 * (y + 1/2) + S2 (T, Q likewise) and r[k] = eb[k] (y + 1/2) + ec[k] in f
 * (whose own rs, rt, rq and r are not read, and are left as some row's);
 * written to color + 4 (y stride + x), nothing else. */
struct hgl_ftex_box {
    int x0, y0, w, h;
    const unsigned *pass;
    double S2, T2, Q2;     /* the texture planes' constant terms */
    double eb[3], ec[3];   /* the edges' y and constant terms */
};

/* Pixels of boxes (ftex_box) whose texturing an implementation holds back,
 * to texture them eight or sixteen at a time across boxes (a small triangle's box
 * mostly has two or three that pass): one thread's, in pixels of the
 * color buffer that no other thread writes until ftex_flush.  Each pixel
 * gets the value ftex_box would write at once, and they are written in the
 * order they came, so that where boxes overlap the last one's stays.
 * Zeroed before the first use; an implementation keeps what it needs in
 * it: here each pixel as it is once its coordinates, level of detail and
 * fragment color (kern_ftex.h) are known. */
#define HGL_FTEX_HELD 24
struct hgl_ftex_queue {
    int n;                              /* pixels held */
    const struct hgl_sampler *sm;       /* theirs (NULL: none yet) */
    bool replace;
    uint8_t *color;                     /* their buffer, stride pixels a row */
    size_t stride;
    float cmag;
    /* the levels from the base level on, eight of them (kern_avx2.c):
     * sides less one, log2 of the width, sides as floats */
    int32_t lmw[8], lmh[8], lsh[8];
    float lfw[8], lfh[8];
    int64_t lrel[8];                    /* byte offsets from the base level's texels */
    int nlev;
    /* the held pixels: coordinates, level of detail, fragment color
     * (0..1 each channel) and place (y stride + x) */
    float s[HGL_FTEX_HELD], t[HGL_FTEX_HELD], lam[HGL_FTEX_HELD], cf[4][HGL_FTEX_HELD];
    uint32_t at[HGL_FTEX_HELD];
};

/* A small triangle's box at once: rows y0 .. y0 + h - 1 and columns x0 ..
 * x0 + w - 1 (1 <= w <= HGL_TINY_W, 1 <= h <= HGL_TINY_H) of its setup's edges e (the rows of
 * hgl_tri_setup's e: (a, b, c) each), bands and depth plane z.  Each row
 * has the pixel loop's values for it, r_k = e[k][1] (y + 0.5) + e[k][2]
 * for the edges and rz = z[1] (y + 0.5) + z[2] for depth, and each pixel
 * the coverage stage's answer with them; when some pixel's answer is 2
 * (in doubt), false, and nothing is written.  Else the depth stage (d,
 * whose za and rz are not read; zbuf the depth buffer, stride values a
 * row) of the covered pixels, then, unless c is NULL, the color stage (c,
 * whose a and r are not read; rgba the color buffer, stride pixels a row)
 * of those that pass, row by row; true, and pass[j] has bit i set where
 * pixel (x0 + i, y0 + j) passed.  Only the box's pixels are read or
 * written. */
#define HGL_TINY_W 8
#define HGL_TINY_H 8
struct hgl_tiny_args {
    int x0, y0, w, h;
    /* e[k][u] at e[(3 k + u) step], band[k] at band[k step], z[u] at
     * z[u step] (step 1 for arrays of their own; 4 for a lane of a group's
     * set-ups, hgl_box_quad, read where it is) */
    const double *e, *band, *z;
    int step;
};
static inline double hgl_tiny_e(const struct hgl_tiny_args *b, int k, int u)
{
    return b->e[(3 * k + u) * b->step];
}
static inline double hgl_tiny_band(const struct hgl_tiny_args *b, int k)
{
    return b->band[k * b->step];
}
static inline double hgl_tiny_z(const struct hgl_tiny_args *b, int u)
{
    return b->z[u * b->step];
}

struct hgl_kernels {
    const char *name;
    unsigned (*coverage)(const struct hgl_cov_args *c, int x0, int n, uint8_t *cov);
    int (*depth)(const struct hgl_depth_args *d, int x0, int n, uint8_t *cov, uint32_t *zrow);
    void (*color)(const struct hgl_color_args *c, int x0, int n, const uint8_t *cov,
                  uint8_t *rgba);
    hgl_zrange_fn zrange;
    hgl_bilinear_fn bilinear;
    hgl_trilinear_fn trilinear;
    void (*ftex)(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov, uint8_t *rgba);
    bool (*tiny)(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
                 const struct hgl_color_args *c, uint8_t *rgba, size_t stride, unsigned *pass);
    /* q NULL: the box's pixels written at once; else some may be held in q
     * (hgl_ftex_queue) until ftex_flush(q) writes them. */
    void (*ftex_box)(struct hgl_ftex_args *f, const struct hgl_ftex_box *b, uint8_t *color,
                     size_t stride, struct hgl_ftex_queue *q);
    void (*ftex_flush)(struct hgl_ftex_queue *q);
    /* NULL, or: four triangles' planes and constants (hgl_ftex_quad) under
     * sampler sm from their edges es (es[i][k][lane]: coefficient k of edge
     * i, already times sign(det)) and each vertex i's s, t, r, q at
     * tc[lane][i], with the same operations as hgl_prepare_attrs and
     * hgl_ftex_setup, four at a time (where a triangle is not affine its
     * constants are never read) */
    void (*ftex_quad)(const struct hgl_sampler *sm, const double es[3][3][4],
                      const float *const tc[4][3], struct hgl_ftex_quad *out);
    /* the CPU has AVX2, and the vertex stage, the set-up and the bands'
     * tests take their AVX2 paths (transform.c, light.c, setup.c) */
    bool avx2;
};

extern const struct hgl_kernels hgl_kernels_c;
/* The plain C texture filters (SSE2 has no rounding instruction to do them
 * better). */
void hgl_bilinear_c(const struct hgl_teximage *im, double s, double t, double out[4]);
void hgl_trilinear_c(const struct hgl_teximage *a, const struct hgl_teximage *b, double s,
                     double t, double f, double out[4]);
void hgl_ftex_c(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov, uint8_t *rgba);
bool hgl_tiny_c(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
                const struct hgl_color_args *c, uint8_t *rgba, size_t stride, unsigned *pass);
/* ftex_flush of an implementation that holds nothing. */
void hgl_ftex_flush_none(struct hgl_ftex_queue *q);
#if defined(__x86_64__) || defined(__i386__)
extern const struct hgl_kernels hgl_kernels_sse2;
extern const struct hgl_kernels hgl_kernels_avx2;
/* AVX2's, with the small box's stage eight doubles a vector and the
 * texture stage's held pixels sixteen floats a vector (AVX-512 F, VL and
 * DQ) */
extern const struct hgl_kernels hgl_kernels_avx512;
#endif

/* The kernels in use (chosen at the first call). */
const struct hgl_kernels *hgl_kernels(void);

/* Use the named implementation ("c", "sse2", "avx2", "avx512") from now on; false
 * (and nothing changed) when it is unknown or the CPU cannot run it.  For
 * tests; not to be called while a draw runs. */
bool hgl_kernels_force(const char *name);

/* Does this CPU have PREFETCHW (ask for a line to be written)? */
bool hgl_cpu_prefetchw(void);

#endif
