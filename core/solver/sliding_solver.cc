#include "core/solver/sliding_solver.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/base/error.h"
#include "core/model/friction.h"
#include "core/model/run_limits.h"
#include "core/solver/hermite_extremum.h"
#include "core/solver/phase_dynamics.h"
#include "core/solver/slip_integrator.h"
#include "core/solver/switch_locator.h"

namespace slidelab {

namespace {

// int_a^b f dt from values and slopes at both ends (corrected trapezoid, exact for cubics).
double HermiteIntegral(double f_a, double rate_a, double f_b, double rate_b, double h) {
  return 0.5 * h * (f_a + f_b) + h * h / 12.0 * (rate_a - rate_b);
}

// One run: steps the phases (PhaseDynamics) between output rows, ends them where the
// SwitchLocator finds a switch, and keeps the energy integrals and the rows.
class Solver {
 public:
  Solver(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings, Result* result);
  SolverStats Run();

 private:
  // Everything at a state that the energy terms, events and rows need.
  struct Look {
    // The plates relative to the base, stacked: u (m), then u' (m/s), then u'' (m/s^2).
    Eigen::VectorXd motion;
    double friction = 0.0;      // N
    double friction_rate = 0.0; // N/s (stick)
    double shear = 0.0;         // N
    double sliding_acc = 0.0;   // m/s^2
    double damping_power = 0.0, damping_power_rate = 0.0;  // W, W/s
    double input_power = 0.0, input_power_rate = 0.0;      // W, W/s
    // The channels whose peaks are kept between rows (peak_channels_), their values and rates.
    Eigen::VectorXd peak_value, peak_rate;
  };

  void Inspect(PhaseState* state, Look* look);
  void InspectPeakChannel(int channel, double t);
  void InspectPeakChannels(const TableSample& table, bool stick, Look* look) const;
  void TrackPeaks(double t_end);
  void RecordPeakChannels(double t, const Look& look);
  void Commit(PhaseState* to);
  void EnterPhase(Phase phase, int direction);
  void StartSlipOrStick(bool after_slip);
  void AppendRow();
  void CheckFinite(const PhaseState& state) const;
  void StepSlipIntegrator(double t_end);

  const SlidingProblem& problem_;
  const Motion& table_;
  SolverSettings settings_;
  Result* result_;
  ChannelLayout layout_;
  int n_ = 0;
  double mt_ = 0.0, gx_ = 0.0, normal_ = 0.0, mu_stick_ = 0.0;
  Eigen::VectorXd m_;       // coupling of the nodes to the base's motion, M 1 (modal: L)
  Eigen::MatrixXd mass_;    // mass matrix of the nodes
  Eigen::RowVectorXd stiffness_sum_, damping_sum_;  // 1^T K and 1^T C: the shear V = 1^T(K u + C u')
  Eigen::RowVectorXd moment_row_;                   // h^T K: overturning moment of the elastic forces
  // The plates' jerk from the phase's equation of motion differentiated once: u''' = J [u'; u'']
  // (+ M^-1 (-m) a_g' while sticking), J = -(phase mass)^-1 [K C], n x 2n column-major; read with
  // plain loops, as the rows are (a 3-plate body at every step).
  Eigen::MatrixXd stick_jerk_, slip_jerk_;
  Eigen::VectorXd stick_jerk_response_;  // M^-1 (-m): u''' per unit of table jerk while sticking

  // Peaks between rows (Result::between_rows): table_acc, base_acc, each plate's acceleration and
  // the rod stress are followed at every step; where one turns inside a step its stationary point is
  // located on the exact solution, and where it jumps or turns at a step's end both sides are kept.
  std::vector<int> peak_channels_;
  Eigen::VectorXd end_value_, end_rate_;  // at the end of the last step (its left limit)
  bool have_end_ = false;
  PhaseState probe_;
  Look probe_look_;

