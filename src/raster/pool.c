/*
 * The context's worker threads (see pool.h).  A generation counter hands
 * out work; the caller waits for a count of workers still running to reach
 * 0, and a barrier inside a run has a generation of its own.  Every wait
 * first spins a while on its atomic (a draw wakes the threads many times a
 * frame, each time for a short job, and sleeping on a condition and being
 * woken costs some 10-20 microseconds here), then sleeps on a condition.
 * Whoever changes a counter another thread may sleep on does so under the
 * mutex and broadcasts, so no wake-up is lost.  Nothing is allocated per
 * run.
 */
#include "pool.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdlib.h>
#include <unistd.h>

/* Spin iterations before a wait sleeps (each a pause, about a tenth of a
 * microsecond): long enough to cover the gap between a draw's runs. */
#define SPIN 4000

static inline void cpu_pause(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/* Spin while (*v == x) is `equal`, until SPIN runs out; its last value. */
static unsigned spin_while(const atomic_uint *v, unsigned x, bool equal)
{
    unsigned cur = atomic_load(v);
    for (int i = 0; i < SPIN && (cur == x) == equal; i++) {
        cpu_pause();
        if ((i & 255) == 255)
            sched_yield(); /* (more threads than processors: let the others on) */
        cur = atomic_load(v);
    }
    return cur;
}

#define MAX_THREADS HGL_POOL_MAX_THREADS

bool hgl_pool_claim_backward = false;
enum hgl_bands hgl_pool_bands = HGL_BANDS_AUTO;

struct hgl_pool {
    int threads;
    pthread_t tid[MAX_THREADS];
    pthread_mutex_t lock;
    pthread_cond_t work, done, barrier;
    atomic_uint generation;     /* of the current run */
    atomic_uint pending;        /* workers still running it */
    atomic_uint barrier_generation;
    atomic_uint barrier_waiting; /* threads at the barrier of this generation */
    atomic_bool quit;
    void (*fn)(void *arg, int index, int count);
    void *arg;
};

struct worker_start {
    struct hgl_pool *pool;
    int index;
};

int hgl_pool_default_threads(void)
{
    const char *e = getenv("HGL_NUM_THREADS");
    if (e && *e) {
        char *end;
        long v = strtol(e, &end, 10);
        if (*end == '\0' && v >= 1)
            return v > MAX_THREADS ? MAX_THREADS : (int)v;
    }
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : (n > MAX_THREADS ? MAX_THREADS : (int)n);
}

static void *worker(void *p)
{
    struct hgl_pool *pool = ((struct worker_start *)p)->pool;
    int index = ((struct worker_start *)p)->index;
    free(p);
    unsigned seen = 0;
    for (;;) {
        if (spin_while(&pool->generation, seen, true) == seen) {
            pthread_mutex_lock(&pool->lock);
            while (!atomic_load(&pool->quit) && atomic_load(&pool->generation) == seen)
                pthread_cond_wait(&pool->work, &pool->lock);
            pthread_mutex_unlock(&pool->lock);
        }
        if (atomic_load(&pool->quit))
            break;
        seen = atomic_load(&pool->generation);
        /* (fn and arg were written before the generation moved on) */
        pool->fn(pool->arg, index, pool->threads);
        if (atomic_fetch_sub(&pool->pending, 1u) == 1u) {
            pthread_mutex_lock(&pool->lock);
            pthread_cond_signal(&pool->done);
            pthread_mutex_unlock(&pool->lock);
        }
    }
    return NULL;
}

struct hgl_pool *hgl_pool_create(int threads)
{
    if (threads < 2)
        return NULL;
    struct hgl_pool *pool = calloc(1, sizeof *pool);
    if (!pool)
        return NULL;
    pool->threads = threads > MAX_THREADS ? MAX_THREADS : threads;
    pthread_mutex_init(&pool->lock, NULL);
    pthread_cond_init(&pool->work, NULL);
    pthread_cond_init(&pool->done, NULL);
    pthread_cond_init(&pool->barrier, NULL);
    for (int i = 1; i < pool->threads; i++) {
        struct worker_start *ws = malloc(sizeof *ws);
        if (ws) {
            ws->pool = pool;
            ws->index = i;
        }
        if (!ws || pthread_create(&pool->tid[i], NULL, worker, ws) != 0) {
            free(ws);
            pool->threads = i; /* run with the workers that did start */
            break;
        }
    }
    if (pool->threads < 2) {
        hgl_pool_destroy(pool);
        return NULL;
    }
    return pool;
}

void hgl_pool_destroy(struct hgl_pool *pool)
{
    if (!pool)
        return;
    pthread_mutex_lock(&pool->lock);
    atomic_store(&pool->quit, true);
    pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
    for (int i = 1; i < pool->threads; i++)
        pthread_join(pool->tid[i], NULL);
    pthread_cond_destroy(&pool->work);
    pthread_cond_destroy(&pool->done);
    pthread_cond_destroy(&pool->barrier);
    pthread_mutex_destroy(&pool->lock);
    free(pool);
}

int hgl_pool_threads(const struct hgl_pool *pool)
{
    return pool ? pool->threads : 1;
}

struct hgl_pool *hgl_pool_get(struct hgl_pool **pool, int *threads)
{
    if (*threads == 0) {
        *pool = hgl_pool_create(hgl_pool_default_threads());
        *threads = hgl_pool_threads(*pool);
    }
    return *pool;
}

void hgl_pool_run(struct hgl_pool *pool, void (*fn)(void *arg, int index, int count), void *arg)
{
    if (!pool) {
        fn(arg, 0, 1);
        return;
    }
    pthread_mutex_lock(&pool->lock);
    pool->fn = fn;
    pool->arg = arg;
    atomic_store(&pool->pending, (unsigned)pool->threads - 1u);
    atomic_fetch_add(&pool->generation, 1u);
    pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
    fn(arg, 0, pool->threads);
    if (spin_while(&pool->pending, 0u, false) != 0u) {
        pthread_mutex_lock(&pool->lock);
        while (atomic_load(&pool->pending) != 0u)
            pthread_cond_wait(&pool->done, &pool->lock);
        pthread_mutex_unlock(&pool->lock);
    }
}

void hgl_pool_barrier(struct hgl_pool *pool)
{
    if (!pool)
        return;
    const unsigned generation = atomic_load(&pool->barrier_generation);
    if (atomic_fetch_add(&pool->barrier_waiting, 1u) + 1u == (unsigned)pool->threads) {
        atomic_store(&pool->barrier_waiting, 0u); /* before anyone can pass */
        pthread_mutex_lock(&pool->lock);
        atomic_fetch_add(&pool->barrier_generation, 1u);
        pthread_cond_broadcast(&pool->barrier);
        pthread_mutex_unlock(&pool->lock);
        return;
    }
    if (spin_while(&pool->barrier_generation, generation, true) != generation)
        return;
    pthread_mutex_lock(&pool->lock);
    while (atomic_load(&pool->barrier_generation) == generation)
        pthread_cond_wait(&pool->barrier, &pool->lock);
    pthread_mutex_unlock(&pool->lock);
}
