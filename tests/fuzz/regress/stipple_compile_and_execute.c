/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 1829, 5000 calls, --lists, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 795 */ rt_tick(); rt_NewList(24u, 0x1301);
    /* 814 */ rt_tick(); glPixelStoref(0x0CF3, (GLfloat)INFINITY);
    /* 817 */ rt_tick(); glBegin(0x0000);
    /* 866 */ rt_tick(); rt_PolygonStipple(0x958CFEAAFB838703ULL);
    return rt_finish();
}
