/*
 * test_vertex.c -- per-vertex lighting through the public API.
 *
 * Each probe is a small GL_FLAT triangle whose provoking (last) vertex is
 * the vertex under test, so the lit color of that one vertex fills the
 * triangle; a covered pixel is read back and compared, within 1 step of 8
 * bits, with the test's own evaluation of the lighting equation (lref.h) on
 * the test's own mirror of the GL state (lgl.h).  See the tests below for
 * what each one covers.
 */
#include "lgl.h"

#define TOL 1

static int setup(void **state)
{
    struct lgl *g = lgl_new();
    lgl_shade_flat(g, 1);
    lgl_enable(g, GL_LIGHTING, 1);
    *state = g;
    return 0;
}

static int teardown(void **state)
{
    lgl_free(*state);
    return 0;
}

/* A cleared window under the identity modelview, with no ambient light
 * anywhere: the scene ambient and the front material's ambient 0, so that
 * a probe sees only what its test sets up. */
static void dark_start(struct lgl *g)
{
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_model_ambient(g, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0, 0, 0, 1);
}

/* A random rigid-ish transform: rotation, optional scale, translation. */
static void rand_matrix(uint64_t *s, int scale_kind, double m[16])
{
    lr_identity(m);
    lr_translate(m, lr_uf(s, -3, 3), lr_uf(s, -3, 3), lr_uf(s, -3, 3));
    lr_rotate(m, lr_uf(s, -180, 180), lr_uf(s, -1, 1), lr_uf(s, -1, 1), lr_uf(s, 0.1, 1));
    if (scale_kind == 1) {
        double k = lr_uf(s, 0.4, 2.5);
        lr_scale(m, k, k, k);
    } else if (scale_kind == 2) {
        lr_scale(m, lr_uf(s, 0.4, 2.5), lr_uf(s, 0.4, 2.5), lr_uf(s, 0.4, 2.5));
    }
}

/* A light given in eye space, specified through glLight under modelview L
 * (its position and direction taken back to L's object space first). */
static void set_light_eye(struct lgl *g, int i, const struct lr_light *eye, const double L[16])
{
    double inv[16];
    assert_true(lr_invert(L, inv));
    struct lr_light o = *eye;
    lr_xform(inv, eye->pos, o.pos);
    double d4[4] = {eye->dir[0], eye->dir[1], eye->dir[2], 0.0}, od[4];
    lr_xform(inv, d4, od); /* the inverse's 3x3 is the 3x3's inverse */
    memcpy(o.dir, od, sizeof o.dir);
    lgl_modelview(g, L);
    lgl_light_all(g, i, &o);
}

/* ---- 1: random configurations --------------------------------------------- */

static void test_random(void **state)
{
    struct lgl *g = *state;
    uint64_t s = 0xfeedbeefull;
    const int frames = 4;
    int cases = 0, skipped = 0, interior = 0, channels = 0, bad = 0;
    for (int f = 0; f < frames; f++) {
        lgl_clear(g);
        for (int cy = 0; cy < LGL_CELLS; cy++)
            for (int cx = 0; cx < LGL_CELLS; cx++) {
                lgl_lights_off(g);
                double z = lr_uf(&s, -15.0, -0.5);
                double w = lr_u(&s) < 0.7 ? 1.0 : lr_uf(&s, 0.5, 2.0);
                double V[4];
                lgl_cell_point(cx, cy, z, w, V);
                double Vd[3] = {V[0] / w, V[1] / w, V[2] / w};
                /* lights, specified under a modelview of their own */
                double L[16];
                rand_matrix(&s, lr_int(&s, 3), L);
                int nl = lr_rand_nlights(&s);
                for (int k = 0; k < nl; k++) {
                    struct lr_light l;
                    lr_rand_light(&s, Vd, &l);
                    set_light_eye(g, lr_int(&s, LR_NLIGHTS), &l, L);
                }
                struct lr_mat mf, mb;
                lr_rand_material(&s, &mf);
                lr_rand_material(&s, &mb);
                lgl_material_all(g, GL_FRONT, &mf);
                lgl_material_all(g, GL_BACK, &mb);
                double sa[4];
                lr_rand_color(&s, 0.0, 0.4, sa);
                lgl_model_ambient(g, sa[0], sa[1], sa[2], sa[3]);
                lgl_local_viewer(g, lr_u(&s) < 0.5);
                lgl_two_side(g, lr_u(&s) < 0.5);
                lgl_front_face(g, lr_u(&s) < 0.8 ? GL_CCW : GL_CW);
                /* the vertex's own modelview */
                double M[16];
                int sk = lr_int(&s, 3);
                rand_matrix(&s, sk, M);
                lgl_modelview(g, M);
                int norm = lr_u(&s) < 0.5;
                lgl_enable(g, GL_NORMALIZE, norm);
                lgl_enable(g, GL_RESCALE_NORMAL, !norm && sk == 1 && lr_u(&s) < 0.7);
                int cw = lr_int(&s, 2);
                unsigned flags = 1;
                for (int tries = 0; tries < 8 && flags; tries++) {
                    double nd[3];
                    lr_rand_dir(&s, lr_u(&s) < 0.5 ? 1.0 : lr_uf(&s, 0.3, 2.0), nd);
                    float n[3] = {(float)nd[0], (float)nd[1], (float)nd[2]};
                    flags = lgl_probe(g, cx, cy, z, w, n, cw, "random case");
                }
                if (flags) {
                    skipped++;
                    continue;
                }
                cases++;
                const double *want = g->probe[g->nprobes - 1].want;
                snprintf(g->probe[g->nprobes - 1].what, sizeof g->probe[0].what,
                         "random frame %d cell (%d, %d)", f, cx, cy);
                for (int k = 0; k < 3; k++) {
                    channels++;
                    interior += want[k] > 0.01 && want[k] < 0.99;
                }
            }
        bad += lgl_check(g, TOL);
    }
    printf("lighting_vertex random: %d probes (%d cells skipped), %.1f%% of channels unclamped, "
           "%d wrong\n",
           cases, skipped, 100.0 * interior / channels, bad);
    assert_true(cases > 1000);
    assert_true(interior > channels / 2);
    assert_int_equal(bad, 0);
}

/* ---- 2: positions and spot directions are fixed at glLight time ----------- */

static void test_light_fixed_at_gllight_time(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){8.0});
    lgl_model_ambient(g, 0, 0, 0, 1);
    /* A: rotate 90 degrees about y (object +z -> eye +x), then move. */
    double A[16], B[16];
    lr_identity(A);
    lr_translate(A, 1.0, -2.0, -4.0);
    lr_rotate(A, 90.0, 0, 1, 0);
    lgl_modelview(g, A);
    lgl_light4(g, 0, GL_POSITION, 0, 0, 1, 0);          /* -> eye (1, 0, 0, 0) */
    lgl_light4(g, 1, GL_POSITION, 0.5, 1.0, 3.0, 1.0);  /* a spotlight */
    lgl_light(g, 1, GL_SPOT_DIRECTION, (double[]){0.2, -0.1, -1.0});
    lgl_light1(g, 1, GL_SPOT_CUTOFF, 60.0);
    lgl_light1(g, 1, GL_SPOT_EXPONENT, 2.0);
    lgl_light4(g, 1, GL_DIFFUSE, 0.6, 0.3, 0.9, 1);
    lgl_light4(g, 1, GL_SPECULAR, 0.6, 0.3, 0.9, 1);
    lgl_light1(g, 1, GL_LINEAR_ATTENUATION, 0.1);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_enable(g, GL_LIGHT1, 1);
    LGL_OK();

    /* glGetLight returns the eye-space values (spec 6.1.3) */
    float p[4], d[3];
    glGetLightfv(GL_LIGHT0, GL_POSITION, p);
    for (int k = 0; k < 4; k++)
        assert_true(fabs(p[k] - g->ref.light[0].pos[k]) < 1e-5);
    assert_true(fabs(p[0] - 1.0) < 1e-6 && fabs(p[2]) < 1e-6);
    glGetLightfv(GL_LIGHT1, GL_POSITION, p);
    for (int k = 0; k < 4; k++)
        assert_true(fabs(p[k] - g->ref.light[1].pos[k]) < 1e-5);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(d[k] - g->ref.light[1].dir[k]) < 1e-5);

    /* Now change the modelview: lights must not move. */
    lr_identity(B);
    lr_rotate(B, -35.0, 1, 0.5, 0);
    lr_translate(B, 0.0, 0.0, -2.0);
    lgl_modelview(g, B);
    glGetLightfv(GL_LIGHT0, GL_POSITION, p);
    assert_true(fabs(p[0] - 1.0) < 1e-6);

    /* The wrong model: lights transformed by the current modelview B. */
    struct lr_model wrong = g->ref;
    double op0[4] = {0, 0, 1, 0}, op1[4] = {0.5, 1.0, 3.0, 1.0};
    lr_xform(B, op0, wrong.light[0].pos);
    lr_xform(B, op1, wrong.light[1].pos);
    for (int r = 0; r < 3; r++)
        wrong.light[1].dir[r] = B[r] * 0.2f + B[4 + r] * -0.1f + B[8 + r] * -1.0f;

    uint64_t s = 77;
    int discriminating = 0;
    for (int cy = 0; cy < LGL_CELLS; cy += 2)
        for (int cx = 0; cx < LGL_CELLS; cx += 2) {
            double nd[3];
            lr_rand_dir(&s, 1.0, nd);
            if (nd[0] < 0)
                nd[0] = -nd[0];
            float n[3] = {(float)nd[0], (float)nd[1], (float)nd[2]};
            double z = lr_uf(&s, -6, -1);
            if (lgl_probe(g, cx, cy, z, 1.0, n, 0, "lights under A, drawn under B"))
                continue;
            /* would the wrong model be caught here? */
            double V[4], ne[3], wv[4], nn[3] = {n[0], n[1], n[2]};
            lgl_cell_point(cx, cy, z, 1.0, V);
            lr_eye_normal(g->mv, nn, 0, 0, ne);
            lr_eval(&wrong, 0, V, ne, wv);
            discriminating += lgl_differ(wv, g->probe[g->nprobes - 1].want, 4.0);
        }
    assert_true(discriminating > 40);
    assert_int_equal(lgl_check(g, TOL), 0);

    /* Respecifying the position under B now does move it. */
    lgl_light4(g, 0, GL_POSITION, 0, 0, 1, 0);
    glGetLightfv(GL_LIGHT0, GL_POSITION, p);
    for (int k = 0; k < 4; k++)
        assert_true(fabs(p[k] - g->ref.light[0].pos[k]) < 1e-5);
    float n[3] = {0.2f, 0.3f, 0.9f};
    lgl_probe(g, 3, 3, -3.0, 1.0, n, 0, "position respecified under B");
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 3: GL_NORMALIZE with non-unit normals and scaling modelviews -------- */

