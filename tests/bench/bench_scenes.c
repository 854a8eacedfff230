/*
 * hgl's benchmark scenes, built twice: against hgl and against Mesa's
 * libOSMesa (llvmpipe or softpipe by GALLIUM_DRIVER), from this one source.
 *
 *   bench --scene NAME [--frames N] [--out FILE.rgba] [--hint nicest|fastest|default]
 *         [--filter nearest|linear|mipmap] [--data DIR]
 *
 * Without --hint the perspective hint is GL_NICEST (hgl's exact path, the
 * reference run_bench.py measures the error against); `default` sets no
 * hint, as a program that never calls glHint.
 * Prints one line "frame_ms: t1 t2 ..." (each frame: clear, draw, glFinish;
 * set-up such as texture upload and geometry generation is not timed), and
 * writes the last frame as raw RGBA (bottom row first) for error analysis.
 * Scenes at 1024x768:
 *   small_tris  200,000 small textured, depth-tested triangles
 *   overdraw    12 huge textured quads at stacked depths (heavy overdraw)
 *               and a textured floor from behind the eye to the horizon
 *   subpixel    1,000,000 sub-pixel triangles
 *   bunny       the Stanford bunny (69,451 triangles, glDrawElements) lit by a
 *               directional and a positional light, with specular
 *               highlights and GL_COLOR_MATERIAL (colors from the normals)
 */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define W 1024
#define H 768

