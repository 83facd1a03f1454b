/* The C API's header compiled for the other scalar than the library's (a
 * float library used with a double header, or the reverse): init refuses
 * with CHUTEDYN_STATUS_SCALAR_MISMATCH before it reads any struct, and the
 * storage stays unusable. Compiled as C99. */
#include <stdio.h>
#include <string.h>

/* The chutedyn::c target defines the library's choice; take the other. */
#if CHUTEDYN_C_REAL_DOUBLE
#undef CHUTEDYN_C_REAL_DOUBLE
#define CHUTEDYN_C_REAL_DOUBLE 0
#else
#undef CHUTEDYN_C_REAL_DOUBLE
#define CHUTEDYN_C_REAL_DOUBLE 1
#endif
#include "check.h"
#include "chutedyn/c_api.h"

static chutedyn_sim sim; /* zero: never initialised */

int main(void) {
  chutedyn_params p;
  chutedyn_table t;
  chutedyn_config c;
  chutedyn_real y[CHUTEDYN_STATE_SIZE], w[3] = {0, 0, 0};
  unsigned char before[64];
  memset(&p, 0, sizeof p);
  memset(&t, 0, sizeof t);
  memset(&c, 0, sizeof c);
  memset(y, 0, sizeof y);
  memcpy(before, sim.storage.bytes, sizeof before);
  CHECK(chutedyn_library_scalar_bytes() != sizeof(chutedyn_real));
  CHECK(chutedyn_init(&sim, &p, &t, y, &c) == CHUTEDYN_STATUS_SCALAR_MISMATCH);
  CHECK(memcmp(before, sim.storage.bytes, sizeof before) == 0);
  CHECK(chutedyn_step(&sim, w, NULL) == CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK(strstr(chutedyn_status_name(CHUTEDYN_STATUS_SCALAR_MISMATCH), "CHUTEDYN_C_REAL_DOUBLE") !=
        NULL);
  printf("%d checks, %d failed (header: %s, library: %u-byte scalar)\n", checks, failures,
         sizeof(chutedyn_real) == 8 ? "double" : "float", chutedyn_library_scalar_bytes());
  return (failures == 0 && checks == 5) ? 0 : 1;
}
