/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 292, 5000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 2014 */ rt_tick(); rt_NewList(12u, 0x1301);
    /* 2118 */ rt_tick(); glPixelStoref(0x0CF4, (GLfloat)0x1.fffffep+127);
    /* 2119 */ rt_tick(); glBegin(0x0006);
    /* 2710 */ rt_tick(); rt_osmesa(1, 0xDD6351DC534A5B69ULL);
    /* 2816 */ rt_tick(); rt_osmesa(40, 0x9B14B204D4F6CBB0ULL);
    /* 2849 */ rt_tick(); rt_PolygonStipple(0xB8FAC6E60E3A9C9BULL);
    return rt_finish();
}
