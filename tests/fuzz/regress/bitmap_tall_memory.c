/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 9, 2292 calls, --lists, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 2291 */ rt_tick(); rt_Bitmap(119, 1824363697, (GLfloat)0x1.218p+9, (GLfloat)-0x1.89374cp-4, (GLfloat)0x1.c363ccp+127, (GLfloat)-0x1p+2, 0xE9C90ABBBC1D8D89ULL);
    return rt_finish();
}
