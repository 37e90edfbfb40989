/* suffusion dam model: the C ABI of the dam reduced-order model.
 *
 * One handle per dam section. From the head drop h [m] at the seepage point of the dam's
 * foundation (piezometers, daily), it predicts the settlement and horizontal displacement of
 * watched points, their piezometer heads and fines content, each cell's state along the flow
 * path, the eroded fraction of the fines and the seepage discharge. The model, its equations
 * (thesis Eqs 6.41-6.43, 7.8, 7.10, 7.42; the dam of §7.4) and its simplifications are in
 * suffusion/predictor/dam_model.hpp and docs/predictor.md; training/ fits its factors to
 * fem_ref's dam.
 *
 * The conventions of suffusion/predictor.h: suffusion_dam_create() is the only call that
 * allocates; the others allocate nothing, throw nothing and touch no global state (one thread
 * per handle at a time); results are deterministic; errors are suffusion_status codes and a
 * failed call changes nothing; the state of a prediction is in each output's flags
 * (SUFFUSION_FLAG_FAILED: a cell has reached its peak strength; SUFFUSION_FLAG_OUTSIDE_CALIBRATION:
 * the head is outside the settings' calibrated range). Units SI, compression positive.
 */
#ifndef SUFFUSION_DAM_H
#define SUFFUSION_DAM_H

#include <stddef.h>

#include "suffusion/predictor.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SUFFUSION_DAM_MAX_CELLS 16
#define SUFFUSION_DAM_MAX_POINTS 8

/* The residual-fines erosion law, thesis Eq 7.42 with f_c - f_rhs (erosion_residual_fines.hpp):
 * n_hat = lambda_e v_f^a_e (p'/p_ref)^b_e (f_c - f_rhs) f_c0. */
typedef struct suffusion_residual_fines_erosion_params {
  double rate_coefficient;       /* lambda_e [s^-1 (m/s)^-a_e] */
  double velocity_exponent;      /* a_e */
  double stress_exponent;        /* b_e */
  double reference_stress_Pa;    /* p_ref */
  double residual_fines_content; /* f_rhs */
} suffusion_residual_fines_erosion_params;

/* A cell of the flow path: a soil element at fixed stresses. */
typedef struct suffusion_dam_cell_params {
  double gradient_per_head;    /* a_i [1/m]: hydraulic gradient per metre of head drop at k_0 (<= 1000) */
  double resistance_share;     /* rho_i: its share of the path's resistance at k_0 (sum <= 1) */
  double mean_stress_Pa;       /* p' > 0, held */
  double deviatoric_stress_Pa; /* q >= 0, held (below the initial peak strength) */
  double area_m2;              /* the soil it stands for, per metre of dam (> 0, <= 1e6) */
} suffusion_dam_cell_params;

/* A watched point (crest, toe, a piezometer). */
typedef struct suffusion_dam_point_params {
  double settlement_per_head;   /* c_j [m/m]: settlement per metre of lagged head drop (each point factor within +-1e6) */
  double displacement_per_head; /* horizontal displacement per metre of lagged head drop [m/m] */
  double piezometer_per_head;   /* b_j: excess pore-pressure head per metre of head drop */
  double settlement_per_volumetric_strain[SUFFUSION_DAM_MAX_CELLS];   /* [m], per cell */
  double settlement_per_shear_strain[SUFFUSION_DAM_MAX_CELLS];        /* [m] */
  double displacement_per_volumetric_strain[SUFFUSION_DAM_MAX_CELLS]; /* [m] */
  double displacement_per_shear_strain[SUFFUSION_DAM_MAX_CELLS];      /* [m] */
  int fines_cell; /* the cell whose f_c the point reports; -1: none (it reports f_c0) */
} suffusion_dam_point_params;

/* The soil as fem_ref's five-field dam has it (its fields named as suffusion_params names
 * them), the cells and points with their trained factors, the trained scalars. */
typedef struct suffusion_dam_params {
  double initial_porosity;        /* phi_0 */
  double initial_fines_content;   /* f_c0 */
  int permeability_law;           /* suffusion_permeability_law */
  double permeability_m_s;        /* k_0, initial */
  double pore_geometry_index;     /* m_k (Eq 6.16) */
  double porosity_exponent;       /* k_1 (Eq 7.10) */
  double solid_fraction_exponent; /* k_2 (Eq 7.10) */
  suffusion_residual_fines_erosion_params residual_fines_erosion;
  suffusion_soil_params soil;     /* the critical-state model, for the strains of erosion */
  int suffusion_strains;          /* 0: no erosion strains (settlement from the head alone) */
  int cell_count;                 /* 1..SUFFUSION_DAM_MAX_CELLS */
  suffusion_dam_cell_params cells[SUFFUSION_DAM_MAX_CELLS];
  int point_count;                /* 0..SUFFUSION_DAM_MAX_POINTS */
  suffusion_dam_point_params points[SUFFUSION_DAM_MAX_POINTS];
  double erosion_scale;           /* > 0: multiplies lambda_e in every cell */
  double discharge_shape_factor;  /* S >= 0: discharge Q = S k_0 h / R [m^2/s per metre] */
  double total_fines_m2;          /* >= 1e-4: initial fines of the section per metre */
  double head_lag_s;              /* tau_h >= 0: consolidation lag of the head's share (0: none) */
  double strain_lag_s;            /* tau_e >= 0: lag of the erosion strains' share (0: none) */
  double initial_head_m;          /* h at time 0 (every lagged share starts at 0) */
} suffusion_dam_params;

