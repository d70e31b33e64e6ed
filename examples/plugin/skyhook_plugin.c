/* A controller plugin: skyhook (and groundhook) damping per axle, the same law as suspsim's
 * built-in `skyhook`, `groundhook` and `hybrid`, in plain C99 against suspsim/plugin.h alone.
 *
 *   F_front = -sky_front v_body_front + ground_front v_wheel_front
 *   F_rear  = -sky_rear  v_body_rear  + ground_rear  v_wheel_rear
 *
 * with v_body_front = z_s_dot - c psi_dot, v_body_rear = z_s_dot + d psi_dot (c, d from the
 * nominal model). Parameters ([controller.plugin.params], N s/m): sky_front_Ns_per_m,
 * sky_rear_Ns_per_m (default 4000), ground_front_Ns_per_m, ground_rear_Ns_per_m (default 0).
 * Build: cc -std=c99 -shared -fPIC -I<suspsim>/include skyhook_plugin.c -o libskyhook_plugin.so
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suspsim/plugin.h"

typedef struct skyhook {
  double sky_front, sky_rear, ground_front, ground_rear; /* N s/m */
  double c_m, d_m;                                       /* CG to front, rear axle */
} skyhook;

int suspsim_plugin_abi_version(void) { return SUSPSIM_PLUGIN_ABI_VERSION; }

void* suspsim_plugin_create(const suspsim_plugin_param* params, int num_params,
                            const suspsim_plugin_model* nominal, char* error, int error_size) {
  skyhook law = {4000.0, 4000.0, 0.0, 0.0, nominal->cg_to_front_axle_m, nominal->cg_to_rear_axle_m};
  for (int i = 0; i < num_params; ++i) {
    double* slot = NULL;
    if (strcmp(params[i].key, "sky_front_Ns_per_m") == 0) slot = &law.sky_front;
    if (strcmp(params[i].key, "sky_rear_Ns_per_m") == 0) slot = &law.sky_rear;
    if (strcmp(params[i].key, "ground_front_Ns_per_m") == 0) slot = &law.ground_front;
    if (strcmp(params[i].key, "ground_rear_Ns_per_m") == 0) slot = &law.ground_rear;
    if (slot == NULL) {
      snprintf(error, (size_t)error_size,
               "unknown parameter '%s'; allowed: sky_front_Ns_per_m, sky_rear_Ns_per_m, "
               "ground_front_Ns_per_m, ground_rear_Ns_per_m",
               params[i].key);
      return NULL;
    }
    if (!(params[i].value >= 0.0)) {
      snprintf(error, (size_t)error_size, "%s = %g: must be >= 0", params[i].key, params[i].value);
      return NULL;
    }
    *slot = params[i].value;
  }
  skyhook* self = malloc(sizeof *self);
  if (self == NULL) {
    snprintf(error, (size_t)error_size, "out of memory");
    return NULL;
  }
  *self = law;
  return self;
}

int suspsim_plugin_step(void* self, double t_s, const double state[8],
                        const suspsim_plugin_road* road, double forces_N[2], char* error,
                        int error_size) {
  const skyhook* law = (const skyhook*)self;
  (void)t_s;
  (void)road;
  (void)error;
  (void)error_size;
  const double v_front = state[1] - law->c_m * state[3];
  const double v_rear = state[1] + law->d_m * state[3];
  forces_N[0] = -law->sky_front * v_front + law->ground_front * state[5];
  forces_N[1] = -law->sky_rear * v_rear + law->ground_rear * state[7];
  return 0;
}

void suspsim_plugin_reset(void* self) { (void)self; /* no memory */ }

void suspsim_plugin_destroy(void* self) { free(self); }
