/* A plain C program using the installed predictor, and the fixed scenario that the install and
 * cross-compilation checks compare between builds: GS-C-5 (the default params) under 300
 * readings, one a minute, the gradient rising by 0.02 a minute and q raised from 100 to 110 kPa
 * after 4 h; one flowmeter reading; a 2 h forecast with the gradient rising to 8; the time to a
 * mass loss of 0.4. Prints the version and every output, all digits (%.17g), and exits 0 when
 * the library's version is the installed header's and the mass loss is positive. */
#include <stdio.h>
#include <string.h>

#include <suffusion/predictor.h>

#define STRINGIFY(x) #x
#define VERSION_TEXT(major, minor, patch) STRINGIFY(major) "." STRINGIFY(minor) "." STRINGIFY(patch)

static void print_output(const char* what, const suffusion_output* o) {
  printf("%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %u\n",
         what, o->time_s, o->hydraulic_gradient, o->mass_loss_ratio, o->void_ratio, o->porosity,
         o->fines_content, o->permeability_m_s, o->seepage_velocity_m_s, o->axial_strain,
         o->volumetric_strain, o->shear_strain, o->peak_stress_ratio, o->confining_stress_Pa,
         o->deviatoric_stress_Pa, o->flags);
}

static int failed(const char* call, suffusion_status status) {
  fprintf(stderr, "%s failed: %s\n", call, suffusion_status_message(status));
  return 1;
}

static int run(suffusion_predictor* predictor) {
  suffusion_output out = {0};
  suffusion_status status;
  for (int minute = 1; minute <= 300; ++minute) {
    /* t [s], hydraulic gradient [-], sigma'_r [Pa], q [Pa] */
    const suffusion_reading reading = {60.0 * minute, 0.02 * minute, 50e3,
                                       minute <= 240 ? 100e3 : 110e3};
    if ((status = suffusion_step(predictor, &reading, &out)) != SUFFUSION_OK) {
      return failed("suffusion_step", status);
    }
    print_output("step", &out);
  }
  const double mass_loss = out.mass_loss_ratio;

  /* A Darcy flux [m/s] one minute later. */
  const suffusion_flux_reading flux = {out.time_s + 60.0, 6.0 * out.permeability_m_s, 50e3, 110e3};
  if ((status = suffusion_step_flux(predictor, &flux, &out)) != SUFFUSION_OK) {
    return failed("suffusion_step_flux", status);
  }
  print_output("flux", &out);

  const suffusion_reading path[] = {{out.time_s + 3600.0, 8.0, 50e3, 110e3}};
  suffusion_output forecast[13];
  size_t written = 0;
  if ((status = suffusion_forecast(predictor, path, 1, 7200.0, 600.0, forecast, 13, &written)) !=
      SUFFUSION_OK) {
    return failed("suffusion_forecast", status);
  }
  for (size_t k = 0; k < written; ++k) print_output("forecast", &forecast[k]);

  double time_s = 0.0;
  if ((status = suffusion_time_to_threshold(predictor, path, 1, 7200.0, 0.4, &time_s)) !=
      SUFFUSION_OK) {
    return failed("suffusion_time_to_threshold", status);
  }
  printf("time_to_threshold %.17g\n", time_s);
  return mass_loss > 0.0 ? 0 : 1;
}

int main(void) {
  const char* header_version =
      VERSION_TEXT(SUFFUSION_VERSION_MAJOR, SUFFUSION_VERSION_MINOR, SUFFUSION_VERSION_PATCH);
  if (strcmp(suffusion_version(), header_version) != 0) {
    fprintf(stderr, "library version %s, header version %s\n", suffusion_version(), header_version);
    return 1;
  }
  printf("suffusion %s\n", suffusion_version());

  suffusion_params params;
  suffusion_predictor* predictor = NULL;
  char message[256];
  suffusion_default_params(&params);
  if (suffusion_create(&params, NULL, &predictor, message, sizeof message) != SUFFUSION_OK) {
    fprintf(stderr, "create failed: %s\n", message);
    return 1;
  }
  const int status = run(predictor);
  suffusion_destroy(predictor);
  return status;
}
