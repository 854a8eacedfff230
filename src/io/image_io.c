/*
 * image_io.c - hgl_io_write and hgl_io_read (image_io.h) through the module
 * libhgl-io.so (image_io.cpp, on top of OpenImageIO), loaded the first time
 * either is called: a program that never reads or writes a picture file
 * never loads OpenImageIO and the libraries behind it (some 260 shared
 * objects on Debian 12, a few hundred milliseconds at every start).
 *
 * Where the module is looked for, first found wins:
 *   1. the file HGL_IO_MODULE names, if set (tests of the library's
 *      objects linked into a program, which has no libhgl.so beside it);
 *   2. <directory of libhgl.so>/hgl/libhgl-io.so: the installed layout
 *      (libdir/hgl/);
 *   3. <directory of libhgl.so>/libhgl-io.so: the build tree;
 *   4. HGL_MODULE_DIR/libhgl-io.so, the configured install directory (for
 *      a program linked with libhgl.a).
 * When none loads, both calls fail with a message saying so.
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* dladdr */
#endif
#include "image_io.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef HGL_MODULE_DIR
#define HGL_MODULE_DIR "/usr/local/lib/hgl"
#endif

#define MODULE "libhgl-io.so"

typedef int (*write_fn)(const char *, int, int, int, enum hgl_io_type, const void *, ptrdiff_t,
                        char *, size_t);
typedef int (*read_fn)(const char *, enum hgl_io_type, struct hgl_io_image *, char *, size_t);

static pthread_once_t once = PTHREAD_ONCE_INIT;
static write_fn module_write;
static read_fn module_read;
static char why[512]; /* why no module loaded */

/* dlopen `path`; true when it has both entry points. */
static bool try_load(const char *path)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        snprintf(why, sizeof why, "%s", e ? e : path);
        return false;
    }
    write_fn w;
    read_fn r;
    /* (POSIX: a function pointer is read from dlsym's object pointer) */
    void *pw = dlsym(h, "hgl_io_module_write"), *pr = dlsym(h, "hgl_io_module_read");
    if (!pw || !pr) {
        snprintf(why, sizeof why, "%s: not hgl's image I/O module", path);
        dlclose(h);
        return false;
    }
    memcpy(&w, &pw, sizeof w);
    memcpy(&r, &pr, sizeof r);
    module_write = w;
    module_read = r;
    return true;
}

/* Try dir/sub/MODULE; true when it loaded. */
static bool try_in(const char *dir, size_t dirlen, const char *sub)
{
    char path[4096];
    const int n = snprintf(path, sizeof path, "%.*s%s/%s", (int)dirlen, dir, sub, MODULE);
    return n > 0 && (size_t)n < sizeof path && try_load(path);
}

static void load(void)
{
    const char *env = getenv("HGL_IO_MODULE");
    if (env && *env && try_load(env))
        return;
    Dl_info info; /* the object this code is in: libhgl.so, or a program */
    if (dladdr((void *)&load, &info) && info.dli_fname) {
        const char *f = info.dli_fname, *slash = strrchr(f, '/');
        const char *dir = slash ? f : ".";
        const size_t len = slash ? (size_t)(slash - f) : 1;
        if (try_in(dir, len, "/hgl") || try_in(dir, len, ""))
            return;
    }
    try_in(HGL_MODULE_DIR, strlen(HGL_MODULE_DIR), "");
}

static bool loaded(char *err, size_t errlen)
{
    pthread_once(&once, load);
    if (module_write)
        return true;
    if (err && errlen > 0)
        snprintf(err, errlen, "image files are not available: cannot load %s (%s)", MODULE, why);
    return false;
}

int hgl_io_write(const char *path, int width, int height, int channels, enum hgl_io_type type,
                 const void *first_row, ptrdiff_t row_stride, char *err, size_t errlen)
{
    if (!loaded(err, errlen))
        return -1;
    return module_write(path, width, height, channels, type, first_row, row_stride, err, errlen);
}

int hgl_io_read(const char *path, enum hgl_io_type want_type, struct hgl_io_image *out, char *err,
                size_t errlen)
{
    if (out) {
        out->width = out->height = out->channels = 0;
        out->type = HGL_IO_UINT8;
        out->pixels = NULL;
    }
    if (!loaded(err, errlen))
        return -1;
    return module_read(path, want_type, out, err, errlen);
}

void hgl_io_free(struct hgl_io_image *img)
{
    if (!img)
        return;
    free(img->pixels); /* (the module allocates with this process's malloc) */
    img->pixels = NULL;
    img->width = img->height = img->channels = 0;
    img->type = HGL_IO_UINT8;
}
