#include "core/sliding_solver.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/friction.h"
#include "core/linear_response.h"
#include "core/slip_integrator.h"
#include "core/table_forcing.h"

namespace slidelab {

namespace {

using ComplexVector = LinearResponse::ComplexVector;

// int_a^b f dt from values and slopes at both ends (corrected trapezoid, exact for cubics).
double HermiteIntegral(double f_a, double rate_a, double f_b, double rate_b, double h) {
  return 0.5 * h * (f_a + f_b) + h * h / 12.0 * (rate_a - rate_b);
}

enum class Phase { kStick, kSlip };

class Solver {
 public:
  Solver(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings, Result* result);
  SolverStats Run();

 private:
  // The state of the current phase at one time.
  struct State {
    double t = 0.0;
    ComplexVector y;  // modal coordinates of the current phase's LinearResponse
    double s = 0.0;   // m
    double sv = 0.0;  // m/s
    bool left = false;  // at a breakpoint of the table, reached from the left (one-sided a_g, jerk)
    Side side() const { return left ? Side::kLeft : Side::kRight; }
  };
  // Everything at a state that the energy terms, events and rows need.
  struct Look {
    Eigen::VectorXd u, v, acc;  // plates relative to the base: m, m/s, m/s^2
    double friction = 0.0;      // N
    double friction_rate = 0.0; // N/s (stick)
    double shear = 0.0;         // N
    double sliding_acc = 0.0;   // m/s^2
    double damping_power = 0.0, damping_power_rate = 0.0;  // W, W/s
    double input_power = 0.0, input_power_rate = 0.0;      // W, W/s
  };

  const LinearResponse& response() const { return phase_ == Phase::kStick ? *stick_ : *slip_; }
  const Eigen::RowVectorXcd& shear_row() const { return phase_ == Phase::kStick ? stick_shear_ : slip_shear_; }
  StepForcing Forcing(double t) const;
  State Propagate(const State& from, double t) const;
  double RequiredFriction(const State& state) const;                // N, stick
  double RequiredFrictionRate(const State& state) const;            // N/s, stick
  double SlidingAcceleration(const State& state) const;            // m/s^2, slip
  Look Inspect(const State& state) const;
  // First time in (from.t, to.t] where the phase ends, or nullopt.
  std::optional<double> FindSwitch(const State& from, const State& to);
  double Locate(const State& from, double lo, double hi, int branch);
  double SwitchFunction(const State& state, int branch, double* rate) const;
  void Commit(const State& to);
  void EnterPhase(Phase phase, int direction);
  void StartSlipOrStick(bool after_slip);
  void AppendRow();
  void CheckFinite(const State& state) const;
  void StepSlipIntegrator(double t_end);

  const SlidingProblem& problem_;
  const Motion& table_;
  const TableMotion* segmented_ = nullptr;
  SolverSettings settings_;
  Result* result_;
  ChannelLayout layout_;
  int n_ = 0;
  double m0_ = 0.0, mt_ = 0.0, gx_ = 0.0, normal_ = 0.0, mu_stick_ = 0.0;
  Eigen::VectorXd m_;  // plate masses

  std::optional<LinearResponse> stick_, slip_;
  Eigen::RowVectorXcd stick_shear_, slip_shear_, slip_mass_u_, slip_mass_v_;
  mutable LinearResponse::StepCoefficients cached_;