static void test_normalize(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    lgl_model_ambient(g, 0.05, 0.05, 0.05, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.4, 0.5, 0.6, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.3, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){5.0});
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_light4(g, 0, GL_POSITION, 0.3, 0.4, 1.0, 0.0);
    lgl_light4(g, 0, GL_DIFFUSE, 0.8, 0.8, 0.8, 1);
    lgl_enable(g, GL_LIGHT0, 1);
    static const float normals[4][3] = {
        {0.1f, 0.2f, 0.35f}, {0.3f, 1.7f, 0.4f}, {-0.2f, 0.1f, 0.6f}, {0.05f, 0.05f, 0.1f}};
    double M[16];
    int discriminating = 0;
    for (int mk = 0; mk < 4; mk++) {
        lr_identity(M);
        if (mk == 1)
            lr_scale(M, 0.5, 0.5, 0.5);
        else if (mk == 2)
            lr_scale(M, 2.5, 0.5, 1.5);
        else if (mk == 3) {
            lr_rotate(M, 30.0, 1, 1, 0);
            lr_scale(M, 0.6, 1.8, 0.9);
        }
        lgl_modelview(g, M);
        for (int on = 0; on < 2; on++) {
            lgl_enable(g, GL_NORMALIZE, on);
            for (int i = 0; i < 4; i++) {
                int cx = mk * 4 + i, cy = on * 2;
                assert_int_equal(lgl_probe(g, cx, cy, -3.0, 1.0, normals[i], 0,
                                           on ? "GL_NORMALIZE on" : "GL_NORMALIZE off"),
                                 0);
            }
        }
        for (int i = 0; i < 4; i++)
            discriminating += lgl_differ(g->probe[g->nprobes - 8 + i].want,
                                         g->probe[g->nprobes - 4 + i].want, 4.0);
    }
    assert_true(discriminating >= 10);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 4: GL_RESCALE_NORMAL ---------------------------------------------------- */

static void test_rescale_normal(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    lgl_model_ambient(g, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.3, 0.4, 0.5, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.2, 0.2, 0.2, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){3.0});
    double M[16];
    lr_identity(M);
    lgl_modelview(g, M);
    lgl_light4(g, 0, GL_POSITION, 0.2, 0.5, 1.0, 0.0);
    lgl_enable(g, GL_LIGHT0, 1);

    /* A uniform scale: rescaling makes unit normals unit again, exactly
     * what GL_NORMALIZE gives. */
    uint64_t s = 5;
    for (int i = 0; i < 8; i++) {
        double k = i < 4 ? 2.5 : 0.4;
        lr_identity(M);
        lr_rotate(M, 40.0 * i, 0.3, 1, 0.2);
        lr_scale(M, k, k, k);
        lgl_modelview(g, M);
        float n[3];
        double V[4], a[4], b[4], c[4];
        lgl_cell_point(i, 0, -2.0, 1.0, V);
        int tries = 0;
        do { /* a normal for which rescaling visibly matters */
            double nd[3];
            lr_rand_dir(&s, 1.0, nd);
            for (int q = 0; q < 3; q++)
                n[q] = (float)nd[q];
            lgl_enable(g, GL_NORMALIZE, 1);
            lgl_expect(g, V, n, 0, a);
            lgl_enable(g, GL_NORMALIZE, 0);
            lgl_enable(g, GL_RESCALE_NORMAL, 1);
            lgl_expect(g, V, n, 0, b);
            lgl_enable(g, GL_RESCALE_NORMAL, 0);
            lgl_expect(g, V, n, 0, c);
            for (int q = 0; q < 4; q++)
                assert_true(fabs(a[q] - b[q]) < 1e-6); /* the model agrees with itself */
        } while (!lgl_differ(b, c, 4.0) && ++tries < 100);
        assert_true(tries < 100);
        lgl_enable(g, GL_RESCALE_NORMAL, 1);
        assert_int_equal(lgl_probe(g, i, 0, -2.0, 1.0, n, 0, "rescale, uniform scale"), 0);
        lgl_enable(g, GL_RESCALE_NORMAL, 0);
        assert_int_equal(lgl_probe(g, i, 2, -2.0, 1.0, n, 0, "no rescale, uniform scale"), 0);
        lgl_enable(g, GL_RESCALE_NORMAL, 1);
        lgl_enable(g, GL_NORMALIZE, 1);
        assert_int_equal(lgl_probe(g, i, 4, -2.0, 1.0, n, 0, "rescale and normalize"), 0);
        lgl_enable(g, GL_NORMALIZE, 0);
        lgl_enable(g, GL_RESCALE_NORMAL, 0);
    }
    /* GL 1.2's factor for a non-uniform scale is 1 / |third row of M^-1|:
     * with M = diag(2, 3, 4), f = 4 and the normal (1, 0, 0) becomes
     * (1/2, 0, 0) * 4 = (2, 0, 0): twice the diffuse of a unit normal. */
    lr_identity(M);
    lr_scale(M, 2.0, 3.0, 4.0);
    lgl_modelview(g, M);
    lgl_light4(g, 1, GL_POSITION, 1.0, 0.0, 0.0, 0.0); /* under M: eye (2, 0, 0) */
    lgl_light4(g, 1, GL_DIFFUSE, 0.2, 0.3, 0.4, 1.0);
    lgl_light4(g, 1, GL_SPECULAR, 0, 0, 0, 1);
    lgl_enable(g, GL_LIGHT0, 0);
    lgl_enable(g, GL_LIGHT1, 1);
    lgl_enable(g, GL_RESCALE_NORMAL, 1);
    const float n[3] = {1.0f, 0.0f, 0.0f};
    double V[4], want[4];
    lgl_cell_point(10, 10, -3.0, 1.0, V);
    lgl_expect(g, V, n, 0, want);
    const double hand[4] = {2 * 0.3 * 0.2, 2 * 0.4 * 0.3, 2 * 0.5 * 0.4, 1.0};
    for (int q = 0; q < 4; q++)
        assert_true(fabs(want[q] - hand[q]) < 1e-6);
    assert_int_equal(lgl_probe(g, 10, 10, -3.0, 1.0, n, 0, "rescale, diag(2, 3, 4)"), 0);
    lgl_enable(g, GL_RESCALE_NORMAL, 0);
    assert_int_equal(lgl_probe(g, 12, 10, -3.0, 1.0, n, 0, "no rescale, diag(2, 3, 4)"), 0);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 5: two-sided lighting ------------------------------------------------- */

