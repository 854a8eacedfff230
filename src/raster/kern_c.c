/*
 * The plain C implementation of the pixel loop's stages (kernels.h): the
 * reference, on every CPU.
 */
#include "kern_ref.h"
#include "kern_ftex.h"

static unsigned cov_c(const struct hgl_cov_args *c, int x0, int n, uint8_t *cov)
{
    unsigned any = 0;
    for (int i = 0; i < n; i++)
        any |= cov[i] = hgl_ref_cov(c, x0 + i);
    return any;
}

static int depth_c(const struct hgl_depth_args *d, int x0, int n, uint8_t *cov, uint32_t *zrow)
{
    int pass = 0;
    for (int i = 0; i < n; i++)
        if (cov[i]) {
            cov[i] = hgl_ref_depth(d, x0 + i, zrow);
            pass += cov[i];
        }
    return pass;
}

static void color_c(const struct hgl_color_args *c, int x0, int n, const uint8_t *cov,
                    uint8_t *rgba)
{
    for (int i = 0; i < n; i++)
        if (cov[i])
            hgl_ref_color(c, x0 + i, rgba + 4 * i);
}

static void zrange_c(const uint32_t *z, int n, uint32_t *lo, uint32_t *hi)
{
    hgl_ref_zrange(z, n, lo, hi);
}

void hgl_bilinear_c(const struct hgl_teximage *im, double s, double t, double out[4])
{
    hgl_ref_bilinear(im, s, t, out);
}

void hgl_trilinear_c(const struct hgl_teximage *a, const struct hgl_teximage *b, double s,
                     double t, double f, double out[4])
{
    hgl_ref_trilinear(a, b, s, t, f, out);
}

void hgl_ftex_c(const struct hgl_ftex_args *f, int x0, int n, const uint8_t *cov, uint8_t *rgba)
{
    struct hgl_ftex_chunk c;
    hgl_ftex_setup(f, x0, &c);
    for (int i = 0; i < n; i++)
        if (cov[i])
            hgl_ftex_pixel(f, &c, i, rgba + 4 * i);
}

bool hgl_tiny_c(const struct hgl_tiny_args *b, const struct hgl_depth_args *d, uint32_t *zbuf,
                const struct hgl_color_args *c, uint8_t *rgba, size_t stride, unsigned *pass)
{
    return hgl_ref_tiny(b, d, zbuf, c, rgba, stride, pass);
}

static void ftex_box_c(struct hgl_ftex_args *f, const struct hgl_ftex_box *b, uint8_t *color,
                       size_t stride, struct hgl_ftex_queue *q)
{
    (void)q; /* (nothing held: written at once) */
    hgl_ftex_rows(hgl_ftex_c, f, b, color, stride);
}

void hgl_ftex_flush_none(struct hgl_ftex_queue *q)
{
    (void)q;
}

const struct hgl_kernels hgl_kernels_c = {"c",        cov_c,          depth_c,
                                          color_c,    zrange_c,       hgl_bilinear_c,
                                          hgl_trilinear_c, hgl_ftex_c, hgl_tiny_c, ftex_box_c,
                                          hgl_ftex_flush_none, NULL, false};
