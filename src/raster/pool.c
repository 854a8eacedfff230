/*
 * The context's worker threads (see pool.h).  A generation counter under
 * one mutex hands out work; the caller waits on a second condition for the
 * workers to finish, and a barrier inside a run is a third condition with
 * its own generation.  Nothing is allocated per run.
 */
#include "pool.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <unistd.h>

#define MAX_THREADS 64

struct hgl_pool {
    int threads;
    pthread_t tid[MAX_THREADS];
    pthread_mutex_t lock;
    pthread_cond_t work, done, barrier;
    unsigned generation;
    int pending;                /* workers still running the current job */
    unsigned barrier_generation;
    int barrier_waiting;        /* threads at the barrier of this generation */
    bool quit;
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
    pthread_mutex_lock(&pool->lock);
    for (;;) {
        while (!pool->quit && pool->generation == seen)
            pthread_cond_wait(&pool->work, &pool->lock);
        if (pool->quit)
            break;
        seen = pool->generation;
        void (*fn)(void *, int, int) = pool->fn;
        void *arg = pool->arg;
        pthread_mutex_unlock(&pool->lock);
        fn(arg, index, pool->threads);
        pthread_mutex_lock(&pool->lock);
        if (--pool->pending == 0)
            pthread_cond_signal(&pool->done);
    }
    pthread_mutex_unlock(&pool->lock);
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
    pool->quit = true;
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
    pool->pending = pool->threads - 1;
    pool->generation++;
    pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
    fn(arg, 0, pool->threads);
    pthread_mutex_lock(&pool->lock);
    while (pool->pending > 0)
        pthread_cond_wait(&pool->done, &pool->lock);
    pthread_mutex_unlock(&pool->lock);
}

void hgl_pool_barrier(struct hgl_pool *pool)
{
    if (!pool)
        return;
    pthread_mutex_lock(&pool->lock);
    unsigned generation = pool->barrier_generation;
    if (++pool->barrier_waiting == pool->threads) {
        pool->barrier_waiting = 0;
        pool->barrier_generation++;
        pthread_cond_broadcast(&pool->barrier);
    } else {
        while (pool->barrier_generation == generation)
            pthread_cond_wait(&pool->barrier, &pool->lock);
    }
    pthread_mutex_unlock(&pool->lock);
}
