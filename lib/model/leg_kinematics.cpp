#include "lib/model/leg_kinematics.hpp"

#include <Eigen/SVD>
#include <limits>

#include "lib/model/rotation.hpp"

namespace sptune {

bool compute_leg_kinematics(const Platform& platform, const Vec6& pose, LegKinematics& out) {
  out.rotation = rotation_zyx(pose(kAlpha), pose(kBeta), pose(kGamma));
  out.rate_map = euler_rate_map(pose(kAlpha), pose(kBeta), pose(kGamma));
  out.rotated.noalias() = out.rotation * platform.platform_joints();
  const Vec3 r = pose.head<3>();
  bool ok = true;
  for (int i = 0; i < 6; ++i) {
    out.joints.col(i) = out.rotated.col(i) + r;
    const Vec3 leg = out.joints.col(i) - platform.base_joints().col(i);
    const double len = leg.norm();
    out.lengths(i) = len;
    if (!(len > 1e-9)) {
      ok = false;
      out.axes.col(i).setZero();
      out.jacobian.row(i).setZero();
      continue;
    }
    const Vec3 a = leg / len;
    out.axes.col(i) = a;
    // qdot_i = a.(rdot + omega x Rp_i) = a.rdot + (Rp_i x a).omega
    const Vec3 moment = out.rotated.col(i).cross(a);
    out.jacobian.block<1, 3>(i, 0) = a.transpose();
    out.jacobian.block<1, 3>(i, 3) = moment.transpose() * out.rate_map;
  }
  return ok;
}

Vec6 leg_lengths(const Platform& platform, const Vec6& pose) {
  const Mat3 rot = rotation_zyx(pose(kAlpha), pose(kBeta), pose(kGamma));
  Vec6 q;
  for (int i = 0; i < 6; ++i)
    q(i) = (rot * platform.platform_joints().col(i) + pose.head<3>() - platform.base_joints().col(i)).norm();
  return q;
}

Vec6 leg_bias_accelerations(const LegKinematics& k, const Vec6& pose, const Vec6& rate) {
  const Vec3 w = k.rate_map * rate.tail<3>();
  const Vec3 alpha_bias = euler_rate_map_bias(pose(kBeta), pose(kGamma), rate.tail<3>());
  const Vec3 rdot = rate.head<3>();
  Vec6 out;
  for (int i = 0; i < 6; ++i) {
    const Vec3 rho = k.rotated.col(i);
    const Vec3 a = k.axes.col(i);
    const Vec3 pdot = rdot + w.cross(rho);
    const Vec3 pdd = alpha_bias.cross(rho) + w.cross(w.cross(rho));
    const double along = a.dot(pdot);
    // qdd = adot.Pdot + a.Pdd with adot = (Pdot - (a.Pdot) a) / q
    out(i) = (pdot.squaredNorm() - along * along) / k.lengths(i) + a.dot(pdd);
  }
  return out;
}

double jacobian_condition(const Mat6& jacobian) {
  const Eigen::JacobiSVD<Mat6> svd(jacobian);
  const Vec6 s = svd.singularValues();
  if (!(s(5) > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / s(5);
}

}  // namespace sptune
