/*
 * test_equation.c -- hgl_light_vertex (src/vertex/light.c) against the
 * tests' own evaluation of the GL 1.1 lighting equation (lref.h).
 *
 *  - random: 200000 seeded configurations (1-8 lights: directional,
 *    positional with w != 1 and w < 0, spotlights of random cutoff and
 *    exponent, attenuation; random materials with negative and > 1
 *    components, shininess 0..128; local viewer on and off; non-unit
 *    normals; eye positions with w != 1; front and back face), to 1e-6,
 *    and a second vertex lit with the first one's hgl_light_prepare after
 *    its material changed (as a draw with a color material lights);
 *  - four: hgl_light_vertex4 (four vertices at once, each with its own
 *    material) bit for bit as hgl_light_vertex_prep lane by lane, under
 *    each SIMD implementation, degenerate lanes included;
 *  - targeted cases whose values are worked out by hand in the test: the
 *    spot cutoff edge, shininess 0 and 128, f_i (specular although
 *    n . VP < 0), directional lights ignore attenuation, alpha is the
 *    diffuse alpha, clamping, the back face's negated normal, w != 1.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>

#include "lref.h"
#include "raster/kernels.h"
#include "vertex/light.h"

#define TOL 1e-6

static void to_hgl(const struct lr_model *m, struct hgl_lighting *h)
{
    memset(h, 0, sizeof *h);
    for (int i = 0; i < HGL_MAX_LIGHTS; i++) {
        const struct lr_light *a = &m->light[i];
        struct hgl_light *b = &h->light[i];
        b->enabled = a->on != 0;
        memcpy(b->ambient, a->amb, sizeof b->ambient);
        memcpy(b->diffuse, a->dif, sizeof b->diffuse);
        memcpy(b->specular, a->spe, sizeof b->specular);
        memcpy(b->position, a->pos, sizeof b->position);
        memcpy(b->spot_direction, a->dir, sizeof b->spot_direction);
        b->spot_exponent = a->expo;
        b->spot_cutoff = a->cut;
        b->constant_attenuation = a->k[0];
        b->linear_attenuation = a->k[1];
        b->quadratic_attenuation = a->k[2];
    }
    for (int f = 0; f < 2; f++) {
        memcpy(h->material[f].ambient, m->mat[f].amb, 4 * sizeof(double));
        memcpy(h->material[f].diffuse, m->mat[f].dif, 4 * sizeof(double));
        memcpy(h->material[f].specular, m->mat[f].spe, 4 * sizeof(double));
        memcpy(h->material[f].emission, m->mat[f].emi, 4 * sizeof(double));
        h->material[f].shininess = m->mat[f].shin;
    }
    memcpy(h->model_ambient, m->scene_amb, sizeof h->model_ambient);
    h->local_viewer = m->local_viewer != 0;
    h->two_side = m->two_side != 0;
}

/* hgl's color for (m, face, V, n) minus the expected one, max abs. */
static double max_err(const struct lr_model *m, int face, const double V[4], const double n[3],
                      const double want[4], float got[4])
{
    struct hgl_lighting h;
    to_hgl(m, &h);
    hgl_light_vertex(&h, face, V, n, got);
    double e = 0.0;
    for (int k = 0; k < 4; k++) {
        double d = fabs((double)got[k] - want[k]);
        e = d > e ? d : e;
    }
    return e;
}

static void check(const struct lr_model *m, int face, const double V[4], const double n[3],
                  const double want[4], const char *what)
{
    float got[4];
    double e = max_err(m, face, V, n, want, got);
    if (e > TOL)
        fail_msg("%s: hgl (%.9f %.9f %.9f %.9f), expected (%.9f %.9f %.9f %.9f)", what, got[0],
                 got[1], got[2], got[3], want[0], want[1], want[2], want[3]);
}

/* ---- random configurations ------------------------------------------------ */