static unsigned rng = 1;
static float frand(void)
{
    rng = rng * 1664525u + 1013904223u;
    return (float)((rng >> 8) / 16777216.0);
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static GLenum min_filter = GL_LINEAR_MIPMAP_LINEAR;

static void make_texture(void)
{
    static unsigned char img[256 * 256 * 4], half[128 * 128 * 4];
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            unsigned char *p = img + 4 * (y * 256 + x);
            int c = ((x >> 4) ^ (y >> 4)) & 1;
            p[0] = (unsigned char)(c ? 240 : 30 + x / 4);
            p[1] = (unsigned char)(c ? 220 - y / 4 : 80);
            p[2] = (unsigned char)(c ? 120 : 200);
            p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    int size = 256;
    unsigned char *src = img;
    for (int lv = 1; size > 1; lv++) {
        int hs = size / 2;
        for (int y = 0; y < hs; y++)
            for (int x = 0; x < hs; x++)
                for (int c = 0; c < 4; c++)
                    half[4 * (y * hs + x) + c] = (unsigned char)(
                        (src[4 * (2 * y * size + 2 * x) + c] + src[4 * (2 * y * size + 2 * x + 1) + c] +
                         src[4 * ((2 * y + 1) * size + 2 * x) + c] +
                         src[4 * ((2 * y + 1) * size + 2 * x + 1) + c] + 2) / 4);
        glTexImage2D(GL_TEXTURE_2D, lv, GL_RGBA, hs, hs, 0, GL_RGBA, GL_UNSIGNED_BYTE, half);
        memcpy(img, half, (size_t)hs * hs * 4);
        src = img;
        size = hs;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    min_filter == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1333, 0.1333, -0.1, 0.1, 0.1, 1000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Geometry in client arrays, drawn with glDrawArrays/glDrawElements. */
static float *pos, *tex, *col, *nrm;
static unsigned *idx;
static int nverts, nidx;
static int textured, lit;

static void alloc_arrays(int nv)
{
    pos = malloc(sizeof(float) * 3 * (size_t)nv);
    tex = malloc(sizeof(float) * 2 * (size_t)nv);
    col = malloc(sizeof(float) * 3 * (size_t)nv);
    nverts = nv;
}

static void setup_random_triangles(int n, float size_px)
{
    alloc_arrays(3 * n);
    /* At z = -2 the view is 2 * 2 * 0.1333/0.1 = 5.33 units wide: W pixels. */
    float unit = 5.333f / W;
    for (int i = 0; i < n; i++) {
        float cx = (frand() - 0.5f) * 5.3f, cy = (frand() - 0.5f) * 4.0f, z = -2.0f - frand() * 0.5f;
        float s = frand(), t = frand();
        for (int k = 0; k < 3; k++) {
            int v = 3 * i + k;
            pos[3 * v] = cx + (frand() - 0.5f) * size_px * unit;
            pos[3 * v + 1] = cy + (frand() - 0.5f) * size_px * unit;
            pos[3 * v + 2] = z;
            tex[2 * v] = s + frand() * 0.05f;
            tex[2 * v + 1] = t + frand() * 0.05f;
            col[3 * v] = 0.5f + 0.5f * frand();
            col[3 * v + 1] = 0.5f + 0.5f * frand();
            col[3 * v + 2] = 0.5f + 0.5f * frand();
        }
    }
}

static void setup_overdraw(void)
{
    /* 12 quads of 4 vertices, then the floor (4 vertices). */
    alloc_arrays(12 * 4 + 4);
    for (int q = 0; q < 12; q++) {
        float z = -2.0f - (q % 2 ? 11 - q : q) * 0.1f; /* alternate near and far */
        static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; k++) {
            int v = 4 * q + k;
            pos[3 * v] = corner[k][0] * 3.0f;
            pos[3 * v + 1] = corner[k][1] * 2.2f;
            pos[3 * v + 2] = z;
            tex[2 * v] = (corner[k][0] + 1) * 2.0f + q * 0.1f;
            tex[2 * v + 1] = (corner[k][1] + 1) * 1.5f;
            col[3 * v] = 0.6f + 0.03f * q;
            col[3 * v + 1] = 0.9f - 0.03f * q;
            col[3 * v + 2] = 0.8f;
        }
    }
    static const float floor_v[4][3] = {{-500, -1, 50}, {500, -1, 50}, {500, -1, -900}, {-500, -1, -900}};
    for (int k = 0; k < 4; k++) {
        int v = 48 + k;
        memcpy(pos + 3 * v, floor_v[k], sizeof floor_v[k]);
        tex[2 * v] = floor_v[k][0] * 0.1f;
        tex[2 * v + 1] = floor_v[k][2] * 0.1f;
        col[3 * v] = col[3 * v + 1] = col[3 * v + 2] = 1.0f;
    }
}

static int setup_bunny(const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/stanford-bunny.obj", dir);
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    int cap = 1 << 17, icap = 1 << 18, nv = 0;
    float *p = malloc(sizeof(float) * 3 * (size_t)cap);
    idx = malloc(sizeof(unsigned) * (size_t)icap);
    char line[256];
    while (fgets(line, sizeof line, f)) {
        float x, y, z;
        unsigned a, b, c;
        if (sscanf(line, "v %f %f %f", &x, &y, &z) == 3 && nv < cap) {
            p[3 * nv] = x;
            p[3 * nv + 1] = y;
            p[3 * nv + 2] = z;
            nv++;
        } else if (sscanf(line, "f %u %u %u", &a, &b, &c) == 3 && nidx + 3 <= icap) {
            idx[nidx++] = a - 1;
            idx[nidx++] = b - 1;
            idx[nidx++] = c - 1;
        }
    }
    fclose(f);
    alloc_arrays(nv);
    memcpy(pos, p, sizeof(float) * 3 * (size_t)nv);
    free(p);
    /* Per-vertex color from the averaged face normal. */
    float *n = calloc((size_t)nv * 3, sizeof(float));
    for (int i = 0; i + 2 < nidx; i += 3) {
        float *a0 = pos + 3 * idx[i], *a1 = pos + 3 * idx[i + 1], *a2 = pos + 3 * idx[i + 2];
        float u[3] = {a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]};
        float v[3] = {a2[0] - a0[0], a2[1] - a0[1], a2[2] - a0[2]};
        float c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        for (int k = 0; k < 3; k++)
            for (int d = 0; d < 3; d++)
                n[3 * idx[i + k] + d] += c[d];
    }
    for (int i = 0; i < nv; i++) {
        float l = sqrtf(n[3 * i] * n[3 * i] + n[3 * i + 1] * n[3 * i + 1] + n[3 * i + 2] * n[3 * i + 2]);
        for (int d = 0; d < 3; d++) {
            n[3 * i + d] = l > 0 ? n[3 * i + d] / l : (d == 2 ? 1.0f : 0.0f);
            col[3 * i + d] = 0.6f + 0.4f * n[3 * i + d];
        }
    }
    nrm = n;
    lit = 1;
    return 0;
}

/* Two lights (set with an identity modelview: given in eye space), a
 * shiny material whose ambient and diffuse follow the color array. */
static void setup_lighting(void)
{
    const GLfloat dir[4] = {0.3f, 0.6f, 1.0f, 0.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat pos1[4] = {-0.2f, 0.1f, 0.0f, 1.0f}, warm[4] = {0.7f, 0.5f, 0.3f, 1.0f};
    const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f}, amb[4] = {0.15f, 0.15f, 0.2f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 2.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, nrm);
}

static void draw_scene(const char *scene)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    perspective();
    if (!strcmp(scene, "bunny")) {
        glTranslatef(0.02f, -0.1f, -0.28f);
        glRotatef(20.0f, 0, 1, 0);
        glDrawElements(GL_TRIANGLES, nidx, GL_UNSIGNED_INT, idx);
    } else if (!strcmp(scene, "overdraw")) {
        glDrawArrays(GL_QUADS, 0, 48);
        glRotatef(5.0f, 1, 0, 0);
        glDrawArrays(GL_QUADS, 48, 4);
    } else {
        glDrawArrays(GL_TRIANGLES, 0, nverts);
    }
    glFinish();
}

