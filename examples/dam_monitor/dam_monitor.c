/* dam_monitor: watching a dam from C with the installed suffusion predictor.
 *
 * Purpose. What `suffusion monitor configs/scenes/monitor/dam-twin.toml` does for its
 * time-to-limit alarms, in one C11 file to copy into monitoring software: an ensemble Kalman
 * filter of dam models (suffusion/assimilation.h) corrected by settlement readings, and an alarm
 * when the crest may settle 18 mm soon.
 *
 * What it computes. For each CSV row (time t [d], head drop h [m] at the seepage point,
 * settlements [mm] at three points):
 *   1. suffusion_dam_filter_step: each of the 64 members (a dam model with its own multipliers
 *      on the erosion scale, the strain weights and the head weights) steps to t under h, linear
 *      since the last reading; the settlements present are then assimilated, each with its
 *      sensor's error (0.3 mm, a standard deviation).
 *   2. suffusion_dam_filter_time_to_threshold: each member forecasts, the head held at h for
 *      365 d, when the crest settlement reaches 18 mm; T05 is the 5 % quantile of those times
 *      (the earliest plausible; INFINITY when too few members get there within the horizon),
 *      and the lead L = T05 - t.
 *   3. The cause of the reading: ALARM if L <= 14 d, WARNING if L <= 60 d, none otherwise. A
 *      level is raised after 3 consecutive readings with a cause at least as high, and cleared
 *      after 3 consecutive readings without a cause (one noisy reading raises nothing); an ALARM
 *      held stays ALARM until it clears, as in `suffusion monitor`.
 *
 * How to run (README.md beside this file has both builds):
 *   suffusion export configs/params/dam-coarse.toml --c-header -o dam_params.h
 *   cc -std=c11 -I. dam_monitor.c $(pkg-config --cflags --libs suffusion) -o dam_monitor
 *   ./dam_monitor configs/scenes/monitor/dam-twin-readings.csv     (or - for standard input)
 *
 * What to look at. Standard output has a line per change of the alarm level,
 *   ALARM day 50: crest settlement 18 mm in 8.1 d at the earliest (5 % quantile; lead 14 d)
 * and a summary at the end. Standard error names every line skipped (malformed, time not
 * increasing, refused by the model) and every cell left out (empty, NaN, not a number); the
 * monitor goes on. Exit status: 0 when the readings were read to their end, 1 when it could not
 * start (file, header, parameter set).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <suffusion/assimilation.h>

/* The parameter set, as `suffusion export PARAMS.toml --c-header` writes it: its names end in
 * the set's name (dam-coarse: dam_coarse). Another set: export it and build with
 * -DDAM_SET=its_name. */
#include "dam_params.h"
#ifndef DAM_SET
#define DAM_SET dam_coarse
#endif
#define PASTE(a, b) a##b
#define OF_SET(prefix, set) PASTE(prefix, set)
#define DAM_PARAMS OF_SET(suffusion_dam_params_, DAM_SET)
#define DAM_SETTINGS OF_SET(suffusion_dam_settings_, DAM_SET)
#define DAM_POINT_NAMES OF_SET(suffusion_dam_point_names_, DAM_SET)

#define DAY_S 86400.0
#define MAX_LINE 1024 /* characters of a CSV line, its end included */
#define MAX_FIELDS 64 /* columns of the CSV */

/* The readings' columns: dam-twin.toml's [input] and [sensors]. */
static const char* const time_column = "time_d"; /* days */
static const char* const head_column = "head_m"; /* m of head drop at the seepage point */

typedef struct sensor {
  const char* column; /* its CSV column */
  const char* point;  /* the parameter set's point it reads */
  int quantity;       /* suffusion_dam_observed */
  double to_si;       /* its unit in SI units: mm -> m */
  double sigma_si;    /* its error, a standard deviation, SI */
} sensor;

static const sensor sensors[] = {
    {"settlement_crest_mm", "crest", SUFFUSION_OBSERVE_SETTLEMENT, 1e-3, 0.3e-3},
    {"settlement_slope_crest_mm", "slope_crest", SUFFUSION_OBSERVE_SETTLEMENT, 1e-3, 0.3e-3},
    {"settlement_toe_mm", "slope_toe", SUFFUSION_OBSERVE_SETTLEMENT, 1e-3, 0.3e-3},
};
#define SENSOR_COUNT (sizeof sensors / sizeof sensors[0])

/* The alarm: dam-twin.toml's [alarms]. */
typedef struct alarm_rule {
  const char* point;     /* the watched point */
  double limit_m;        /* its settlement limit */
  double warning_lead_d; /* WARNING when the limit may be reached within this */
  double alarm_lead_d;   /* ALARM when within this (at most the warning lead) */
  double horizon_d;      /* how far the forecasts look, the head held at its last reading */
  int consecutive;       /* readings in a row that raise a level, or clear it */
} alarm_rule;

