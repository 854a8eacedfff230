/*
 * A fixed pool of worker threads for one context: run one function on every
 * thread (the caller included) and wait for all of them.  With one thread
 * there are no workers at all and the caller runs the function alone.
 */
#ifndef HGL_RASTER_POOL_H
#define HGL_RASTER_POOL_H

#include <stdbool.h>
#include <stddef.h>

struct hgl_pool;

#define HGL_POOL_MAX_THREADS 64 /* threads in a pool, at most */

/* The thread count HGL_NUM_THREADS asks for (1..64), else the number of
 * online processors. */
int hgl_pool_default_threads(void);

/* A pool of `threads` threads in all (threads - 1 workers); NULL when the
 * threads cannot be started (the caller then runs alone). */
struct hgl_pool *hgl_pool_create(int threads);
void hgl_pool_destroy(struct hgl_pool *pool);
int hgl_pool_threads(const struct hgl_pool *pool);

/* The pool kept in *pool, started at the first call with the default thread
 * count; *threads is 0 until then, and after it the count that did start
 * (1 with no pool).  Every user of one context's pool goes through this. */
struct hgl_pool *hgl_pool_get(struct hgl_pool **pool, int *threads);

/* fn(arg, i, n) on every thread i of n (the caller is thread 0), then wait. */
void hgl_pool_run(struct hgl_pool *pool, void (*fn)(void *arg, int index, int count), void *arg);

/* Inside fn of hgl_pool_run: wait until every thread of the run has come
 * here, so that what each wrote before is seen by all after.  Every thread
 * must call it as often as the others; with no pool (NULL) it returns. */
void hgl_pool_barrier(struct hgl_pool *pool);

/* Whether the threads of a batch's run take each share of its chunks and
 * tiles from its last item down (false; the tests set it, so that each
 * thread sets up its chunks out of their order). */
extern bool hgl_pool_claim_backward;

/* How the threads share a batch of triangles (src/api/draw.c): as the
 * counts of the batch before say (HGL_BANDS_AUTO, the default), always in
 * tiles after binning (HGL_BANDS_NEVER) or always in bands of rows
 * (HGL_BANDS_ALWAYS).  The tests set it, to draw every scene both ways. */
enum hgl_bands { HGL_BANDS_AUTO, HGL_BANDS_NEVER, HGL_BANDS_ALWAYS };
extern enum hgl_bands hgl_pool_bands;

/* Thread index's share [*lo, *hi) of n items split in count contiguous
 * ranges, in order. */
static inline void hgl_pool_range(size_t n, int index, int count, size_t *lo, size_t *hi)
{
    *lo = n * (size_t)index / (size_t)count;
    *hi = n * (size_t)(index + 1) / (size_t)count;
}

#endif