int main(int argc, char **argv)
{
    const char *scene = "small_tris", *out = NULL, *data = "../shared/data";
    int frames = 5;
    GLenum hint = GL_NICEST;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--scene")) scene = argv[i + 1];
        else if (!strcmp(argv[i], "--frames")) frames = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--out")) out = argv[i + 1];
        else if (!strcmp(argv[i], "--data")) data = argv[i + 1];
        else if (!strcmp(argv[i], "--hint"))
            hint = !strcmp(argv[i + 1], "fastest")   ? GL_FASTEST
                   : !strcmp(argv[i + 1], "default") ? 0 /* no glHint: the context's own */
                                                     : GL_NICEST;
        else if (!strcmp(argv[i], "--filter"))
            min_filter = !strcmp(argv[i + 1], "nearest") ? GL_NEAREST
                         : !strcmp(argv[i + 1], "linear") ? GL_LINEAR
                                                          : GL_LINEAR_MIPMAP_LINEAR;
        else {
            fprintf(stderr, "bench: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bench: no context\n");
        return 1;
    }
    if (hint)
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, hint);
    glEnable(GL_DEPTH_TEST);
    if (!strcmp(scene, "small_tris")) {
        setup_random_triangles(200000, 6.0f);
        textured = 1;
    } else if (!strcmp(scene, "subpixel")) {
        setup_random_triangles(1000000, 0.7f);
    } else if (!strcmp(scene, "overdraw")) {
        setup_overdraw();
        textured = 1;
    } else if (!strcmp(scene, "bunny")) {
        if (setup_bunny(data) != 0) {
            printf("skip: no stanford-bunny.obj in %s\n", data);
            return 0;
        }
    } else {
        fprintf(stderr, "bench: unknown scene %s\n", scene);
        return 2;
    }
    if (textured) {
        make_texture();
        glEnable(GL_TEXTURE_2D);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, tex);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    if (lit)
        setup_lighting();

    draw_scene(scene); /* warm-up, untimed */
    printf("frame_ms:");
    for (int f = 0; f < frames; f++) {
        double t0 = now_ms();
        draw_scene(scene);
        printf(" %.3f", now_ms() - t0);
    }
    printf("\n");
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "bench: GL error\n");
        return 1;
    }
    if (out) {
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        FILE *f = fopen(out, "wb");
        if (!f || fwrite(buf, 1, sizeof buf, f) != sizeof buf || fclose(f) != 0)
            return 1;
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
