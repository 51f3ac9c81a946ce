/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 44, 5000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 30 */ rt_tick(); glPixelStoref(0x0CF4, (GLfloat)0x1.3be76cp-1);
    /* 640 */ rt_tick(); rt_TexImage2D(0x0DE1, 1, 0x84EE, 0, 32, 0, 0x1907, 0x1401, 0x60A495162672D5C8ULL);
    return rt_finish();
}
