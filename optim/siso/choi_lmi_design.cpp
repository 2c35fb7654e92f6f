#include "optim/siso/choi_lmi_design.hpp"

#include <Eigen/LU>

namespace sptune {

using lmi::AffineMatrix;
using siso::ChoiPlant;

ChoiLmiDesign design_choi_lmi(const ChoiLmiOptions& o) {
  const Eigen::MatrixXd A = ChoiPlant::A(), B = ChoiPlant::B(), D = ChoiPlant::D(), EA = ChoiPlant::E_A(),
                        EB = ChoiPlant::E_B();
  const Eigen::MatrixXd Qinv = o.Q.inverse();
  const Eigen::MatrixXd Rinv = Eigen::MatrixXd::Constant(1, 1, 1.0 / o.R);

  lmi::LmiProblem p;
  const AffineMatrix X = p.symmetric(3);
  const AffineMatrix L = p.full(1, 3);
  const AffineMatrix Lam = p.diagonal(3);
  const AffineMatrix W = p.symmetric(3);
  const AffineMatrix I3 = AffineMatrix::identity(3), Z31 = AffineMatrix::zero(3, 1), Z13 = AffineMatrix::zero(1, 3),
                     Z33 = AffineMatrix::zero(3, 3);
  const AffineMatrix EK = EA * X + EB * L;
  const AffineMatrix top = A * X + X * A.transpose() + B * L + L.transpose() * B.transpose() + D * Lam * D.transpose();
  const AffineMatrix M = AffineMatrix::blocks({{top, EK.transpose(), X, L.transpose()},
                                               {EK, -Lam, Z33, Z31},
                                               {X, Z33, AffineMatrix(-Qinv), Z31},
                                               {L, Z13, Z13, AffineMatrix(-Rinv)}});
  const double eps = o.margin;
  ChoiLmiDesign out;
  auto require = [&](const std::string& name, const AffineMatrix& F) {
    p.require_psd(name, F);
    out.block_names.push_back(name);
  };
  require("X - margin I >= 0", X - eps * I3);
  require("Lambda - margin I >= 0", Lam - eps * I3);
  require("[W I; I X] >= 0", AffineMatrix::blocks({{W, I3}, {I3, X}}));
  require("-(guaranteed-cost LMI) - margin I >= 0", -M - eps * AffineMatrix::identity(M.rows()));
  p.minimise(trace(W));

  out.sdp = lmi::solve_sdp(p);
  out.feasible = out.sdp.solved();
  out.X = X.value(out.sdp.x);
  out.lambda = Lam.value(out.sdp.x).diagonal();
  out.cost_bound = trace(W).value(out.sdp.x)(0, 0);
  if (out.feasible) {
    const siso::Mat3 P = out.X.inverse();
    const Eigen::RowVector3d Lv = L.value(out.sdp.x);
    out.K = -(Lv * P);
    const Eigen::RowVector3d S = ChoiPlant::B().transpose() * P;
    out.G = S / (S * ChoiPlant::B()).value();
  }
  return out;
}

}  // namespace sptune