static void test_two_sided(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    lgl_model_ambient(g, 0.1, 0.1, 0.1, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.5, 0.2, 0.1, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.9, 0.3, 0.1, 0.25);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.2, 0.2, 0.0, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){4.0});
    lgl_material4(g, GL_BACK, GL_AMBIENT, 0.1, 0.3, 0.5, 1);
    lgl_material4(g, GL_BACK, GL_DIFFUSE, 0.1, 0.5, 0.9, 0.75);
    lgl_material4(g, GL_BACK, GL_SPECULAR, 0.0, 0.3, 0.3, 1);
    lgl_material(g, GL_BACK, GL_SHININESS, (double[]){20.0});
    lgl_material4(g, GL_BACK, GL_EMISSION, 0.05, 0.0, 0.1, 1);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_light4(g, 0, GL_POSITION, 0.3, 0.2, 1.0, 0.0);
    lgl_light4(g, 1, GL_POSITION, 0.0, 0.0, -6.0, 1.0);
    lgl_light4(g, 1, GL_DIFFUSE, 0.5, 0.5, 0.5, 1);
    lgl_light4(g, 1, GL_SPECULAR, 0.5, 0.5, 0.5, 1);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_enable(g, GL_LIGHT1, 1);
    static const float normals[4][3] = {
        {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, {0.6f, 0.0f, -0.8f}, {-0.3f, 0.4f, 0.866f}};
    int row = 0;
    for (int ff = 0; ff < 2; ff++) {
        lgl_front_face(g, ff ? GL_CW : GL_CCW);
        for (int two = 0; two < 2; two++) {
            lgl_two_side(g, two);
            for (int cw = 0; cw < 2; cw++) {
                for (int i = 0; i < 4; i++) {
                    char what[64];
                    snprintf(what, sizeof what, "%s, two-side %d, %s winding, normal %d",
                             ff ? "GL_CW front" : "GL_CCW front", two, cw ? "CW" : "CCW", i);
                    assert_int_equal(lgl_probe(g, i * 2, row, -4.0, 1.0, normals[i], cw, what),
                                     0);
                }
                row++;
            }
        }
    }
    /* The back colors really differ from the front ones. */
    lgl_front_face(g, GL_CCW);
    lgl_two_side(g, 1);
    double V[4], a[4], b[4];
    lgl_cell_point(0, 0, -4.0, 1.0, V);
    for (int i = 0; i < 4; i++) {
        lgl_expect(g, V, normals[i], 0, a);
        lgl_expect(g, V, normals[i], 1, b);
        assert_true(lgl_differ(a, b, 8.0));
    }
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 6: glColorMaterial, every mode and face -------------------------------- */

static void check_materials(struct lgl *g, const char *what)
{
    static const GLenum pnames[4] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
    for (int f = 0; f < 2; f++)
        for (int p = 0; p < 4; p++) {
            float v[4];
            glGetMaterialfv(f ? GL_BACK : GL_FRONT, pnames[p], v);
            const struct lr_mat *m = &g->ref.mat[f];
            const double *w = p == 0 ? m->amb : p == 1 ? m->dif : p == 2 ? m->spe : m->emi;
            for (int k = 0; k < 4; k++)
                if (fabs(v[k] - w[k]) > 1e-6)
                    fail_msg("%s: glGetMaterialfv(%s, 0x%x)[%d] = %g, expected %g", what,
                             f ? "GL_BACK" : "GL_FRONT", pnames[p], k, v[k], w[k]);
        }
}

static void base_materials(struct lgl *g)
{
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.3, 0.1, 0.1, 0.9);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.2, 0.1, 0.8);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.2, 0.3, 0.1, 0.7);
    lgl_material4(g, GL_FRONT, GL_EMISSION, 0.05, 0.1, 0.0, 0.6);
    lgl_material4(g, GL_BACK, GL_AMBIENT, 0.1, 0.1, 0.3, 0.5);
    lgl_material4(g, GL_BACK, GL_DIFFUSE, 0.1, 0.2, 0.5, 0.4);
    lgl_material4(g, GL_BACK, GL_SPECULAR, 0.1, 0.3, 0.2, 0.3);
    lgl_material4(g, GL_BACK, GL_EMISSION, 0.0, 0.1, 0.05, 0.2);
}

static void test_color_material(void **state)
{
    struct lgl *g = *state;
    static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                    GL_AMBIENT_AND_DIFFUSE};
    static const char *fname[3] = {"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
    static const char *mname[5] = {"GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                                   "GL_AMBIENT_AND_DIFFUSE"};
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_model_ambient(g, 0.3, 0.3, 0.3, 1);
    lgl_light4(g, 0, GL_POSITION, 0.2, 0.3, 1.0, 0.0);
    lgl_light4(g, 0, GL_AMBIENT, 0.2, 0.2, 0.2, 1.0);
    lgl_light4(g, 0, GL_DIFFUSE, 0.6, 0.6, 0.6, 1.0);
    lgl_light4(g, 0, GL_SPECULAR, 0.7, 0.7, 0.7, 1.0);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_two_side(g, 1);
    const float nf[3] = {0.1f, 0.2f, 0.97f}, nb[3] = {-0.1f, 0.1f, -0.98f};
    for (int fi = 0; fi < 3; fi++)
        for (int mi = 0; mi < 5; mi++) {
            int cx = mi * 3, cy = fi * 5;
            lgl_enable(g, GL_COLOR_MATERIAL, 0);
            base_materials(g);
            lgl_material(g, GL_FRONT_AND_BACK, GL_SHININESS, (double[]){2.0});
            lgl_color(g, 0.9f, 0.6f, 0.3f, 0.55f);
            lgl_color_material(g, faces[fi], modes[mi]);
            lgl_enable(g, GL_COLOR_MATERIAL, 1); /* now the color is the material */
            LGL_OK();
            char what[64];
            snprintf(what, sizeof what, "%s %s", fname[fi], mname[mi]);
            check_materials(g, what);
            /* with the color set outside glBegin/glEnd */
            assert_int_equal(lgl_probe(g, cx, cy, -3.0, 1.0, nf, 0, what), 0);
            assert_int_equal(lgl_probe(g, cx + 1, cy, -3.0, 1.0, nb, 1, what), 0);
            /* with glColor between glBegin and glEnd, before the lit vertex */
            for (int back = 0; back < 2; back++) {
                double V[4], want[4];
                lgl_cell_point(cx + back, cy + 1, -3.0, 1.0, V);
                glBegin(GL_TRIANGLES);
                lgl_color(g, 0.2f, 0.3f, 0.4f, 0.9f);
                static const float other[3] = {0.5f, 0.5f, 0.7f};
                double x = V[0], y = V[1];
                double a[4] = {x + 0.8, y, V[2], 1}, b[4] = {x, y + 0.8, V[2], 1};
                glNormal3fv(other);
                lgl_vertex_eye(g, back ? b : a);
                lgl_vertex_eye(g, back ? a : b);
                lgl_color(g, back ? 0.1f : 0.7f, 0.8f, back ? 0.6f : 0.2f, 0.35f);
                glNormal3fv(back ? nb : nf);
                lgl_vertex_eye(g, V);
                glEnd();
                LGL_OK();
                assert_int_equal(lgl_expect(g, V, back ? nb : nf, back, want), 0);
                lgl_add_probe(g, V, want, "%s, glColor in glBegin/glEnd, %s", what,
                              back ? "back" : "front");
            }
            check_materials(g, what);
            /* Disabled: glColor leaves the materials alone. */
            lgl_enable(g, GL_COLOR_MATERIAL, 0);
            lgl_color(g, 0.0f, 1.0f, 0.0f, 1.0f);
            check_materials(g, what);
            assert_int_equal(lgl_probe(g, cx, cy + 2, -3.0, 1.0, nf, 0, what), 0);
            assert_int_equal(lgl_probe(g, cx + 1, cy + 2, -3.0, 1.0, nb, 1, what), 0);
        }
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 7: glMaterial between glBegin and glEnd -------------------------------- */

static void test_material_in_begin_end(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_light4(g, 0, GL_POSITION, 0.1, 0.2, 1.0, 0.0);
    lgl_light4(g, 0, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.8, 0.1, 0.1, 1.0);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.0, 0.0, 0.0, 1.0);
    const float n[3] = {0.0f, 0.3f, 0.95f}, other[3] = {0.8f, 0.0f, 0.6f};
    double V1[4], V2[4], V3[4], w1[4], w2[4], w3[4];
    lgl_cell_point(2, 2, -3.0, 1.0, V1);
    lgl_cell_point(4, 2, -3.0, 1.0, V2);
    lgl_cell_point(6, 2, -3.0, 1.0, V3);
    double red[4];
    lgl_expect(g, V1, n, 0, red);
    glBegin(GL_TRIANGLES);
    /* triangle 1: two vertices red, then the material changes, then the
     * provoking vertex: it is lit with the new material */
    double a[4] = {V1[0] + 0.8, V1[1], V1[2], 1}, b[4] = {V1[0], V1[1] + 0.8, V1[2], 1};
    glNormal3fv(other);
    lgl_vertex_eye(g, a);
    lgl_vertex_eye(g, b);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.1, 0.7, 0.2, 0.5);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.6, 1.0);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){6.0});
    glNormal3fv(n);
    lgl_vertex_eye(g, V1);
    lgl_expect(g, V1, n, 0, w1);
    /* triangle 2: all with the new material; a change after its last
     * vertex does not reach it */
    double c[4] = {V2[0] + 0.8, V2[1], V2[2], 1}, d[4] = {V2[0], V2[1] + 0.8, V2[2], 1};
    glNormal3fv(other);
    lgl_vertex_eye(g, c);
    lgl_vertex_eye(g, d);
    glNormal3fv(n);
    lgl_vertex_eye(g, V2);
    lgl_expect(g, V2, n, 0, w2);
    lgl_material4(g, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2, 0.2, 0.9, 0.75);
    lgl_material4(g, GL_FRONT, GL_EMISSION, 0.1, 0.0, 0.1, 1.0);
    glEnd();
    assert_int_equal(glGetError(), GL_NO_ERROR); /* glMaterial is allowed in there */
    /* after glEnd the last material stays */
    assert_int_equal(lgl_probe(g, 6, 2, -3.0, 1.0, n, 0, "material set before glEnd"), 0);
    lgl_expect(g, V3, n, 0, w3);
    lgl_add_probe(g, V1, w1, "glMaterial before the provoking vertex");
    lgl_add_probe(g, V2, w2, "glMaterial after the last vertex");
    assert_true(lgl_differ(red, w1, 8.0));
    assert_true(lgl_differ(w2, w3, 8.0));
    float v[4];
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    assert_true(fabs(v[2] - 0.9f) < 1e-6 && fabs(v[3] - 0.75f) < 1e-6);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 8: all eight lights --------------------------------------------------- */