static const alarm_rule rule = {"crest", 0.018, 60.0, 14.0, 365.0, 3};

enum level { LEVEL_NONE = 0, LEVEL_WARNING = 1, LEVEL_ALARM = 2 };
static const char* const level_names[] = {"CLEARED", "WARNING", "ALARM"};

/* The alarm state of the rule: the level held and the runs of readings behind it. */
typedef struct alarm_state {
  enum level level;
  int run_warning; /* readings in a row with a cause (WARNING or ALARM) */
  int run_alarm;   /* readings in a row with the cause ALARM */
  int run_clear;   /* readings in a row without a cause */
} alarm_state;

/* A run of readings one longer when `on`, else 0; counted up to `most` (more decides nothing). */
static int saturating_run(int run, int on, int most) {
  return on ? (run < most ? run + 1 : most) : 0;
}

/* Takes the cause of one reading; returns the level changed to (LEVEL_NONE: cleared), or -1 when
 * the level stays. */
static int alarm_update(alarm_state* s, enum level cause) {
  s->run_warning = saturating_run(s->run_warning, cause != LEVEL_NONE, rule.consecutive);
  s->run_alarm = saturating_run(s->run_alarm, cause == LEVEL_ALARM, rule.consecutive);
  s->run_clear = saturating_run(s->run_clear, cause == LEVEL_NONE, rule.consecutive);
  const enum level due = s->run_alarm >= rule.consecutive     ? LEVEL_ALARM
                         : s->run_warning >= rule.consecutive ? LEVEL_WARNING
                                                              : LEVEL_NONE;
  if (due > s->level) {
    s->level = due;
    return (int)due;
  }
  if (s->level != LEVEL_NONE && s->run_clear >= rule.consecutive) {
    s->level = LEVEL_NONE;
    return (int)LEVEL_NONE;
  }
  return -1;
}

/* Splits a CSV line at its commas, in place (no quoting: the readings are numbers); the line end
 * (\n or \r\n) is dropped. Returns the number of fields, at most `most` (the rest stay in the
 * last). */
static int split_fields(char* line, char** fields, int most) {
  line[strcspn(line, "\r\n")] = '\0';
  int count = 0;
  fields[count++] = line;
  for (char* c = line; *c != '\0' && count < most; ++c) {
    if (*c == ',') {
      *c = '\0';
      fields[count++] = c + 1;
    }
  }
  return count;
}

enum cell { CELL_NUMBER, CELL_EMPTY, CELL_BAD };

/* A cell as a finite number: blanks around it allowed; an empty cell, NaN, inf, text or an
 * overflow is not a number (the filter would refuse it). strtod reads "3.25" in the C locale,
 * which a program has until it calls setlocale. */
static enum cell parse_cell(const char* text, double* value) {
  while (*text == ' ' || *text == '\t') ++text;
  if (*text == '\0') return CELL_EMPTY;
  char* end = NULL;
  errno = 0;
  *value = strtod(text, &end);
  while (*end == ' ' || *end == '\t') ++end;
  if (end == text || *end != '\0' || errno == ERANGE || !isfinite(*value)) return CELL_BAD;
  return CELL_NUMBER;
}

/* A blank line, or a comment (# first), as `suffusion monitor` skips them. */
static int skipped_line(const char* line) {
  const char first = line[strspn(line, " \t")];
  return first == '\0' || first == '\r' || first == '\n' || first == '#';
}

static int column_named(char** fields, int count, const char* name, const char* file) {
  for (int k = 0; k < count; ++k) {
    if (strcmp(fields[k], name) == 0) return k;
  }
  fprintf(stderr, "%s: the header has no column %s\n", file, name);
  return -1;
}

static int point_named(const char* name) {
  for (int j = 0; j < DAM_PARAMS.point_count; ++j) {
    if (strcmp(DAM_POINT_NAMES[j], name) == 0) return j;
  }
  fprintf(stderr, "the parameter set has no point named %s\n", name);
  return -1;
}

