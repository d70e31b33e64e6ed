/* Tests of the C interface (controller_c.h, plant_c.h), compiled as C99. Exit 0 when every
 * check passes; each failure prints its line. Argument: the source folder (for scenarios/). */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "suspsim/controller_c.h"
#include "suspsim/plant_c.h"

static int g_failures = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++g_failures;                                                            \
    }                                                                          \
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

/* The laws that read the road (lqr): suspsim_controller_step refuses them, and
 * suspsim_controller_step_with_road gives the road-relative law. The LQ law acts on
 * deflections: lifting the body, both wheels and the road by the same height changes no
 * deflection, so the force stays that of the equilibrium (zero); with a road of zeros instead,
 * the tires would seem compressed by that height and the force would not be zero. */
static void TestRoad(void) {
  const char* path = "c_api_test_lqr.toml";
  FILE* file = fopen(path, "w");
  CHECK(file != NULL);
  if (file == NULL) return;
  fputs("name = \"lqr\"\n[road]\ntype = \"flat\"\n[controller]\nkind = \"lqr\"\n", file);
  fclose(file);
  suspsim_controller* lqr = NULL;
  CHECK(suspsim_controller_create_from_scenario(path, &lqr) == SUSPSIM_OK);
  remove(path);
  if (lqr == NULL) return;
  CHECK(strcmp(suspsim_controller_name(lqr), "lqr") == 0);
  CHECK(suspsim_controller_reads_road(lqr) == 1);
  CHECK(suspsim_controller_reads_road(NULL) == -1);
  const double h = 0.05; /* m */
  double x[SUSPSIM_NUM_STATES] = {h, 0.0, 0.0, 0.0, h, 0.0, h, 0.0};
  double f[2] = {-1.0, -1.0};
  CHECK(suspsim_controller_step(lqr, 0.0, x, f) == SUSPSIM_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(suspsim_last_error(), "suspsim_controller_step_with_road") != NULL);
  CHECK(f[0] == -1.0 && f[1] == -1.0); /* untouched */
  const double lifted[4] = {h, h, 0.0, 0.0};
  CHECK(suspsim_controller_step_with_road(lqr, 0.0, x, lifted, f) == SUSPSIM_OK);
  CHECK(fabs(f[0]) < 1e-9 && fabs(f[1]) < 1e-9);
  const double flat[4] = {0.0, 0.0, 0.0, 0.0};
  CHECK(suspsim_controller_step_with_road(lqr, 0.001, x, flat, f) == SUSPSIM_OK);
  CHECK(fabs(f[0]) > 1.0 && fabs(f[1]) > 1.0);
  const double bad[4] = {0.0, NAN, 0.0, 0.0};
  CHECK(suspsim_controller_step_with_road(lqr, 0.002, x, bad, f) == SUSPSIM_ERROR_NON_FINITE);
  CHECK(suspsim_controller_step_with_road(lqr, 0.002, x, NULL, f) == SUSPSIM_ERROR_NULL_ARGUMENT);
  suspsim_controller_destroy(lqr);

  suspsim_controller* paper = NULL; /* afppf: the state alone; the road is ignored */
  CHECK(suspsim_controller_create_from_scenario("paper", &paper) == SUSPSIM_OK);
  CHECK(suspsim_controller_reads_road(paper) == 0);
  double g[2] = {0.0, 0.0};
  CHECK(suspsim_controller_step(paper, 0.0, x, f) == SUSPSIM_OK);
  CHECK(suspsim_controller_reset(paper) == SUSPSIM_OK);
  CHECK(suspsim_controller_step_with_road(paper, 0.0, x, lifted, g) == SUSPSIM_OK);
  CHECK(f[0] == g[0] && f[1] == g[1]);
  suspsim_controller_destroy(paper);
}

int main(int argc, char** argv) {
  TestErrors(argc > 1 ? argv[1] : ".");
  TestBadGains();
  TestStepResetAndGains();
  TestPlant();
  TestRoad();
  if (g_failures == 0) printf("c_api_test: all checks passed\n");
  return g_failures == 0 ? 0 : 1;
}
