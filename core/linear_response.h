#pragma once
// Exact propagation of a linear body, mass u'' + damping u' + stiffness u = direction f(t), over a
// step on which f is a line plus sinusoids: the first-order system z = [u; u'] is diagonalised once
// (complex modes, any damping), and each modal coordinate is advanced in closed form. Evaluating the
// state at any time inside a step is as exact as at its end, which is what event location needs.

#include <Eigen/Dense>

#include <array>
#include <complex>

namespace slidelab {

// f(t0 + s) = offset + slope s + sum amplitude_j sin(phase_j + omega_j s), for s in [0, tau].
struct StepForcing {
  double offset = 0.0;
  double slope = 0.0;
  struct Term {
    double amplitude = 0.0;
    double omega = 0.0;
    double phase = 0.0;  // at the start of the step
  };
  std::array<Term, 3> terms{};
  int term_count = 0;
};

class LinearResponse {
 public:
  using ComplexVector = Eigen::VectorXcd;

  // Throws UnsupportedError when the system has coinciding (defective) modes.
  LinearResponse(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping, const Eigen::MatrixXd& stiffness,
                 const Eigen::VectorXd& direction);

  int size() const { return n_; }
  ComplexVector ToModal(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const;
  void ToPhysical(const ComplexVector& y, Eigen::VectorXd* u, Eigen::VectorXd* v) const;
  // d/dt of the modal state for forcing value f.
  ComplexVector Rate(const ComplexVector& y, double f) const;
  // u'' at a physical state for forcing value f.
  Eigen::VectorXd Acceleration(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double f) const;

  // Row vectors r with a scalar quantity q = Re(r . y) of the state: `physical` holds the weights of
  // [u; u'] (q = w_u . u + w_v . u').
  Eigen::RowVectorXcd ModalRow(const Eigen::RowVectorXd& physical) const;
  // Re(row . y) and its time derivative Re(row . Rate(y, f)), fused.
  double Project(const Eigen::RowVectorXcd& row, const ComplexVector& y) const;
  double ProjectRate(const Eigen::RowVectorXcd& row, const ComplexVector& y, double f) const;
  // The second time derivative, for forcing value f and its rate f_rate.
  double ProjectSecondRate(const Eigen::RowVectorXcd& row, const ComplexVector& y, double f, double f_rate) const;

  // What a step of length tau needs, for the forcing's sinusoid frequencies `omegas`.
  struct StepCoefficients {
    double tau = -1.0;
    std::array<double, 3> omegas{};
    int omega_count = 0;
    ComplexVector decay;  // e^{lambda tau}
    ComplexVector line0;  // int_0^tau e^{lambda (tau - s)} ds
    ComplexVector line1;  // int_0^tau e^{lambda (tau - s)} s ds
    std::array<ComplexVector, 3> plus;   // int_0^tau e^{lambda (tau - s)} e^{+i omega s} ds
    std::array<ComplexVector, 3> minus;  // int_0^tau e^{lambda (tau - s)} e^{-i omega s} ds
    bool matches(double tau_in, const StepForcing& forcing) const;
  };
  StepCoefficients Coefficients(double tau, const StepForcing& forcing) const;
  void Advance(ComplexVector* y, const StepCoefficients& coefficients, const StepForcing& forcing) const;

 private:
  int n_ = 0;
  Eigen::VectorXcd lambda_;
  Eigen::MatrixXcd modes_;          // columns: eigenvectors of the first-order system (2n x 2n)
  Eigen::MatrixXcd modes_inverse_;
  Eigen::VectorXcd forcing_modal_;  // modes^-1 [0; mass^-1 direction]
  Eigen::MatrixXd mass_inverse_;
  Eigen::MatrixXd damping_;
  Eigen::MatrixXd stiffness_;
  Eigen::VectorXd direction_;
};

}  // namespace slidelab
