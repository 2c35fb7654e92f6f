#include "lib/model/rotation.hpp"

#include <cmath>

namespace sptune {

Mat3 rotation_zyx(double alpha, double beta, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Mat3 r;
  r << cg * cb, -sg * ca + cg * sb * sa, sg * sa + ca * cg * sb,  //
      cb * sg, cg * ca + sa * sb * sg, -sa * cg + ca * sg * sb,   //
      -sb, cb * sa, cb * ca;
  return r;
}

Mat3 euler_rate_map(double /*alpha*/, double beta, double gamma) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Mat3 e;
  e << cb * cg, -sg, 0.0,  //
      cb * sg, cg, 0.0,    //
      -sb, 0.0, 1.0;
  return e;
}

Vec3 euler_rate_map_bias(double beta, double gamma, const Vec3& th) {
  const double cb = std::cos(beta), sb = std::sin(beta), cg = std::cos(gamma), sg = std::sin(gamma);
  const double bd = th(1), gd = th(2);
  const Vec3 col0_dot(-sb * cg * bd - cb * sg * gd, -sb * sg * bd + cb * cg * gd, -cb * bd);
  const Vec3 col1_dot(-cg * gd, -sg * gd, 0.0);
  return th(0) * col0_dot + th(1) * col1_dot;
}

}  // namespace sptune
