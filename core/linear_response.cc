#include "core/linear_response.h"

#include <cmath>

#include "core/error.h"

namespace slidelab {

namespace {

using Complex = std::complex<double>;

// phi1(z) = (e^z - 1) / z and phi2(z) = (e^z - 1 - z) / z^2, by series where the closed form cancels.
void Phi12(Complex z, Complex* phi1, Complex* phi2) {
  if (std::abs(z) < 0.5) {
    Complex term1 = 1.0;  // z^k / (k+1)!
    Complex term2 = 0.5;  // z^k / (k+2)!
    Complex sum1 = term1;
    Complex sum2 = term2;
    for (int k = 1; k < 18; ++k) {
      term1 *= z / static_cast<double>(k + 1);
      term2 *= z / static_cast<double>(k + 2);
      sum1 += term1;
      sum2 += term2;
    }
    *phi1 = sum1;
    *phi2 = sum2;
    return;
  }
  const Complex e = std::exp(z);
  *phi1 = (e - 1.0) / z;
  *phi2 = (e - 1.0 - z) / (z * z);
}

Complex Phi1(Complex z) {
  Complex phi1, phi2;
  Phi12(z, &phi1, &phi2);
  return phi1;
}

}  // namespace

LinearResponse::LinearResponse(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                               const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& direction)
    : n_(static_cast<int>(mass.rows())), damping_(damping), stiffness_(stiffness), direction_(direction) {
  if (n_ == 0) return;
  mass_inverse_ = mass.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n_, 2 * n_);
  a.topRightCorner(n_, n_).setIdentity();
  a.bottomLeftCorner(n_, n_) = -mass_inverse_ * stiffness;
  a.bottomRightCorner(n_, n_) = -mass_inverse_ * damping;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
  lambda_ = solver.eigenvalues();
  modes_ = solver.eigenvectors();
  Eigen::FullPivLU<Eigen::MatrixXcd> lu(modes_);
  if (lu.rcond() < 1e-10) {
    throw UnsupportedError("the body's modes coincide (a critically damped or repeated mode), so the exact "
                           "solution cannot be diagonalised; change body.damping.ratio slightly");
  }
  modes_inverse_ = lu.inverse();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * n_);
  b.tail(n_) = mass_inverse_ * direction;
  forcing_modal_ = modes_inverse_ * b.cast<Complex>();
}

LinearResponse::ComplexVector LinearResponse::ToModal(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
  Eigen::VectorXcd z(2 * n_);
  z.head(n_) = u.cast<Complex>();
  z.tail(n_) = v.cast<Complex>();
  return modes_inverse_ * z;
}

void LinearResponse::ToPhysical(const ComplexVector& y, Eigen::VectorXd* u, Eigen::VectorXd* v) const {
  const Eigen::VectorXcd z = modes_ * y;
  *u = z.head(n_).real();
  *v = z.tail(n_).real();
}

LinearResponse::ComplexVector LinearResponse::Rate(const ComplexVector& y, double f) const {
  return lambda_.cwiseProduct(y) + forcing_modal_ * f;
}

Eigen::VectorXd LinearResponse::Acceleration(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double f) const {
  return mass_inverse_ * (direction_ * f - damping_ * v - stiffness_ * u);
}

Eigen::RowVectorXcd LinearResponse::ModalRow(const Eigen::RowVectorXd& physical) const {
  return physical.cast<Complex>() * modes_;
}

double LinearResponse::Project(const Eigen::RowVectorXcd& row, const ComplexVector& y) const {
  return row.transpose().cwiseProduct(y).sum().real();  // sum_k row_k y_k, no conjugation
}

double LinearResponse::ProjectRate(const Eigen::RowVectorXcd& row, const ComplexVector& y, double f) const {
  Complex sum = 0.0;
  for (int k = 0; k < 2 * n_; ++k) sum += row[k] * (lambda_[k] * y[k] + forcing_modal_[k] * f);
  return sum.real();
}

double LinearResponse::ProjectSecondRate(const Eigen::RowVectorXcd& row, const ComplexVector& y, double f,
                                         double f_rate) const {
  Complex sum = 0.0;
  for (int k = 0; k < 2 * n_; ++k) {
    const Complex rate = lambda_[k] * y[k] + forcing_modal_[k] * f;
    sum += row[k] * (lambda_[k] * rate + forcing_modal_[k] * f_rate);
  }
  return sum.real();
}

bool LinearResponse::StepCoefficients::matches(double tau_in, const StepForcing& forcing) const {
  if (tau_in != tau || forcing.term_count != omega_count) return false;
  for (int j = 0; j < omega_count; ++j) {
    if (forcing.terms[j].omega != omegas[j]) return false;
  }
  return true;
}

LinearResponse::StepCoefficients LinearResponse::Coefficients(double tau, const StepForcing& forcing) const {
  StepCoefficients c;
  c.tau = tau;
  c.omega_count = forcing.term_count;
  const int m = 2 * n_;
  c.decay.resize(m);
  c.line0.resize(m);
  c.line1.resize(m);
  for (int j = 0; j < c.omega_count; ++j) {
    c.omegas[j] = forcing.terms[j].omega;
    c.plus[j].resize(m);
    c.minus[j].resize(m);
  }
  for (int k = 0; k < m; ++k) {
    const Complex z = lambda_[k] * tau;
    Complex phi1, phi2;
    Phi12(z, &phi1, &phi2);
    c.decay[k] = std::exp(z);
    c.line0[k] = tau * phi1;
    c.line1[k] = tau * tau * phi2;
    // int_0^tau e^{lambda (tau - s)} e^{mu s} ds = tau e^{lambda tau} phi1((mu - lambda) tau).
    for (int j = 0; j < c.omega_count; ++j) {
      const Complex i_omega(0.0, c.omegas[j]);
      c.plus[j][k] = tau * c.decay[k] * Phi1((i_omega - lambda_[k]) * tau);
      c.minus[j][k] = tau * c.decay[k] * Phi1((-i_omega - lambda_[k]) * tau);
    }
  }
  return c;
}

void LinearResponse::Advance(ComplexVector* y, const StepCoefficients& c, const StepForcing& f) const {
  // sin(p + w s) = (e^{ip} e^{iws} - e^{-ip} e^{-iws}) / 2i.
  std::array<Complex, 3> plus_weight;
  std::array<Complex, 3> minus_weight;
  for (int j = 0; j < f.term_count; ++j) {
    const Complex e(std::cos(f.terms[j].phase), std::sin(f.terms[j].phase));
    plus_weight[j] = f.terms[j].amplitude * e / Complex(0.0, 2.0);
    minus_weight[j] = -f.terms[j].amplitude * std::conj(e) / Complex(0.0, 2.0);
  }
  for (int k = 0; k < 2 * n_; ++k) {
    Complex forced = f.offset * c.line0[k] + f.slope * c.line1[k];
    for (int j = 0; j < f.term_count; ++j) forced += plus_weight[j] * c.plus[j][k] + minus_weight[j] * c.minus[j][k];
    (*y)[k] = c.decay[k] * (*y)[k] + forcing_modal_[k] * forced;
  }
}

}  // namespace slidelab
