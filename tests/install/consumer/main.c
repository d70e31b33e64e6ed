/* The installed C interface on the core library alone (suspsim::core): a controller built from
 * its gains and the nominal car, one control step. */
#include <stdio.h>

#include "suspsim/controller_c.h"

int main(void) {
  suspsim_controller_config config;
  suspsim_half_car_params nominal;
  suspsim_controller* c = NULL;
  double x[SUSPSIM_NUM_STATES] = {0.01, 0, 0, 0, 0, 0, 0, 0}, f[2];
  suspsim_controller_config_default(&config);
  config.kind = SUSPSIM_CONTROLLER_BACK_PPF;
  suspsim_half_car_params_default(&nominal);
  if (suspsim_controller_create(&config, &nominal, &c) != SUSPSIM_OK ||
      suspsim_controller_step(c, 0.0, x, f) != SUSPSIM_OK) {
    fprintf(stderr, "consumer_c: %s\n", suspsim_last_error());
    return 1;
  }
  printf("consumer_c: %s F_uf = %.3f N, F_ur = %.3f N\n", suspsim_controller_name(c), f[0], f[1]);
  suspsim_controller_destroy(c);
  return f[0] < 0.0 && f[1] < 0.0 ? 0 : 1; /* a body above equilibrium is pulled down */
}
