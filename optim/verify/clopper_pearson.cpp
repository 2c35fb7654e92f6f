#include "optim/verify/clopper_pearson.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <stdexcept>

namespace sptune {

std::array<double, 2> clopper_pearson(long failures, long samples, double confidence) {
  if (samples <= 0 || failures < 0 || failures > samples || !(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("clopper_pearson: need 0 <= failures <= samples, samples > 0, 0 < confidence < 1");
  const double alpha = 1.0 - confidence;
  const double k = static_cast<double>(failures), n = static_cast<double>(samples);
  const double lower = failures == 0 ? 0.0 : boost::math::ibeta_inv(k, n - k + 1.0, alpha / 2.0);
  const double upper = failures == samples ? 1.0 : boost::math::ibeta_inv(k + 1.0, n - k, 1.0 - alpha / 2.0);
  return {lower, upper};
}

}  // namespace sptune
