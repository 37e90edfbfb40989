/* A plain C program using the installed predictor: 2 h of the laboratory schedule's first
 * stages, one reading a minute; prints the mass loss and exits 0 when it is positive. */
#include <stdio.h>

#include <suffusion/predictor.h>

int main(void) {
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
