/* A plain C program using the installed predictor: 2 h of the laboratory schedule's first
 * stages, one reading a minute; prints the mass loss and exits 0 when it is positive and the
 * library's version is the installed header's. */
#include <stdio.h>
#include <string.h>

#include <suffusion/predictor.h>

#define STRINGIFY(x) #x
#define VERSION_TEXT(major, minor, patch) STRINGIFY(major) "." STRINGIFY(minor) "." STRINGIFY(patch)

int main(void) {
  const char* header_version =
      VERSION_TEXT(SUFFUSION_VERSION_MAJOR, SUFFUSION_VERSION_MINOR, SUFFUSION_VERSION_PATCH);
  if (strcmp(suffusion_version(), header_version) != 0) {
    fprintf(stderr, "library version %s, header version %s\n", suffusion_version(), header_version);
    return 1;
  }
  suffusion_params params;
  suffusion_predictor* predictor = NULL;
  char message[256];
  suffusion_default_params(&params);
  if (suffusion_create(&params, NULL, &predictor, message, sizeof message) != SUFFUSION_OK) {
    fprintf(stderr, "create failed: %s\n", message);
    return 1;
  }
  suffusion_output out = {0};
  for (int minute = 1; minute <= 120; ++minute) {
    /* t [s], hydraulic gradient [-], sigma'_r [Pa], q [Pa] */
    const suffusion_reading reading = {60.0 * minute, 0.02 * minute, 50e3, 100e3};
    const suffusion_status status = suffusion_step(predictor, &reading, &out);
    if (status != SUFFUSION_OK) {
      fprintf(stderr, "step failed: %s\n", suffusion_status_message(status));
      suffusion_destroy(predictor);
      return 1;
    }
  }
  printf("suffusion %s: mass loss %.4f after %.0f min\n", suffusion_version(), out.mass_loss_ratio,
         out.time_s / 60.0);
  suffusion_destroy(predictor);
  return out.mass_loss_ratio > 0.0 ? 0 : 1;
}
