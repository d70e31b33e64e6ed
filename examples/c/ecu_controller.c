/* The controller as it would run on an ECU: built from its gains and the car's nominal
 * parameters (no scenario file, no TOML reader: this program links the core library alone),
 * stepped once per control period on the measured state, returning the two actuator forces.
 *
 * Here the "measurement" is a body bouncing at 1.4 Hz with 1 cm of heave; a real ECU reads its
 * sensors (or a state estimate) instead. Prints t, z_s and the front and rear forces. */
#include <math.h>
#include <stdio.h>

#include "suspsim/controller_c.h"

int main(void) {
  suspsim_controller_config config;
  suspsim_half_car_params nominal;
  suspsim_controller* controller = NULL;
  const double period_s = 0.001; /* 1 kHz */
  double x[SUSPSIM_NUM_STATES] = {0};
  double forces_N[2];
  int k;

  suspsim_controller_config_default(&config); /* the paper's gains (Table 2) */
  config.kind = SUSPSIM_CONTROLLER_BACK_PPF;
  suspsim_half_car_params_default(&nominal); /* the paper's nominal car (Table 1) */
  if (suspsim_controller_create(&config, &nominal, &controller) != SUSPSIM_OK) {
    fprintf(stderr, "ecu_controller: %s\n", suspsim_last_error());
    return 1;
  }
  printf("t_s,z_s_m,F_uf_N,F_ur_N\n");
  for (k = 0; k <= 20; ++k) {
    const double t = k * period_s;
    const double w = 2.0 * 3.14159265358979 * 1.4;
    x[0] = 0.01 * cos(w * t);      /* z_s, m */
    x[1] = -0.01 * w * sin(w * t); /* z_s', m/s */
    if (suspsim_controller_step(controller, t, x, forces_N) != SUSPSIM_OK) {
      fprintf(stderr, "ecu_controller: %s\n", suspsim_last_error());
      suspsim_controller_destroy(controller);
      return 1;
    }
    /* a body above its equilibrium is pulled down: both forces negative at t = 0 */
    if (k == 0 && !(forces_N[0] < 0.0 && forces_N[1] < 0.0)) {
      fprintf(stderr, "ecu_controller: unexpected sign of the forces at t = 0\n");
      suspsim_controller_destroy(controller);
      return 1;
    }
    printf("%.3f,%.6f,%.3f,%.3f\n", t, x[0], forces_N[0], forces_N[1]);
  }
  suspsim_controller_destroy(controller);
  return 0;
}