static void test_random(void **state)
{
    (void)state;
    uint64_t s = 0x1234abcdull;
    const int N = 200000;
    int redrawn = 0, interior = 0, channels = 0, fails = 0, reused = 0;
    double worst = 0.0;
    for (int c = 0; c < N; c++) {
        struct lr_model m;
        double V[4], n[3], want[4];
        int face;
        unsigned flags;
        do {
            lr_model_defaults(&m);
            V[0] = lr_uf(&s, -8, 8);
            V[1] = lr_uf(&s, -8, 8);
            V[2] = lr_uf(&s, -15, -0.5);
            V[3] = 1.0;
            int nl = lr_rand_nlights(&s);
            for (int i = 0; i < nl; i++)
                lr_rand_light(&s, V, &m.light[lr_int(&s, LR_NLIGHTS)]);
            lr_rand_material(&s, &m.mat[0]);
            lr_rand_material(&s, &m.mat[1]);
            lr_rand_color(&s, 0.0, 0.4, m.scene_amb);
            m.local_viewer = lr_u(&s) < 0.5;
            if (lr_u(&s) < 0.25) { /* a homogeneous eye position */
                double w = lr_u(&s) < 0.5 ? lr_uf(&s, 0.25, 3.0) : lr_uf(&s, -3.0, -0.25);
                for (int k = 0; k < 4; k++)
                    V[k] *= w;
            }
            lr_rand_dir(&s, lr_u(&s) < 0.5 ? 1.0 : lr_uf(&s, 0.3, 2.0), n);
            face = lr_int(&s, 2);
            flags = lr_eval(&m, face, V, n, want);
            redrawn += flags != 0;
        } while (flags);
        for (int k = 0; k < 3; k++) {
            channels++;
            interior += want[k] > 0.01 && want[k] < 0.99;
        }
        float got[4];
        double e = max_err(&m, face, V, n, want, got);
        worst = e > worst ? e : worst;
        if (e > TOL && fails++ < 5)
            print_error("case %d face %d: hgl (%.8f %.8f %.8f %.8f) expected (%.8f %.8f %.8f "
                        "%.8f)\n",
                        c, face, got[0], got[1], got[2], got[3], want[0], want[1], want[2],
                        want[3]);
        /* A draw lights all its vertices with one hgl_light_prepare, made
         * before the color material changes the materials: another vertex,
         * normal and face, with new ambient and diffuse colors, lit with
         * the first one's. */
        struct hgl_lighting h;
        to_hgl(&m, &h);
        struct hgl_light_prep prep;
        hgl_light_prepare(&h, &prep);
        const double V2[4] = {lr_uf(&s, -8, 8), lr_uf(&s, -8, 8), lr_uf(&s, -15, -0.5), 1.0};
        double n2[3], want2[4];
        lr_rand_dir(&s, 1.0, n2);
        const int face2 = lr_int(&s, 2);
        lr_rand_color(&s, 0.0, 1.0, m.mat[face2].amb);
        lr_rand_color(&s, 0.0, 1.0, m.mat[face2].dif);
        if (lr_eval(&m, face2, V2, n2, want2))
            continue; /* (near a discontinuity) */
        to_hgl(&m, &h); /* (the materials' change, as track_into makes it) */
        float got2[4];
        hgl_light_vertex_prep(&h, &prep, face2, V2, n2, got2);
        reused++;
        for (int k = 0; k < 4; k++)
            if (fabs((double)got2[k] - want2[k]) > TOL && fails++ < 5)
                print_error("case %d, the draw's second vertex: channel %d is %.8f, expected "
                            "%.8f\n", c, k, got2[k], want2[k]);
    }
    printf("lighting_equation random: %d cases (%d redrawn near discontinuities), %.1f%% of "
           "channels unclamped, worst error %.3g\n",
           N, redrawn, 100.0 * interior / channels, worst);
    /* The cases must exercise the equation, not only its clamps. */
    assert_true(interior > channels / 2);
    assert_true(reused > N / 2);
    assert_int_equal(fails, 0);
}

/* ---- four vertices at once ----------------------------------------------- */

/* hgl_light_vertex4 against hgl_light_vertex_prep lane by lane, bit for bit,
 * under each implementation the CPU has: random lights (one prepare, as a
 * draw makes it), and per lane its own eye position, normal and material
 * (a color material changes the materials vertex by vertex); some lanes
 * degenerate: a zero normal, the vertex at a positional light (VP of
 * length 0), eye w = 0 or NaN, a zero attenuation (1 / 0 is not taken),
 * a NaN normal, a normal at right angles to the half vector under
 * shininess 0, lights of an infinite color where they add nothing. */
