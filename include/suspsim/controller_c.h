#ifndef SUSPSIM_CONTROLLER_C_H_
#define SUSPSIM_CONTROLLER_C_H_
/* @file controller_c.h
 * The embeddable controller core: a plain C interface to suspsim's controllers, for an
 * electronic control unit, a Simulink S-function or any C host (docs/c_api.md).
 *
 *   suspsim_controller* c = NULL;
 *   if (suspsim_controller_create_from_scenario("scenarios/bump.toml", &c) != SUSPSIM_OK)
 *     fprintf(stderr, "%s\n", suspsim_last_error());
 *   double forces_N[2];
 *   suspsim_controller_step(c, t_s, x, forces_N);   (every control period)
 *   suspsim_controller_destroy(c);
 *
 * Contract: every function catches everything (no exception crosses this interface); only
 * the create functions allocate; step and reset never allocate; a step takes time in proportion
 * to the hold interval before it (one Runge-Kutta sub-step per 0.1 ms, see below).
 * Functions return a suspsim_status; on failure suspsim_last_error() gives a one-line message
 * (the one `suspsim run` would print for the same scenario problem).
 *
 * Sampled-data semantics (identical to the simulator with simulation.control_period_s > 0):
 * a step at t_k computes the command from (t_k, x(t_k)) and the controller's internal state
 * (adaptive weights, observers); the host holds the command until the next step; at the next
 * step, at t_{k+1}, the internal state is first advanced over t_{k+1} - t_k along its own ODE,
 * driven by the held measurement (t_k, x(t_k)): classical Runge-Kutta in sub-steps of at most
 * 0.1 ms (the simulator integrates the same ODE with the plant). Steps need not be periodic,
 * but time must not go backwards. State layout (x1..x8 of the paper, SI units): z_s m,
 * z_s_dot m/s, psi rad (positive lowers the front), psi_dot rad/s, z_uf m, z_uf_dot m/s,
 * z_ur m, z_ur_dot m/s.
 */

