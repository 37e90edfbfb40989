/* The dam model's C ABI from a plain C program (compiled as C11): a dam of four cells and a
 * crest point, the critical state of the element ABI's defaults (Table 6.4), a month of daily
 * readings, a forecast, a threshold time and a refused parameter; then its filter
 * (suffusion/assimilation.h) reading the settlement of a truth that erodes 1.5 times as fast.
 * Exits 1, saying why, when a call fails or an output is not finite. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "suffusion/assimilation.h"
#include "suffusion/dam.h"

static int failures = 0;

static void expect(int ok, const char* what) {
  if (!ok) {
    fprintf(stderr, "dam_c_program: %s\n", what);
    ++failures;
  }
}

static void fill_params(suffusion_dam_params* p) {
  suffusion_params element;
  suffusion_default_params(&element);
  memset(p, 0, sizeof *p);
  p->initial_porosity = 0.375;
  p->initial_fines_content = 0.4;
  p->permeability_law = SUFFUSION_PERMEABILITY_POROSITY;
  p->permeability_m_s = 7.5e-5;
  p->porosity_exponent = 3.0;
  p->solid_fraction_exponent = 2.0;
  p->residual_fines_erosion.rate_coefficient = 2.5e3;
  p->residual_fines_erosion.velocity_exponent = 2.0;
  p->residual_fines_erosion.stress_exponent = 0.5;
  p->residual_fines_erosion.reference_stress_Pa = 30e3;
  p->residual_fines_erosion.residual_fines_content = 0.2;
  p->soil = element.soil;
  p->suffusion_strains = 1;
  p->cell_count = 4;
  for (int i = 0; i < 4; ++i) {
    p->cells[i].gradient_per_head = 0.04 - 0.007 * i;
    p->cells[i].resistance_share = 0.15;
    p->cells[i].mean_stress_Pa = 20e3 + 10e3 * i;
    p->cells[i].deviatoric_stress_Pa = 0.4 * p->cells[i].mean_stress_Pa;
    p->cells[i].area_m2 = 5.0;
    p->points[0].settlement_per_volumetric_strain[i] = 0.5;
    p->points[0].settlement_per_shear_strain[i] = 0.1;
  }
  p->point_count = 1;
  p->points[0].settlement_per_head = 0.002;
  p->points[0].piezometer_per_head = 0.3;
  p->points[0].fines_cell = 0;
  p->erosion_scale = 1.0;
  p->discharge_shape_factor = 5.0;
  p->total_fines_m2 = 10.0;
  p->head_lag_s = 5.0 * 86400.0;
  p->strain_lag_s = 10.0 * 86400.0;
  p->initial_head_m = 4.0;
}

/* Sixty days of the truth's crest settlement (0.3 mm noise free: the filter is told 0.3 mm):
 * the erosion multiplier's interval holds 1.5 and is narrower than the prior's. */
