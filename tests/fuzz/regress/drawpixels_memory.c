/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 431, 5000 calls, --lists, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 432 */ rt_tick(); rt_DrawPixels(404895316, 9, 0x1907, 0x8362, 0xC936BCCC889C56A2ULL);
    return rt_finish();
}