#ifdef __cplusplus
extern "C" {
#endif
/* NOLINTBEGIN(modernize-use-using): a C header has typedef, not using */

/* ---- status and errors ------------------------------------------------------------------ */

typedef enum suspsim_status {
  SUSPSIM_OK = 0,
  SUSPSIM_ERROR_NULL_ARGUMENT = 1,    /* a required pointer was NULL */
  SUSPSIM_ERROR_INVALID_ARGUMENT = 2, /* bad gains, parameters or kind; time went backwards */
  SUSPSIM_ERROR_SCENARIO = 3,         /* the scenario file cannot be read or is invalid */
  SUSPSIM_ERROR_NON_FINITE = 4,       /* a NaN or Inf input, or a non-finite result */
  SUSPSIM_ERROR_UNSUPPORTED = 5,      /* plant: a feature this interface does not model */
  SUSPSIM_ERROR_INTERNAL = 6          /* out of memory or an unexpected failure */
} suspsim_status;

/* The message of the last failing call on this thread ("" when none failed). Valid until
 * the next failing call on the same thread. */
const char* suspsim_last_error(void);
/* "ok", "null_argument", ... ; "unknown" for a value outside the enum. */
const char* suspsim_status_name(suspsim_status status);

/* ---- parameters (mirror the C++ aggregates; the _default functions fill the paper's values) */

#define SUSPSIM_NUM_STATES 8

/* Physical parameters, as suspsim::HalfCarParams (half_car.h). */
typedef struct suspsim_half_car_params {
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
} suspsim_half_car_params;

/* Performance envelope -beta_lower delta(t) < e < beta_upper delta(t),
 * delta(t) = (delta_0 - delta_inf) exp(-rate t) + delta_inf (m for heave, rad for pitch). */
typedef struct suspsim_envelope {
  double delta_0;
  double delta_inf;
  double rate_per_s;
  double beta_lower;
  double beta_upper;
  double eta_clamp_fraction;
  double eta_knee_fraction; /* 0: eta clamped; in (0, 1): saturated smoothly from this fraction */
} suspsim_envelope;

typedef enum suspsim_controller_kind {
  SUSPSIM_CONTROLLER_PASSIVE = 0,
  SUSPSIM_CONTROLLER_BACKSTEPPING = 1,
  SUSPSIM_CONTROLLER_BACK_PPF = 2,
  SUSPSIM_CONTROLLER_AFPPF_PRINTED = 3,
  SUSPSIM_CONTROLLER_AFPPF = 4,
  SUSPSIM_CONTROLLER_AFPPF_FTC = 5
} suspsim_controller_kind;

typedef struct suspsim_backstepping_gains {
  double k1_per_s;
  double k2_per_s;
} suspsim_backstepping_gains;

typedef struct suspsim_back_ppf_gains {
  double k1_per_s;
  double k2_per_s;
  suspsim_envelope heave;
  suspsim_envelope pitch;
} suspsim_back_ppf_gains;

/* afppf and afppf-printed (controllers/adaptive_fuzzy_ppf.h). */
typedef struct suspsim_afppf_gains {
  double k1;
  double k2;
  double kappa1_per_s;
  double kappa2_per_s;
  double zeta_v;
  double rho_v;
  double zeta_psi;
  double rho_psi;
  suspsim_envelope heave;
  suspsim_envelope pitch;
} suspsim_afppf_gains;

/* afppf-ftc (controllers/afppf_ftc.h; the meaning and unit of each field are there). */
typedef struct suspsim_afppf_ftc_gains {
  double k1_per_s;
  double k2_per_s;
  double barrier_rate_heave_per_s;
  double barrier_rate_pitch_per_s;
  double observer_bandwidth_per_s;
  double fuzzy_rate_heave_per_s2;
  double fuzzy_rate_pitch_per_s2;
  double fuzzy_leakage_per_s;
  double fuzzy_rate_scale_per_s;
  double mu_rate_heave;
  double mu_rate_pitch;
  double bias_rate_heave;
  double bias_rate_pitch;
  double mu_min;
  double actuator_bandwidth_Hz;
  double actuator_max_force_N;
  double command_lead_s;
  double lead_filter_per_s;
  double position_filter_per_s;
  double auxiliary_gain;
  suspsim_envelope heave;
  suspsim_envelope pitch;
} suspsim_afppf_ftc_gains;

/* Which controller, and every controller's gains (only those of `kind` are used). */
typedef struct suspsim_controller_config {
  suspsim_controller_kind kind;
  suspsim_backstepping_gains backstepping;
  suspsim_back_ppf_gains back_ppf;
  suspsim_afppf_gains afppf;
  suspsim_afppf_ftc_gains afppf_ftc;
} suspsim_controller_config;

/* The paper's nominal parameters (Table 1). Does nothing for NULL. */
void suspsim_half_car_params_default(suspsim_half_car_params* params);
/* Table 2 gains for every controller, kind = passive. Does nothing for NULL. */
void suspsim_controller_config_default(suspsim_controller_config* config);

/* ---- the controller --------------------------------------------------------------------- */

typedef struct suspsim_controller suspsim_controller;

/* A controller designed with `nominal` parameters. On failure *out is NULL. */
suspsim_status suspsim_controller_create(const suspsim_controller_config* config,
                                         const suspsim_half_car_params* nominal,
                                         suspsim_controller** out);
/* The controller of a scenario: a built-in name ("paper") or a .toml file; its
 * [controller] table and its [plant.nominal] parameters. On failure *out is NULL. */
suspsim_status suspsim_controller_create_from_scenario(const char* name_or_file,
                                                       suspsim_controller** out);
/* One control instant (see the sampled-data semantics above): writes the front and rear
 * actuator forces F_uf, F_ur (N, positive pushes the body up; eq. 42 with the nominal axle
 * distances) to forces_out. On failure nothing changes and forces_out is untouched. */
suspsim_status suspsim_controller_step(suspsim_controller* controller, double t_s,
                                       const double state[SUSPSIM_NUM_STATES],
                                       double forces_out[2]);
/* As suspsim_controller_step, with the road under the wheels: road[4] = z_front (m),
 * z_rear (m), zdot_front (m/s), zdot_rear (m/s), the heights the tires stand on (positive up,
 * from the road's zero). The laws that read it (suspsim_controller_reads_road: lqr, for the
 * tire deflection, and a plugin) must be stepped with this function; the others ignore it. */
suspsim_status suspsim_controller_step_with_road(suspsim_controller* controller, double t_s,
                                                 const double state[SUSPSIM_NUM_STATES],
                                                 const double road[4], double forces_out[2]);
/* 1 when the controller reads the road input, 0 when it does not, -1 for NULL. For a
 * controller that reads it, suspsim_controller_step fails (SUSPSIM_ERROR_INVALID_ARGUMENT)
 * instead of computing with a road of zeros. */
int suspsim_controller_reads_road(const suspsim_controller* controller);
/* The virtual command of the last step, F_v* (N) and F_psi* (N m) (zeros before the first). */
suspsim_status suspsim_controller_last_command(const suspsim_controller* controller,
                                               double virtual_out[2]);
/* Back to the state right after creation (initial internal state, no step taken). */
suspsim_status suspsim_controller_reset(suspsim_controller* controller);
/* Number of internal states (0 for the non-adaptive controllers); -1 for NULL. */
int suspsim_controller_num_states(const suspsim_controller* controller);
/* Copies min(capacity, num_states) internal states into out. */
suspsim_status suspsim_controller_get_state(const suspsim_controller* controller, double* out,
                                            int capacity);
/* The controller's CLI name ("back-ppf"); "" for NULL. */
const char* suspsim_controller_name(const suspsim_controller* controller);
/* Frees the controller; NULL is allowed. */
void suspsim_controller_destroy(suspsim_controller* controller);

/* NOLINTEND(modernize-use-using) */

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SUSPSIM_CONTROLLER_C_H_ */
