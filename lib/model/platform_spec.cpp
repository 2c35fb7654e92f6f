#include "lib/model/platform_spec.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace sptune {

void JointLayoutSpec::check(const FieldChecker& c) const {
  const bool circle = radius || angles;
  if (circle && points) c.fail("", "give either radius + angles or points, not both");
  if (!circle && !points) c.fail("", "missing joint layout: give radius + angles, or points");
  if (circle && !(radius && angles)) c.fail(radius ? "angles" : "radius", "missing: radius and angles go together");
  const auto p = positions();
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if ((p[i] - p[j]).norm() < 1e-6)
        c.fail(points ? "points" : "angles", "joints " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                                                 " coincide (closer than 1e-6 m)");
}

std::array<Vec3, 6> JointLayoutSpec::positions() const {
  if (points) return *points;
  std::array<Vec3, 6> p;
  for (int i = 0; i < 6; ++i) {
    const double a = angles ? (*angles)[i] : 0.0;
    const double r = radius.value_or(0.0);
    p[i] = Vec3(r * std::cos(a), r * std::sin(a), height);
  }
  return p;
}

void RigidBodySpec::check(const FieldChecker& c) const {
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(scale, 1.0))
    c.fail("inertia", "inertia tensor must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
  const Vec3 m = eig.eigenvalues();
  if (!(m.minCoeff() > 0.0)) {
    std::ostringstream s;
    s << "inertia tensor must be positive definite (smallest principal moment " << m.minCoeff() << " kg*m^2)";
    c.fail("inertia", s.str());
  }
  // Principal moments of a real body obey the triangle inequality.
  if (m(0) + m(1) < m(2) * (1.0 - 1e-9))
    c.fail("inertia", "principal moments violate the triangle inequality I1 + I2 >= I3: no real body has them");
}

void WorkspaceSpec::check(const FieldChecker& c) const {
  for (int i = 0; i < 6; ++i)
    if (!(lower(i) < upper(i)))
      c.fail("lower", "workspace lower limit of " + std::string(kDofNames[i]) + " must be below its upper limit");
}

void StrokeSpec::check(const FieldChecker& c) const {
  if (!(min_length < max_length)) c.fail("min_length", "the stroke's min_length must be below its max_length");
}

std::string StrokeSpec::describe_outside(int leg, double length) const {
  std::ostringstream s;
  s.precision(6);
  s << "leg " << leg + 1 << " length " << length << " m "
    << (length < min_length ? "below min_length " : "above max_length ")
    << (length < min_length ? min_length : max_length) << " m";
  return s.str();
}

void PlatformSpec::check(const FieldChecker& c) const {
  if (!workspace.contains(home_pose)) c.fail("home_pose", "home pose lies outside the workspace limits");
  if (home_pose(kZ) <= 0.0) c.fail("home_pose", "platform must be above the base (z > 0)");
}

}  // namespace sptune
