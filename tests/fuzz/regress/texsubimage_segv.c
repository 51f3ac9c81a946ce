/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 1734, 5000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 2 */ rt_tick(); rt_NewList(26u, 0x1301);
    /* 2997 */ rt_tick(); glPixelStoref(0x0CF3, (GLfloat)0x1.fffffep+127);
    /* 3014 */ rt_tick(); glBegin(0x0007);
    /* 3018 */ rt_tick(); rt_TexSubImage1D(0x0DE0, 2, 0, 38, 0x1908, 0x8035, 0xC502BBB1D75D6DF4ULL);
    return rt_finish();
}
