/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 53, 5000 calls, --lists, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 612 */ rt_tick(); glScissor(1, 218, 40, 320);
    /* 1089 */ rt_tick(); glEnable(0x0C11);
    /* 2881 */ rt_tick(); rt_Bitmap(2, 57, (GLfloat)0x1.93e594p+99, (GLfloat)0x1.37cedap-1, (GLfloat)0x1.86e978p+0, (GLfloat)0x1p+8, 0x11239311454158D8ULL);
    return rt_finish();
}
