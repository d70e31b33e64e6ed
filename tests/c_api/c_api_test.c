/* Tests of the C interface (controller_c.h, plant_c.h), compiled as C99. Exit 0 when every
 * check passes; each failure prints its line. Argument: the source folder (for scenarios/). */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "suspsim/controller_c.h"
#include "suspsim/plant_c.h"

static int g_failures = 0;
#define CHECK(cond)                                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++g_failures;                                                   \
    }                                                                 \
  } while (0)

static void TestErrors(const char* source_dir) {
  suspsim_controller* c = (suspsim_controller*)1;
  char path[1024];
  double x[8] = {0}, f[2];
  CHECK(suspsim_controller_create_from_scenario("no-such-scenario", &c) != SUSPSIM_OK);
  CHECK(c == NULL);
  CHECK(strlen(suspsim_last_error()) > 0);
  snprintf(path, sizeof path, "%s/tests/scenarios_bad/bad_road_type.toml", source_dir);
  /* a broken file: the message is the loader's one line, FILE:LINE: key: ... */
  if (suspsim_controller_create_from_scenario(path, &c) == SUSPSIM_ERROR_SCENARIO) {
    CHECK(strstr(suspsim_last_error(), "road.type") != NULL);
  }
  CHECK(suspsim_controller_create(NULL, NULL, &c) == SUSPSIM_ERROR_NULL_ARGUMENT);
  CHECK(suspsim_controller_step(NULL, 0.0, x, f) == SUSPSIM_ERROR_NULL_ARGUMENT);
  CHECK(strcmp(suspsim_status_name(SUSPSIM_ERROR_SCENARIO), "scenario") == 0);
  suspsim_controller_destroy(NULL);
  suspsim_plant_destroy(NULL);
}

static void TestBadGains(void) {
  suspsim_controller_config config;
  suspsim_half_car_params nominal;
  suspsim_controller* c = NULL;
  suspsim_controller_config_default(&config);
  suspsim_half_car_params_default(&nominal);
  config.kind = SUSPSIM_CONTROLLER_BACK_PPF;
  config.back_ppf.k1_per_s = -1.0;
  CHECK(suspsim_controller_create(&config, &nominal, &c) == SUSPSIM_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(suspsim_last_error(), "k1") != NULL);
  config.back_ppf.k1_per_s = 40.0;
  nominal.sprung_mass_kg = 0.0;
  CHECK(suspsim_controller_create(&config, &nominal, &c) == SUSPSIM_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(suspsim_last_error(), "sprung_mass_kg") != NULL);
  config.kind = (suspsim_controller_kind)42;
  suspsim_half_car_params_default(&nominal);
  CHECK(suspsim_controller_create(&config, &nominal, &c) == SUSPSIM_ERROR_INVALID_ARGUMENT);
}

/* The paper scenario's controller built from the scenario and from the default structs (the
 * paper's values) gives the same forces; reset repeats a run exactly; time must not go back. */
static void TestStepResetAndGains(void) {
  suspsim_controller_config config;
  suspsim_half_car_params nominal;
  suspsim_controller *a = NULL, *b = NULL;
  double x[8] = {0.01, 0.0, 0.002, 0.0, 0.0, 0.0, 0.0, 0.0}, fa[2], fb[2], first[2], s[10];
  double nan_state[8] = {0};
  int k;
  CHECK(suspsim_controller_create_from_scenario("paper", &a) == SUSPSIM_OK);
  CHECK(strcmp(suspsim_controller_name(a), "afppf") == 0);
  CHECK(suspsim_controller_num_states(a) == 10);
  suspsim_controller_config_default(&config);
  suspsim_half_car_params_default(&nominal);
  config.kind = SUSPSIM_CONTROLLER_AFPPF;
  CHECK(suspsim_controller_create(&config, &nominal, &b) == SUSPSIM_OK);
  for (k = 0; k < 100; ++k) {
    const double t = 1e-3 * k;
    x[1] = 0.1 * sin(10.0 * t);
    CHECK(suspsim_controller_step(a, t, x, fa) == SUSPSIM_OK);
    CHECK(suspsim_controller_step(b, t, x, fb) == SUSPSIM_OK);
    CHECK(fa[0] == fb[0] && fa[1] == fb[1]);
    if (k == 0) memcpy(first, fa, sizeof first);
  }
  CHECK(suspsim_controller_get_state(a, s, 10) == SUSPSIM_OK);
  CHECK(fabs(s[0]) + fabs(s[5]) > 0.0); /* the adaptive weights moved */
  CHECK(suspsim_controller_step(a, 0.05, x, fa) == SUSPSIM_ERROR_INVALID_ARGUMENT);
  nan_state[0] = NAN;
  CHECK(suspsim_controller_step(a, 1.0, nan_state, fa) == SUSPSIM_ERROR_NON_FINITE);
  CHECK(suspsim_controller_reset(a) == SUSPSIM_OK);
  x[1] = 0.0;
  CHECK(suspsim_controller_step(a, 0.0, x, fa) == SUSPSIM_OK);
  CHECK(fa[0] == first[0] && fa[1] == first[1]);
  suspsim_controller_destroy(a);
  suspsim_controller_destroy(b);
}

static void TestPlant(void) {
  suspsim_plant* p = NULL;
  suspsim_plant_timing timing;
  double x0[8], dx[8], zero[2] = {0.0, 0.0};
  CHECK(suspsim_plant_create_from_scenario("paper", &p) == SUSPSIM_OK);
  CHECK(suspsim_plant_get_timing(p, &timing) == SUSPSIM_OK);
  CHECK(timing.duration_s == 15.0);
  CHECK(suspsim_plant_initial_state(p, x0) == SUSPSIM_OK);
  CHECK(suspsim_plant_derivatives(p, 0.0, 0.0, x0, zero, dx) == SUSPSIM_OK);
  CHECK(dx[0] == x0[1]); /* z_s_dot */
  CHECK(suspsim_plant_derivatives(p, 0.0, 0.0, NULL, zero, dx) == SUSPSIM_ERROR_NULL_ARGUMENT);
  suspsim_plant_destroy(p);
}

int main(int argc, char** argv) {
  TestErrors(argc > 1 ? argv[1] : ".");
  TestBadGains();
  TestStepResetAndGains();
  TestPlant();
  if (g_failures == 0) printf("c_api_test: all checks passed\n");
  return g_failures == 0 ? 0 : 1;
}
