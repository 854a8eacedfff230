/*
 * Which implementation of the pixel loop's stages runs (kernels.h): the
 * best the CPU has, or the one HGL_SIMD names, chosen once.
 */
#include "kernels.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

static _Atomic(const struct hgl_kernels *) current;
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* The named implementation, if this CPU can run it. */
static const struct hgl_kernels *by_name(const char *name)
{
    if (!strcmp(name, "c"))
        return &hgl_kernels_c;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    if (!strcmp(name, "sse2") && __builtin_cpu_supports("sse2"))
        return &hgl_kernels_sse2;
    if (!strcmp(name, "avx2") && __builtin_cpu_supports("avx2"))
        return &hgl_kernels_avx2;
    if (!strcmp(name, "avx512") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq"))
        return &hgl_kernels_avx512;
#endif
    return NULL;
}

static void choose(void)
{
    const struct hgl_kernels *k = NULL;
    const char *e = getenv("HGL_SIMD");
    if (e && *e)
        k = by_name(e);
    if (!k)
        k = by_name("avx512");
    if (!k)
        k = by_name("avx2");
    if (!k)
        k = by_name("sse2");
    if (!k)
        k = &hgl_kernels_c;
    const struct hgl_kernels *none = NULL;
    atomic_compare_exchange_strong(&current, &none, k); /* hgl_kernels_force may have run */
}

const struct hgl_kernels *hgl_kernels(void)
{
    const struct hgl_kernels *k = atomic_load_explicit(&current, memory_order_acquire);
    if (k)
        return k;
    pthread_once(&once, choose);
    return atomic_load_explicit(&current, memory_order_acquire);
}

bool hgl_kernels_force(const char *name)
{
    const struct hgl_kernels *k = by_name(name);
    if (!k)
        return false;
    atomic_store_explicit(&current, k, memory_order_release);
    return true;
}

bool hgl_cpu_prefetchw(void)
{
#if defined(__x86_64__) || defined(__i386__)
    unsigned a, b, c, d;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) && (c & bit_PRFCHW);
#else
    return false;
#endif
}
