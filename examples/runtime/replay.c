/* Replays a control log of `sptune simulate --control-log` through the
 * controller runtime, as a fixed-rate loop on the machine would run it, and
 * checks that the runtime commands the simulator's leg forces bit for bit.
 * Prints the step times. docs/deployment.md explains the check.
 *
 *   sptune_replay GAINS.json CONTROL_LOG.csv [--scenario SCENARIO.json] [--case NAME] [--seed N]
 *
 * --seed replaces the log's controller seed (a law with seeded initial state
 * then commands other forces: the check can tell).
 * GAINS "-": the controller the scenario names. Exit status 0 when every
 * sample's forces are identical, 1 when one differs, 2 on an error.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
#include <sptune/control.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { kColumns = 43 }; /* t, reference (18), pose and rate (12), legs (6), forces (6) */

static char* read_file(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  size_t size = 0, capacity = 1 << 16;
  char* text = malloc(capacity);
  size_t n;
  while (text && (n = fread(text + size, 1, capacity - size - 1, f)) > 0) {
    size += n;
    if (capacity - size < 2) {
      char* bigger = realloc(text, capacity *= 2);
      if (!bigger) free(text);
      text = bigger;
    }
  }
  fclose(f);
  if (text) text[size] = '\0';
  return text;
}

typedef struct {
  size_t rows;
  double* values; /* rows x kColumns */
  unsigned long long seed;
} control_log;

/* '#' lines are comments ("# controller_seed N" among them), the first other
 * line names the columns. */
static int parse_log(char* text, control_log* log) {
  size_t capacity = 1024;
  int header_seen = 0;
  log->rows = 0;
  log->seed = 0;
  log->values = malloc(capacity * kColumns * sizeof(double));
  for (char* line = strtok(text, "\n"); line && log->values; line = strtok(NULL, "\n")) {
    if (line[0] == '#') {
      sscanf(line, "# controller_seed %llu", &log->seed);
      continue;
    }
    if (!header_seen) {
      header_seen = 1;
      continue;
    }
    if (log->rows == capacity) {
      double* bigger = realloc(log->values, (capacity *= 2) * kColumns * sizeof(double));
      if (!bigger) return 0;
      log->values = bigger;
    }
    double* row = log->values + log->rows * kColumns;
    char* p = line;
    for (int j = 0; j < kColumns; ++j) {
      char* end;
      row[j] = strtod(p, &end);
      if (end == p) return 0;
      p = *end == ',' ? end + 1 : end;
    }
    ++log->rows;
  }
  return log->values != NULL && header_seen;
}

static double seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

int main(int argc, char** argv) {
  const char *gains_path = NULL, *log_path = NULL, *scenario_path = NULL, *case_name = NULL, *seed = NULL;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--scenario") && i + 1 < argc) scenario_path = argv[++i];
    else if (!strcmp(argv[i], "--case") && i + 1 < argc) case_name = argv[++i];
    else if (!strcmp(argv[i], "--seed") && i + 1 < argc) seed = argv[++i];
    else if (!gains_path) gains_path = argv[i];
    else if (!log_path) log_path = argv[i];
    else gains_path = NULL, i = argc;
  }
  if (!gains_path || !log_path) {
    fprintf(stderr, "usage: %s GAINS.json|- CONTROL_LOG.csv [--scenario SCENARIO.json] [--case NAME] [--seed N]\n", argv[0]);
    return 2;
  }
  char* gains = strcmp(gains_path, "-") ? read_file(gains_path) : NULL;
  char* scenario = scenario_path ? read_file(scenario_path) : NULL;
  char* log_text = read_file(log_path);
  if ((strcmp(gains_path, "-") && !gains) || (scenario_path && !scenario) || !log_text) {
    fprintf(stderr, "sptune_replay: cannot read %s\n", !log_text ? log_path : scenario_path && !scenario ? scenario_path : gains_path);
    return 2;
  }
  control_log log;
  if (!parse_log(log_text, &log) || log.rows == 0) {
    fprintf(stderr, "sptune_replay: %s: not a control log of %d columns\n", log_path, kColumns);
    return 2;
  }

  sptune_open_options options;
  sptune_open_options_init(&options);
  options.gains_json = gains;
  options.gains_path = gains ? gains_path : NULL;
  options.scenario_json = scenario;
  options.scenario_path = scenario_path;
  options.case_name = case_name;
  options.seed = seed ? strtoull(seed, NULL, 10) : log.seed;
  sptune_controller* controller = NULL;
  sptune_status status = sptune_controller_open(&options, &controller);
  if (status != SPTUNE_OK) {
    fprintf(stderr, "sptune_replay: open: %s: %s\n", sptune_status_name(status), sptune_controller_last_error(controller));
    sptune_controller_close(controller);
    return 2;
  }
  const sptune_measurement_kind kind = sptune_controller_measurement_kind(controller);
  printf("%s, sample period %g s, computation delay %d, measures %s; %zu samples\n", sptune_controller_type(controller),
         sptune_controller_sample_period(controller), sptune_controller_computation_delay(controller),
         kind == SPTUNE_MEASURE_POSE ? "the pose" : "the leg lengths", log.rows);

  double* step_time = malloc(log.rows * sizeof(double));
  sptune_controller_reset(controller, log.values + 19); /* the first sample's pose: where the machine starts */
  size_t differing = 0;
  int result = 0;
  for (size_t k = 0; k < log.rows && step_time; ++k) {
    const double* row = log.values + k * kColumns;
    sptune_reference reference;
    sptune_measurement measurement;
    sptune_output output;
    memcpy(reference.pose, row + 1, sizeof reference.pose);
    memcpy(reference.rate, row + 7, sizeof reference.rate);
    memcpy(reference.acc, row + 13, sizeof reference.acc);
    measurement.kind = kind;
    memcpy(measurement.pose, row + 19, sizeof measurement.pose);
    memcpy(measurement.rate, row + 25, sizeof measurement.rate);
    memcpy(measurement.legs, row + 31, sizeof measurement.legs);
    const double start = seconds();
    status = sptune_controller_step(controller, row[0], &reference, &measurement, &output);
    step_time[k] = seconds() - start;
    if (status != SPTUNE_OK) {
      fprintf(stderr, "sptune_replay: step %zu (t = %.17g s): %s: %s\n", k, row[0], sptune_status_name(status),
              sptune_controller_last_error(controller));
      result = 2;
      break;
    }
    if (memcmp(output.forces, row + 37, sizeof output.forces) != 0) {
      if (differing++ == 0)
        for (int i = 0; i < 6; ++i)
          if (memcmp(&output.forces[i], row + 37 + i, sizeof(double)))
            fprintf(stderr, "sptune_replay: sample %zu (t = %.17g s), leg %d: runtime %.17g N, simulator %.17g N\n", k,
                    row[0], i + 1, output.forces[i], row[37 + i]);
    }
  }
  if (result == 0 && step_time) {
    qsort(step_time, log.rows, sizeof(double), by_value);
    printf("step time: median %.2f us, worst %.2f us over %zu steps\n", 1e6 * step_time[log.rows / 2],
           1e6 * step_time[log.rows - 1], log.rows);
    printf("%zu of %zu samples with forces not bit-identical to the simulator's\n", differing, log.rows);
    result = differing ? 1 : 0;
  }
  sptune_controller_close(controller);
  free(step_time);
  free(log.values);
  free(log_text);
  free(scenario);
  free(gains);
  return result;
}