static void assimilate(const suffusion_dam_params* params) {
  const double day_s = 86400.0;
  suffusion_dam_params truth_params = *params;
  truth_params.erosion_scale *= 1.5;
  suffusion_dam* truth = NULL;
  suffusion_dam_filter* filter = NULL;
  suffusion_dam_filter_settings settings;
  suffusion_dam_filter_default_settings(&settings);
  settings.members = 48;
  settings.tuned = SUFFUSION_TUNE_EROSION_SCALE;
  char message[256];
  if (suffusion_dam_create(&truth_params, NULL, &truth, message, sizeof message) != SUFFUSION_OK ||
      suffusion_dam_filter_create(params, NULL, &settings, &filter, message, sizeof message) != SUFFUSION_OK) {
    fprintf(stderr, "dam_c_program: create: %s\n", message);
    ++failures;
    return;
  }
  suffusion_dam_filter_output out;
  memset(&out, 0, sizeof out);
  for (int d = 1; d <= 60; ++d) {
    const suffusion_dam_reading r = {d * day_s, 4.0};
    suffusion_dam_output o;
    expect(suffusion_dam_step(truth, &r, &o) == SUFFUSION_OK, "the truth's step failed");
    const suffusion_dam_observation seen = {SUFFUSION_OBSERVE_SETTLEMENT, 0, o.settlement_m[0], 3e-4};
    expect(suffusion_dam_filter_step(filter, &r, &seen, 1, &out) == SUFFUSION_OK, "a filter step failed");
  }
  const suffusion_interval erosion = out.multiplier[0];
  expect(erosion.q05 <= 1.5 && erosion.q95 >= 1.5, "the erosion multiplier's interval misses 1.5");
  expect(erosion.q95 / erosion.q05 < 2.0, "the erosion multiplier's interval did not narrow");
  expect(out.observations == 1 && isfinite(out.nis) && out.nis >= 0.0, "no analysis was made");
  suffusion_dam_forecast_row rows[31];
  size_t written = 0;
  const suffusion_dam_reading path[] = {{90 * day_s, 4.0}};
  expect(suffusion_dam_filter_forecast(filter, path, 1, 30 * day_s, day_s, SUFFUSION_DAM_SETTLEMENT, 0, rows, 31,
                                       &written) == SUFFUSION_OK && written == 31 &&
             rows[30].value.q05 <= rows[30].value.mean && rows[30].value.mean <= rows[30].value.q95,
         "the filter's forecast failed");
  suffusion_dam_filter_destroy(filter);
  suffusion_dam_destroy(truth);
  settings.members = 1;
  expect(suffusion_dam_filter_create(params, NULL, &settings, &filter, message, sizeof message) ==
                 SUFFUSION_ERROR_INVALID_PARAMETER &&
             filter == NULL && strcmp(message, "parameter filter.members = 1: accepted 2 <= value <= 64") == 0,
         "a filter of one member was not refused by name");
}

int main(void) {
  const double day_s = 86400.0;
  suffusion_dam_params params;
  suffusion_dam* dam = NULL;
  char message[256];
  fill_params(&params);
  if (suffusion_dam_create(&params, NULL, &dam, message, sizeof message) != SUFFUSION_OK) {
    fprintf(stderr, "dam_c_program: suffusion_dam_create: %s\n", message);
    return 1;
  }
  suffusion_dam_output out;
  memset(&out, 0, sizeof out);
  for (int d = 1; d <= 30; ++d) {
    const suffusion_dam_reading r = {d * day_s, 4.0};
    expect(suffusion_dam_step(dam, &r, &out) == SUFFUSION_OK, "a daily step failed");
  }
  expect(isfinite(out.settlement_m[0]) && out.settlement_m[0] > 0.0, "the crest does not settle");
  expect(out.fines_content[0] < 0.4 && out.eroded_fraction > 0.0, "nothing eroded");
  expect(out.piezometer_head_m[0] == 0.3 * 4.0, "the piezometer head is not b h");

  suffusion_dam_output rows[11];
  size_t written = 0;
  const suffusion_dam_reading path[] = {{40 * day_s, 5.0}};
  expect(suffusion_dam_forecast(dam, path, 1, 10 * day_s, day_s, rows, 11, &written) == SUFFUSION_OK && written == 11,
         "the forecast failed");
  expect(rows[10].settlement_m[0] > rows[0].settlement_m[0], "the forecast does not settle further");
  double t = 0.0;
  expect(suffusion_dam_time_to_threshold(dam, path, 1, 365 * day_s, SUFFUSION_DAM_FINES_CONTENT, 0, 0.25, &t) ==
                 SUFFUSION_OK &&
             t > 30 * day_s && isfinite(t),
         "the fines of the crest's cell never reach 0.25");
  const suffusion_dam_reading late = {29 * day_s, 4.0};
  expect(suffusion_dam_step(dam, &late, &out) == SUFFUSION_ERROR_TIME_NOT_INCREASING, "a late reading was taken");
  suffusion_dam_destroy(dam);
  assimilate(&params);

  params.cells[2].area_m2 = -1.0;
  expect(suffusion_dam_create(&params, NULL, &dam, message, sizeof message) == SUFFUSION_ERROR_INVALID_PARAMETER &&
             dam == NULL && strcmp(message, "parameter cells[2].area_m2 = -1: accepted > 0") == 0,
         "a negative area was not refused by name");
  return failures == 0 ? 0 : 1;
}