static void test_eight_lights(void **state)
{
    struct lgl *g = *state;
    GLint max = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max);
    assert_int_equal(max, 8);
    lgl_clear(g);
    double M[16];
    lr_identity(M);
    lr_rotate(M, 25.0, 0, 0, 1);
    lgl_modelview(g, M);
    lgl_model_ambient(g, 0.02, 0.02, 0.02, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 1, 1, 1, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){10.0});
    for (int i = 0; i < 8; i++) {
        double r = (i & 1) ? 0.12 : 0.03, gg = (i & 2) ? 0.12 : 0.03, b = (i & 4) ? 0.12 : 0.03;
        lgl_light4(g, i, GL_AMBIENT, 0.01 * (i + 1), 0.0, 0.01, 1);
        lgl_light4(g, i, GL_DIFFUSE, r, gg, b, 1);
        lgl_light4(g, i, GL_SPECULAR, b, r, gg, 1);
        if (i < 4)
            lgl_light4(g, i, GL_POSITION, cos(i * 1.5), sin(i * 1.5), 1.0, 0.0);
        else
            lgl_light4(g, i, GL_POSITION, 2.0 * cos(i * 1.1), 2.0 * sin(i * 1.1), 2.0, 1.0);
        if (i == 6) {
            lgl_light(g, i, GL_SPOT_DIRECTION, (double[]){0.0, 0.0, -1.0});
            lgl_light1(g, i, GL_SPOT_CUTOFF, 80.0);
            lgl_light1(g, i, GL_SPOT_EXPONENT, 1.0);
        }
        if (i == 7)
            lgl_light1(g, i, GL_QUADRATIC_ATTENUATION, 0.02);
        lgl_enable(g, GL_LIGHT0 + (GLenum)i, 1);
    }
    uint64_t s = 8;
    int probes = 0, matters[8] = {0};
    for (int cy = 0; cy < LGL_CELLS; cy += 3)
        for (int cx = 0; cx < LGL_CELLS; cx += 3) {
            double nd[3];
            lr_rand_dir(&s, 1.0, nd);
            nd[2] = fabs(nd[2]) + 0.5;
            float n[3] = {(float)nd[0], (float)nd[1], (float)nd[2]};
            double z = lr_uf(&s, -4, -1);
            if (lgl_probe(g, cx, cy, z, 1.0, n, 0, "eight lights"))
                continue;
            probes++;
            /* how often removing light i would change the probe visibly */
            double V[4], ne[3], nn[3] = {n[0], n[1], n[2]}, wv[4], all[4];
            lgl_cell_point(cx, cy, z, 1.0, V);
            lr_eye_normal(g->mv, nn, 0, 0, ne);
            lr_eval(&g->ref, 0, V, ne, all);
            for (int i = 0; i < 8; i++) {
                struct lr_model m = g->ref;
                m.light[i].on = 0;
                lr_eval(&m, 0, V, ne, wv);
                matters[i] += lgl_differ(all, wv, 1.5);
            }
        }
    assert_true(probes >= 30);
    for (int i = 0; i < 8; i++)
        if (matters[i] < probes / 3)
            fail_msg("light %d matters in only %d of %d probes", i, matters[i], probes);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 9: model ambient, emission, no lights ---------------------------------- */

static void test_ambient_emission(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    lgl_lights_off(g);
    const float n[3] = {0, 0, 1};
    /* hand-computed: c = e + a_cm * a_cs */
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.5, 0.25, 1.0, 1);
    lgl_material4(g, GL_FRONT, GL_EMISSION, 0.1, 0.2, 0.3, 1);
    lgl_model_ambient(g, 0.4, 0.8, 0.2, 1);
    double V[4], want[4];
    lgl_cell_point(1, 1, -2.0, 1.0, V);
    lgl_expect(g, V, n, 0, want);
    assert_true(fabs(want[0] - 0.3) < 1e-6 && fabs(want[1] - 0.4) < 1e-6 &&
                fabs(want[2] - 0.5) < 1e-6);
    assert_int_equal(lgl_probe(g, 1, 1, -2.0, 1.0, n, 0, "model ambient + emission"), 0);
    /* the initial state: light 0 off, so 0.2 * 0.2 from the defaults */
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.2, 0.2, 0.2, 1);
    lgl_material4(g, GL_FRONT, GL_EMISSION, 0, 0, 0, 1);
    lgl_model_ambient(g, 0.2, 0.2, 0.2, 1);
    assert_int_equal(lgl_probe(g, 3, 1, -2.0, 1.0, n, 0, "defaults, no light"), 0);
    /* light ambient only (diffuse/specular zero), attenuated */
    lgl_light4(g, 3, GL_AMBIENT, 0.6, 0.3, 0.9, 1);
    lgl_light4(g, 3, GL_DIFFUSE, 0, 0, 0, 1);
    lgl_light4(g, 3, GL_SPECULAR, 0, 0, 0, 1);
    lgl_light4(g, 3, GL_POSITION, -6.0, -6.0, 0.0, 1.0);
    lgl_light1(g, 3, GL_LINEAR_ATTENUATION, 0.2);
    lgl_enable(g, GL_LIGHT3, 1);
    assert_int_equal(lgl_probe(g, 5, 1, -2.0, 1.0, n, 0, "light ambient, attenuated"), 0);
    /* a negative emission and large ambient clamp per channel */
    lgl_material4(g, GL_FRONT, GL_EMISSION, -1.0, 0.9, 0.2, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 2.0, 2.0, 0.3, 1);
    assert_int_equal(lgl_probe(g, 7, 1, -2.0, 1.0, n, 0, "clamped"), 0);
    lgl_cell_point(7, 1, -2.0, 1.0, V);
    lgl_expect(g, V, n, 0, want);
    assert_true(want[0] == 0.0 && want[1] == 1.0);
    /* lighting off: the current color, whatever the materials */
    lgl_enable(g, GL_LIGHTING, 0);
    lgl_color(g, 0.25f, 0.5f, 0.75f, 0.125f);
    assert_int_equal(lgl_probe(g, 9, 1, -2.0, 1.0, n, 0, "lighting off"), 0);
    lgl_two_side(g, 1); /* no effect without lighting: the current color */
    assert_int_equal(lgl_probe(g, 13, 1, -2.0, 1.0, n, 1, "lighting off, two-sided, back"), 0);
    lgl_two_side(g, 0);
    lgl_enable(g, GL_LIGHTING, 1);
    assert_int_equal(lgl_probe(g, 11, 1, -2.0, 1.0, n, 0, "lighting on again"), 0);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 10: shininess 0 and 128, local viewer ---------------------------------- */

