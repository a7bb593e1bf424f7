#include "engines/physics/channel_recorder.h"

#include <algorithm>
#include <cmath>

namespace slidelab {

namespace {

double KineticEnergy(double base_mass, const Eigen::VectorXd& masses, const WorldState& state) {
  double kinetic = 0.5 * base_mass * state.base_vel * state.base_vel;
  for (int i = 0; i < masses.size(); ++i) {
    const double speed = state.base_vel + state.plate_vel[i];
    kinetic += 0.5 * masses[i] * speed * speed;
  }
  return kinetic;
}

}  // namespace

ChannelRecorder::ChannelRecorder(const PhysicsPlan& plan, const TableMotion& table, Result* result)
    : plan_(plan), table_(table), result_(result), layout_(static_cast<int>(plan.plates.size())) {
  masses_.resize(static_cast<int>(plan.plates.size()));
  for (int i = 0; i < masses_.size(); ++i) masses_[i] = plan.plates[i].mass;
  row_.resize(layout_.count);
  mean_vel_.resize(masses_.size());
  viscous_.resize(masses_.size());
  elastic_.resize(masses_.size());
  result_->Reserve(static_cast<std::size_t>(plan.steps / plan.output_stride + 2));
}

void ChannelRecorder::RecordStep(long k, const WorldState& before, const WorldState& after,
                                 const StepCommand& command, double table_vel_before, bool sticking) {
  const double h = plan_.step;
  if (k == 0) {
    table_start_ = table_.displacement(0.0);
    base_start_ = before.base_pos;
    initial_kinetic_ = KineticEnergy(plan_.base_mass, masses_, before);
    initial_strain_ = masses_.size() > 0 ? 0.5 * before.plate_disp.dot(plan_.stiffness * before.plate_disp) : 0.0;
  }
  const double t = static_cast<double>(k) * h;
  // Rows on the output grid, and a last one at the last step when the end is not on the grid (as the
  // native engines end on the end time; here it is the last whole step before it).
  if (k % plan_.output_stride == 0 || k == plan_.steps) AppendRow(t, before, after, table_vel_before, sticking);

  // The step's powers, each force held over the step against the mean of the velocities at its ends
  // (the engines integrate velocity first, then position: semi-implicit Euler).
  // The table's velocity at a state is that of the step which ended there, as the base's is (a base
  // sticking to the table has exactly the table's velocity at every state, so no friction work).
  const double force = after.interface_force;
  const double base_mean_vel = 0.5 * (before.base_vel + after.base_vel);
  const double table_mean_vel = 0.5 * (table_vel_before + command.table_vel);
  energy_input_ += force * table_mean_vel * h;
  energy_friction_ += -force * (base_mean_vel - table_mean_vel) * h;
  double momentum_rate = plan_.base_mass * base_mean_vel;
  if (masses_.size() > 0) {
    mean_vel_ = 0.5 * (before.plate_vel + after.plate_vel);
    viscous_.noalias() = plan_.damping * before.plate_vel;
    energy_damping_ += viscous_.dot(mean_vel_) * h;
    momentum_rate += masses_.sum() * base_mean_vel + masses_.dot(mean_vel_);
  }
  energy_gravity_ += plan_.gravity_along * momentum_rate * h;
  max_abs_input_ = std::max(max_abs_input_, std::abs(energy_input_));
}

double ChannelRecorder::EnergyResidual(const WorldState& after) const {
  double strain = 0.0;
  if (masses_.size() > 0) {
    elastic_.noalias() = plan_.stiffness * after.plate_disp;
    strain = 0.5 * after.plate_disp.dot(elastic_);
  }
  return energy_input_ + energy_gravity_ - (KineticEnergy(plan_.base_mass, masses_, after) - initial_kinetic_) -
         (strain - initial_strain_) - energy_damping_ - energy_friction_;
}

double ChannelRecorder::EnergyScale() const {
  return max_abs_input_ + std::abs(energy_friction_) + std::abs(energy_damping_) + std::abs(energy_gravity_);
}

void ChannelRecorder::AppendRow(double t, const WorldState& before, const WorldState& after,
                                double table_vel_before, bool sticking) {
  const double h = plan_.step;
  const double u_g = table_.displacement(t);
  double* r = row_.data();
  r[layout_.time] = t;
  r[layout_.table_acc] = table_.acceleration(t);
  r[layout_.table_vel] = table_.velocity(t);
  r[layout_.table_disp] = u_g;
  r[layout_.sliding_disp] = (before.base_pos - base_start_) - (u_g - table_start_);
  r[layout_.sliding_vel] = before.base_vel - table_vel_before;
  // The acceleration of the step that starts at t: semi-implicit Euler's v(t + h) = v(t) + h a(t).
  const double base_acc = (after.base_vel - before.base_vel) / h;
  r[layout_.base_acc] = base_acc;
  double shear = 0.0, moment = 0.0, strain = 0.0;
  const int n = static_cast<int>(masses_.size());
  if (n > 0) {
    elastic_.noalias() = plan_.stiffness * before.plate_disp;
    viscous_.noalias() = plan_.damping * before.plate_vel;
    shear = elastic_.sum() + viscous_.sum();
    moment = elastic_.dot(plan_.heights);
    strain = 0.5 * before.plate_disp.dot(elastic_);
  }
  for (int i = 0; i < n; ++i) {
    r[layout_.plate_acc(i)] = base_acc + (after.plate_vel[i] - before.plate_vel[i]) / h;
    r[layout_.plate_disp(i)] = before.plate_disp[i];
  }
  const double kinetic = KineticEnergy(plan_.base_mass, masses_, before);
  r[layout_.friction_force] = after.interface_force;
  r[layout_.normal_force] = after.normal_force;
  r[layout_.base_shear] = shear;
  r[layout_.rod_stress] = plan_.rod_stress_per_moment * moment;
  r[layout_.sticking] = sticking ? 1.0 : 0.0;
  WriteEnergyColumns(layout_, {energy_input_, kinetic, initial_kinetic_, strain, initial_strain_, energy_damping_,
                               energy_friction_, energy_gravity_},
                     r);
  result_->AppendRow(r);
}

}  // namespace slidelab