static void test_four(void **state)
{
    (void)state;
    static const char *const names[] = {"c", "sse2", "avx2", "avx512"};
    int ran = 0, simd = 0;
    for (int im = 0; im < 4; im++) {
        if (!hgl_kernels_force(names[im]))
            continue;
        ran++;
        simd += hgl_light_vertex4_ok();
        uint64_t s = 0x5eed4ull + (uint64_t)im;
        const int N = 20000;
        int fails = 0, lanes = 0, interior = 0, degenerate = 0;
        for (int c = 0; c < N; c++) {
            struct lr_model m;
            lr_model_defaults(&m);
            double V[4][4], n[4][3];
            for (int j = 0; j < 4; j++) {
                V[j][0] = lr_uf(&s, -8, 8);
                V[j][1] = lr_uf(&s, -8, 8);
                V[j][2] = lr_uf(&s, -15, -0.5);
                V[j][3] = 1.0;
                if (lr_u(&s) < 0.25) {
                    const double w = lr_u(&s) < 0.5 ? lr_uf(&s, 0.25, 3.0) : lr_uf(&s, -3.0, -0.25);
                    for (int k = 0; k < 4; k++)
                        V[j][k] *= w;
                }
                lr_rand_dir(&s, lr_u(&s) < 0.5 ? 1.0 : lr_uf(&s, 0.3, 2.0), n[j]);
            }
            const int nl = lr_rand_nlights(&s);
            for (int i = 0; i < nl; i++)
                lr_rand_light(&s, V[lr_int(&s, 4)], &m.light[lr_int(&s, LR_NLIGHTS)]);
            lr_rand_color(&s, 0.0, 0.4, m.scene_amb);
            m.local_viewer = lr_u(&s) < 0.5;
            const int face = lr_int(&s, 2);
            struct hgl_lighting h;
            to_hgl(&m, &h);
            int zero_shine = -1;
            if (c % 8 == 7) { /* a degenerate lane */
                degenerate++;
                const int j = lr_int(&s, 4), kind = lr_int(&s, 7);
                if (kind == 0) {
                    n[j][0] = n[j][1] = n[j][2] = 0.0;
                } else if (kind == 1) {
                    for (int i = 0; i < HGL_MAX_LIGHTS; i++)
                        if (h.light[i].enabled && h.light[i].position[3] != 0.0) {
                            for (int k = 0; k < 3; k++)
                                V[j][k] = h.light[i].position[k] / h.light[i].position[3];
                            V[j][3] = 1.0;
                            break;
                        }
                } else if (kind == 2) {
                    V[j][3] = lr_u(&s) < 0.5 ? 0.0 : NAN;
                } else if (kind == 3) {
                    /* (and an infinite ambient color, which the light
                     * must not add where f is 0: 0 inf is NaN) */
                    for (int i = 0; i < HGL_MAX_LIGHTS; i++) {
                        h.light[i].constant_attenuation = h.light[i].linear_attenuation =
                            h.light[i].quadratic_attenuation = 0.0;
                        if (h.light[i].position[3] != 0.0)
                            h.light[i].ambient[0] = INFINITY;
                    }
                } else if (kind == 4) {
                    for (int i = 0; i < HGL_MAX_LIGHTS; i++)
                        if (h.light[i].enabled && h.light[i].position[3] == 0.0) {
                            /* a normal exactly at right angles to the
                             * light's half vector, shininess 0 (below) */
                            struct hgl_light_prep q;
                            hgl_light_prepare(&h, &q);
                            for (int a = 0; a < q.n; a++)
                                if (q.light[a] == &h.light[i]) {
                                    n[j][0] = q.h[a][1];
                                    n[j][1] = -q.h[a][0];
                                    n[j][2] = 0.0;
                                }
                            m.local_viewer = 0;
                            h.local_viewer = false;
                            zero_shine = j;
                            break;
                        }
                } else if (kind == 5) {
                    n[j][lr_int(&s, 3)] = NAN;
                } else {
                    /* spotlights of an infinite ambient color: NaN or
                     * infinite inside their cones, nothing outside */
                    for (int i = 0; i < HGL_MAX_LIGHTS; i++)
                        if (h.light[i].spot_cutoff != 180.0)
                            h.light[i].ambient[1] = INFINITY;
                }
            }
            struct hgl_light_prep prep;
            hgl_light_prepare(&h, &prep);
            struct hgl_material mat[4];
            const struct hgl_material *mp[4];
            for (int j = 0; j < 4; j++) {
                struct lr_model mj = m;
                lr_rand_material(&s, &mj.mat[face]);
                struct hgl_lighting hj;
                to_hgl(&mj, &hj);
                mat[j] = hj.material[face];
                if (j == zero_shine)
                    mat[j].shininess = 0.0;
                mp[j] = &mat[j];
            }
            /* the sums before clamping, bit for bit */
            double sum4[4][3], sum1[4][3];
            hgl_light_sums(&h, &prep, face, mp, (const double(*)[4])V, (const double(*)[3])n,
                           true, sum4);
            hgl_light_sums(&h, &prep, face, mp, (const double(*)[4])V, (const double(*)[3])n,
                           false, sum1);
            if (memcmp(sum4, sum1, sizeof sum4) != 0 && fails++ < 5)
                print_error("%s case %d: the sums differ\n", names[im], c);
            float got[4][4];
            hgl_light_vertex4(&h, &prep, face, mp, (const double(*)[4])V, (const double(*)[3])n,
                              got);
            for (int j = 0; j < 4; j++) {
                struct hgl_lighting hj = h;
                hj.material[face] = mat[j];
                float want[4];
                hgl_light_vertex_prep(&hj, &prep, face, V[j], n[j], want);
                lanes++;
                for (int k = 0; k < 3; k++)
                    interior += want[k] > 0.0f && want[k] < 1.0f;
                if (memcmp(got[j], want, sizeof want) != 0 && fails++ < 5)
                    print_error("%s case %d lane %d: (%.9g %.9g %.9g %.9g), one by one (%.9g "
                                "%.9g %.9g %.9g)\n",
                                names[im], c, j, got[j][0], got[j][1], got[j][2], got[j][3],
                                want[0], want[1], want[2], want[3]);
            }
        }
        printf("lighting_equation four (%s%s): %d lanes, %.1f%% of channels unclamped, %d "
               "degenerate groups\n",
               names[im], hgl_light_vertex4_ok() ? ", one pass" : ", one by one", lanes,
               100.0 * interior / (3.0 * lanes), degenerate);
        assert_true(interior > lanes * 3 / 2);
        assert_int_equal(fails, 0);
    }
    assert_true(ran > 0);
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2"))
        assert_true(simd > 0); /* (the pass itself ran) */
#endif
}

