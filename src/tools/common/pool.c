/* pool.c - see pool.h. */
#include "pool.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <unistd.h>

int pool_run(int workers, pool_fn fn, void *args, size_t stride)
{
    if (workers < 1)
        workers = 1;
    /* No room to remember the threads: then there are none, and the calling
       thread does all the work as worker 0. */
    pthread_t *tids =
        workers > 1 ? malloc((size_t)(workers - 1) * sizeof *tids) : NULL;
    bool *started =
        workers > 1 ? calloc((size_t)(workers - 1), sizeof *started) : NULL;
    int extra = tids && started ? workers - 1 : 0, ran = 1;
    for (int i = 0; i < extra; i++) {
        void *arg = (char *)args + (size_t)(i + 1) * stride;
        started[i] = pthread_create(&tids[i], NULL, fn, arg) == 0;
        ran += started[i];
    }
    fn(args);
    for (int i = 0; i < extra; i++)
        if (started[i])
            pthread_join(tids[i], NULL);
    free(started);
    free(tids);
    return ran;
}

int pool_default_workers(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}
