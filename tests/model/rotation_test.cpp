#include "lib/model/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace sptune {
namespace {

TEST(Rotation, MatchesProductOfElementaryRotations) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int n = 0; n < 100; ++n) {
    const double a = u(rng), b = u(rng), g = u(rng);
    const Mat3 expected = (Eigen::AngleAxisd(g, Vec3::UnitZ()) * Eigen::AngleAxisd(b, Vec3::UnitY()) *
                           Eigen::AngleAxisd(a, Vec3::UnitX()))
                              .toRotationMatrix();
    EXPECT_LT((rotation_zyx(a, b, g) - expected).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Rotation, RateMapGivesAngularVelocity) {
  // skew(omega) = Rdot R^T, with Rdot by central differences along the Euler rates.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 100; ++n) {
    const Vec3 th(u(rng), u(rng), u(rng)), rate(u(rng), u(rng), u(rng));
    const double h = 1e-6;
    const Vec3 tp = th + h * rate, tm = th - h * rate;
    const Mat3 rdot = (rotation_zyx(tp(0), tp(1), tp(2)) - rotation_zyx(tm(0), tm(1), tm(2))) / (2 * h);
    const Mat3 w = rdot * rotation_zyx(th(0), th(1), th(2)).transpose();
    const Vec3 omega_fd(w(2, 1), w(0, 2), w(1, 0));
    const Vec3 omega = euler_rate_map(th(0), th(1), th(2)) * rate;
    EXPECT_LT((omega - omega_fd).norm(), 1e-8);
  }
}

}  // namespace
}  // namespace sptune
