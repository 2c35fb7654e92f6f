#include "lib/sim/force_spectrum.hpp"

#include <algorithm>
#include <complex>

#include <unsupported/Eigen/FFT>

namespace sptune {

double dominant_force_frequency(const std::vector<double>& forces, std::size_t samples, double sample_period) {
  if (samples < 4 || forces.size() < 6 * samples) return 0.0;
  std::size_t n = 1;
  while (n < samples) n *= 2;
  Eigen::FFT<double> fft;
  std::vector<double> x(n);
  std::vector<std::complex<double>> spectrum;
  std::vector<double> power(n / 2 + 1, 0.0);
  for (std::size_t leg = 0; leg < 6; ++leg) {
    double mean = 0.0;
    for (std::size_t k = 0; k < samples; ++k) mean += forces[6 * k + leg];
    mean /= static_cast<double>(samples);
    for (std::size_t k = 0; k < samples; ++k) x[k] = forces[6 * k + leg] - mean;
    std::fill(x.begin() + static_cast<std::ptrdiff_t>(samples), x.end(), 0.0);
    fft.fwd(spectrum, x);
    for (std::size_t k = 1; k <= n / 2; ++k) power[k] += std::norm(spectrum[k]);
  }
  // power[0] stays 0: a bin above it is a peak, the lowest on a tie.
  const std::size_t best = static_cast<std::size_t>(std::max_element(power.begin(), power.end()) - power.begin());
  return static_cast<double>(best) / (static_cast<double>(n) * sample_period);
}

}  // namespace sptune
