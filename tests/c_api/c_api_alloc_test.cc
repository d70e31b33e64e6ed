// The C interface's promise "no allocation after creation": a counting operator new around
// 2000 steps (and a reset) of every controller, built from the paper scenario.
#include <cstdio>
#include <cstdlib>
#include <new>

#include "suspsim/controller_c.h"
#include "suspsim/plant_c.h"

namespace {
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

int main() {
  int failures = 0;
  for (int kind = SUSPSIM_CONTROLLER_PASSIVE; kind <= SUSPSIM_CONTROLLER_AFPPF_FTC; ++kind) {
    suspsim_controller_config config;
    suspsim_half_car_params nominal;
    suspsim_controller_config_default(&config);
    suspsim_half_car_params_default(&nominal);
    config.kind = static_cast<suspsim_controller_kind>(kind);
    suspsim_controller* c = nullptr;
    suspsim_plant* p = nullptr;
    if (suspsim_controller_create(&config, &nominal, &c) != SUSPSIM_OK ||
        suspsim_plant_create_from_scenario("paper", &p) != SUSPSIM_OK) {
      std::fprintf(stderr, "create failed: %s\n", suspsim_last_error());
      return 2;
    }
    double x[SUSPSIM_NUM_STATES] = {0.01, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0};
    double f[2], dx[SUSPSIM_NUM_STATES];
    const long before = g_allocations;
    for (int k = 0; k < 2000; ++k) {
      const double t = 1e-3 * k;
      suspsim_controller_step(c, t, x, f);
      suspsim_plant_derivatives(p, t, t, x, f, dx);
      for (int i = 0; i < SUSPSIM_NUM_STATES; ++i) x[i] += 1e-3 * dx[i];
    }
    suspsim_controller_reset(c);
    suspsim_controller_step(c, 0.0, x, f);
    const long used = g_allocations - before;
    std::printf("%-14s %ld allocations in 2001 steps\n", suspsim_controller_name(c), used);
    failures += used != 0;
    suspsim_controller_destroy(c);
    suspsim_plant_destroy(p);
  }
  return failures == 0 ? 0 : 1;
}
