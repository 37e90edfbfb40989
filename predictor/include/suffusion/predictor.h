/* suffusion predictor: the C ABI that monitoring software links.
 *
 * One handle per monitored soil element. suffusion_create() is the only call that allocates;
 * suffusion_step(), suffusion_forecast() and suffusion_time_to_threshold() allocate nothing,
 * throw nothing and touch no global state, so handles may be used from different threads
 * (one thread per handle at a time). Results are deterministic.
 *
 * Units: SI (Pa, m, s, m/s), compression positive, the hydraulic gradient positive along the
 * flow, mass loss ratio as a fraction of the initial fines. The element model, its equations
 * and parameters are documented in the C++ headers of suffusion/predictor/ and in the
 * project's docs/ (thesis Eqs 6.1-6.43).
 *
 * Errors are status codes (suffusion_status); the state of a prediction (failed sample,
 * reading outside the calibrated range) is reported in the flags of each output instead.
 */
#ifndef SUFFUSION_PREDICTOR_H
#define SUFFUSION_PREDICTOR_H

#include <stddef.h>

#if defined(__GNUC__)
#define SUFFUSION_API __attribute__((visibility("default")))
#else
#define SUFFUSION_API
#endif

/* SUFFUSION_VERSION_MAJOR, _MINOR, _PATCH: generated from the project's version. */
#include "suffusion/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every status code, once: name, value, message. */
#define SUFFUSION_STATUS_LIST(X)                                                               \
  X(SUFFUSION_OK, 0, "ok")                                                                     \
  X(SUFFUSION_ERROR_NULL_ARGUMENT, 1, "a required pointer argument is NULL")                  \
  X(SUFFUSION_ERROR_INVALID_PARAMETER, 2, "a parameter is outside its accepted range")        \
  X(SUFFUSION_ERROR_INVALID_READING, 3,                                                        \
    "a reading is not finite, is negative, has sigma'_r <= 0, or lies beyond what a soil sees "  \
    "(sigma'_r or q above 10 MPa, a gradient above 1000)")                                     \
  X(SUFFUSION_ERROR_TIME_NOT_INCREASING, 4, "a time is not later than the one before it")     \
  X(SUFFUSION_ERROR_BUFFER_TOO_SMALL, 5, "the output buffer cannot hold the forecast")        \
  X(SUFFUSION_ERROR_INVALID_PATH, 6, "an input path is empty, not finite, or goes back in time") \
  X(SUFFUSION_ERROR_OUT_OF_MEMORY, 7, "the handle could not be allocated")                   \
  X(SUFFUSION_ERROR_TOO_MANY_STEPS, 8,                                                         \
    "the call needs more than SUFFUSION_MAX_STEPS_PER_CALL integration steps (a time or horizon " \
    "too far ahead for settings.max_step_s); nothing was changed")

/* The most integration steps one call takes (about half a second on a desktop core): a step,
 * forecast or search that would need more returns SUFFUSION_ERROR_TOO_MANY_STEPS. At the
 * default max_step_s of 60 s it spans 1.9 years. A build of the library may lower it for a
 * tighter real-time budget (-DSUFFUSION_MAX_STEPS_PER_CALL=N); the fuzz build does. */
#ifndef SUFFUSION_MAX_STEPS_PER_CALL
#define SUFFUSION_MAX_STEPS_PER_CALL 1000000L
#endif

typedef enum suffusion_status {
#define SUFFUSION_STATUS_ENUM(name, value, message) name = value,
  SUFFUSION_STATUS_LIST(SUFFUSION_STATUS_ENUM)
#undef SUFFUSION_STATUS_ENUM
} suffusion_status;

/* Flags of an output: the state of the prediction, not errors. */
#define SUFFUSION_FLAG_FAILED 1u              /* the sample has failed (eta at M_p, or shear strain limit),
                                                 or its integration broke down (a state with m_e outside
                                                 [0, 1] or e <= 0: parameters far from any calibration) */
#define SUFFUSION_FLAG_OUTSIDE_CALIBRATION 2u /* the gradient is outside settings' calibrated range */

typedef enum suffusion_permeability_law {
  SUFFUSION_PERMEABILITY_FINES_CONTENT = 0, /* thesis Eq 6.16 */
  SUFFUSION_PERMEABILITY_POROSITY = 1       /* thesis Eq 7.10 */
} suffusion_permeability_law;

/* Erosion law, thesis Eqs 6.1, 6.2, 6.21 (suffusion/predictor/erosion_thesis.hpp). */
typedef struct suffusion_erosion_params {
  double rate_coefficient;         /* lambda_e [s^-1 (m/s)^-a_e] */
  double velocity_exponent;        /* a_e */
  double stress_exponent;          /* b_e */
  double reference_stress_Pa;      /* p_ref */
  double max_final_loss;           /* m_0, fraction */
  double stress_coefficient;       /* L_1 */
  double stress_ratio_coefficient; /* L_2 */
  double stress_ratio_exponent;    /* c_e */
  double onset_steepness_s_m;      /* s > 0 */
  double critical_velocity_m_s;    /* v_fc */
} suffusion_erosion_params;

/* Fines-dependent critical-state model, thesis Eqs 6.31-6.40 (critical_state.hpp). */
typedef struct suffusion_soil_params {
  double bulk_modulus_ref_Pa, shear_modulus_ref_Pa, elastic_exponent;
  double peak_interlocking, dilatancy_interlocking, dilatancy_magnitude, dilatancy_rate;
  double critical_friction_angle_rad;
  double coarse_critical_void_ratio, fine_critical_void_ratio, csl_slope, csl_exponent;
  double fines_filling, size_ratio_exponent, transition_sharpness, threshold_fines_content;
  double size_ratio;
} suffusion_soil_params;