  Phase phase_ = Phase::kStick;
  int direction_ = 0;       // sign of s' in slip
  double slip_force_ = 0;   // N, Coulomb slip friction
  bool use_integrator_ = false;
  std::optional<SlipIntegrator> integrator_;
  State state_;
  Look look_;
  double energy_input_ = 0.0, energy_damping_ = 0.0, energy_friction_ = 0.0;
  double initial_kinetic_ = 0.0, initial_strain_ = 0.0, initial_potential_position_ = 0.0;
  SolverStats stats_;
  std::vector<double> row_;
};

Solver::Solver(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings, Result* result)
    : problem_(problem), table_(table), settings_(settings), result_(result), layout_(problem.body.size()) {
  n_ = problem.body.size();
  m0_ = problem.body.base_mass;
  mt_ = problem.body.total_mass();
  gx_ = problem.gravity_along;
  normal_ = problem.normal_force;
  mu_stick_ = StickingCoefficient(problem.friction);
  m_ = problem.body.node_mass;
  use_integrator_ = !problem.fixed_base && problem.friction.law == FrictionLaw::kVelocityDependent;
  if (n_ > 0) {
    segmented_ = dynamic_cast<const TableMotion*>(&table);
    if (!segmented_) throw std::logic_error("a flexible body needs a segmented TableMotion");
    const Eigen::MatrixXd mass = m_.asDiagonal();
    const Eigen::MatrixXd& k = problem.body.stiffness;
    const Eigen::MatrixXd& c = problem.body.damping;
    // Stick: M u'' + C u' + K u = -M 1 (a_g - g_x). Slip: (M - M11^TM/M_t) u'' + C u' + K u = -M 1 F / M_t.
    stick_.emplace(mass, c, k, -m_);
    slip_.emplace(mass - m_ * m_.transpose() / mt_, c, k, -m_ / mt_);
    const Eigen::RowVectorXd ones = Eigen::RowVectorXd::Ones(n_);
    Eigen::RowVectorXd shear(2 * n_);
    shear << ones * k, ones * c;
    stick_shear_ = stick_->ModalRow(shear);
    slip_shear_ = slip_->ModalRow(shear);
    Eigen::RowVectorXd mass_u = Eigen::RowVectorXd::Zero(2 * n_);
    Eigen::RowVectorXd mass_v = Eigen::RowVectorXd::Zero(2 * n_);
    mass_u.head(n_) = m_.transpose();
    mass_v.tail(n_) = m_.transpose();
    slip_mass_u_ = slip_->ModalRow(mass_u);
    slip_mass_v_ = slip_->ModalRow(mass_v);
  }
  row_.resize(layout_.count);
}

StepForcing Solver::Forcing(double t) const {
  if (phase_ == Phase::kSlip) {
    StepForcing f;
    f.offset = slip_force_;
    return f;
  }
  return TableForcing(*segmented_, t, -gx_);  // stick: f = a_g - g_x
}

Solver::State Solver::Propagate(const State& from, double t) const {
  State to = from;
  to.t = t;
  to.left = t > from.t && t == table_.next_breakpoint(from.t);
  const double tau = t - from.t;
  if (n_ > 0 && tau > 0.0) {
    const StepForcing forcing = Forcing(from.t);
    if (cached_.matches(tau, forcing)) {
      response().Advance(&to.y, cached_, forcing);
    } else {
      const auto coefficients = response().Coefficients(tau, forcing);
      response().Advance(&to.y, coefficients, forcing);
      // Keep the regular step's coefficients: most steps have the same length.
      if (tau > 0.5 * stats_.internal_step) cached_ = coefficients;
    }
  }
  if (phase_ == Phase::kSlip) {
    // Total momentum: M_t (a_g + s'') + m^T u'' = F + M_t g_x, integrated exactly once and twice.
    const double g_total = slip_force_ / mt_ + gx_;
    double mu_change = 0.0, mv_change = 0.0;
    if (n_ > 0) {
      const double mu_from = slip_->Project(slip_mass_u_, from.y);
      const double mv_from = slip_->Project(slip_mass_v_, from.y);
      mu_change = slip_->Project(slip_mass_u_, to.y) - mu_from - mv_from * tau;
      mv_change = slip_->Project(slip_mass_v_, to.y) - mv_from;
    }
    const double vg_from = table_.velocity(from.t);
    to.sv = from.sv + g_total * tau - mv_change / mt_ - (table_.velocity(t) - vg_from);
    to.s = from.s + from.sv * tau + 0.5 * g_total * tau * tau - mu_change / mt_ -
           (table_.displacement(t) - table_.displacement(from.t) - vg_from * tau);
  }
  return to;
}

double Solver::RequiredFriction(const State& state) const {
  const double shear = n_ > 0 ? stick_->Project(stick_shear_, state.y) : 0.0;
  return m0_ * table_.acceleration(state.t, state.side()) - shear - m0_ * gx_;
}

double Solver::RequiredFrictionRate(const State& state) const {
  const double shear_rate =
      n_ > 0 ? stick_->ProjectRate(stick_shear_, state.y, table_.acceleration(state.t, state.side()) - gx_) : 0.0;
  return m0_ * table_.jerk(state.t, state.side()) - shear_rate;
}

double Solver::SlidingAcceleration(const State& state) const {
  const double mass_acc = n_ > 0 ? slip_->ProjectRate(slip_mass_v_, state.y, slip_force_) : 0.0;
  return (slip_force_ + mt_ * gx_ - mass_acc) / mt_ - table_.acceleration(state.t, state.side());
}

Solver::Look Solver::Inspect(const State& state) const {
  Look look;
  const double a_g = table_.acceleration(state.t, state.side());
  const double v_g = table_.velocity(state.t);
  if (n_ > 0) {
    response().ToPhysical(state.y, &look.u, &look.v);
    const double f = phase_ == Phase::kStick ? a_g - gx_ : slip_force_;
    look.acc = response().Acceleration(look.u, look.v, f);
    const Eigen::MatrixXd& c = problem_.body.damping;
    look.shear = (problem_.body.stiffness * look.u + c * look.v).sum();
    const Eigen::VectorXd cv = c * look.v;
    look.damping_power = look.v.dot(cv);
    look.damping_power_rate = 2.0 * look.acc.dot(cv);
  }
  if (phase_ == Phase::kStick) {
    look.friction = RequiredFriction(state);
    look.friction_rate = RequiredFrictionRate(state);
    look.sliding_acc = 0.0;
    look.input_power = look.friction * v_g;
    look.input_power_rate = look.friction_rate * v_g + look.friction * a_g;
  } else {
    look.friction = slip_force_;
    look.sliding_acc = SlidingAcceleration(state);
  }
  return look;
}

void Solver::CheckFinite(const State& state) const {
  bool finite = std::isfinite(state.s) && std::isfinite(state.sv);
  for (int k = 0; finite && k < state.y.size(); ++k) finite = std::isfinite(state.y[k].real()) && std::isfinite(state.y[k].imag());
  // A sliding that outruns a kilometre is a runaway state, not a result.
  if (finite && std::abs(state.s) < 1e3) return;
  std::ostringstream message;
  message << "the native solver stopped at t = " << state.t << " s: "
          << (finite ? "runaway state" : "non-finite state") << " (sliding_disp = " << state.s
          << " m, sliding_vel = " << state.sv << " m/s)";
  throw RunError(message.str());
}

// branch +1 / -1 in stick: d F_req - mu_s N (slip when > 0, in direction -d);
// branch 0 in slip: direction s' (slip ends when <= 0).
double Solver::SwitchFunction(const State& state, int branch, double* rate) const {
  if (branch == 0) {
    *rate = direction_ * SlidingAcceleration(state);
    return direction_ * state.sv;
  }
  *rate = branch * RequiredFrictionRate(state);
  return branch * RequiredFriction(state) - mu_stick_ * normal_;
}

double Solver::Locate(const State& from, double lo, double hi, int branch) {
  // Safeguarded Newton on the exact solution, keeping the bracket: f(lo) "before", f(hi) "after".
  double t = hi;
  for (int iteration = 0; iteration < 200; ++iteration) {
    ++stats_.event_iterations;
    const State trial = Propagate(from, t);
    double rate = 0.0;
    const double value = SwitchFunction(trial, branch, &rate);
    const bool after = branch == 0 ? value <= 0.0 : value > 0.0;
    if (after) hi = t;
    else lo = t;
    if (hi - lo <= settings_.event_time_tolerance) break;
    double next = rate != 0.0 ? t - value / rate : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Newton that barely moves the far end: bisect instead so the bracket shrinks.
    if (std::abs(next - t) < 0.25 * settings_.event_time_tolerance) next = after ? t - 0.5 * settings_.event_time_tolerance : t + 0.5 * settings_.event_time_tolerance;
    t = std::clamp(next, lo, hi);
  }
  return hi;  // the first time known to be past the switch
}

std::optional<double> Solver::FindSwitch(const State& from, const State& to) {
  if (problem_.fixed_base) return std::nullopt;
  const double h = to.t - from.t;
  std::vector<int> branches;
  if (phase_ == Phase::kSlip) branches = {0};
  else if (problem_.downslope_only) branches = {-1};
  else branches = {+1, -1};
  std::optional<double> earliest;
  for (int branch : branches) {
    double rate_from = 0.0, rate_to = 0.0;
    const double value_from = SwitchFunction(from, branch, &rate_from);
    const double value_to = SwitchFunction(to, branch, &rate_to);
    auto is_after = [&](double value) { return branch == 0 ? value <= 0.0 : value > 0.0; };
    double hi = -1.0;
    if (is_after(value_to)) {
      hi = to.t;
    } else {
      // Both ends before the switch: the cubic through values and slopes says whether the function
      // may cross and come back inside the step; probe its extremum on the exact solution.
      const double a = value_from, b = rate_from * h, c = value_to, d = rate_to * h;
      // p(x) = a + b x + (3(c-a) - 2b - d) x^2 + (2(a-c) + b + d) x^3, x in [0, 1].
      const double q2 = 3 * (c - a) - 2 * b - d, q3 = 2 * (a - c) + b + d;
      const double disc = q2 * q2 - 3 * q3 * b;
      if (disc >= 0) {
        for (double sign : {-1.0, 1.0}) {
          const double x = q3 != 0 ? (-q2 + sign * std::sqrt(disc)) / (3 * q3) : (q2 != 0 ? -b / (2 * q2) : -1);
          // A slip starts with s' = 0, so right after its start the switch function is zero to
          // rounding: no probe within a nanosecond of the step's start.
          if (x <= 0.0 || x >= 1.0 || x * h < 1e-9) continue;
          const double p = a + x * (b + x * (q2 + x * q3));
          if (!is_after(p) && std::abs(p) > 1e-3 * (std::abs(a) + std::abs(c))) continue;
          const State probe = Propagate(from, from.t + x * h);
          double rate = 0.0;
          if (is_after(SwitchFunction(probe, branch, &rate))) {
            hi = probe.t;
            break;
          }
        }
      }
    }
    if (hi < 0.0) continue;
    const double time = Locate(from, from.t, hi, branch);
    if (!earliest || time < *earliest) earliest = time;
  }
  return earliest;
}

void Solver::Commit(const State& to) {
  const Look next = Inspect(to);
  const double h = to.t - state_.t;
  if (h > 0.0) {
    energy_damping_ += HermiteIntegral(look_.damping_power, look_.damping_power_rate, next.damping_power,
                                       next.damping_power_rate, h);
    if (phase_ == Phase::kStick) {
      energy_input_ += HermiteIntegral(look_.input_power, look_.input_power_rate, next.input_power,
                                       next.input_power_rate, h);
    } else {
      // Constant friction: both works are exact.
      energy_input_ += slip_force_ * (table_.displacement(to.t) - table_.displacement(state_.t));
      energy_friction_ += -slip_force_ * (to.s - state_.s);
    }
  }
  state_ = to;
  look_ = next;
  if (state_.left) {
    // The integrals took the limit from the left; the next step starts from the right one.
    state_.left = false;
    look_ = Inspect(state_);
  }
}

void Solver::EnterPhase(Phase phase, int direction) {
  if (n_ > 0 && phase != phase_) {
    Eigen::VectorXd u, v;
    response().ToPhysical(state_.y, &u, &v);
    phase_ = phase;
    state_.y = response().ToModal(u, v);
    cached_ = LinearResponse::StepCoefficients();
  }
  phase_ = phase;
  direction_ = direction;
  if (phase == Phase::kSlip) {
    slip_force_ = -SlidingCoefficient(problem_.friction, 0.0) * normal_ * direction;
    result_->events.push_back({state_.t, EventKind::kSlipStart, direction});
  } else {
    state_.sv = 0.0;
  }
  look_ = Inspect(state_);
}

// At the start, or when a slip has just ended (s' = 0): stick if friction can hold, else slip.
void Solver::StartSlipOrStick(bool after_slip) {
  if (after_slip) {
    result_->events.push_back({state_.t, EventKind::kSlipEnd, direction_});
    state_.sv = 0.0;
    EnterPhase(Phase::kStick, 0);
  }
  ++stats_.events;
  if (problem_.fixed_base) return;
  const double required = RequiredFriction(state_);
  const double limit = mu_stick_ * normal_;
  if (required < -limit) EnterPhase(Phase::kSlip, +1);
  else if (required > limit && !problem_.downslope_only) EnterPhase(Phase::kSlip, -1);
  if (stats_.events > 10'000'000) {
    throw RunError("the native solver stopped at t = " + std::to_string(state_.t) +
                   " s: more than 10 million stick/slip switches (chattering)");
  }
}

void Solver::StepSlipIntegrator(double t_end) {
  // Velocity-dependent slip: the Runge-Kutta integrator carries the phase in physical coordinates.
  Eigen::VectorXd u, v;
  if (n_ > 0) slip_->ToPhysical(state_.y, &u, &v);
  SlipIntegrator::State x{state_.t, u, v, state_.s, state_.sv, energy_input_, energy_damping_, energy_friction_};
  const SlipIntegrator::Outcome outcome = integrator_->Advance(&x, t_end, direction_);
  stats_.steps += outcome.steps;
  state_.t = x.t;
  state_.s = x.s;
  state_.sv = outcome.stopped ? 0.0 : x.sv;
  if (n_ > 0) state_.y = slip_->ToModal(x.u, x.v);
  energy_input_ = x.energy_input;
  energy_damping_ = x.energy_damping;
  energy_friction_ = x.energy_friction;
  slip_force_ = -SlidingCoefficient(problem_.friction, state_.sv) * normal_ * direction_;
  look_ = Inspect(state_);
  CheckFinite(state_);
  if (outcome.stopped) StartSlipOrStick(true);
}

void Solver::AppendRow() {
  const State& s = state_;
  const Look& look = look_;
  const double a_g = table_.acceleration(s.t), v_g = table_.velocity(s.t), u_g = table_.displacement(s.t);
  const double base_acc = a_g + look.sliding_acc;
  double* r = row_.data();
  r[layout_.time] = s.t;
  r[layout_.table_acc] = a_g;
  r[layout_.table_vel] = v_g;
  r[layout_.table_disp] = u_g;
  r[layout_.sliding_disp] = s.s;
  r[layout_.sliding_vel] = s.sv;
  r[layout_.base_acc] = base_acc;
  double kinetic = 0.5 * m0_ * (v_g + s.sv) * (v_g + s.sv);
  double strain = 0.0, moment = 0.0, mass_u = 0.0;
  for (int i = 0; i < n_; ++i) {
    r[layout_.plate_acc(i)] = base_acc + look.acc[i];
    r[layout_.plate_disp(i)] = look.u[i];
    const double speed = v_g + s.sv + look.v[i];
    kinetic += 0.5 * m_[i] * speed * speed;
    mass_u += m_[i] * look.u[i];
  }
  if (n_ > 0) {
    const Eigen::VectorXd elastic = problem_.body.stiffness * look.u;
    strain = 0.5 * look.u.dot(elastic);
    moment = elastic.dot(problem_.body.heights);
  }
  // Work of gravity along the plane: g_x times the change of sum(m x) in the absolute frame.
  const double potential_position = mt_ * (u_g + s.s) + mass_u;
  if (result_->rows() == 0) {
    initial_kinetic_ = kinetic;
    initial_strain_ = strain;
    initial_potential_position_ = potential_position;
  }
  const double gravity = gx_ * (potential_position - initial_potential_position_);
  r[layout_.friction_force] = look.friction;
  r[layout_.normal_force] = normal_;
  r[layout_.base_shear] = look.shear;
  r[layout_.rod_stress] = problem_.body.rod_stress_per_moment * moment;
  r[layout_.sticking] = phase_ == Phase::kStick ? 1.0 : 0.0;
  r[layout_.energy_input] = energy_input_;
  r[layout_.energy_transmitted] = energy_input_ - energy_friction_;
  r[layout_.energy_kinetic] = kinetic;
  r[layout_.energy_strain] = strain;
  r[layout_.energy_damping] = energy_damping_;
  r[layout_.energy_friction] = energy_friction_;
  r[layout_.energy_gravity] = gravity;
  r[layout_.energy_residual] = energy_input_ + gravity - (kinetic - initial_kinetic_) - (strain - initial_strain_) -
                               energy_damping_ - energy_friction_;
  result_->AppendRow(r);
}

SolverStats Solver::Run() {
  const double end = settings_.end_time;
  const double out_dt = settings_.output_dt;
  double cap = settings_.max_step > 0.0 ? settings_.max_step : out_dt;
  const int substeps = std::max(1, static_cast<int>(std::ceil(out_dt / cap - 1e-9)));
  stats_.internal_step = out_dt / substeps;
  const long output_count = static_cast<long>(std::floor(end / out_dt + 1e-9));
  result_->Reserve(output_count + 2);

  // Start at rest on the table, the body in static equilibrium under gravity along the plane.
  state_.t = 0.0;
  if (n_ > 0) {
    const Eigen::VectorXd u0 = problem_.body.stiffness.ldlt().solve(m_ * gx_);
    state_.y = stick_->ToModal(u0, Eigen::VectorXd::Zero(n_));
  }
  if (use_integrator_) {
    integrator_.emplace(problem_, table_, settings_.tolerance);
  }
  phase_ = Phase::kStick;
  look_ = Inspect(state_);
  StartSlipOrStick(false);
  AppendRow();

  for (long k = 1; k <= output_count + 1; ++k) {
    const double t_out = k <= output_count ? static_cast<double>(k) * out_dt : end;
    if (k == output_count + 1 && t_out - state_.t <= 1e-9 * out_dt) break;  // the last row is already at the end
    for (int sub = 1; sub <= substeps; ++sub) {
      const double t_step = sub == substeps ? t_out : state_.t + (t_out - state_.t) / (substeps - sub + 1);
      while (state_.t < t_step) {
        if (phase_ == Phase::kSlip && use_integrator_) {
          StepSlipIntegrator(t_step);
          continue;
        }
        // Steps end at the table's breakpoints, so each sees one closed-form forcing and the
        // energy integrals never straddle a jump of acceleration or jerk.
        double t_next = t_step;
        const double boundary = table_.next_breakpoint(state_.t);
        if (boundary < t_next - 1e-12) t_next = boundary;
        else if (boundary <= t_next + 1e-12) t_next = boundary;  // land on it, not a hair off
        const State trial = Propagate(state_, t_next);
        ++stats_.steps;
        CheckFinite(trial);
        const std::optional<double> switch_time = FindSwitch(state_, trial);
        if (!switch_time) {
          Commit(trial);
          continue;
        }
        State at_switch = Propagate(state_, *switch_time);
        if (phase_ == Phase::kSlip) at_switch.sv = 0.0;
        Commit(at_switch);
        if (phase_ == Phase::kSlip) StartSlipOrStick(true);
        else StartSlipOrStick(false);
      }
    }
    AppendRow();
  }
  return stats_;
}

}  // namespace

double AutomaticMaxStep(const BodyModel& body, const Excitation& excitation) {
  // Steps short enough that a switch function cannot cross and recross unseen: a tenth of the
  // shortest natural period, a fiftieth of the excitation's period, and the record's own step.
  double cap = 0.005;
  if (body.size() > 0) {
    const Modes modes = ComputeModes(body.node_mass, body.stiffness);
    cap = std::min(cap, 2.0 * std::numbers::pi / modes.omega.maxCoeff() / 10.0);
  }
  switch (excitation.kind) {
    case ExcitationKind::kSine: cap = std::min(cap, 1.0 / excitation.sine.frequency / 50.0); break;
    case ExcitationKind::kPulse: cap = std::min(cap, excitation.pulse.length / 20.0); break;
    case ExcitationKind::kRecord: cap = std::min(cap, excitation.record.sample_dt); break;
  }
  return cap;
}

SolverStats SolveSliding(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings,
                         Result* result) {
  Solver solver(problem, table, settings, result);
  return solver.Run();
}

}  // namespace slidelab
