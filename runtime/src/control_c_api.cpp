// The C ABI of libsptune_control (runtime/include/sptune/control.h) over
// ControllerRuntime: no C++ exception crosses it.
#include <new>
#include <string>

#include "lib/version.hpp"
#include "runtime/include/sptune/control.h"
#include "runtime/src/c_enum_value.hpp"
#include "runtime/src/controller_runtime.hpp"

struct sptune_controller {
  std::unique_ptr<sptune::runtime::ControllerRuntime> runtime;  // null when open failed
  std::string open_error;
};

namespace {

std::optional<std::string> text(const char* s) {
  if (!s) return std::nullopt;
  return std::string(s);
}

}  // namespace

extern "C" {

void sptune_open_options_init(sptune_open_options* options) {
  if (options) *options = sptune_open_options{};
}

sptune_status sptune_controller_open(const sptune_open_options* options, sptune_controller** controller) {
  if (!controller) return SPTUNE_ERROR_ARGUMENT;
  *controller = nullptr;
  sptune_controller* handle = new (std::nothrow) sptune_controller;
  if (!handle) return SPTUNE_ERROR_INTERNAL;
  *controller = handle;
  try {
    if (!options) {
      handle->open_error = "no options given";
      return SPTUNE_ERROR_ARGUMENT;
    }
    sptune::runtime::OpenRequest request;
    request.gains_json = text(options->gains_json);
    request.gains_path = text(options->gains_path);
    request.scenario_json = text(options->scenario_json);
    request.scenario_path = text(options->scenario_path);
    request.case_name = text(options->case_name);
    request.seed = options->seed;
    request.allow_other_scenario = options->allow_other_scenario != 0;
    handle->runtime = std::make_unique<sptune::runtime::ControllerRuntime>(request);
    return SPTUNE_OK;
  } catch (const sptune::runtime::OpenError& e) {
    handle->open_error = e.what();
    return e.status();
  } catch (const std::bad_alloc&) {
    handle->open_error = "out of memory";
    return SPTUNE_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    handle->open_error = std::string("internal error: ") + e.what();
    return SPTUNE_ERROR_INTERNAL;
  } catch (...) {
    handle->open_error = "internal error";
    return SPTUNE_ERROR_INTERNAL;
  }
}

sptune_status sptune_controller_step(sptune_controller* c, double t, const sptune_reference* reference,
                                     const sptune_measurement* measurement, sptune_output* output) {
  if (!c) return SPTUNE_ERROR_ARGUMENT;
  if (!c->runtime) return SPTUNE_ERROR_STATE;
  if (!reference || !measurement || !output) return SPTUNE_ERROR_ARGUMENT;
  return c->runtime->step(t, *reference, *measurement, *output);
}

sptune_status sptune_controller_reset(sptune_controller* c, const double start_pose[6]) {
  if (!c) return SPTUNE_ERROR_ARGUMENT;
  if (!c->runtime) return SPTUNE_ERROR_STATE;
  c->runtime->reset(start_pose);
  return SPTUNE_OK;
}

const char* sptune_controller_last_error(const sptune_controller* c) {
  if (!c) return "no controller (out of memory, or a NULL handle)";
  return c->runtime ? c->runtime->last_error() : c->open_error.c_str();
}

void sptune_controller_close(sptune_controller* c) { delete c; }

const char* sptune_controller_type(const sptune_controller* c) {
  return c && c->runtime ? c->runtime->type().c_str() : "";
}

double sptune_controller_sample_period(const sptune_controller* c) {
  return c && c->runtime ? c->runtime->sample_period() : 0.0;
}

int sptune_controller_computation_delay(const sptune_controller* c) {
  return c && c->runtime ? c->runtime->computation_delay() : 0;
}

sptune_measurement_kind sptune_controller_measurement_kind(const sptune_controller* c) {
  return c && c->runtime ? c->runtime->measurement_kind() : SPTUNE_MEASURE_POSE;
}

const char* sptune_status_name(sptune_status status) {
  switch (sptune::runtime::c_enum_value(status)) {
    case SPTUNE_OK: return "ok";
    case SPTUNE_ERROR_ARGUMENT: return "argument";
    case SPTUNE_ERROR_PARSE: return "parse";
    case SPTUNE_ERROR_FORMAT: return "format";
    case SPTUNE_ERROR_UNKNOWN_CONTROLLER: return "unknown_controller";
    case SPTUNE_ERROR_OTHER_PLATFORM: return "other_platform";
    case SPTUNE_ERROR_OTHER_SCENARIO: return "other_scenario";
    case SPTUNE_ERROR_MEASUREMENT: return "measurement";
    case SPTUNE_ERROR_ESTIMATE: return "estimate";
    case SPTUNE_ERROR_SINGULAR: return "singular";
    case SPTUNE_ERROR_CONTROLLER: return "controller";
    case SPTUNE_ERROR_STATE: return "state";
    case SPTUNE_ERROR_INTERNAL: return "internal";
  }
  return "unknown status";
}

const char* sptune_control_version(void) { return sptune::kVersion; }

}  // extern "C"
