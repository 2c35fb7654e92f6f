#pragma once
// The SUNDIALS context each integrator owns. Its creation is the call whose
// signature changed between SUNDIALS 6 and 7, so it is written once, here.
#include <sundials/sundials_context.h>

namespace sptune {

// Throws std::runtime_error when SUNDIALS cannot create it.
SUNContext make_sundials_context();

}  // namespace sptune
