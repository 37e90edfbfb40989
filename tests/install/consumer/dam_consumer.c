/* A plain C program predicting a dam with the installed predictor (suffusion/dam.h): the
 * parameter set comes as the C header that `suffusion export dam_params.toml --c-header` writes
 * (dam_params.h, on the include path), the head drop as a CSV of time_d,head_m (argv[1]: a header
 * row, then a row per reading, the first at day 0). Steps the dam to every reading and prints
 * each step's settlements and the final crest settlement, all digits (%.17g);
 * tests/install/installed_consumer.sh compares the last with `suffusion predict`'s. */
#include <stdio.h>
#include <string.h>

#include <suffusion/dam.h>

#include "dam_params.h"

#define MAX_READINGS 4096

static int read_heads(const char* path, suffusion_dam_reading* readings, size_t* count) {
  FILE* csv = fopen(path, "r");
  char line[256];
  if (csv == NULL || fgets(line, sizeof line, csv) == NULL || strncmp(line, "time_d,head_m", 13) != 0) {
    fprintf(stderr, "%s: not a CSV with the header time_d,head_m\n", path);
    if (csv != NULL) fclose(csv);
    return 0;
  }
  *count = 0;
  double day = 0.0, head = 0.0;
  while (*count < MAX_READINGS && fscanf(csv, "%lf,%lf", &day, &head) == 2) {
    readings[*count].time_s = 86400.0 * day;
    readings[*count].head_m = head;
    ++*count;
  }
  fclose(csv);
  if (*count == 0 || readings[0].time_s != 0.0) {
    fprintf(stderr, "%s: the first reading must be at day 0\n", path);
    return 0;
  }
  return 1;
}

static int point_named(const char* name) {
  for (int j = 0; j < suffusion_dam_params_dam_test_4.point_count; ++j) {
    if (strcmp(suffusion_dam_point_names_dam_test_4[j], name) == 0) return j;
  }
  return -1;
}

int main(int argc, char** argv) {
  static suffusion_dam_reading readings[MAX_READINGS];
  size_t count = 0;
  if (argc != 2 || !read_heads(argv[1], readings, &count)) return 1;
  const int crest = point_named("crest");
  if (crest < 0) {
    fprintf(stderr, "the parameter set has no point named crest\n");
    return 1;
  }
  suffusion_dam_params params = suffusion_dam_params_dam_test_4;
  params.initial_head_m = readings[0].head_m; /* the dam starts at the head of day 0 */
  suffusion_dam* dam = NULL;
  char message[256];
  if (suffusion_dam_create(&params, &suffusion_dam_settings_dam_test_4, &dam, message, sizeof message) != SUFFUSION_OK) {
    fprintf(stderr, "suffusion_dam_create: %s\n", message);
    return 1;
  }
  suffusion_dam_output out;
  memset(&out, 0, sizeof out);
  for (size_t k = 1; k < count; ++k) {
    const suffusion_status status = suffusion_dam_step(dam, &readings[k], &out);
    if (status != SUFFUSION_OK) {
      fprintf(stderr, "suffusion_dam_step at day %g: %s\n", readings[k].time_s / 86400.0, suffusion_status_message(status));
      suffusion_dam_destroy(dam);
      return 1;
    }
    printf("step %.17g", out.time_s);
    for (int j = 0; j < params.point_count; ++j) printf(" %.17g", out.settlement_m[j]);
    printf(" %.17g %u\n", out.eroded_fraction, out.flags);
  }
  printf("final_settlement_crest %.17g\n", out.settlement_m[crest]);
  suffusion_dam_destroy(dam);
  return 0;
}
