#ifndef SUSPSIM_PLANT_C_H_
#define SUSPSIM_PLANT_C_H_
/* @file plant_c.h
 * The true plant of a scenario as a plain C right-hand side, so that a C host (examples/c)
 * can close the loop around the controller of controller_c.h in its own integration loop.
 * Same status codes and suspsim_last_error() as controller_c.h.
 *
 * What it models: the half-car with the TRUE parameters and moment arms, the road, every fault
 * window (virtual channels and physical actuators) and actuator force saturation. Not
 * modelled (create fails with SUSPSIM_ERROR_UNSUPPORTED): actuator dynamics (a lag or a servo),
 * sensor noise, delay or resolution, tire lift-off and end stops, and a computation delay (the
 * host loop owns the timing of its commands).
 */

#include "suspsim/controller_c.h"

#ifdef __cplusplus
extern "C" {
#endif
/* NOLINTBEGIN(modernize-use-using): a C header has typedef, not using */

typedef struct suspsim_plant suspsim_plant;

/* The plant of a scenario (built-in name or .toml file). On failure *out is NULL. */
suspsim_status suspsim_plant_create_from_scenario(const char* name_or_file, suspsim_plant** out);
void suspsim_plant_destroy(suspsim_plant* plant);

/* The scenario's simulation settings that a host loop needs. */
typedef struct suspsim_plant_timing {
  double duration_s;
  double log_period_s;
  double control_period_s; /* 0 in the scenario means continuous-time control */
  double fixed_step_s;     /* the RK4 step of the scenario */
} suspsim_plant_timing;
suspsim_status suspsim_plant_get_timing(const suspsim_plant* plant, suspsim_plant_timing* out);
suspsim_status suspsim_plant_initial_state(const suspsim_plant* plant,
                                           double x0[SUSPSIM_NUM_STATES]);

/* dx/dt of the plant state at time t_s for the commanded actuator forces F_uf, F_ur (N) as
 * suspsim_controller_step returns them. The faults in force are those at fault_t_s: pass t_s,
 * or, as the simulator does, the midpoint of the current integration step, so that a stage
 * landing exactly on a fault-window edge sees the step's regime. Never allocates. */
suspsim_status suspsim_plant_derivatives(const suspsim_plant* plant, double t_s, double fault_t_s,
                                         const double x[SUSPSIM_NUM_STATES],
                                         const double wheel_forces_N[2],
                                         double dx_out[SUSPSIM_NUM_STATES]);

/* NOLINTEND(modernize-use-using) */

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SUSPSIM_PLANT_C_H_ */
