/* race: THREADS threads race OSMesaMakeCurrent on one context, ROUNDS times (issue 12; osmesa.h:
 * a context is current in one thread at most). Each round every thread waits at a barrier, then
 * all call OSMesaMakeCurrent(ctx) at once into buffers of their own: exactly one may win. The
 * winner clears to its own colour, checks that its buffer got it, and releases the context; the
 * losers check that they have no current context. Then a free-for-all of the same length:
 * threads make the context current whenever they can (each until it has drawn ROUNDS / THREADS
 * times), draw and release, and a drawing that lands in another thread's buffer, or two owners
 * at once, is a failure.
 *
 * Usage: race THREADS ROUNDS. Prints `race THREADS: N rounds, N free-for-all draws (N
 * make-current refused), N failures` and exits 0 only with no failure.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "soak_common.h"

#define SIDE 64

static OSMesaContext ctx;
static int threads, rounds;
static pthread_barrier_t barrier;
static int wins[MAX_THREADS];
static int owners;                /* threads that believe they have the context current */
static long free_draws, refused;

/* Clears to this thread's colour and checks that its own buffer has it. */
static void draw_mine(int id, GLubyte *buf, int round)
{
    int i;
    glClearColor(id / 255.0f, (255 - id) / 255.0f, (round & 255) / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (i = 0; i < SIDE * SIDE; i++) {
        if (buf[4 * i] != id || buf[4 * i + 1] != 255 - id || buf[4 * i + 2] != (round & 255)) {
            fail("the drawing is not in the winner's buffer", id, round);
            return;
        }
    }
    if (glGetError() != GL_NO_ERROR)
        fail("GL error", id, round);
}

static void *racer(void *arg)
{
    int id = (int)(size_t)arg, r;
    GLubyte *buf = calloc(SIDE * SIDE, 4);
    for (r = 0; r < rounds; r++) {
        int won;
        pthread_barrier_wait(&barrier);
        won = OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIDE, SIDE);
        if (won)
            __atomic_add_fetch(&wins[r % MAX_THREADS], 1, __ATOMIC_SEQ_CST);
        if (won != (OSMesaGetCurrentContext() == ctx))
            fail("OSMesaGetCurrentContext disagrees with OSMesaMakeCurrent", id, r);
        /* Everyone has tried before the winner draws and lets go. */
        pthread_barrier_wait(&barrier);
        if (won) {
            draw_mine(id, buf, r);
            if (!OSMesaMakeCurrent(NULL, NULL, 0, 0, 0))
                fail("release", id, r);
        }
        pthread_barrier_wait(&barrier);
        if (id == 0) {
            if (wins[r % MAX_THREADS] != 1) {
                char what[64];
                snprintf(what, sizeof what, "%d threads won the round", wins[r % MAX_THREADS]);
                fail(what, id, r);
            }
            wins[r % MAX_THREADS] = 0;
        }
    }
    /* Free for all: no barrier, the context goes to whoever takes it, until each thread has
     * drawn its share (rounds / threads, at least one). */
    long attempts = 0, share = rounds / threads > 0 ? rounds / threads : 1;
    for (r = 0; r < share; r++) {
        if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIDE, SIDE)) {
            __atomic_add_fetch(&refused, 1, __ATOMIC_SEQ_CST);
            if (++attempts > 100000L * rounds) {
                fail("never got the context", id, r);
                break;
            }
            r--;
            sched_yield();
            continue;
        }
        if (__atomic_add_fetch(&owners, 1, __ATOMIC_SEQ_CST) != 1)
            fail("two threads have the context current", id, r);
        draw_mine(id, buf, r);
        __atomic_sub_fetch(&owners, 1, __ATOMIC_SEQ_CST);
        __atomic_add_fetch(&free_draws, 1, __ATOMIC_SEQ_CST);
        if (!OSMesaMakeCurrent(NULL, NULL, 0, 0, 0))
            fail("release", id, r);
        sched_yield();
    }
    free(buf);
    return NULL;
}

int main(int argc, char **argv)
{
    pthread_t th[MAX_THREADS];
    int t;
    if (!race_args(argc, argv, "race", 1000, &threads, &rounds))
        return 2;
    failures_program = "race (thread, round)";
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx)
        return 2;
    pthread_barrier_init(&barrier, NULL, threads);
    for (t = 0; t < threads; t++)
        pthread_create(&th[t], NULL, racer, (void *)(size_t)t);
    for (t = 0; t < threads; t++)
        pthread_join(th[t], NULL);
    OSMesaDestroyContext(ctx);
    printf("race %d: %d rounds, %ld free-for-all draws (%ld make-current refused), %ld failures\n",
           threads, rounds, free_draws, refused, failures);
    return failures == 0 ? 0 : 1;
}
