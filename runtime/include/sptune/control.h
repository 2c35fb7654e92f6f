/* sptune controller runtime: the control law sptune designed and simulated,
 * for a real-time loop on the machine. See docs/deployment.md.
 *
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * One handle per control loop; any number of handles per process; a handle
 * is used by one thread at a time. sptune_controller_open() reads, checks and
 * prepares everything; after it, sptune_controller_step() and
 * sptune_controller_reset() allocate no memory, throw no exception and take
 * no lock.
 *
 * Units are SI: metres, radians, seconds, newtons. A pose is
 * (x, y, z, alpha, beta, gamma): the platform centre in the base frame and
 * the Z-Y-X Euler angles (R = Rz(gamma) Ry(beta) Rx(alpha)); its rate is the
 * time derivative of those six numbers (not the angular velocity). Legs are
 * in the order of the platform's joint lists (leg i joins base joint i and
 * platform joint i).
 */
#ifndef SPTUNE_CONTROL_H
#define SPTUNE_CONTROL_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define SPTUNE_CONTROL_API
#elif defined(SPTUNE_CONTROL_BUILDING)
#define SPTUNE_CONTROL_API __attribute__((visibility("default")))
#else
#define SPTUNE_CONTROL_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define SPTUNE_CONTROL_VERSION_MAJOR 1
#define SPTUNE_CONTROL_VERSION_MINOR 0

typedef enum sptune_status {
  SPTUNE_OK = 0,
  SPTUNE_ERROR_ARGUMENT = 1,           /* a NULL pointer or an option out of range */
  SPTUNE_ERROR_PARSE = 2,              /* a text is not JSON (or is truncated) */
  SPTUNE_ERROR_FORMAT = 3,             /* JSON, but not a valid gains/controller/scenario file */
  SPTUNE_ERROR_UNKNOWN_CONTROLLER = 4, /* a controller type this runtime does not know */
  SPTUNE_ERROR_OTHER_PLATFORM = 5,     /* the gains were designed for another platform */
  SPTUNE_ERROR_OTHER_SCENARIO = 6,     /* ... for another scenario on this platform (see allow_other_scenario) */
  SPTUNE_ERROR_MEASUREMENT = 7,        /* a measurement of the wrong kind, or not finite */
  SPTUNE_ERROR_ESTIMATE = 8,           /* the pose estimate from leg lengths failed */
  SPTUNE_ERROR_SINGULAR = 9,           /* the controller met a singular Jacobian */
  SPTUNE_ERROR_CONTROLLER = 10,        /* the control law failed (model failure, non-finite output) */
  SPTUNE_ERROR_STATE = 11,             /* a call on a handle whose open failed */
  SPTUNE_ERROR_INTERNAL = 12           /* out of memory or a defect; the message says which */
} sptune_status;

/* What the loop measures at a sample. The kind must be the one the
 * scenario's measurement mode names (sptune_controller_measurement_kind):
 * `ideal` mode takes the pose and its rate; the leg modes take the leg
 * lengths alone (rates and pose are estimated here, as simulated). */
typedef enum sptune_measurement_kind { SPTUNE_MEASURE_POSE = 1, SPTUNE_MEASURE_LEGS = 2 } sptune_measurement_kind;

typedef struct sptune_measurement {
  sptune_measurement_kind kind;
  double pose[6]; /* SPTUNE_MEASURE_POSE */
  double rate[6]; /* SPTUNE_MEASURE_POSE */
  double legs[6]; /* SPTUNE_MEASURE_LEGS: leg lengths, m */
} sptune_measurement;

/* The task-space reference at the sample: pose, its rate, its acceleration. */
typedef struct sptune_reference {
  double pose[6];
  double rate[6];
  double acc[6];
} sptune_reference;

typedef struct sptune_output {
  double forces[6];        /* leg force command, N */
  double sliding[6];       /* the sliding variable, when has_sliding */
  int has_sliding;
  double pose_estimate[6]; /* the pose the law used (NaN when it reads no pose) */
} sptune_output;

typedef struct sptune_open_options {
  /* gains.json of `sptune design` (or a controller file {"type","params"}),
   * as text; NULL: the controller the scenario names. */
  const char* gains_json;
  /* Its path: named in messages, and the folder relative file references
   * (fuzzy systems) are read from. NULL: "<gains>", the working folder. */
  const char* gains_path;
  /* The scenario the gains were designed on (its platform is the model the
   * law uses; its case gives the measurement mode and sample period), as
   * text; NULL: the embedded scenario the gains file names. */
  const char* scenario_json;
  const char* scenario_path; /* as gains_path, for the scenario */
  /* The case whose measurement and sample period the loop follows; NULL:
   * the scenario's first case. */
  const char* case_name;
  /* The seed of the law's random initial state (the NFSMC's network
   * weights); the controller_seed of `sptune simulate --control-log` gives
   * the simulated controller. */
  uint64_t seed;
  /* Non-zero: accept gains designed on another scenario of the same
   * platform (a different platform is always refused). */
  int allow_other_scenario;
} sptune_open_options;

typedef struct sptune_controller sptune_controller;

/* Options with every field at its default (NULLs, seed 0, 0). */
SPTUNE_CONTROL_API void sptune_open_options_init(sptune_open_options* options);

/* Reads and checks the gains and the scenario, builds the controller and
 * resets it. On success *controller is ready to step. On failure too
 * *controller is a handle (unless memory ran out: then NULL) that holds the
 * message for sptune_controller_last_error(); close it either way. */
SPTUNE_CONTROL_API sptune_status sptune_controller_open(const sptune_open_options* options,
                                                        sptune_controller** controller);

/* One control sample at time t (s since the start): the reference and the
 * measurement in, the leg forces out. The first step after open or reset
 * starts the law (integrals at zero, networks at their seeded weights). On
 * an error the output is left untouched, last_error says why, and the handle
 * needs a reset before it steps again. */
SPTUNE_CONTROL_API sptune_status sptune_controller_step(sptune_controller* controller, double t,
                                                        const sptune_reference* reference,
                                                        const sptune_measurement* measurement,
                                                        sptune_output* output);

/* Back to the start: the next step starts the law again. `start_pose` is
 * where the machine stands (the first guess of the pose estimate from leg
 * lengths); NULL: the first step's reference pose. */
SPTUNE_CONTROL_API sptune_status sptune_controller_reset(sptune_controller* controller, const double start_pose[6]);

/* The last error's message ("" after success); valid until the next call on
 * the handle. Accepts NULL (a failed open out of memory). */
SPTUNE_CONTROL_API const char* sptune_controller_last_error(const sptune_controller* controller);

SPTUNE_CONTROL_API void sptune_controller_close(sptune_controller* controller);

/* What the loop must match: the controller type, the sample period it was
 * designed for (s), the computation delay the design assumed (samples: the
 * case's, or the largest the scenario's uncertainty draws), and
 * the measurement kind step() expects. */
SPTUNE_CONTROL_API const char* sptune_controller_type(const sptune_controller* controller);
SPTUNE_CONTROL_API double sptune_controller_sample_period(const sptune_controller* controller);
SPTUNE_CONTROL_API int sptune_controller_computation_delay(const sptune_controller* controller);
SPTUNE_CONTROL_API sptune_measurement_kind sptune_controller_measurement_kind(const sptune_controller* controller);

SPTUNE_CONTROL_API const char* sptune_status_name(sptune_status status);
SPTUNE_CONTROL_API const char* sptune_control_version(void);

#ifdef __cplusplus
}
#endif

#endif /* SPTUNE_CONTROL_H */