/* ---- targeted cases -------------------------------------------------------- */

static void one_light(struct lr_model *m)
{
    lr_model_defaults(m);
    lr_set4(m->scene_amb, 0, 0, 0, 1);
    for (int f = 0; f < 2; f++) {
        lr_set4(m->mat[f].amb, 0, 0, 0, 1);
        lr_set4(m->mat[f].dif, 0, 0, 0, 1);
    }
    m->light[0].on = 1;
}

/* A spotlight at the origin looking down -z, cutoff 30: a vertex at angle
 * 29.99 degrees gets cos^expo, one at 30.01 gets nothing. */
static void test_spot_edge(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].dif, 1, 1, 1, 0.5);
    lr_set4(m.light[0].pos, 0, 0, 0, 1);
    m.light[0].cut = 30.0;
    m.light[0].expo = 3.0;
    const double n[3] = {0, 0, 1};
    for (int side = 0; side < 2; side++) {
        double a = (side ? 30.01 : 29.99) * LR_PI / 180.0;
        double V[4] = {5.0 * sin(a), 0.0, -5.0 * cos(a), 1.0};
        /* VP = -V / 5, n . VP = cos a; spot = cos(a)^3 inside the cone */
        double want = side ? 0.0 : pow(cos(a), 3.0) * cos(a);
        double w[4] = {want, want, want, 0.5};
        check(&m, 0, V, n, w, side ? "just outside the cone" : "just inside the cone");
    }
    /* Cutoff 90 is a half-space: a vertex at 89.9 degrees is lit. */
    m.light[0].cut = 90.0;
    m.light[0].expo = 0.0;
    double a = 89.9 * LR_PI / 180.0;
    double V[4] = {5.0 * sin(a), 0.0, -5.0 * cos(a), 1.0};
    double nn[3] = {-sin(a), 0.0, cos(a)}; /* facing the light */
    double w[4] = {1, 1, 1, 0.5};
    check(&m, 0, V, nn, w, "cutoff 90");
}

