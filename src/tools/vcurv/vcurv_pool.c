/* vcurv_pool.c - the threads of vcurv.c: a pass runs over all
 * workers, which take chunks of items from one atomic counter. */
#define _POSIX_C_SOURCE 200809L

#include "vcurv_internal.h"

#include <pthread.h>
#include <unistd.h>

/* ---- threads ----------------------------------------------------------- */

static void *worker_main(void *arg)
{
    worker *w = arg;
    job *j = w->j;
    for (;;) {
        uint32_t begin = atomic_fetch_add(&j->next_item, VCURV_CHUNK);
        if (begin >= j->item_count)
            break;
        uint32_t end = j->item_count - begin < VCURV_CHUNK
                           ? j->item_count
                           : begin + VCURV_CHUNK;
        j->range_fn(j, w, begin, end);
    }
    return NULL;
}

/* Runs range_fn over [0, count) on nthreads workers, the caller being one;
 * a thread that fails to start just leaves its share to the others. */
void vcurv_run_pass(job *j, worker *workers, int nthreads,
                    void (*range_fn)(const job *, worker *, uint32_t, uint32_t),
                    uint32_t count)
{
    j->range_fn = range_fn;
    j->item_count = count;
    atomic_store(&j->next_item, 0u);
    pthread_t tid[VCURV_MAX_THREADS];
    bool started[VCURV_MAX_THREADS] = {false};
    for (int t = 1; t < nthreads; t++)
        started[t] =
            pthread_create(&tid[t], NULL, worker_main, &workers[t]) == 0;
    worker_main(&workers[0]);
    for (int t = 1; t < nthreads; t++)
        if (started[t])
            pthread_join(tid[t], NULL);
}

int vcurv_thread_count(const vcurv_desc *d, uint32_t face_count)
{
    long n = d && d->threads > 0 ? d->threads : sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    long useful = 1 + (long)(face_count / VCURV_MIN_FACES_PER_THREAD);
    if (n > useful)
        n = useful;
    if (n > VCURV_MAX_THREADS)
        n = VCURV_MAX_THREADS;
    return (int)n;
}
