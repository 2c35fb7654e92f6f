#include "lib/model/platform_dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

#include "lib/model/rotation.hpp"

namespace sptune {
namespace {

using Mat3x6 = Eigen::Matrix<double, 3, 6>;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
  return s;
}

// Velocity Jacobian of a point fixed to the platform at rho = R*p (base frame):
// v = rdot + omega x rho = [I, -[rho]x E] Xd.
Mat3x6 point_jacobian(const Vec3& rho, const Mat3& e) {
  Mat3x6 j;
  j.leftCols<3>().setIdentity();
  j.rightCols<3>().noalias() = -skew(rho) * e;
  return j;
}

}  // namespace

std::string_view to_string(DynamicsStatus s) {
  switch (s) {
    case DynamicsStatus::ok: return "ok";
    case DynamicsStatus::degenerate_leg: return "degenerate_leg";
    case DynamicsStatus::singular_mass: return "singular_mass";
    case DynamicsStatus::non_finite: return "non_finite";
  }
  return "unknown";
}

DynamicsStatus compute_dynamics(const Platform& platform, const Vec6& pose, const Vec6& rate, DynamicsData& d) {
  if (!pose.allFinite() || !rate.allFinite()) return DynamicsStatus::non_finite;
  LegKinematics& k = d.kin;
  if (!compute_leg_kinematics(platform, pose, k)) return DynamicsStatus::degenerate_leg;
  const double g = platform.gravity();
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 theta_dot = rate.tail<3>();
  d.omega.noalias() = k.rate_map * theta_dot;
  const Vec3& w = d.omega;
  const Vec3 alpha_bias = euler_rate_map_bias(pose(kBeta), pose(kGamma), theta_dot);
  d.leg_rates.noalias() = k.jacobian * rate;

  // Platform + payload: one rigid body.
  const RigidBodySpec& body = platform.moving_body();
  const Vec3 rho = k.rotation * body.com;
  const Mat3x6 jv = point_jacobian(rho, k.rate_map);
  Mat3x6 jw;
  jw.leftCols<3>().setZero();
  jw.rightCols<3>() = k.rate_map;
  const Mat3 inertia_world = k.rotation * body.inertia * k.rotation.transpose();
  const Vec3 acc_bias = alpha_bias.cross(rho) + w.cross(w.cross(rho));
  const Vec3 iw = inertia_world * w;
  d.mass.noalias() = body.mass * jv.transpose() * jv;
  d.mass.noalias() += jw.transpose() * inertia_world * jw;
  d.coriolis.noalias() = body.mass * jv.transpose() * acc_bias;
  d.coriolis.noalias() += jw.transpose() * (inertia_world * alpha_bias + w.cross(iw));
  d.gravity.noalias() = (body.mass * g) * jv.transpose() * ez;

  // Legs. Both parts turn with omega_i = a x Pdot / q (no spin), so the axial
  // inertias drop out; see docs/model.md for the 3x3 leg mass matrix.
  const LegPartSpec& lo = platform.legs().lower;
  const LegPartSpec& up = platform.legs().upper;
  const double inertia_t = lo.transverse_inertia + up.transverse_inertia;
  for (int i = 0; i < 6; ++i) {
    const Vec3 rho_i = k.rotated.col(i);
    const Mat3x6 jp = point_jacobian(rho_i, k.rate_map);
    const Vec3 a = k.axes.col(i);
    const double q = k.lengths(i);
    const Vec3 pdot = jp * rate;
    const double qdot = d.leg_rates(i);
    const Vec3 adot = (pdot - qdot * a) / q;
    const Mat3 proj = Mat3::Identity() - a * a.transpose();
    // Velocity-product accelerations (the accelerations when Xdd = 0).
    const Vec3 pdd = alpha_bias.cross(rho_i) + w.cross(w.cross(rho_i));
    const double qdd = adot.dot(pdot) + a.dot(pdd);
    const Vec3 add = (pdd - qdd * a - 2.0 * qdot * adot) / q;
    const Vec3 acc_lower = lo.com_distance * add;
    const Vec3 acc_upper = pdd - up.com_distance * add;
    // CG velocities: v_lower = A_l Pdot, v_upper = A_u Pdot, omega = A_w Pdot.
    const Mat3 a_lower = (lo.com_distance / q) * proj;
    const Mat3 a_upper = Mat3::Identity() - (up.com_distance / q) * proj;
    const double ku = 1.0 - up.com_distance / q;
    const double m_trans = up.mass * ku * ku + (lo.mass * lo.com_distance * lo.com_distance + inertia_t) / (q * q);
    const Mat3 m_leg = up.mass * (a * a.transpose()) + m_trans * proj;
    // A_w^T (a x add) = proj * add / q
    const Vec3 bias = lo.mass * (a_lower.transpose() * acc_lower) + up.mass * (a_upper.transpose() * acc_upper) +
                      (inertia_t / q) * (proj * add);
    const Vec3 grav = g * (lo.mass * a_lower.transpose() + up.mass * a_upper.transpose()) * ez;
    d.mass.noalias() += jp.transpose() * m_leg * jp;
    d.coriolis.noalias() += jp.transpose() * bias;
    d.gravity.noalias() += jp.transpose() * grav;
  }
  // Each term is symmetric in exact arithmetic; make the sum symmetric to the bit.
  d.mass = 0.5 * (d.mass + d.mass.transpose()).eval();
  d.mass_ldlt.compute(d.mass);
  if (d.mass_ldlt.info() != Eigen::Success || !(d.mass_ldlt.vectorD().array() > 0.0).all())
    return DynamicsStatus::singular_mass;
  if (!d.coriolis.allFinite() || !d.gravity.allFinite()) return DynamicsStatus::non_finite;
  return DynamicsStatus::ok;
}

DynamicsStatus forward_dynamics(const Platform& platform, const Vec6& pose, const Vec6& rate, const Vec6& net_forces,
                                DynamicsData& d, Vec6& acceleration) {
  const DynamicsStatus s = compute_dynamics(platform, pose, rate, d);
  if (s != DynamicsStatus::ok) return s;
  if (!net_forces.allFinite()) return DynamicsStatus::non_finite;
  acceleration = d.mass_ldlt.solve(d.kin.jacobian.transpose() * net_forces - d.coriolis - d.gravity);
  return acceleration.allFinite() ? DynamicsStatus::ok : DynamicsStatus::non_finite;
}

bool static_leg_forces(const DynamicsData& d, Vec6& forces) {
  const Eigen::PartialPivLU<Mat6> lu(d.kin.jacobian.transpose());
  if (!(std::abs(lu.determinant()) > 1e-12)) return false;
  forces = lu.solve(d.gravity);
  return forces.allFinite();
}

double kinetic_energy(const DynamicsData& d, const Vec6& rate) { return 0.5 * rate.dot(d.mass * rate); }

double potential_energy(const Platform& platform, const Vec6& pose) {
  LegKinematics k;
  compute_leg_kinematics(platform, pose, k);
  const RigidBodySpec& body = platform.moving_body();
  const LegPartSpec& lo = platform.legs().lower;
  const LegPartSpec& up = platform.legs().upper;
  double mz = body.mass * (pose(kZ) + (k.rotation * body.com)(2));
  for (int i = 0; i < 6; ++i) {
    const double az = k.axes(2, i);
    mz += lo.mass * (platform.base_joints()(2, i) + lo.com_distance * az);
    mz += up.mass * (k.joints(2, i) - up.com_distance * az);
  }
  return platform.gravity() * mz;
}

}  // namespace sptune
