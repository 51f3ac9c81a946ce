/* robust.h: what the luz-only robustness programs share: an address-space limit set before the
 * context is made, so that a call needing more memory than that meets a failing allocation.
 */
#ifndef LUZ_ROBUST_H
#define LUZ_ROBUST_H

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

/* Limits the address space to `mib` MiB (0: no limit); exits with status 2 when it cannot. */
static void robust_limit_address_space(long mib)
{
    struct rlimit rl;
    if (mib <= 0)
        return;
    rl.rlim_cur = rl.rlim_max = (rlim_t)mib << 20;
    if (setrlimit(RLIMIT_AS, &rl) != 0) {
        perror("setrlimit");
        exit(2);
    }
}

#endif
