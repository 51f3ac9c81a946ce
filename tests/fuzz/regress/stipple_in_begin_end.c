/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 240, 5000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 4751 */ rt_tick(); glPixelStorei(0x0CF2, 1073741824);
    /* 4781 */ rt_tick(); glBegin(0x0009);
    /* 4803 */ rt_tick(); rt_PolygonStipple(0x1B7C41441FF1F2C1ULL);
    return rt_finish();
}
