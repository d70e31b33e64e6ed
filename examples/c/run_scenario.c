/* run_scenario: closes the loop of a shipped scenario in C, with the controller core of
 * controller_c.h and the plant of plant_c.h, in its own fixed-step loop:
 *
 *   every control period T:  forces = suspsim_controller_step(t_k, x(t_k))   (held for T)
 *                            x(t_k + T) = RK4 substeps of the plant with the held forces
 *
 * which is the simulator's sampled-data mode (simulation.control_period_s = T). Writes
 * t_s, the 8 states and the virtual command Fv_cmd_N, Fpsi_cmd_Nm at every log period, with
 * the column names of `suspsim run`'s trajectory.csv.
 *
 *   run_scenario SCENARIO OUT.csv [CONTROL_PERIOD_S]
 *
 * CONTROL_PERIOD_S defaults to the scenario's simulation.control_period_s, or 1e-3 s when that
 * is 0 (continuous). The log period must be a multiple of it. Exit codes: 0 ok, 1 usage,
 * 2 the scenario or the C interface failed, 4 the output could not be written. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suspsim/controller_c.h"
#include "suspsim/plant_c.h"

enum { kExitOk = 0, kExitUsage = 1, kExitFailed = 2, kExitCannotWrite = 4 };

static int Report(const char* what, suspsim_status status) {
  fprintf(stderr, "run_scenario: %s: %s: %s\n", what, suspsim_status_name(status),
          suspsim_last_error());
  return kExitFailed;
}

/* One RK4 step of the plant over [t, t + h] with the forces held and the fault regime of
 * fault_t_s. forces == NULL: no actuator. */
static suspsim_status Rk4Step(const suspsim_plant* plant, double t, double h, double fault_t_s,
                              const double* forces, double x[SUSPSIM_NUM_STATES]) {
  double k1[SUSPSIM_NUM_STATES], k2[SUSPSIM_NUM_STATES], k3[SUSPSIM_NUM_STATES],
      k4[SUSPSIM_NUM_STATES], xt[SUSPSIM_NUM_STATES];
  suspsim_status s;
  int i;
  if ((s = suspsim_plant_derivatives(plant, t, fault_t_s, x, forces, k1)) != SUSPSIM_OK) return s;
  for (i = 0; i < SUSPSIM_NUM_STATES; ++i) xt[i] = x[i] + 0.5 * h * k1[i];
  if ((s = suspsim_plant_derivatives(plant, t + 0.5 * h, fault_t_s, xt, forces, k2)) != SUSPSIM_OK)
    return s;
  for (i = 0; i < SUSPSIM_NUM_STATES; ++i) xt[i] = x[i] + 0.5 * h * k2[i];
  if ((s = suspsim_plant_derivatives(plant, t + 0.5 * h, fault_t_s, xt, forces, k3)) != SUSPSIM_OK)
    return s;
  for (i = 0; i < SUSPSIM_NUM_STATES; ++i) xt[i] = x[i] + h * k3[i];
  if ((s = suspsim_plant_derivatives(plant, t + h, fault_t_s, xt, forces, k4)) != SUSPSIM_OK)
    return s;
  for (i = 0; i < SUSPSIM_NUM_STATES; ++i) {
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return SUSPSIM_OK;
}

static void WriteRow(FILE* out, double t, const double x[SUSPSIM_NUM_STATES],
                     const double command[2]) {
  int i;
  fprintf(out, "%.10g", t);
  for (i = 0; i < SUSPSIM_NUM_STATES; ++i) fprintf(out, ",%.10g", x[i]);
  fprintf(out, ",%.10g,%.10g\n", command[0], command[1]);
}

int main(int argc, char** argv) {
  suspsim_controller* controller = NULL;
  suspsim_plant* plant = NULL;
  suspsim_plant_timing timing;
  suspsim_status s;
  double x[SUSPSIM_NUM_STATES], forces[2] = {0.0, 0.0}, command[2] = {0.0, 0.0};
  double period_s, h;
  long k, num_periods, log_every, num_substeps, i;
  int passive, code = kExitOk;
  FILE* out;

  if (argc < 3 || argc > 4) {
    fprintf(stderr, "usage: run_scenario SCENARIO OUT.csv [CONTROL_PERIOD_S]\n");
    return kExitUsage;
  }
  if ((s = suspsim_plant_create_from_scenario(argv[1], &plant)) != SUSPSIM_OK) {
    return Report("plant", s);
  }
  if ((s = suspsim_controller_create_from_scenario(argv[1], &controller)) != SUSPSIM_OK) {
    suspsim_plant_destroy(plant);
    return Report("controller", s);
  }
  suspsim_plant_get_timing(plant, &timing);
  suspsim_plant_initial_state(plant, x);
  period_s = argc == 4 ? atof(argv[3]) : timing.control_period_s > 0.0 ? timing.control_period_s
                                                                      : 1e-3;
  log_every = lround(timing.log_period_s / period_s);
  if (!(period_s > 0.0) || log_every < 1 ||
      fabs((double)log_every * period_s - timing.log_period_s) > 1e-9 * timing.log_period_s) {
    fprintf(stderr, "run_scenario: control period %g s: must be > 0 and divide the log period %g s\n",
            period_s, timing.log_period_s);
    suspsim_controller_destroy(controller);
    suspsim_plant_destroy(plant);
    return kExitUsage;
  }
  num_periods = (long)ceil(timing.duration_s / period_s - 1e-9);
  num_substeps = (long)ceil(period_s / timing.fixed_step_s - 1e-9);
  if (num_substeps < 1) num_substeps = 1;
  passive = strcmp(suspsim_controller_name(controller), "passive") == 0;

  out = fopen(argv[2], "w");
  if (out == NULL) {
    fprintf(stderr, "run_scenario: %s: cannot open for writing\n", argv[2]);
    suspsim_controller_destroy(controller);
    suspsim_plant_destroy(plant);
    return kExitCannotWrite;
  }
  fprintf(out, "t_s,z_s_m,z_s_dot_m_per_s,psi_rad,psi_dot_rad_per_s,z_uf_m,z_uf_dot_m_per_s,"
               "z_ur_m,z_ur_dot_m_per_s,Fv_cmd_N,Fpsi_cmd_Nm\n");
  for (k = 0; k < num_periods && code == kExitOk; ++k) {
    const double t = (double)k * period_s;
    const double t_next = k + 1 < num_periods ? (double)(k + 1) * period_s : timing.duration_s;
    if ((s = suspsim_controller_step(controller, t, x, forces)) != SUSPSIM_OK) {
      code = Report("controller step", s);
      break;
    }
    suspsim_controller_last_command(controller, command);
    if (k % log_every == 0) WriteRow(out, t, x, command);
    h = (t_next - t) / (double)num_substeps;
    for (i = 0; i < num_substeps; ++i) {
      s = Rk4Step(plant, t + (double)i * h, h, 0.5 * (t + t_next), passive ? NULL : forces, x);
      if (s != SUSPSIM_OK) {
        code = Report("plant", s);
        break;
      }
    }
  }
  /* the sample at the horizon, with the command held from the last period */
  if (code == kExitOk && num_periods % log_every == 0) WriteRow(out, timing.duration_s, x, command);
  if (fclose(out) != 0 && code == kExitOk) code = kExitCannotWrite;
  suspsim_controller_destroy(controller);
  suspsim_plant_destroy(plant);
  return code;
}
