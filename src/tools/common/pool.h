/* pool.h - run a job on N threads and wait for them: the one thread pool of
 * the tools (the reference tracer; per-vertex curvature can use it too).
 * Prefix `pool_`.
 *
 * The model is "workers pull work": every worker runs the same function,
 * which takes its next share from the job itself (an atomic counter of
 * tiles, chunks, ...) until none is left. So a worker whose thread could not
 * be started loses nothing but parallelism, and the pool needs no queue.
 *
 *     static void *worker(void *arg) {
 *         my_job *j = arg;
 *         for (int k; (k = atomic_fetch_add(&j->next, 1)) < j->count;)
 *             do_item(j, k);
 *         return NULL;
 *     }
 *     pool_run(threads, worker, &job, 0);          one argument for all
 *     pool_run(threads, worker_main, workers,      one per worker:
 *              sizeof *workers);                   workers[0..threads-1]
 */
#ifndef CURVAO_POOL_H
#define CURVAO_POOL_H

#include <stddef.h>

/* The signature of pthread_create's start routine, so an existing one can
 * be passed as it is; the return value is ignored. */
typedef void *(*pool_fn)(void *arg);

/* Runs fn on `workers` workers (values < 1 count as 1) and returns when all
 * have finished. Worker i gets (char *)args + i * stride: stride 0 hands
 * every worker the same args, stride sizeof(elem) one element of an array
 * each. Worker 0 runs on the calling thread, workers 1.. on new threads;
 * one whose thread cannot be created is skipped (its share is left to the
 * others: fn must pull its work, see above). Returns how many workers ran,
 * at least 1. */
int pool_run(int workers, pool_fn fn, void *args, size_t stride);

/* The number of online cores, at least 1: the default worker count. */
int pool_default_workers(void);

#endif
