/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed 70, 1000 calls, the calls of a --keep file.
 * Build: cc -std=gnu99 -I tests/fuzz THIS.c -lOSMesa -lm; it must exit 0 with no "panicked at" on stderr. */
#include "rt.h"
RT_REQUIRE_GENERATION(5);
int main(void)
{
    rt_setup();
    /* 711 */ rt_tick(); glBindBuffer(0x8893, 30u);
    /* 775 */ rt_tick(); rt_BufferData(0x8893, 1073741824, 0x88E4, 0x69369A57A755FD9FULL);
    return rt_finish();
}
