/* The installed C interface: one controller step of the built-in paper scenario. */
#include <stdio.h>

#include "suspsim/controller_c.h"

int main(void) {
  suspsim_controller* c = NULL;
  double x[SUSPSIM_NUM_STATES] = {0.01, 0, 0, 0, 0, 0, 0, 0}, f[2];
  if (suspsim_controller_create_from_scenario("paper", &c) != SUSPSIM_OK ||
      suspsim_controller_step(c, 0.0, x, f) != SUSPSIM_OK) {
    fprintf(stderr, "consumer_c: %s\n", suspsim_last_error());
    return 1;
  }
  printf("consumer_c: %s F_uf = %.3f N, F_ur = %.3f N\n", suspsim_controller_name(c), f[0], f[1]);
  suspsim_controller_destroy(c);
  return 0;
}