  SolverStats stats_;
  PhaseDynamics phases_;
  SwitchLocator switches_;
  bool use_integrator_ = false;
  std::optional<SlipIntegrator> integrator_;
  PhaseState state_, trial_, switch_state_;
  Look look_, next_look_;
  double energy_input_ = 0.0, energy_damping_ = 0.0, energy_friction_ = 0.0;
  double initial_kinetic_ = 0.0, initial_strain_ = 0.0, initial_potential_position_ = 0.0;
  std::vector<double> row_;
  RowAppender rows_;
};

Solver::Solver(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings, Result* result)
    : problem_(problem), table_(table), settings_(settings), result_(result), layout_(problem.body.size()),
      phases_(problem, table),
      switches_(&phases_, problem, StickingCoefficient(problem.friction) * problem.normal_force,
                settings.event_time_tolerance, &stats_),
      rows_(result) {
  n_ = problem.body.size();
  mt_ = problem.body.total_mass();
  gx_ = problem.gravity_along;
  normal_ = problem.normal_force;
  mu_stick_ = StickingCoefficient(problem.friction);
  m_ = problem.body.coupling;
  mass_ = problem.body.mass;
  use_integrator_ = !problem.fixed_base && problem.friction.law == FrictionLaw::kVelocityDependent;
  if (n_ > 0) {
    const Eigen::MatrixXd& k = problem.body.stiffness;
    const Eigen::MatrixXd& c = problem.body.damping;
    const Eigen::RowVectorXd ones = Eigen::RowVectorXd::Ones(n_);
    stiffness_sum_ = ones * k;
    damping_sum_ = ones * c;
    moment_row_ = problem.body.heights.transpose() * k;
    for (Look* look : {&look_, &next_look_, &probe_look_}) look->motion.setZero(3 * n_);
    Eigen::MatrixXd stiffness_damping(n_, 2 * n_);
    stiffness_damping << k, c;
    const Eigen::MatrixXd stick_inverse = mass_.inverse();
    stick_jerk_ = -(stick_inverse * stiffness_damping);
    slip_jerk_ = -((mass_ - m_ * m_.transpose() / mt_).inverse() * stiffness_damping);
    stick_jerk_response_ = -(stick_inverse * m_);
  }
  row_.resize(layout_.count);
  peak_channels_ = {layout_.table_acc, layout_.base_acc};
  for (int i = 0; i < n_; ++i) peak_channels_.push_back(layout_.plate_acc(i));
  if (n_ > 0) peak_channels_.push_back(layout_.rod_stress);
  for (Look* look : {&look_, &next_look_, &probe_look_}) {
    look->peak_value.setZero(peak_channels_.size());
    look->peak_rate.setZero(peak_channels_.size());
  }
  result_->between_rows.assign(layout_.count, {});
}

void Solver::Inspect(PhaseState* state, Look* look) {
  const TableSample& table = phases_.table().At(state->t, state->side());
  const bool stick = phases_.phase() == Phase::kStick;
  if (n_ > 0) {
    const double f = stick ? table.a - gx_ : phases_.slip_force();
    phases_.response().Readout(state->y, f, look->motion.data());
    const double* u = look->motion.data();
    const double* v = u + n_;
    const double* acc = v + n_;
    const double* c = problem_.body.damping.data();  // column-major
    double shear = 0.0, power = 0.0, power_rate = 0.0;
    for (int i = 0; i < n_; ++i) {
      shear += stiffness_sum_[i] * u[i] + damping_sum_[i] * v[i];
      if (settings_.channels_only) continue;  // the damping power is the energies' only
      double cv = 0.0;
      for (int k = 0; k < n_; ++k) cv += c[i + k * n_] * v[k];
      power += v[i] * cv;
      power_rate += 2.0 * acc[i] * cv;
    }
    look->shear = shear;
    look->damping_power = power;
    look->damping_power_rate = power_rate;
  }
  if (stick) {
    look->friction = phases_.RequiredFriction(state);
    look->sliding_acc = 0.0;
    if (!settings_.channels_only) {  // the friction's rate and the input power are the energies' only
      look->friction_rate = phases_.RequiredFrictionRate(state);
      look->input_power = look->friction * table.v;
      look->input_power_rate = look->friction_rate * table.v + look->friction * table.a;
    }
  } else {
    look->friction = phases_.slip_force();
    look->sliding_acc = phases_.SlidingAcceleration(state);
  }
  if (!settings_.channels_only) InspectPeakChannels(table, stick, look);
}

// The peak channels at time t inside the current step, into probe_look_, for a turn of `channel`:
// what Inspect gives them, by the same operations, without the terms that only the energies and
// rows need. The table's acceleration, and the base's while sticking, need no propagation.
void Solver::InspectPeakChannel(int channel, double t) {
  const bool stick = phases_.phase() == Phase::kStick;
  if (channel == 0 || (channel == 1 && stick)) {
    const bool left = t > state_.t && t == phases_.table().NextBreakpoint(state_.t);  // as Propagate sets it
    const TableSample& table = phases_.table().At(t, left ? Side::kLeft : Side::kRight);
    probe_look_.peak_value[channel] = channel == 0 ? table.a : table.a + 0.0;  // stick: sliding_acc = 0
    probe_look_.peak_rate[channel] = table.jerk;
    return;
  }
  phases_.Propagate(&state_, t, &probe_);
  const TableSample& table = phases_.table().At(probe_.t, probe_.side());
  if (n_ > 0) phases_.response().Readout(probe_.y, stick ? table.a - gx_ : phases_.slip_force(), probe_look_.motion.data());
  probe_look_.sliding_acc = stick ? 0.0 : phases_.SlidingAcceleration(&probe_);
  InspectPeakChannels(table, stick, &probe_look_);
}

void Solver::InspectPeakChannels(const TableSample& table, bool stick, Look* look) const {
  double* value = look->peak_value.data();
  double* rate = look->peak_rate.data();
  value[0] = table.a;
  rate[0] = table.jerk;
  value[1] = table.a + look->sliding_acc;
  rate[1] = table.jerk;  // stick: the base moves with the table
  if (n_ == 0) {
    if (!stick) rate[1] = 0.0;  // a rigid block in Coulomb slip: constant acceleration
    return;
  }
  const double* u = look->motion.data();
  const double* v = u + n_;  // then u'', contiguous: [u'; u''] is what the jerk matrix reads
  const double* jerk_matrix = (stick ? stick_jerk_ : slip_jerk_).data();
  double* jerk = rate + 2;  // u''' first, then each plate's rate adds the base's
  double base_jerk = 0.0, moment = 0.0, moment_rate = 0.0;
  for (int i = 0; i < n_; ++i) {
    double sum = stick ? stick_jerk_response_[i] * table.jerk : 0.0;
    for (int j = 0; j < 2 * n_; ++j) sum += jerk_matrix[i + j * n_] * v[j];
    jerk[i] = sum;
    base_jerk += m_[i] * sum;
    moment += moment_row_[i] * u[i];
    moment_rate += moment_row_[i] * v[i];
  }
  // Slip with a constant friction: M_t (a_g + s'') + m^T u'' is constant, so the base's
  // acceleration changes at -m^T u''' / M_t.
  if (!stick) rate[1] = -base_jerk / mt_;
  for (int i = 0; i < n_; ++i) {
    value[2 + i] = value[1] + v[n_ + i];
    rate[2 + i] += rate[1];
  }
  value[2 + n_] = problem_.body.rod_stress_per_moment * moment;
  rate[2 + n_] = problem_.body.rod_stress_per_moment * moment_rate;
}

void Solver::RecordPeakChannels(double t, const Look& look) {
  for (std::size_t c = 0; c < peak_channels_.size(); ++c) result_->between_rows[peak_channels_[c]].Add(t, look.peak_value[c]);
}

// After a step from state_ (look_) to t_end (next_look_), one phase and one forcing throughout.
void Solver::TrackPeaks(double t_end) {
  const double h = t_end - state_.t;
  for (std::size_t c = 0; c < peak_channels_.size(); ++c) {
    BetweenRows& kept = result_->between_rows[peak_channels_[c]];
    const double value_a = look_.peak_value[c], rate_a = look_.peak_rate[c];
    if (have_end_) {
      // The step's start: a jump (a switch), or a turn at a kink (the rate changes sign across a
      // breakpoint or a switch), is an extremum that no step's inside holds.
      const double value_left = end_value_[c], rate_left = end_rate_[c];
      if (value_left != value_a) {
        kept.Add(state_.t, value_left);
        kept.Add(state_.t, value_a);
      } else if (rate_left * rate_a < 0.0 || ((rate_left == 0.0) != (rate_a == 0.0))) {
        kept.Add(state_.t, value_a);
      }
    }
    const double value_b = next_look_.peak_value[c], rate_b = next_look_.peak_rate[c];
    if (!(rate_a * rate_b < 0.0)) continue;
    // A turn inside the step: the exact solution at the Hermite interpolant's stationary point,
    // plus the Newton correction -x'^2 / (2 x'') that takes its value to the turn's (x'' from the
    // interpolant: the correction is already second order, so its own error is negligible).
    const HermiteTurn turn = HermiteStationaryPoint(value_a, rate_a, value_b, rate_b, h);
    ++stats_.peak_turns;
    const double t = state_.t + turn.fraction * h;
    InspectPeakChannel(static_cast<int>(c), t);
    const double probe_rate = probe_look_.peak_rate[c];
    const double correction = turn.curvature != 0.0 ? -probe_rate * probe_rate / (2.0 * turn.curvature) : 0.0;
    kept.Add(t, probe_look_.peak_value[c] + correction);
  }
  end_value_ = next_look_.peak_value;
  end_rate_ = next_look_.peak_rate;
  have_end_ = true;
}

void Solver::CheckFinite(const PhaseState& state) const {
  // Every step asks: one sum is finite when every value is, so the usual case is one test.
  double sum = state.s + state.sv;
  for (const std::complex<double>& value : state.y) sum += value.real() + value.imag();
  if (std::isfinite(sum) && std::abs(state.s) < kNativeRunawaySliding) return;
  bool finite = std::isfinite(state.s) && std::isfinite(state.sv);
  for (int k = 0; finite && k < state.y.size(); ++k) finite = std::isfinite(state.y[k].real()) && std::isfinite(state.y[k].imag());
  if (finite && std::abs(state.s) < kNativeRunawaySliding) return;
  std::ostringstream message;
  message << "the native solver stopped at t = " << state.t << " s: "
          << (finite ? "runaway state" : "non-finite state") << " (sliding_disp = " << state.s
          << " m, sliding_vel = " << state.sv << " m/s)";
  throw RunError(message.str());
}

void Solver::Commit(PhaseState* to) {
  Inspect(to, &next_look_);
  const double h = to->t - state_.t;
  const Phase phase = phases_.phase();
  if (h > 0.0 && !settings_.channels_only) {
    TrackPeaks(to->t);
    energy_damping_ += HermiteIntegral(look_.damping_power, look_.damping_power_rate, next_look_.damping_power,
                                       next_look_.damping_power_rate, h);
    if (phase == Phase::kStick && n_ == 0) {
      // A sticking rigid block: F = M_t (a - g_x), so int F v dt = M_t (v^2/2 - g_x u) exactly. (Under
      // the decoupled a_eq, whose v carries the body's modes, the quadrature would cost 1e-4.)
      const TableSample& a = phases_.table().At(state_.t, state_.side());
      const TableSample& b = phases_.table().At(to->t, to->side());
      energy_input_ += mt_ * (0.5 * (b.v * b.v - a.v * a.v) - gx_ * (b.u - a.u));
    } else if (phase == Phase::kStick) {
      energy_input_ += HermiteIntegral(look_.input_power, look_.input_power_rate, next_look_.input_power,
                                       next_look_.input_power_rate, h);
    } else {
      // Constant friction: both works are exact.
      const double slip_force = phases_.slip_force();
      energy_input_ += slip_force * (phases_.table().At(to->t, to->side()).u - phases_.table().At(state_.t, state_.side()).u);
      energy_friction_ += -slip_force * (to->s - state_.s);
    }
  }
  state_ = *to;
  std::swap(look_, next_look_);
  if (state_.left) {
    // The integrals took the limit from the left; the next step starts from the right one.
    state_.left = false;
    state_.derived = false;
    Inspect(&state_, &look_);
  }
}

void Solver::EnterPhase(Phase phase, int direction) {
  phases_.Enter(phase, direction, &state_);
  if (phase == Phase::kSlip) {
    phases_.set_slip_force(-SlidingCoefficient(problem_.friction, 0.0) * normal_ * direction);
    result_->events.push_back({state_.t, EventKind::kSlipStart, direction});
  } else {
    state_.sv = 0.0;
  }
  Inspect(&state_, &look_);
}

// At the start, or when a slip has just ended (s' = 0): stick if friction can hold, else slip.
void Solver::StartSlipOrStick(bool after_slip) {
  if (after_slip) {
    result_->events.push_back({state_.t, EventKind::kSlipEnd, phases_.direction()});
    // Sliding is monotonic within a slip and constant in a stick: its extrema are the slip ends.
    result_->between_rows[layout_.sliding_disp].Add(state_.t, state_.s);
    state_.sv = 0.0;
    EnterPhase(Phase::kStick, 0);
  }
  ++stats_.events;
  if (problem_.fixed_base) return;
  const double required = phases_.RequiredFriction(&state_);
  const double limit = mu_stick_ * normal_;
  if (required < -limit) EnterPhase(Phase::kSlip, +1);
  else if (required > limit && !problem_.downslope_only) EnterPhase(Phase::kSlip, -1);
  if (stats_.events > kMaxStickSlipSwitches) {
    throw RunError("the native solver stopped at t = " + std::to_string(state_.t) +
                   " s: more than 10 million stick/slip switches (chattering)");
  }
}

void Solver::StepSlipIntegrator(double t_end) {
  // Velocity-dependent slip: the Runge-Kutta integrator carries the phase in physical coordinates.
  const LinearResponse& slip = phases_.slip_response();
  Eigen::VectorXd u, v;
  if (n_ > 0) slip.ToPhysical(state_.y, &u, &v);
  SlipIntegrator::State x{state_.t, u, v, state_.s, state_.sv, energy_input_, energy_damping_, energy_friction_};
  const SlipIntegrator::Outcome outcome = integrator_->Advance(&x, t_end, phases_.direction());
  stats_.steps += outcome.steps;
  state_.t = x.t;
  state_.s = x.s;
  state_.sv = outcome.stopped ? 0.0 : x.sv;
  state_.left = false;
  state_.Invalidate();
  if (n_ > 0) state_.y = slip.ToModal(x.u, x.v);
  energy_input_ = x.energy_input;
  energy_damping_ = x.energy_damping;
  energy_friction_ = x.energy_friction;
  phases_.set_slip_force(-SlidingCoefficient(problem_.friction, state_.sv) * normal_ * phases_.direction());
  Inspect(&state_, &look_);
  CheckFinite(state_);
  // The velocity-dependent slip is not in closed form: its peaks are sampled at the integrator's steps.
  if (!settings_.channels_only) RecordPeakChannels(state_.t, look_);
  end_value_ = look_.peak_value;
  end_rate_ = look_.peak_rate;
  have_end_ = true;
  if (outcome.stopped) StartSlipOrStick(true);
}

void Solver::AppendRow() {
  const PhaseState& s = state_;
  const Look& look = look_;
  const TableSample& table = phases_.table().At(s.t, s.side());
  const double base_acc = table.a + look.sliding_acc;
  double* r = row_.data();
  r[layout_.time] = s.t;
  r[layout_.table_acc] = table.a;
  r[layout_.table_vel] = table.v;
  r[layout_.table_disp] = table.u;
  r[layout_.sliding_disp] = s.s;
  r[layout_.sliding_vel] = s.sv;
  r[layout_.base_acc] = base_acc;
  // Kinetic energy in the absolute frame, W the base's speed: M_t W^2 / 2 + W m^T u' + u'^T M u' / 2.
  const double base_speed = table.v + s.sv;
  double kinetic = 0.5 * mt_ * base_speed * base_speed;
  double strain = 0.0, moment = 0.0, mass_u = 0.0;
  const double* u = look.motion.data();
  const double* v = u + n_;
  const double* acc = v + n_;
  const double* mass = mass_.data();  // column-major, as the stiffness
  const double* k = problem_.body.stiffness.data();
  for (int i = 0; i < n_; ++i) {
    r[layout_.plate_acc(i)] = base_acc + acc[i];
    r[layout_.plate_disp(i)] = u[i];
    double mass_v = 0.0, stiffness_u = 0.0;
    for (int j = 0; j < n_; ++j) {
      mass_v += mass[i + j * n_] * v[j];
      stiffness_u += k[i + j * n_] * u[j];
    }
    kinetic += v[i] * (base_speed * m_[i] + 0.5 * mass_v);
    strain += 0.5 * u[i] * stiffness_u;
    mass_u += m_[i] * u[i];
    moment += moment_row_[i] * u[i];
  }
  // Work of gravity along the plane: g_x times the change of sum(m x) in the absolute frame.
  const double potential_position = mt_ * (table.u + s.s) + mass_u;
  if (rows_.rows() == 0) {
    initial_kinetic_ = kinetic;
    initial_strain_ = strain;
    initial_potential_position_ = potential_position;
  }
  const double gravity = gx_ * (potential_position - initial_potential_position_);
  r[layout_.friction_force] = look.friction;
  r[layout_.normal_force] = normal_;
  r[layout_.base_shear] = look.shear;
  r[layout_.rod_stress] = problem_.body.rod_stress_per_moment * moment;
  r[layout_.sticking] = phases_.phase() == Phase::kStick ? 1.0 : 0.0;
  if (settings_.channels_only) {
    WriteEnergyColumns(layout_, {}, r);  // not integrated: zeros
  } else {
    WriteEnergyColumns(layout_, {energy_input_, kinetic, initial_kinetic_, strain, initial_strain_, energy_damping_,
                                 energy_friction_, gravity},
                       r);
  }
  rows_.Append(r);
}

SolverStats Solver::Run() {
  const double end = settings_.end_time;
  const double out_dt = settings_.output_dt;
  double cap = settings_.max_step > 0.0 ? settings_.max_step : out_dt;
  const int substeps = std::max(1, static_cast<int>(std::ceil(out_dt / cap - 1e-9)));
  stats_.internal_step = out_dt / substeps;
  phases_.set_regular_step(stats_.internal_step);
  const long output_count = static_cast<long>(std::floor(end / out_dt + 1e-9));
  result_->Reserve(output_count + 2);

  // Start at rest on the table, the body in static equilibrium under gravity along the plane.
  state_.t = 0.0;
  if (n_ > 0) {
    const Eigen::VectorXd u0 = problem_.body.stiffness.ldlt().solve(m_ * gx_);
    state_.y = phases_.stick_response().ToModal(u0, Eigen::VectorXd::Zero(n_));
  }
  if (use_integrator_) {
    integrator_.emplace(problem_, table_, settings_.tolerance);
  }
  Inspect(&state_, &look_);
  StartSlipOrStick(false);
  AppendRow();

  for (long k = 1; k <= output_count + 1; ++k) {
    const double t_out = k <= output_count ? static_cast<double>(k) * out_dt : end;
    if (k == output_count + 1 && t_out - state_.t <= 1e-9 * out_dt) break;  // the last row is already at the end
    for (int sub = 1; sub <= substeps; ++sub) {
      const double t_step = sub == substeps ? t_out : state_.t + (t_out - state_.t) / (substeps - sub + 1);
      while (state_.t < t_step) {
        if (phases_.phase() == Phase::kSlip && use_integrator_) {
          StepSlipIntegrator(t_step);
          continue;
        }
        // Steps end at the table's breakpoints, so each sees one closed-form forcing and the
        // energy integrals never straddle a jump of acceleration or jerk.
        double t_next = t_step;
        const double boundary = phases_.table().NextBreakpoint(state_.t);
        if (boundary < t_next - 1e-12) t_next = boundary;
        else if (boundary <= t_next + 1e-12) t_next = boundary;  // land on it, not a hair off
        phases_.Propagate(&state_, t_next, &trial_);
        ++stats_.steps;
        CheckFinite(trial_);
        const double switch_time = switches_.FindSwitch(&state_, &trial_);
        if (switch_time == SwitchLocator::kNoSwitch) {
          Commit(&trial_);
          continue;
        }
        const bool slipping = phases_.phase() == Phase::kSlip;
        phases_.Propagate(&state_, switch_time, &switch_state_);
        if (slipping) switch_state_.sv = 0.0;
        Commit(&switch_state_);
        StartSlipOrStick(slipping);
      }
    }
    AppendRow();
    if (settings_.progress) settings_.progress->At(state_.t);
  }
  rows_.Flush();
  result_->peaks_method = use_integrator_ ? kPeaksExactSampledSlip : kPeaksExact;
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
  switch (excitation.kind()) {
    case ExcitationKind::kSine:
      cap = std::min(cap, 1.0 / std::get<SineExcitation>(excitation.motion).frequency / 50.0);
      break;
    case ExcitationKind::kPulse: cap = std::min(cap, std::get<PulseExcitation>(excitation.motion).length / 20.0); break;
    case ExcitationKind::kRecord: cap = std::min(cap, excitation.record()->sample_dt); break;
  }
  return cap;
}

SolverStats SolveSliding(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings,
                         Result* result) {
  Solver solver(problem, table, settings, result);
  return solver.Run();
}

}  // namespace slidelab
