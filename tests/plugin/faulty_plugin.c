/* Plugins that fail in each way suspsim must report (tests/unit/plugin_test.cc), one library
 * per FAULT:
 *   1 wrong ABI version      2 no suspsim_plugin_reset   3 create refuses its parameters
 *   4 step returns an error from t = 0.5 s                5 step returns NaN from t = 0.5 s
 *   6 a law with memory: counts its steps and commands -count N (checks one instance per run,
 *     reset, and how often it is called)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "suspsim/plugin.h"

#ifndef FAULT
#error "define FAULT"
#endif

typedef struct counter {
  double steps;
} counter;

int suspsim_plugin_abi_version(void) {
  return FAULT == 1 ? SUSPSIM_PLUGIN_ABI_VERSION + 98 : SUSPSIM_PLUGIN_ABI_VERSION;
}

void* suspsim_plugin_create(const suspsim_plugin_param* params, int num_params,
                            const suspsim_plugin_model* nominal, char* error, int error_size) {
  (void)nominal;
  if (FAULT == 3) {
    snprintf(error, (size_t)error_size, "gain_Ns_per_m missing (given %d parameters%s%s)",
             num_params, num_params > 0 ? ", the first " : "", num_params > 0 ? params[0].key : "");
    return NULL;
  }
  counter* self = calloc(1, sizeof *self);
  return self;
}

int suspsim_plugin_step(void* self, double t_s, const double state[8],
                        const suspsim_plugin_road* road, double forces_N[2], char* error,
                        int error_size) {
  counter* c = (counter*)self;
  (void)state;
  (void)road;
  c->steps += 1.0;
  forces_N[0] = -c->steps;
  forces_N[1] = 0.0;
  if (FAULT == 4 && t_s >= 0.5) {
    snprintf(error, (size_t)error_size, "the law diverged (step %.0f)", c->steps);
    return 7;
  }
  if (FAULT == 5 && t_s >= 0.5) forces_N[1] = NAN;
  return 0;
}

#if FAULT != 2
void suspsim_plugin_reset(void* self) { ((counter*)self)->steps = 0.0; }
#endif

void suspsim_plugin_destroy(void* self) { free(self); }
