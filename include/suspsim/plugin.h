#ifndef SUSPSIM_PLUGIN_H_
#define SUSPSIM_PLUGIN_H_
/* @file plugin.h
 * A controller of your own as a shared library that suspsim loads (dlopen) when a scenario says
 *
 *   [controller]
 *   kind = "plugin"
 *   [controller.plugin]
 *   path = "libmy_law.so"            (relative to the scenario file's folder)
 *   [controller.plugin.params]
 *   gain_Ns_per_m = 4000.0           (any numbers, handed to create by name)
 *
 * This header is all a plugin needs: it depends on nothing else of suspsim, and the library
 * links nothing of suspsim. It exports the five functions below with C linkage.
 *
 * Calls (docs/baselines.md shows a whole plugin):
 *   suspsim_plugin_abi_version()  first, once per load: must return SUSPSIM_PLUGIN_ABI_VERSION
 *                                 of the header the plugin was built with, or suspsim refuses it.
 *   suspsim_plugin_create(...)    once per run (a sweep creates one instance per run, on the
 *                                 run's thread): the parameters of the scenario file and the
 *                                 NOMINAL model. Returns the instance, or NULL with a message
 *                                 written to `error` (at most error_size bytes, terminated).
 *   suspsim_plugin_step(...)      at each control instant t_k (simulation.control_period_s > 0):
 *                                 the measured or estimated state and the road input, to the
 *                                 front and rear actuator forces. With control_period_s = 0
 *                                 (continuous-time control, as in the paper's scenario) it is
 *                                 called at every stage of every trial step of the integrator,
 *                                 times not monotone: then it must be a pure function of its
 *                                 arguments (a law without memory, such as skyhook).
 *                                 Returns 0, or non-zero with a message in `error`.
 *   suspsim_plugin_reset(self)    back to the state right after create (Python's reset()).
 *   suspsim_plugin_destroy(self)  once per instance.
 * A non-finite force is an error too. Every error stops the run with status controller_error,
 * the plugin's path, the time and the message.
 *
 * Units are SI. The state is x1..x8 of the paper: z_s m, z_s_dot m/s, psi rad (positive lowers
 * the front), psi_dot rad/s, z_uf m, z_uf_dot m/s, z_ur m, z_ur_dot m/s, about the static
 * equilibrium. Forces: positive pushes the body up and the wheel down. The road input: heights
 * (m) and vertical velocities (m/s) under the front and rear tires.
 */

#ifdef __cplusplus
extern "C" {
#endif
/* NOLINTBEGIN(modernize-use-using): a C header has typedef, not using */

#define SUSPSIM_PLUGIN_ABI_VERSION 1

/* One entry of [controller.plugin.params]. `key` is valid during create only. */
typedef struct suspsim_plugin_param {
  const char* key;
  double value;
} suspsim_plugin_param;

/* The nominal model the controller may be built from (the scenario's plant.nominal). */
typedef struct suspsim_plugin_model {
  double sprung_mass_kg;
  double pitch_inertia_kg_m2;
  double unsprung_mass_front_kg;
  double unsprung_mass_rear_kg;
  double spring_front_N_per_m;
  double spring_rear_N_per_m;
  double damper_front_Ns_per_m;
  double damper_rear_Ns_per_m;
  double tire_stiffness_front_N_per_m;
  double tire_stiffness_rear_N_per_m;
  double tire_damping_front_Ns_per_m;
  double tire_damping_rear_Ns_per_m;
  double cg_to_front_axle_m;
  double cg_to_rear_axle_m;
  double stroke_limit_m;
  double gravity_m_per_s2;
} suspsim_plugin_model;

typedef struct suspsim_plugin_road {
  double z_front_m;
  double z_rear_m;
  double zdot_front_m_per_s;
  double zdot_rear_m_per_s;
} suspsim_plugin_road;

int suspsim_plugin_abi_version(void);
void* suspsim_plugin_create(const suspsim_plugin_param* params, int num_params,
                            const suspsim_plugin_model* nominal, char* error, int error_size);
int suspsim_plugin_step(void* self, double t_s, const double state[8],
                        const suspsim_plugin_road* road, double forces_N[2], char* error,
                        int error_size);
void suspsim_plugin_reset(void* self);
void suspsim_plugin_destroy(void* self);

/* NOLINTEND(modernize-use-using) */
#ifdef __cplusplus
}
#endif

#endif /* SUSPSIM_PLUGIN_H_ */