static void test_shininess_and_viewer(void **state)
{
    struct lgl *g = *state;
    dark_start(g);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.9, 0.6, 0.3, 1);
    lgl_light4(g, 0, GL_POSITION, 0.0, 1.0, 2.0, 0.0);
    lgl_enable(g, GL_LIGHT0, 1);
    const float n[3] = {0.0f, 0.2f, 1.0f};
    /* shininess 0: the full specular color wherever n . h > 0 */
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){0.0});
    double V[4], want[4];
    lgl_cell_point(1, 1, -3.0, 1.0, V);
    assert_int_equal(lgl_expect(g, V, n, 0, want), 0);
    assert_true(fabs(want[0] - 0.9) < 1e-6 && fabs(want[2] - 0.3) < 1e-6);
    assert_int_equal(lgl_probe(g, 1, 1, -3.0, 1.0, n, 0, "shininess 0"), 0);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){128.0});
    for (int i = 0; i < 8; i++) {
        /* normals close to h, where x^128 is steep */
        float m[3] = {0.0f, 0.2f + 0.03f * (float)i, 1.0f};
        lgl_enable(g, GL_NORMALIZE, 1);
        assert_int_equal(lgl_probe(g, 1 + i, 3, -3.0, 1.0, m, 0, "shininess 128"), 0);
    }
    lgl_light4(g, 0, GL_POSITION, 1.0, 4.0, 0.0, 1.0);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){12.0});
    int discriminating = 0;
    for (int i = 0; i < 8; i++) {
        float m[3] = {0.1f * (float)i - 0.3f, 0.4f, 1.0f};
        double a[4], b[4];
        lgl_cell_point(1 + i, 5, -2.0, 1.0, V);
        lgl_local_viewer(g, 0);
        assert_int_equal(lgl_probe(g, 1 + i, 5, -2.0, 1.0, m, 0, "infinite viewer"), 0);
        lgl_expect(g, V, m, 0, a);
        lgl_cell_point(1 + i, 7, -2.0, 1.0, V);
        lgl_local_viewer(g, 1);
        assert_int_equal(lgl_probe(g, 1 + i, 7, -2.0, 1.0, m, 0, "local viewer"), 0);
        lgl_expect(g, V, m, 0, b);
        discriminating += lgl_differ(a, b, 4.0);
    }
    assert_true(discriminating >= 4);
    lgl_local_viewer(g, 0);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* A light just behind the surface, grazing it, seen from in front: the half
 * vector is in front (n . h > 0) but n . VP < 0, so f_i = 0 and there is
 * no highlight (spec 2.13.1: f_i = 1 only where the clamped n . VP is not
 * 0).  The same light mirrored to just in front gives one, at shininess 1
 * a large one: the probe can see it. */
static void test_backlit_no_highlight(void **state)
{
    struct lgl *g = *state;
    dark_start(g);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0, 0, 0, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){1.0});
    lgl_enable(g, GL_LIGHT0, 1);
    const float n[3] = {0.0f, 0.0f, 1.0f};
    double V[4], want[4];
    for (int side = 0; side < 2; side++) {
        /* directional: VP = (1, 0, -+0.1) / |.|, h = VP + (0, 0, 1) normalised */
        const double z = side ? 0.1 : -0.1;
        lgl_light4(g, 0, GL_POSITION, 1.0, 0.0, z, 0.0);
        lgl_cell_point(1 + 2 * side, 1, -3.0, 1.0, V);
        assert_int_equal(lgl_expect(g, V, n, 0, want), 0);
        const double l = sqrt(1.0 + z * z), hx = 1.0 / l, hz = z / l + 1.0;
        const double nh = hz / sqrt(hx * hx + hz * hz); /* n . h, by hand */
        const double hand = side ? nh : 0.0;
        for (int k = 0; k < 3; k++)
            if (!(fabs(want[k] - hand) < 1e-6)) /* (the position went through floats) */
                fail_msg("side %d: model %.9f, by hand %.9f", side, want[k], hand);
        assert_int_equal(lgl_probe(g, 1 + 2 * side, 1, -3.0, 1.0, n, 0,
                                   side ? "light in front" : "light behind"), 0);
    }
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 11: the edge of a spotlight's cone ------------------------------------ */

static void test_spot_cutoff_edge(void **state)
{
    struct lgl *g = *state;
    dark_start(g);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    static const double cutoffs[4] = {10.0, 30.0, 60.0, 90.0};
    static const double exps[4] = {0.0, 2.0, 1.0, 0.0};
    for (int c = 0; c < 4; c++)
        for (int side = 0; side < 2; side++)
            for (int j = 0; j < 2; j++) {
                int cx = c * 4 + side * 2 + j, cy = 2;
                double V[4];
                lgl_cell_point(cx, cy, -3.0, 1.0, V);
                /* the light 4 units in front of the vertex (+z); the spot
                 * axis turned from the light-to-vertex direction by
                 * cutoff -+ 0.25 degrees about the y axis */
                double delta = (cutoffs[c] + (side ? 0.25 : -0.25)) * LR_PI / 180.0;
                double sgn = j ? -1.0 : 1.0;
                lgl_light4(g, 0, GL_POSITION, V[0], V[1], V[2] + 4.0, 1.0);
                double dir[3] = {sgn * sin(delta), 0.0, -cos(delta)};
                lgl_light(g, 0, GL_SPOT_DIRECTION, dir);
                lgl_light1(g, 0, GL_SPOT_CUTOFF, cutoffs[c]);
                lgl_light1(g, 0, GL_SPOT_EXPONENT, exps[c]);
                lgl_enable(g, GL_LIGHT0, 1);
                const float n[3] = {0.0f, 0.0f, 1.0f};
                double want[4];
                assert_int_equal(lgl_expect(g, V, n, 0, want), 0);
                double hand = side ? 0.0 : pow(cos(delta), exps[c]);
                assert_true(fabs(want[0] - hand) < 1e-5); /* model vs. hand */
                if (!side)
                    assert_true(want[0] > 0.05);
                char what[64];
                snprintf(what, sizeof what, "cutoff %g, %s the cone", cutoffs[c],
                         side ? "just outside" : "just inside");
                assert_int_equal(lgl_probe(g, cx, cy, -3.0, 1.0, n, 0, what), 0);
                /* cutoff 180 again: no longer a spotlight */
                lgl_light1(g, 0, GL_SPOT_CUTOFF, 180.0);
                assert_int_equal(lgl_expect(g, V, n, 0, want), 0);
                assert_true(fabs(want[0] - 1.0) < 1e-6);
                assert_int_equal(lgl_probe(g, cx, cy + 2, -3.0, 1.0, n, 0, "cutoff back to 180"),
                                 0);
            }
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 12: alpha is the diffuse material's alpha ------------------------------ */

static void test_alpha(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.2, 0.2, 0.2, 0.1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.5, 0.5, 0.45);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.3, 0.6);
    lgl_material4(g, GL_FRONT, GL_EMISSION, 0.1, 0.1, 0.1, 0.3);
    lgl_model_ambient(g, 0.2, 0.2, 0.2, 0.9);
    lgl_light4(g, 0, GL_AMBIENT, 0.3, 0.3, 0.3, 0.2);
    lgl_light4(g, 0, GL_DIFFUSE, 0.8, 0.8, 0.8, 0.7);
    lgl_light4(g, 0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    lgl_enable(g, GL_LIGHT0, 1);
    const float n[3] = {0, 0, 1};
    assert_int_equal(lgl_probe(g, 1, 1, -2.0, 1.0, n, 0, "alpha, lit"), 0);
    assert_true(fabs(g->probe[0].want[3] - 0.45f) < 1e-7);
    lgl_enable(g, GL_LIGHT0, 0);
    assert_int_equal(lgl_probe(g, 3, 1, -2.0, 1.0, n, 0, "alpha, no light"), 0);
    /* tracking the diffuse color brings the color's alpha... */
    lgl_color(g, 0.4f, 0.4f, 0.4f, 0.8f);
    lgl_color_material(g, GL_FRONT, GL_DIFFUSE);
    lgl_enable(g, GL_COLOR_MATERIAL, 1);
    assert_int_equal(lgl_probe(g, 5, 1, -2.0, 1.0, n, 0, "alpha, color material diffuse"), 0);
    /* ...tracking ambient does not */
    lgl_enable(g, GL_COLOR_MATERIAL, 0);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.5, 0.5, 0.45);
    lgl_color_material(g, GL_FRONT, GL_AMBIENT);
    lgl_enable(g, GL_COLOR_MATERIAL, 1);
    assert_int_equal(lgl_probe(g, 7, 1, -2.0, 1.0, n, 0, "alpha, color material ambient"), 0);
    assert_true(fabs(g->probe[3].want[3] - 0.45f) < 1e-7);
    lgl_enable(g, GL_COLOR_MATERIAL, 0);
    /* alpha clamped */
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.5, 0.5, 1.7);
    assert_int_equal(lgl_probe(g, 9, 1, -2.0, 1.0, n, 0, "alpha > 1"), 0);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.5, 0.5, -0.3);
    assert_int_equal(lgl_probe(g, 11, 1, -2.0, 1.0, n, 0, "alpha < 0"), 0);
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 13: vertex arrays ------------------------------------------------------- */