/* Shininess 0: (n . h)^0 = 1 wherever n . h > 0; shininess 128. */
static void test_shininess(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].spe, 0.25, 0.5, 0.75, 1);
    lr_set4(m.light[0].pos, 1, 0, 1, 0); /* VP = (1, 0, 1)/sqrt2 */
    double V[4] = {0, 0, -3, 1};
    double n[3] = {0, 0, 1};
    /* h = VP + (0,0,1) normalised; n . h = cos(22.5 degrees) */
    double nh = cos(22.5 * LR_PI / 180.0);
    m.mat[0].shin = 0.0;
    double w0[4] = {0.25, 0.5, 0.75, 1};
    check(&m, 0, V, n, w0, "shininess 0");
    m.mat[0].shin = 128.0;
    double p = pow(nh, 128.0);
    double w1[4] = {0.25 * p, 0.5 * p, 0.75 * p, 1};
    check(&m, 0, V, n, w1, "shininess 128");
    assert_true(p > 1e-5 && p < 1e-3);
}

/* Whole exponents (the lighting raises to them by squaring, four lanes at
 * once where they share one): for every shininess 0 .. 128 and normals
 * spread over the highlight, the specular sum before clamping is
 * (n . h)^s in long double to 1e-12 (the few roundings of the squaring,
 * and h's own, amplified s times), and the four-lane pass gives the
 * one-by-one bits; a spotlight's whole exponents likewise. */
static void test_whole_exponents(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].spe, 1, 1, 1, 1);
    lr_set4(m.light[0].pos, 0.3, 0.4, 1.0, 0);
    uint64_t s = 0x90e5ull;
    double worst = 0.0;
    int compared = 0;
    for (int e = 0; e <= 128; e++)
        for (int spot = 0; spot <= 1; spot++) {
            struct lr_model mm = m;
            if (spot) { /* a spotlight at the origin, its exponent e, shininess 3 */
                lr_set4(mm.light[0].pos, 0, 0, 0, 1);
                mm.light[0].dir[0] = mm.light[0].dir[1] = 0.0;
                mm.light[0].dir[2] = -1.0;
                mm.light[0].cut = 80.0;
                mm.light[0].expo = e;
                mm.mat[0].shin = 3.0;
            } else {
                mm.mat[0].shin = e;
            }
            struct hgl_lighting h;
            to_hgl(&mm, &h);
            struct hgl_light_prep prep;
            hgl_light_prepare(&h, &prep);
            const struct hgl_material *mp[4] = {&h.material[0], &h.material[0], &h.material[0],
                                                &h.material[0]};
            double V[4][4], n[4][3];
            for (int j = 0; j < 4; j++) {
                V[j][0] = lr_uf(&s, -0.5, 0.5);
                V[j][1] = lr_uf(&s, -0.5, 0.5);
                V[j][2] = -2.0;
                V[j][3] = 1.0;
                /* the normal near the half vector: n . h from about 0.7 to 1 */
                double d[3];
                lr_rand_dir(&s, 1.0, d);
                const double *hv = spot ? (const double[3]){0, 0, 1} : prep.h[0];
                const double t = lr_uf(&s, 0.0, 0.8);
                for (int k = 0; k < 3; k++)
                    n[j][k] = hv[k] + t * d[k];
                const double l = sqrt(n[j][0] * n[j][0] + n[j][1] * n[j][1] + n[j][2] * n[j][2]);
                for (int k = 0; k < 3; k++)
                    n[j][k] /= l;
            }
            double s4[4][3], s1[4][3];
            hgl_light_sums(&h, &prep, 0, mp, (const double(*)[4])V, (const double(*)[3])n, true, s4);
            hgl_light_sums(&h, &prep, 0, mp, (const double(*)[4])V, (const double(*)[3])n, false, s1);
            assert_memory_equal(s4, s1, sizeof s4);
            if (spot)
                continue; /* (the spot's value needs the light's own vector: compared above) */
            for (int j = 0; j < 4; j++) {
                long double nh = 0.0L, ndl = 0.0L;
                for (int k = 0; k < 3; k++) {
                    nh += (long double)n[j][k] * (long double)prep.h[0][k];
                    ndl += (long double)n[j][k] * (long double)prep.p[0][k];
                }
                if (!(ndl > 0.0L && nh > 0.0L))
                    continue;
                const long double want = e == 0 ? 1.0L : powl(nh, (long double)e);
                const double err = (double)fabsl((long double)s1[j][0] - want) / (double)want;
                worst = err > worst ? err : worst;
                compared++;
                if (err > 1e-12)
                    fail_msg("shininess %d, n . h %.17Lg: %.17g, want %.17Lg", e, nh, s1[j][0], want);
            }
        }
    printf("lighting_equation whole exponents: %d sums, worst relative error %.2g\n", compared,
           worst);
    assert_true(compared > 129 * 3);
}