typedef struct suffusion_dam_settings {
  double max_step_s;            /* largest sub-step; default 14 days */
  double calibrated_head_min_m; /* heads outside [min, max] are flagged; default 0 */
  double calibrated_head_max_m; /* default 1000 */
  double max_erosion_per_step;  /* > 0: the largest share of a cell's erodible fines
                                   (f_c0 - f_rhs) a sub-step may take at its start's rate (sub-steps
                                   shorten while a cell erodes fast); a large one: max_step_s
                                   alone; default 0.1 */
} suffusion_dam_settings;

/* The head drop is linear in time between readings. */
typedef struct suffusion_dam_reading {
  double time_s; /* later than the previous reading's */
  double head_m; /* h, 0 <= h <= 1000 m */
} suffusion_dam_reading;

/* Entries beyond cell_count and point_count are 0. */
typedef struct suffusion_dam_output {
  double time_s;
  double head_m;
  double cell_fines_content[SUFFUSION_DAM_MAX_CELLS];     /* f_c,i */
  double cell_porosity[SUFFUSION_DAM_MAX_CELLS];          /* phi_i */
  double cell_gradient[SUFFUSION_DAM_MAX_CELLS];          /* i_i */
  double cell_volumetric_strain[SUFFUSION_DAM_MAX_CELLS]; /* eps_v,i of erosion */
  double cell_shear_strain[SUFFUSION_DAM_MAX_CELLS];      /* eps_d,i of erosion */
  double settlement_m[SUFFUSION_DAM_MAX_POINTS];
  double horizontal_displacement_m[SUFFUSION_DAM_MAX_POINTS];
  double piezometer_head_m[SUFFUSION_DAM_MAX_POINTS];     /* excess pore-pressure head */
  double fines_content[SUFFUSION_DAM_MAX_POINTS];
  double eroded_fraction; /* fines detached / total_fines_m2 */
  double discharge_m2_s;  /* Q */
  unsigned flags;         /* SUFFUSION_FLAG_* */
} suffusion_dam_output;

/* What suffusion_dam_time_to_threshold watches. */
typedef enum suffusion_dam_quantity {
  SUFFUSION_DAM_SETTLEMENT = 0,     /* a point's settlement rises to >= the threshold */
  SUFFUSION_DAM_FINES_CONTENT = 1,  /* a point's fines content falls to <= the threshold */
  SUFFUSION_DAM_ERODED_FRACTION = 2 /* the eroded fraction rises to >= the threshold (no point) */
} suffusion_dam_quantity;

typedef struct suffusion_dam suffusion_dam; /* opaque */

SUFFUSION_API void suffusion_dam_default_settings(suffusion_dam_settings* settings);

/* Validates and allocates (settings NULL: the defaults); on SUFFUSION_ERROR_INVALID_PARAMETER,
 * `message` (if not NULL) gets the field, e.g. "cells[2].area_m2", its value and what is
 * accepted. The dam starts at time 0 with head initial_head_m. */
SUFFUSION_API suffusion_status suffusion_dam_create(const suffusion_dam_params* params,
                                                    const suffusion_dam_settings* settings,
                                                    suffusion_dam** dam, char* message, size_t message_size);
SUFFUSION_API void suffusion_dam_destroy(suffusion_dam* dam);

/* Advances to reading->time_s, the head linear from the previous reading, and writes the state
 * there. A head outside the calibrated range is a flag, not an error. */
SUFFUSION_API suffusion_status suffusion_dam_step(suffusion_dam* dam, const suffusion_dam_reading* reading,
                                                  suffusion_dam_output* output);

/* From the current state, without changing it: outputs every output_interval_s up to horizon_s
 * later (the first is the current state) under the head path `path` (absolute times after the
 * current time; linear between them, held after the last) into `outputs` (capacity rows);
 * `written` gets how many. */
SUFFUSION_API suffusion_status suffusion_dam_forecast(const suffusion_dam* dam, const suffusion_dam_reading* path,
                                                      size_t path_length, double horizon_s,
                                                      double output_interval_s, suffusion_dam_output* outputs,
                                                      size_t capacity, size_t* written);

/* The first time within horizon_s under `path` at which `quantity` (suffusion_dam_quantity) at
 * `point` reaches `threshold` (linear within a sub-step; the current time if it has; INFINITY if
 * it does not). An unknown quantity, or a point outside [0, point_count) where the quantity has
 * one: SUFFUSION_ERROR_INVALID_PARAMETER. */
SUFFUSION_API suffusion_status suffusion_dam_time_to_threshold(const suffusion_dam* dam,
                                                               const suffusion_dam_reading* path,
                                                               size_t path_length, double horizon_s, int quantity,
                                                               int point, double threshold, double* time_s);

/* Bytes that suffusion_dam_create allocates for one handle (its only allocation). */
SUFFUSION_API size_t suffusion_dam_handle_size(void);

#ifdef __cplusplus
}
#endif

#endif /* SUFFUSION_DAM_H */
