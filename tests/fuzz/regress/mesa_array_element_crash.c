/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 2, 5000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 477 */ rt_tick(); rt_EnableClientState(0x8074);
    /* 1014 */ rt_tick(); rt_VertexPointer(4, 0x140A, -2147483648, 0x62B97F2B7098565AULL);
    /* 1201 */ rt_tick(); rt_NewList(3u, 0x1300);
    /* 1239 */ rt_tick(); rt_DrawArrays(0x0001, 33, 18);
    return rt_finish();
}