/* f_i = 1 where n (.) VP != 0, (.) the dot product clamped at 0 as in the
 * diffuse term (2.13.1): a light slightly behind the surface gives no
 * specular light even where n . h > 0, and no diffuse; the same light as
 * far in front of it gives both. */
static void test_f_i(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].dif, 1, 1, 1, 1);
    lr_set4(m.mat[0].spe, 1, 1, 1, 1);
    m.mat[0].shin = 1.0;
    double V[4] = {0, 0, -3, 1};
    double n[3] = {0, 0, 1};
    double a = 100.0 * LR_PI / 180.0; /* light 100 degrees from the normal */
    lr_set4(m.light[0].pos, sin(a), 0, cos(a), 0);
    /* (h = (sin a, 0, cos a + 1) normalised: n . h = cos(a / 2) > 0) */
    double none[4] = {0, 0, 0, 1};
    check(&m, 0, V, n, none, "no specular with n . VP < 0");
    a = 80.0 * LR_PI / 180.0;
    lr_set4(m.light[0].pos, sin(a), 0, cos(a), 0);
    double w = cos(a) + cos(a / 2.0);
    double want[4] = {w, w, w, 1};
    check(&m, 0, V, n, want, "diffuse and specular with n . VP > 0");
}

/* Attenuation applies to positional lights only; ambient is attenuated
 * and spotted too. */
static void test_attenuation(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].amb, 1, 1, 1, 1);
    lr_set4(m.mat[0].dif, 1, 1, 1, 1);
    lr_set4(m.light[0].amb, 0.5, 0.25, 0.125, 1);
    lr_set4(m.light[0].dif, 0.5, 0.5, 0.5, 1);
    m.light[0].k[0] = 0.5;
    m.light[0].k[1] = 0.25;
    m.light[0].k[2] = 0.125;
    double V[4] = {0, 0, -4, 1};
    double n[3] = {0, 0, 1};
    lr_set4(m.light[0].pos, 0, 0, 0, 1); /* d = 4: att = 1 / (0.5 + 1 + 2) */
    double att = 1.0 / 3.5;
    double want[4] = {att * 1.0, att * 0.75, att * 0.625, 1};
    check(&m, 0, V, n, want, "positional");
    lr_set4(m.light[0].pos, 0, 0, 2, 0); /* directional: att = 1 */
    double want2[4] = {1.0, 0.75, 0.625, 1};
    check(&m, 0, V, n, want2, "directional");
    /* the same positional light given with w = -2 */
    lr_set4(m.light[0].pos, 0, 0, 0, -2);
    check(&m, 0, V, n, want, "positional, w = -2");
}

/* Emission + model ambient, alpha from the diffuse material only, and
 * clamping of each channel. */
