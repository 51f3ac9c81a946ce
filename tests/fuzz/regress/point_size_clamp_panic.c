/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 26, 5000 calls, --lists, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 985 */ rt_tick(); glPointParameteri(0x8126, 2147483647);
    /* 1142 */ rt_tick(); glBegin(0x0000);
    /* 1158 */ rt_tick(); glVertex2iv(rt_iv(0x29A5C628F9B51463ULL, 2));
    /* 1185 */ rt_tick(); glEnd();
    return rt_finish();
}
