#include "lib/sim/sundials_context.hpp"

#include <sundials/sundials_config.h>

#include <stdexcept>

namespace sptune {

SUNContext make_sundials_context() {
  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  const int status = SUNContext_Create(SUN_COMM_NULL, &ctx);
#else
  const int status = SUNContext_Create(nullptr, &ctx);
#endif
  if (status != 0 || ctx == nullptr) throw std::runtime_error("SUNContext_Create failed");
  return ctx;
}

}  // namespace sptune