static void test_alpha_and_clamp(void **state)
{
    (void)state;
    struct lr_model m;
    lr_model_defaults(&m);
    lr_set4(m.mat[0].emi, 0.9, -0.7, 0.1, 0.3);
    lr_set4(m.mat[0].amb, 1, 1, 1, 0.9);
    lr_set4(m.mat[0].dif, 0, 0, 0, 0.375);
    lr_set4(m.scene_amb, 0.5, 0.5, 0.5, 0.1);
    double V[4] = {1, 2, -3, 1};
    double n[3] = {0, 0, 1};
    double want[4] = {1.0, 0.0, 0.6, 0.375};
    check(&m, 0, V, n, want, "no lights");
    lr_set4(m.mat[0].dif, 0, 0, 0, 1.5);
    want[3] = 1.0;
    check(&m, 0, V, n, want, "alpha clamped");
    lr_set4(m.mat[0].dif, 0, 0, 0, -0.25);
    want[3] = 0.0;
    check(&m, 0, V, n, want, "alpha clamped at 0");
}

/* Face 1 uses the back material and -n. */
static void test_back_face(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].dif, 1, 0, 0, 0.25);
    lr_set4(m.mat[1].dif, 0, 1, 0, 0.75);
    lr_set4(m.light[0].pos, 0, 0, 1, 0);
    double V[4] = {0, 0, -3, 1};
    double n[3] = {0, 0.6, -0.8}; /* faces away: only -n is lit */
    double front[4] = {0, 0, 0, 0.25}, back[4] = {0, 0.8, 0, 0.75};
    check(&m, 0, V, n, front, "front");
    check(&m, 1, V, n, back, "back");
}

/* The vertex's eye position is homogeneous: (2, 4, -6, 2) is (1, 2, -3). */
static void test_homogeneous_vertex(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].dif, 1, 1, 1, 1);
    lr_set4(m.light[0].pos, 1, 2, 1, 1); /* 4 above the vertex */
    m.light[0].k[1] = 0.25;              /* att = 1 / (1 + 1) */
    double V[4] = {2, 4, -6, 2};
    double n[3] = {0, 0, 1};
    double want[4] = {0.5, 0.5, 0.5, 1};
    check(&m, 0, V, n, want, "w = 2");
    double V2[4] = {-1, -2, 3, -1};
    check(&m, 0, V2, n, want, "w = -1");
}

/* A local viewer changes h.  With n = VP = (0, 1, 0) (a directional light
 * along +y) and unit a = VP, b = the direction to the viewer,
 * n . h = (1 + a . b) / |a + b| = sqrt((1 + a . b) / 2).  At V = (0, 3, -3)
 * the local viewer's b = (0, -1, 1)/sqrt2, the infinite one's (0, 0, 1). */
static void test_local_viewer(void **state)
{
    (void)state;
    struct lr_model m;
    one_light(&m);
    lr_set4(m.mat[0].spe, 1, 1, 1, 1);
    m.mat[0].shin = 10.0;
    lr_set4(m.light[0].pos, 0, 1, 0, 0);
    double V[4] = {0, 3, -3, 1};
    double n[3] = {0, 1, 0};
    double a = pow(sqrt(0.5), 10.0);
    double w0[4] = {a, a, a, 1};
    check(&m, 0, V, n, w0, "infinite viewer");
    m.local_viewer = 1;
    double b = pow(sqrt((1.0 - sqrt(0.5)) / 2.0), 10.0);
    double w1[4] = {b, b, b, 1};
    check(&m, 0, V, n, w1, "local viewer");
    assert_true(a - b > 0.02); /* the case tells the two apart */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random),
        cmocka_unit_test(test_four),
        cmocka_unit_test(test_spot_edge),
        cmocka_unit_test(test_shininess),
        cmocka_unit_test(test_whole_exponents),
        cmocka_unit_test(test_f_i),
        cmocka_unit_test(test_attenuation),
        cmocka_unit_test(test_alpha_and_clamp),
        cmocka_unit_test(test_back_face),
        cmocka_unit_test(test_homogeneous_vertex),
        cmocka_unit_test(test_local_viewer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