/* The lead to the limit in days, for the messages. */
static void print_lead(double lead_d) {
  if (isinf(lead_d)) {
    printf("not within %g d", rule.horizon_d);
  } else {
    printf("in %.1f d at the earliest", lead_d);
  }
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s READINGS.csv (- for standard input)\n", argv[0]);
    return 1;
  }
  FILE* csv = strcmp(argv[1], "-") == 0 ? stdin : fopen(argv[1], "r");
  if (csv == NULL) {
    fprintf(stderr, "%s: %s\n", argv[1], strerror(errno));
    return 1;
  }

  /* The header, the first line that is not skipped, names the columns; find ours among them. */
  char line[MAX_LINE];
  char* fields[MAX_FIELDS];
  long line_number = 0;
  do {
    ++line_number;
    if (fgets(line, sizeof line, csv) == NULL) {
      fprintf(stderr, "%s: no header row\n", argv[1]);
      return 1;
    }
  } while (skipped_line(line));
  if (strchr(line, '\n') == NULL && !feof(csv)) {
    fprintf(stderr, "%s: the header is longer than %d characters\n", argv[1], MAX_LINE - 2);
    return 1;
  }
  const int columns = split_fields(line, fields, MAX_FIELDS);
  const int time_field = column_named(fields, columns, time_column, argv[1]);
  const int head_field = column_named(fields, columns, head_column, argv[1]);
  const int limit_point = point_named(rule.point);
  int ready = time_field >= 0 && head_field >= 0 && limit_point >= 0;
  int sensor_field[SENSOR_COUNT], sensor_point[SENSOR_COUNT];
  for (size_t k = 0; k < SENSOR_COUNT; ++k) {
    sensor_field[k] = column_named(fields, columns, sensors[k].column, argv[1]);
    sensor_point[k] = point_named(sensors[k].point);
    ready = ready && sensor_field[k] >= 0 && sensor_point[k] >= 0;
  }
  if (!ready) return 1; /* each problem named above */

  /* The filter: dam-twin.toml's [filter]; what it does not set keeps the defaults (multipliers
   * within 0.1-10, the fines corrected, no fixed inflation, seed 1). The dam starts at time 0 at
   * the set's initial head. Create is the filter's only allocation. */
  suffusion_dam_filter_settings filter_settings;
  suffusion_dam_filter_default_settings(&filter_settings);
  filter_settings.members = 64;
  filter_settings.tuned =
      SUFFUSION_TUNE_EROSION_SCALE | SUFFUSION_TUNE_STRAIN_WEIGHTS | SUFFUSION_TUNE_HEAD_WEIGHTS;
  for (int t = 0; t < SUFFUSION_DAM_TUNED_COUNT; ++t) filter_settings.prior_spread[t] = 0.3;
  filter_settings.adaptive_inflation = 1.2;
  suffusion_dam_filter* filter = NULL;
  char message[256];
  const suffusion_status created = suffusion_dam_filter_create(
      &DAM_PARAMS, &DAM_SETTINGS, &filter_settings, &filter, message, sizeof message);
  if (created != SUFFUSION_OK) {
    fprintf(stderr, "suffusion_dam_filter_create: %s: %s\n", suffusion_status_message(created),
            message);
    return 1;
  }

  alarm_state alarm = {LEVEL_NONE, 0, 0, 0};
  suffusion_dam_filter_output out;
  memset(&out, 0, sizeof out);
  double last_time_s = 0.0; /* the filter's time: it starts at 0 */
  long taken = 0, skipped = 0, left_out = 0;
  while (fgets(line, sizeof line, csv) != NULL) {
    ++line_number;
    if (strchr(line, '\n') == NULL && !feof(csv)) { /* longer than the buffer: skip all of it */
      int c;
      while ((c = fgetc(csv)) != EOF && c != '\n') continue;
      fprintf(stderr, "line %ld: longer than %d characters; skipped\n", line_number, MAX_LINE - 2);
      ++skipped;
      continue;
    }
    if (skipped_line(line)) continue;
    const int count = split_fields(line, fields, MAX_FIELDS);
    if (count != columns) {
      fprintf(stderr, "line %ld: %d fields, the header has %d; skipped\n", line_number, count,
              columns);
      ++skipped;
      continue;
    }

    /* The time and the head drive the model: a reading without them is skipped. */
    double time_d = 0.0, head_m = 0.0;
    if (parse_cell(fields[time_field], &time_d) != CELL_NUMBER) {
      fprintf(stderr, "line %ld: %s '%s' is not a number; skipped\n", line_number, time_column,
              fields[time_field]);
      ++skipped;
      continue;
    }
    if (parse_cell(fields[head_field], &head_m) != CELL_NUMBER) {
      fprintf(stderr, "line %ld: day %g: %s '%s' is not a number; skipped\n", line_number, time_d,
              head_column, fields[head_field]);
      ++skipped;
      continue;
    }
    const suffusion_dam_reading reading = {time_d * DAY_S, head_m};
    if (!(reading.time_s > last_time_s)) {
      fprintf(stderr, "line %ld: day %g is not after the last reading's, day %g; skipped\n",
              line_number, time_d, last_time_s / DAY_S);
      ++skipped;
      continue;
    }

    /* The observations present; a missing or bad cell leaves its sensor out of this reading. */
    suffusion_dam_observation observations[SENSOR_COUNT];
    size_t observed = 0;
    for (size_t k = 0; k < SENSOR_COUNT; ++k) {
      double value = 0.0;
      const char* text = fields[sensor_field[k]];
      const enum cell cell = parse_cell(text, &value);
      if (cell == CELL_EMPTY) {
        fprintf(stderr, "line %ld: day %g: %s is empty; left out\n", line_number, time_d,
                sensors[k].column);
      } else if (cell == CELL_BAD) {
        fprintf(stderr, "line %ld: day %g: %s '%s' is not a number; left out\n", line_number,
                time_d, sensors[k].column, text);
      }
      if (cell != CELL_NUMBER) {
        ++left_out;
        continue;
      }
      observations[observed].quantity = sensors[k].quantity;
      observations[observed].point = sensor_point[k];
      observations[observed].value = value * sensors[k].to_si;
      observations[observed].sigma = sensors[k].sigma_si;
      ++observed;
    }

    /* Step and assimilate. A refused call changes nothing, so the monitor goes on. */
    const suffusion_status stepped =
        suffusion_dam_filter_step(filter, &reading, observations, observed, &out);
    if (stepped != SUFFUSION_OK) {
      fprintf(stderr, "line %ld: day %g, head %g m: suffusion_dam_filter_step: %s; skipped\n",
              line_number, time_d, head_m, suffusion_status_message(stepped));
      ++skipped;
      continue;
    }
    last_time_s = reading.time_s;
    ++taken;

    /* The time to the limit, the head held at this reading's for the horizon. */
    const double horizon_s = rule.horizon_d * DAY_S;
    const suffusion_dam_reading held[] = {{reading.time_s + horizon_s, head_m}};
    double median_s = INFINITY, q05_s = INFINITY;
    const suffusion_status timed =
        suffusion_dam_filter_time_to_threshold(filter, held, 1, horizon_s, SUFFUSION_DAM_SETTLEMENT,
                                               limit_point, rule.limit_m, &median_s, &q05_s);
    if (timed != SUFFUSION_OK) {
      fprintf(stderr, "line %ld: day %g: suffusion_dam_filter_time_to_threshold: %s\n", line_number,
              time_d, suffusion_status_message(timed));
      continue; /* the alarm state waits for the next reading */
    }
    const double lead_d = (q05_s - reading.time_s) / DAY_S; /* INFINITY stays INFINITY */
    const enum level cause = lead_d <= rule.alarm_lead_d     ? LEVEL_ALARM
                             : lead_d <= rule.warning_lead_d ? LEVEL_WARNING
                                                             : LEVEL_NONE;
    const int changed = alarm_update(&alarm, cause);
    if (changed >= 0) {
      printf("%s day %g: %s settlement %g mm ", level_names[changed], time_d, rule.point,
             1e3 * rule.limit_m);
      print_lead(lead_d);
      if (changed == LEVEL_NONE) {
        printf(" (5 %% quantile; beyond the %g-d warning lead for %d readings)\n",
               rule.warning_lead_d, rule.consecutive);
      } else {
        printf(" (5 %% quantile; lead %g d)\n",
               changed == LEVEL_ALARM ? rule.alarm_lead_d : rule.warning_lead_d);
      }
      fflush(stdout); /* the line goes out now, also into a pipe */
    }
  }
  const int read_error = ferror(csv);
  if (csv != stdin) fclose(csv);

  /* The last reading's ensemble: the crest settlement and the erosion scale's multiplier (index
   * 0 of the multipliers: bit 0, SUFFUSION_TUNE_EROSION_SCALE). */
  const suffusion_interval crest = out.settlement_m[limit_point];
  const suffusion_interval erosion = out.multiplier[0];
  printf("end day %g: %ld readings taken, %ld lines skipped, %ld values left out; ",
         last_time_s / DAY_S, taken, skipped, left_out);
  printf("%s settlement %.2f mm (5-95 %%: %.2f-%.2f mm), ", rule.point, 1e3 * crest.mean,
         1e3 * crest.q05, 1e3 * crest.q95);
  printf("erosion scale x %.3f (5-95 %%: %.3f-%.3f); level %s\n", erosion.mean, erosion.q05,
         erosion.q95, alarm.level == LEVEL_NONE ? "none" : level_names[alarm.level]);
  suffusion_dam_filter_destroy(filter);
  if (read_error) {
    fprintf(stderr, "%s: a read error\n", argv[1]);
    return 1;
  }
  return 0;
}