typedef struct suffusion_params {
  suffusion_erosion_params erosion;
  suffusion_soil_params soil;
  int permeability_law;              /* suffusion_permeability_law */
  double permeability_m_s;           /* k_0, initial */
  double pore_geometry_index;        /* m_k (Eq 6.16) */
  double porosity_exponent;          /* k_1 (Eq 7.10) */
  double solid_fraction_exponent;    /* k_2 (Eq 7.10) */
  double initial_fines_content;      /* f_c0 */
  double initial_void_ratio;         /* e_0 */
  double confining_stress_Pa;        /* sigma'_r at time 0 (readings change it) */
  double deviatoric_stress_Pa;       /* q at time 0 (readings change it) */
  double failure_shear_strain;       /* eps_d at which the sample counts as failed */
} suffusion_params;

typedef struct suffusion_settings {
  double max_step_s;            /* largest integration step (RK4); default 60 s */
  double calibrated_gradient_min; /* readings outside [min, max] are flagged; default 0 */
  double calibrated_gradient_max; /* default 12 */
} suffusion_settings;

/* The inputs at one time. The gradient is linear in time since the previous reading; the
 * stresses are held since the previous reading and change to these values at time_s (the
 * strains take the jump of Eqs 6.41-6.43 there). */
typedef struct suffusion_reading {
  double time_s;               /* later than the previous reading's */
  double hydraulic_gradient;   /* i >= 0 */
  double confining_stress_Pa;  /* sigma'_r > 0 */
  double deviatoric_stress_Pa; /* q >= 0 */
} suffusion_reading;

/* The same with a flowmeter instead of piezometers: the measured Darcy flux q >= 0 [m/s]
 * stands for the gradient i = q / k, with k the permeability of the current state. */
typedef struct suffusion_flux_reading {
  double time_s;
  double flux_m_s;
  double confining_stress_Pa;
  double deviatoric_stress_Pa;
} suffusion_flux_reading;

typedef struct suffusion_output {
  double time_s;
  double hydraulic_gradient;
  double mass_loss_ratio;      /* m_e */
  double void_ratio;           /* e */
  double porosity;             /* phi */
  double fines_content;        /* f_c */
  double permeability_m_s;     /* k */
  double seepage_velocity_m_s; /* v_f = k i */
  double axial_strain;         /* eps_a */
  double volumetric_strain;    /* eps_v */
  double shear_strain;         /* eps_d */
  double peak_stress_ratio;    /* M_p */
  double confining_stress_Pa;  /* sigma'_r */
  double deviatoric_stress_Pa; /* q */
  unsigned flags;              /* SUFFUSION_FLAG_* */
} suffusion_output;

typedef struct suffusion_predictor suffusion_predictor; /* opaque */

/* The thesis Table 6.4 sets (HK-CDG) for the laboratory test GS-C-5. */
SUFFUSION_API void suffusion_default_params(suffusion_params* params);
SUFFUSION_API void suffusion_default_settings(suffusion_settings* settings);

/* Validates and allocates; on SUFFUSION_ERROR_INVALID_PARAMETER, `message` (if not NULL) gets
 * the parameter, its value and what is accepted. The element starts at time 0, gradient 0. */
SUFFUSION_API suffusion_status suffusion_create(const suffusion_params* params,
                                                const suffusion_settings* settings,
                                                suffusion_predictor** predictor, char* message,
                                                size_t message_size);
SUFFUSION_API void suffusion_destroy(suffusion_predictor* predictor);

/* Advances the element to reading->time_s with the gradient linear from the previous reading
 * (time 0: gradient 0, the stresses of params) to this one, applies the reading's stresses,
 * and writes the state there. A stress ratio at or above M_p fails the sample (a flag). */
SUFFUSION_API suffusion_status suffusion_step(suffusion_predictor* predictor,
                                              const suffusion_reading* reading,
                                              suffusion_output* output);

/* suffusion_step with a measured flux (suffusion_flux_reading). */
SUFFUSION_API suffusion_status suffusion_step_flux(suffusion_predictor* predictor,
                                                   const suffusion_flux_reading* reading,
                                                   suffusion_output* output);

/* From the current state, without changing it: outputs every output_interval_s up to
 * horizon_s later (the first is the current state), under the input path `path` of
 * path_length readings (absolute times after the current time; linear between them, held
 * after the last). `capacity` outputs fit in `outputs`; `written` gets how many were written. */
SUFFUSION_API suffusion_status suffusion_forecast(const suffusion_predictor* predictor,
                                                  const suffusion_reading* path,
                                                  size_t path_length, double horizon_s,
                                                  double output_interval_s,
                                                  suffusion_output* outputs, size_t capacity,
                                                  size_t* written);

/* The first time, within horizon_s under `path`, at which the mass loss ratio reaches
 * `mass_loss_threshold` (linear within a step); INFINITY when it does not. */
SUFFUSION_API suffusion_status suffusion_time_to_threshold(const suffusion_predictor* predictor,
                                                           const suffusion_reading* path,
                                                           size_t path_length, double horizon_s,
                                                           double mass_loss_threshold,
                                                           double* time_s);

/* Bytes that suffusion_create allocates for one handle (its only allocation). */
SUFFUSION_API size_t suffusion_handle_size(void);

SUFFUSION_API const char* suffusion_status_message(suffusion_status status);
SUFFUSION_API const char* suffusion_version(void); /* "MAJOR.MINOR.PATCH" of the library */

#ifdef __cplusplus
}
#endif

#endif /* SUFFUSION_PREDICTOR_H */
