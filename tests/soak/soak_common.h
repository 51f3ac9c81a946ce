/* soak_common.h: what the programs of tests/soak share. A failure from any thread is a line on
 * stderr (the first 20 of them) naming the program, what failed, the thread or context and the
 * round or frame, and a count the program's exit status comes from. The race programs take
 * THREADS and ROUNDS as arguments. */
#ifndef LUZ_SOAK_COMMON_H
#define LUZ_SOAK_COMMON_H
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#define MAX_THREADS 64

static const char *failures_program = "soak";
static long failures;
static pthread_mutex_t failures_lock = PTHREAD_MUTEX_INITIALIZER;

static inline void fail(const char *what, int who, long when)
{
    pthread_mutex_lock(&failures_lock);
    if (failures < 20)
        fprintf(stderr, "%s: FAIL %s (%d, %ld)\n", failures_program, what, who, when);
    failures++;
    pthread_mutex_unlock(&failures_lock);
}

/* THREADS (2 to MAX_THREADS, default 2) and ROUNDS (default `rounds_default`) from the command
 * line; 0 and a usage line for bad ones. */
static inline int race_args(int argc, char **argv, const char *program, int rounds_default, int *threads, int *rounds)
{
    *threads = argc > 1 ? atoi(argv[1]) : 2;
    *rounds = argc > 2 ? atoi(argv[2]) : rounds_default;
    if (*threads < 2 || *threads > MAX_THREADS || *rounds < 1) {
        fprintf(stderr, "usage: %s THREADS(2-%d) ROUNDS\n", program, MAX_THREADS);
        return 0;
    }
    return 1;
}
#endif