static void test_arrays(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    double M[16];
    lr_identity(M);
    lr_rotate(M, 20.0, 1, 0, 0);
    lgl_modelview(g, M);
    lgl_light4(g, 0, GL_POSITION, 1.0, 2.0, 3.0, 1.0);
    lgl_light4(g, 0, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    lgl_light1(g, 0, GL_LINEAR_ATTENUATION, 0.1);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.5, 0.4, 0.3, 1.0);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){9.0});
    lgl_enable(g, GL_NORMALIZE, 1);
    enum { NT = 12 };
    static GLdouble pos[NT * 3][4];
    static GLfloat nrm[NT * 3][3], col[NT * 3][4];
    double inv[16];
    assert_true(lr_invert(g->mv, inv));
    uint64_t s = 13;
    double V[NT][4];
    for (int t = 0; t < NT; t++) {
        lgl_cell_point(t, 4, lr_uf(&s, -5, -1), 1.0, V[t]);
        double a[4] = {V[t][0] + 0.8, V[t][1], V[t][2], 1}, b[4] = {V[t][0], V[t][1] + 0.8, V[t][2], 1};
        lr_xform(inv, a, pos[3 * t]);
        lr_xform(inv, b, pos[3 * t + 1]);
        lr_xform(inv, V[t], pos[3 * t + 2]);
        for (int k = 0; k < 3; k++) {
            double d[3];
            lr_rand_dir(&s, lr_uf(&s, 0.5, 2.0), d);
            d[2] = fabs(d[2]);
            for (int q = 0; q < 3; q++)
                nrm[3 * t + k][q] = (float)d[q];
            for (int q = 0; q < 4; q++)
                col[3 * t + k][q] = (float)lr_uf(&s, 0.1, 0.9);
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(4, GL_DOUBLE, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    /* glDrawArrays, triangles 0-3: the material as set */
    glDrawArrays(GL_TRIANGLES, 0, 12);
    for (int t = 0; t < 4; t++) {
        double want[4];
        assert_int_equal(lgl_expect(g, V[t], nrm[3 * t + 2], 0, want), 0);
        lgl_add_probe(g, V[t], want, "glDrawArrays triangle %d", t);
    }
    /* glDrawElements with a color array under GL_COLOR_MATERIAL, 4-7 */
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, col);
    lgl_color_material(g, GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    lgl_enable(g, GL_COLOR_MATERIAL, 1);
    static const GLushort idx[12] = {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23};
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, idx);
    for (int t = 4; t < 8; t++) {
        double want[4];
        lgl_color(g, col[3 * t + 2][0], col[3 * t + 2][1], col[3 * t + 2][2], col[3 * t + 2][3]);
        assert_int_equal(lgl_expect(g, V[t], nrm[3 * t + 2], 0, want), 0);
        lgl_add_probe(g, V[t], want, "glDrawElements + color array, triangle %d", t);
    }
    /* glArrayElement between glBegin and glEnd, 8-11 */
    glBegin(GL_TRIANGLES);
    for (int i = 24; i < 36; i++)
        glArrayElement(i);
    glEnd();
    for (int t = 8; t < 12; t++) {
        double want[4];
        lgl_color(g, col[3 * t + 2][0], col[3 * t + 2][1], col[3 * t + 2][2], col[3 * t + 2][3]);
        assert_int_equal(lgl_expect(g, V[t], nrm[3 * t + 2], 0, want), 0);
        lgl_add_probe(g, V[t], want, "glArrayElement triangle %d", t);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    LGL_OK();
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 14: integer normals ----------------------------------------------------- */

static void test_integer_normals(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_light4(g, 0, GL_POSITION, 0.5, 0.2, 1.0, 0.0);
    lgl_enable(g, GL_LIGHT0, 1);
    /* glNormal3b: c -> (2c + 1) / 255 (spec Table 2.6); with GL_NORMALIZE
     * off the length matters */
    static const GLbyte nb[4][3] = {{0, 0, 127}, {40, -20, 90}, {-128, 0, 60}, {10, 10, 30}};
    for (int i = 0; i < 4; i++) {
        double V[4], want[4];
        lgl_cell_point(2 * i, 6, -2.0, 1.0, V);
        float n[3];
        for (int k = 0; k < 3; k++)
            n[k] = (float)((2.0 * nb[i][k] + 1.0) / 255.0);
        assert_int_equal(lgl_expect(g, V, n, 0, want), 0);
        double x = V[0], y = V[1];
        double a[4] = {x + 0.8, y, V[2], 1}, b[4] = {x, y + 0.8, V[2], 1};
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 1, 0);
        lgl_vertex_eye(g, a);
        lgl_vertex_eye(g, b);
        glNormal3bv(nb[i]);
        lgl_vertex_eye(g, V);
        glEnd();
        lgl_add_probe(g, V, want, "glNormal3bv %d", i);
    }
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 15: the matrix commands keep the normal matrix current ---------------- */

/* The modelview changed by every matrix command, mirrored by the test: the
 * normals of each probe (GL_NORMALIZE off, non-uniform scales) must follow
 * the matrix of the moment. */
static void test_matrix_commands(void **state)
{
    struct lgl *g = *state;
    dark_start(g);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.3, 0.4, 0.5, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.2, 0.2, 0.2, 1);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){4.0});
    lgl_light4(g, 0, GL_POSITION, 0.3, 0.3, 1.0, 0.0);
    lgl_light4(g, 0, GL_DIFFUSE, 0.9, 0.9, 0.9, 1);
    lgl_enable(g, GL_LIGHT0, 1);
    const float n[3] = {0.3f, 0.4f, 0.8f};
    double stack[4][16];
    int depth = 0, cell = 0;
#define PROBE(what)                                                                                \
    do {                                                                                           \
        assert_int_equal(lgl_probe(g, cell % 16, 2 * (cell / 16), -3.0, 1.0, n, 0, what), 0);      \
        cell++;                                                                                    \
    } while (0)
    glMatrixMode(GL_MODELVIEW);
    glScaled(2.0, 0.5, 1.0);
    lr_scale(g->mv, 2.0, 0.5, 1.0);
    PROBE("glScaled");
    glPushMatrix();
    memcpy(stack[depth++], g->mv, sizeof g->mv);
    glRotated(40.0, 0.0, 0.0, 1.0);
    lr_rotate(g->mv, 40.0, 0.0, 0.0, 1.0);
    PROBE("glRotated after glPushMatrix");
    glScalef(0.5f, 3.0f, 1.5f);
    lr_scale(g->mv, 0.5, 3.0, 1.5);
    PROBE("glScalef");
    glPopMatrix();
    memcpy(g->mv, stack[--depth], sizeof g->mv);
    PROBE("glPopMatrix");
    glTranslated(1.0, 2.0, 3.0); /* no effect on normals */
    lr_translate(g->mv, 1.0, 2.0, 3.0);
    PROBE("glTranslated");
    const double shear[16] = {1, 0.5, 0, 0, 0, 1, 0.25, 0, 0.3, 0, 1, 0, 0, 0, 0, 1};
    glMultMatrixd(shear);
    lr_mul_in(g->mv, shear);
    PROBE("glMultMatrixd");
    float fm[16];
    double dm[16];
    lr_identity(dm);
    lr_rotate(dm, -70.0, 1.0, 1.0, 0.0);
    lr_scale(dm, 1.0, 1.0, 0.4);
    for (int k = 0; k < 16; k++) {
        fm[k] = (float)dm[k];
        dm[k] = fm[k];
    }
    glLoadMatrixf(fm);
    memcpy(g->mv, dm, sizeof dm);
    PROBE("glLoadMatrixf");
    glMultMatrixf(fm);
    lr_mul_in(g->mv, dm);
    PROBE("glMultMatrixf");
    /* the projection stack is not the modelview */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glScaled(1.0, 1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    PROBE("projection pushed");
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lr_identity(g->mv);
    PROBE("glLoadIdentity");
#undef PROBE
    LGL_OK();
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 16: every primitive's provoking vertex is lit -------------------------- */

/* Flat shading takes the color of the provoking vertex (spec 2.13.7, Table
 * 2.2): the last vertex of each triangle (independent, strip, fan), the
 * last of each quad, the first of a polygon.  Every vertex is lit as it is
 * given, so the color there must be that vertex's own. */
static void test_flat_primitives(void **state)
{
    struct lgl *g = *state;
    lgl_clear(g);
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_light4(g, 0, GL_POSITION, 0.2, 0.4, 1.0, 0.0);
    lgl_light4(g, 1, GL_POSITION, -4.0, 3.0, 2.0, 1.0);
    lgl_light4(g, 1, GL_DIFFUSE, 0.5, 0.2, 0.1, 1.0);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_enable(g, GL_LIGHT1, 1);
    lgl_material4(g, GL_FRONT, GL_SPECULAR, 0.4, 0.4, 0.4, 1.0);
    lgl_material(g, GL_FRONT, GL_SHININESS, (double[]){10.0});
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.5, 0.6, 0.7, 1.0);
    lgl_enable(g, GL_NORMALIZE, 1);
    static const struct {
        GLenum mode;
        int nverts, provoking; /* of the first primitive */
        const char *name;
    } prims[5] = {{GL_TRIANGLE_STRIP, 3, 2, "GL_TRIANGLE_STRIP"},
                  {GL_TRIANGLE_FAN, 3, 2, "GL_TRIANGLE_FAN"},
                  {GL_QUADS, 4, 3, "GL_QUADS"},
                  {GL_QUAD_STRIP, 4, 3, "GL_QUAD_STRIP"},
                  {GL_POLYGON, 5, 0, "GL_POLYGON"}};
    for (int p = 0; p < 5; p++) {
        /* a convex CCW outline in the cell (3p, 4): the vertex order each
         * mode needs for a convex, CCW first primitive */
        double x = -8.0 + 3 * p + 0.2, y = -8.0 + 4 + 0.2, z = -2.5;
        double v[5][4];
        if (prims[p].mode == GL_QUAD_STRIP) {
            lr_set4(v[0], x, y, z, 1);
            lr_set4(v[1], x + 2.4, y, z, 1);
            lr_set4(v[2], x, y + 2.4, z, 1);
            lr_set4(v[3], x + 2.4, y + 2.4, z, 1);
        } else if (prims[p].mode == GL_TRIANGLE_STRIP || prims[p].mode == GL_TRIANGLE_FAN) {
            lr_set4(v[0], x, y, z, 1);
            lr_set4(v[1], x + 2.4, y, z, 1);
            lr_set4(v[2], x, y + 2.4, z, 1);
        } else {
            lr_set4(v[0], x, y, z, 1);
            lr_set4(v[1], x + 2.4, y, z, 1);
            lr_set4(v[2], x + 2.6, y + 1.4, z, 1);
            lr_set4(v[3], x + 1.2, y + 2.6, z, 1);
            lr_set4(v[4], x - 0.1, y + 1.5, z, 1);
        }
        float nrm[5][3];
        glBegin(prims[p].mode);
        for (int i = 0; i < prims[p].nverts; i++) {
            nrm[i][0] = 0.45f * (float)(i - 2);
            nrm[i][1] = 0.3f * (float)((2 * i) % 5) - 0.6f;
            nrm[i][2] = 1.0f;
            glNormal3fv(nrm[i]);
            lgl_vertex_eye(g, v[i]);
        }
        glEnd();
        double want[4], c[2] = {x + 0.5, y + 0.5}, V[4];
        const int k = prims[p].provoking;
        assert_int_equal(lgl_expect(g, v[k], nrm[k], 0, want), 0);
        /* the probe pixel near the outline's first corner */
        lr_set4(V, c[0] - 0.32, c[1] - 0.32, z, 1); /* lgl_add_probe adds 0.18 */
        lgl_add_probe(g, V, want, "%s, flat", prims[p].name);
        /* and the colors of the other vertices are different */
        for (int i = 0; i < prims[p].nverts; i++)
            if (i != k) {
                double o[4];
                lgl_expect(g, v[i], nrm[i], 0, o);
                if (!lgl_differ(o, want, 4.0))
                    fail_msg("%s: vertices %d and %d look alike", prims[p].name, i, k);
            }
    }
    LGL_OK();
    assert_int_equal(lgl_check(g, TOL), 0);
}

/* ---- 17: two-sided lighting under glPolygonMode ----------------------------- */

/* Polygon mode changes only how a polygon is rasterized: its vertices are
 * lit and its facing decided first (spec 3.5.4), so the outline or the
 * vertices of a back-facing polygon take the back colors under two-sided
 * lighting (2.13.1).  Each triangle has one normal and a directional light
 * with the infinite viewer lights all its vertices alike: every pixel drawn
 * for it must have that one color, whatever the line and point rules. */
static void test_two_sided_polygon_mode(void **state)
{
    struct lgl *g = *state;
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_shade_flat(g, 0);
    lgl_model_ambient(g, 0.1, 0.1, 0.1, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.9, 0.4, 0.1, 1);
    lgl_material4(g, GL_FRONT, GL_AMBIENT, 0.3, 0.1, 0.0, 1);
    lgl_material4(g, GL_BACK, GL_DIFFUSE, 0.1, 0.5, 0.9, 1);
    lgl_material4(g, GL_BACK, GL_AMBIENT, 0.0, 0.2, 0.3, 1);
    lgl_light4(g, 0, GL_POSITION, 0.0, 0.3, 1.0, 0.0);
    lgl_enable(g, GL_LIGHT0, 1);
    const float n[3] = {0.0f, 0.0f, -1.0f}; /* the back face's -n faces the light */
    static const GLenum modes[3] = {GL_FILL, GL_LINE, GL_POINT};
    static const char *mname[3] = {"GL_FILL", "GL_LINE", "GL_POINT"};
    static unsigned char px[LGL_W * LGL_H * 4];
    int bad = 0;
    for (int two = 0; two < 2; two++)
        for (int m = 0; m < 3; m++)
            for (int cw = 0; cw < 2; cw++) {
                lgl_two_side(g, two);
                glPolygonMode(GL_FRONT_AND_BACK, modes[m]);
                glPointSize(3.0f);
                glClearColor(0, 0, 0, 0);
                glClear(GL_COLOR_BUFFER_BIT);
                /* a big triangle, its vertices on pixel centres */
                double a[4] = {-6.0 + 0.5 / 16, -6.0 + 0.5 / 16, -3.0, 1.0};
                double b[4] = {6.0 + 0.5 / 16, -5.0 + 0.5 / 16, -3.0, 1.0};
                double c[4] = {-1.0 + 0.5 / 16, 6.0 + 0.5 / 16, -3.0, 1.0};
                glBegin(GL_TRIANGLES);
                glNormal3fv(n);
                lgl_vertex_eye(g, a);
                lgl_vertex_eye(g, cw ? c : b);
                lgl_vertex_eye(g, cw ? b : c);
                glEnd();
                LGL_OK();
                double want[4], other[4];
                int back = lgl_is_back(g, cw);
                assert_int_equal(lgl_expect(g, a, n, back, want), 0);
                lgl_expect(g, a, n, !back, other);
                if (two)
                    assert_true(lgl_differ(want, other, 8.0));
                glReadPixels(0, 0, LGL_W, LGL_H, GL_RGBA, GL_UNSIGNED_BYTE, px);
                int drawn = 0, wrong = 0;
                for (int i = 0; i < LGL_W * LGL_H; i++) {
                    const unsigned char *q = px + 4 * i;
                    if (!(q[0] | q[1] | q[2] | q[3]))
                        continue;
                    drawn++;
                    int ok = 1;
                    for (int k = 0; k < 4; k++)
                        ok &= lr_byte_close(q[k], want[k], TOL);
                    if (!ok && wrong++ == 0)
                        print_error("%s, two-side %d, %s face: pixel (%d, %d) = (%d %d %d %d), "
                                    "expected (%.1f %.1f %.1f %.1f)\n",
                                    mname[m], two, back ? "back" : "front", i % LGL_W, i / LGL_W,
                                    q[0], q[1], q[2], q[3], want[0] * 255, want[1] * 255,
                                    want[2] * 255, want[3] * 255);
                }
                assert_true(drawn >= (m == 2 ? 3 : 100));
                bad += wrong > 0;
            }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    assert_int_equal(bad, 0);
}

/* ---- 18: lit points and lines ------------------------------------------------ */

/* Points and lines are lit per vertex like everything else and always take
 * the front colors: facing, hence two-sided lighting, is for polygons only
 * (2.13.1).  A line under GL_FLAT has the color of its second vertex
 * (Table 2.2).  Each cell holds one point or line; every pixel drawn in a
 * cell must show that cell's color. */
static void test_points_and_lines(void **state)
{
    struct lgl *g = *state;
    double I[16];
    lr_identity(I);
    lgl_modelview(g, I);
    lgl_two_side(g, 1);
    lgl_material4(g, GL_FRONT, GL_DIFFUSE, 0.7, 0.5, 0.3, 1);
    lgl_material4(g, GL_BACK, GL_DIFFUSE, 0.1, 0.4, 0.9, 1);
    lgl_material4(g, GL_FRONT_AND_BACK, GL_SPECULAR, 0.3, 0.3, 0.3, 1);
    lgl_material(g, GL_FRONT_AND_BACK, GL_SHININESS, (double[]){12.0});
    lgl_light4(g, 0, GL_POSITION, 0.3, 0.2, 1.0, 0.0);
    lgl_light4(g, 1, GL_POSITION, 2.0, -3.0, 1.0, 1.0);
    lgl_light4(g, 1, GL_DIFFUSE, 0.3, 0.3, 0.6, 1);
    lgl_light4(g, 1, GL_SPECULAR, 0.3, 0.3, 0.6, 1);
    lgl_enable(g, GL_LIGHT0, 1);
    lgl_enable(g, GL_LIGHT1, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4.0f);
    static double want[LGL_CELLS][LGL_CELLS][4];
    uint64_t s = 1234;
    for (int cy = 0; cy < LGL_CELLS; cy += 2)
        for (int cx = 0; cx < LGL_CELLS; cx += 2) {
            int line = (cx / 2 + cy / 2) % 2;
            double a[4], b[4], d[3];
            float n0[3], n1[3];
            lr_set4(a, -8.0 + cx + 0.27, -8.0 + cy + 0.52, lr_uf(&s, -6, -1), 1.0);
            lr_set4(b, a[0] + 0.5, a[1] + 0.11, a[2], 1.0);
            lr_rand_dir(&s, 1.0, d);
            for (int k = 0; k < 3; k++)
                n0[k] = (float)d[k];
            lr_rand_dir(&s, 1.0, d);
            d[2] = fabs(d[2]) + 0.3; /* a lit vertex, unlike its back side */
            for (int k = 0; k < 3; k++)
                n1[k] = (float)d[k];
            lgl_shade_flat(g, line);
            if (line) {
                glBegin(GL_LINES);
                glNormal3fv(n0);
                lgl_vertex_eye(g, a);
                glNormal3fv(n1);
                lgl_vertex_eye(g, b);
                glEnd();
            } else {
                glBegin(GL_POINTS);
                glNormal3fv(n1);
                lgl_vertex_eye(g, b);
                glEnd();
            }
            assert_int_equal(lgl_expect(g, b, n1, 0, want[cy][cx]), 0);
            double backc[4];
            lgl_expect(g, b, n1, 1, backc);
            assert_true(lgl_differ(want[cy][cx], backc, 8.0));
        }
    LGL_OK();
    static unsigned char px[LGL_W * LGL_H * 4];
    glReadPixels(0, 0, LGL_W, LGL_H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    static int drawn[LGL_CELLS][LGL_CELLS];
    memset(drawn, 0, sizeof drawn);
    int wrong = 0;
    for (int y = 0; y < LGL_H; y++)
        for (int x = 0; x < LGL_W; x++) {
            const unsigned char *q = px + 4 * (y * LGL_W + x);
            if (!(q[0] | q[1] | q[2] | q[3]))
                continue;
            int cx = x / 16, cy = y / 16;
            if (cx % 2 || cy % 2) {
                if (wrong++ < 5)
                    print_error("pixel (%d, %d) drawn outside any primitive's cell\n", x, y);
                continue;
            }
            drawn[cy][cx]++;
            int ok = 1;
            for (int k = 0; k < 4; k++)
                ok &= lr_byte_close(q[k], want[cy][cx][k], TOL);
            if (!ok && wrong++ < 5)
                print_error("%s in cell (%d, %d): pixel (%d, %d) = (%d %d %d %d), expected (%.1f "
                            "%.1f %.1f %.1f)\n",
                            (cx / 2 + cy / 2) % 2 ? "line" : "point", cx, cy, x, y, q[0], q[1],
                            q[2], q[3], want[cy][cx][0] * 255, want[cy][cx][1] * 255,
                            want[cy][cx][2] * 255, want[cy][cx][3] * 255);
        }
    for (int cy = 0; cy < LGL_CELLS; cy += 2)
        for (int cx = 0; cx < LGL_CELLS; cx += 2)
            assert_true(drawn[cy][cx] >= 4);
    assert_int_equal(wrong, 0);
}

/* ---- 19: the raster position is lit like a vertex ---------------------------- */

/* glRasterPos lights its point as a vertex and keeps the (front) color as
 * GL_CURRENT_RASTER_COLOR (spec 2.12): random configurations, compared in
 * float. */
static void test_raster_position(void **state)
{
    struct lgl *g = *state;
    uint64_t s = 0xabcdef;
    int cases = 0;
    for (int c = 0; c < 300; c++) {
        lgl_lights_off(g);
        double V[4] = {lr_uf(&s, -7, 7), lr_uf(&s, -7, 7), lr_uf(&s, -15, -0.5), 1.0};
        double L[16];
        rand_matrix(&s, lr_int(&s, 3), L);
        int nl = lr_rand_nlights(&s);
        for (int k = 0; k < nl; k++) {
            struct lr_light l;
            lr_rand_light(&s, V, &l);
            set_light_eye(g, lr_int(&s, LR_NLIGHTS), &l, L);
        }
        struct lr_mat mf, mb;
        lr_rand_material(&s, &mf);
        lr_rand_material(&s, &mb);
        lgl_material_all(g, GL_FRONT, &mf);
        lgl_material_all(g, GL_BACK, &mb);
        lgl_local_viewer(g, lr_u(&s) < 0.5);
        lgl_two_side(g, lr_u(&s) < 0.5);
        double M[16];
        rand_matrix(&s, 1, M);
        lgl_modelview(g, M);
        lgl_enable(g, GL_NORMALIZE, lr_u(&s) < 0.5);
        double nd[3];
        lr_rand_dir(&s, lr_uf(&s, 0.5, 1.5), nd);
        float n[3] = {(float)nd[0], (float)nd[1], (float)nd[2]};
        double want[4];
        if (lgl_expect(g, V, n, 0, want))
            continue;
        glNormal3fv(n);
        double inv[16], o[4];
        assert_true(lr_invert(g->mv, inv));
        lr_xform(inv, V, o);
        glRasterPos4d(o[0], o[1], o[2], o[3]);
        GLboolean valid = GL_FALSE;
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        assert_int_equal(valid, GL_TRUE);
        float got[4];
        glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
        LGL_OK();
        for (int k = 0; k < 4; k++)
            if (fabs(got[k] - want[k]) > 2e-6)
                fail_msg("case %d: raster color[%d] = %.7f, expected %.7f", c, k, got[k],
                         want[k]);
        cases++;
    }
    assert_true(cases > 250);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_random, setup, teardown),
        cmocka_unit_test_setup_teardown(test_light_fixed_at_gllight_time, setup, teardown),
        cmocka_unit_test_setup_teardown(test_normalize, setup, teardown),
        cmocka_unit_test_setup_teardown(test_rescale_normal, setup, teardown),
        cmocka_unit_test_setup_teardown(test_two_sided, setup, teardown),
        cmocka_unit_test_setup_teardown(test_color_material, setup, teardown),
        cmocka_unit_test_setup_teardown(test_material_in_begin_end, setup, teardown),
        cmocka_unit_test_setup_teardown(test_eight_lights, setup, teardown),
        cmocka_unit_test_setup_teardown(test_ambient_emission, setup, teardown),
        cmocka_unit_test_setup_teardown(test_shininess_and_viewer, setup, teardown),
        cmocka_unit_test_setup_teardown(test_backlit_no_highlight, setup, teardown),
        cmocka_unit_test_setup_teardown(test_spot_cutoff_edge, setup, teardown),
        cmocka_unit_test_setup_teardown(test_alpha, setup, teardown),
        cmocka_unit_test_setup_teardown(test_arrays, setup, teardown),
        cmocka_unit_test_setup_teardown(test_integer_normals, setup, teardown),
        cmocka_unit_test_setup_teardown(test_matrix_commands, setup, teardown),
        cmocka_unit_test_setup_teardown(test_flat_primitives, setup, teardown),
        cmocka_unit_test_setup_teardown(test_two_sided_polygon_mode, setup, teardown),
        cmocka_unit_test_setup_teardown(test_points_and_lines, setup, teardown),
        cmocka_unit_test_setup_teardown(test_raster_position, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
