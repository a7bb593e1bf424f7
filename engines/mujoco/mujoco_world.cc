#include "engines/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "engines/mujoco/mujoco_runtime.h"

static_assert(sizeof(mjtNum) == sizeof(double), "the mujoco engine needs MuJoCo's double-precision mjtNum");

namespace slidelab {

namespace {

// The table is a body on a slide joint whose position and velocity are set before each step (a mocap
// body has no velocity in MuJoCo's contacts, so it would not drag the base). Its mass, this many times
// the body's, keeps the contact's reaction from changing its velocity within a step (1e-7 relative).
constexpr double kTableMassRatio = 1e7;
// The base's depth in the table at rest is found by bisection over this range (m) and tolerance (m).
constexpr double kRestDepthMax = 1e-2;
constexpr double kRestDepthTolerance = 1e-15;
const char* const kModelFile = "slidelab.xml";
// The fixed condition's weld: the base's x joint's dry friction with this limit (N), far above any
// force the body can need, so it never slips. (A base in the table's body tree with no joint would be
// exact, but the table's prescribed velocity changes between steps outside MuJoCo's dynamics, so
// MuJoCo's interaction force would miss the base's share of it.)
constexpr double kWeldFrictionLimit = 1e9;

// Numbers into the XML without losing a digit.
std::string Num(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

std::string Vec(double x, double y, double z) { return Num(x) + " " + Num(y) + " " + Num(z); }

// MJCF spells the solvers with capitals.
std::string SolverKeyword(const std::string& solver) {
  if (solver == "newton") return "Newton";
  if (solver == "cg") return "CG";
  return "PGS";
}

}  // namespace

struct MujocoWorld::Impl {
  PhysicsPlan plan;
  MujocoSettings settings;
  int plates = 0;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int table_dof = 0, table_qpos = 0;
  int base_x_dof = -1, base_x_qpos = -1, base_z_qpos = -1, base_z_dof = -1;
  std::vector<int> plate_dof, plate_qpos;
  int base_geom = -1;
  double table_mass = 0.0;
  double table_pos = 0.0;     // m, the table's prescribed position now
  double normal_force = 0.0;  // N, the contact's normal force over the last step

  // N, the base's dry-friction limit for coefficient mu: mu N, or the weld's in the fixed condition.
  double FrictionLimit(double mu, double normal) const { return plan.fixed_base ? kWeldFrictionLimit : mu * normal; }

  Impl(const PhysicsPlan& p, const MujocoSettings& s, double table_start, double table_vel_start);
  ~Impl();
  std::string Translate() const;
  void Load(const std::string& xml);
  void Settle();
  WorldState Read() const;
};

MujocoWorld::Impl::Impl(const PhysicsPlan& p, const MujocoSettings& s, double table_start, double table_vel_start)
    : plan(p), settings(s), plates(static_cast<int>(p.plates.size())) {
  EnsureMujocoHandlers();
  table_mass = kTableMassRatio * plan.total_mass;
  Load(Translate());
  // The base's joints are relative to the table: at rest on it, moving with it.
  table_pos = table_start;
  data->qpos[table_qpos] = table_start;
  data->qvel[table_dof] = table_vel_start;
  for (int i = 0; i < plates; ++i) data->qpos[plate_qpos[i]] = plan.initial_plate_disp[i];
  Settle();
}

MujocoWorld::Impl::~Impl() {
  if (data) mj_deleteData(data);
  if (model) mj_deleteModel(model);
}

// The one place where the plan becomes MuJoCo's model: bodies, joints, geoms, contact parameters and
// solver options, as MJCF. MuJoCo boxes and cylinders take half sizes, and a body's joints move it
// relative to its parent: the base hangs from the table on slide joints z (normal) and x (sliding,
// so its coordinate is the sliding itself), the plates from the base on slide joints x.
//
// Friction: MuJoCo's frictional contact lifts a sliding body (its convex soft-contact model puts the
// velocity on the dual cone, a normal velocity of about mu times the slip's: measured, the base lost the
// table on 581 of 2000 rows of agreement_rigid_stick_slip, base acceleration NRMSE 0.42, with either
// cone, noslip or not, Newton or PGS). So the contact is frictionless (condim 1) and carries the normal
// force, and the base-table friction is MuJoCo's dry friction (frictionloss) of the base's x joint,
// which acts on the relative velocity; its limit, set each step, is the emulation's coefficient times
// the contact's normal force.
std::string MujocoWorld::Impl::Translate() const {
  const auto& ts = plan.table_size;
  const auto& bs = plan.base_size;
  const double base_half = 0.5 * bs[2];
  std::ostringstream x;
  x << "<mujoco model=\"slidelab\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n"
    << "  <option timestep=\"" << Num(plan.step) << "\" gravity=\""
    << Vec(plan.gravity[0], plan.gravity[1], plan.gravity[2]) << "\" integrator=\"Euler\" solver=\""
    << SolverKeyword(settings.solver) << "\" iterations=\"" << settings.iterations << "\" tolerance=\""
    << Num(settings.tolerance) << "\" noslip_iterations=\"" << settings.noslip_iterations
    << "\" noslip_tolerance=\"1e-12\">\n"
    // The base is the table's child: its contact with its parent must not be filtered out.
    << "    <flag warmstart=\"enable\" filterparent=\"disable\"/>\n"
    << "  </option>\n"
    << "  <worldbody>\n"
    // Table: its top face the plane z = 0.
    << "    <body name=\"table\" pos=\"0 0 " << Num(-0.5 * ts[2]) << "\">\n"
    << "      <joint name=\"table_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\" armature=\"0\"/>\n"
    << "      <geom name=\"table\" type=\"box\" size=\"" << Vec(0.5 * ts[0], 0.5 * ts[1], 0.5 * ts[2])
    << "\" mass=\"" << Num(table_mass) << "\" condim=\"1\"/>\n"
    << "      <body name=\"base\" pos=\"0 0 " << Num(0.5 * ts[2] + base_half) << "\">\n"
    << "        <joint name=\"base_z\" type=\"slide\" axis=\"0 0 1\" damping=\"0\"/>\n"
    << "        <joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\" frictionloss=\""
    << Num(FrictionLimit(plan.static_friction, plan.normal_force)) << "\" solreffriction=\""
    << Num(settings.friction_timeconst) << " 1\" solimpfriction=\"" << Num(settings.friction_impedance) << " "
    << Num(settings.friction_impedance) << " 0.001\"/>\n"
    << "        <geom name=\"base\" type=\"box\" size=\"" << Vec(0.5 * bs[0], 0.5 * bs[1], base_half) << "\" mass=\""
    << Num(plan.base_mass) << "\" condim=\"1\" solref=\"" << Num(settings.contact_timeconst) << " 1\"/>\n";
  for (int i = 0; i < plates; ++i) {
    const PlanPlate& plate = plan.plates[i];
    x << "        <body name=\"plate" << i + 1 << "\" pos=\"0 0 " << Num(base_half + plate.height) << "\">\n"
      << "          <joint name=\"plate" << i + 1 << "_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\"/>\n"
      << "          <geom type=\"cylinder\" size=\"" << Num(plate.radius) << " " << Num(0.5 * plate.thickness)
      << "\" mass=\"" << Num(plate.mass) << "\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "        </body>\n";
  }
  x << "      </body>\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "</mujoco>\n";
  return x.str();
}

void MujocoWorld::Impl::Load(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(xml.size())) != 0) {
    throw RunError("MuJoCo: cannot make the model's in-memory file");
  }
  const int file = mj_findFileVFS(vfs.get(), kModelFile);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  model = mj_loadXML(kModelFile, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) throw RunError(std::string("MuJoCo could not compile the model: ") + error);
  data = mj_makeData(model);

  auto joint = [&](const std::string& name) {
    const int id = mj_name2id(model, mjOBJ_JOINT, name.c_str());
    if (id < 0) throw RunError("MuJoCo model has no joint " + name);
    return id;
  };
  const int table_joint = joint("table_x");
  table_dof = model->jnt_dofadr[table_joint];
  table_qpos = model->jnt_qposadr[table_joint];
  base_x_dof = model->jnt_dofadr[joint("base_x")];
  base_x_qpos = model->jnt_qposadr[joint("base_x")];
  base_z_dof = model->jnt_dofadr[joint("base_z")];
  base_z_qpos = model->jnt_qposadr[joint("base_z")];
  for (int i = 0; i < plates; ++i) {
    const int id = joint("plate" + std::to_string(i + 1) + "_x");
    plate_dof.push_back(model->jnt_dofadr[id]);
    plate_qpos.push_back(model->jnt_qposadr[id]);
  }
  base_geom = mj_name2id(model, mjOBJ_GEOM, "base");
}

// MuJoCo's contact is soft: the base carries its weight at a small depth. Start it there (at rest
// along z), so the run does not begin with the base dropping onto the table.
void MujocoWorld::Impl::Settle() {
  double shallow = 0.0, deep = kRestDepthMax;
  auto lifts = [&](double depth) {
    data->qpos[base_z_qpos] = -depth;
    mj_forward(model, data);
    return data->qacc[base_z_dof] > 0.0;
  };
  if (!lifts(deep)) throw RunError("MuJoCo: the contact cannot carry the body's weight within 1 cm of depth");
  while (deep - shallow > kRestDepthTolerance) {
    const double mid = 0.5 * (shallow + deep);
    (lifts(mid) ? deep : shallow) = mid;
  }
  data->qpos[base_z_qpos] = -0.5 * (shallow + deep);
  mj_forward(model, data);
  normal_force = data->qfrc_constraint[base_z_dof];
}

WorldState MujocoWorld::Impl::Read() const {
  WorldState state;
  state.base_pos = data->qpos[table_qpos] + data->qpos[base_x_qpos];
  state.base_vel = data->qvel[table_dof] + data->qvel[base_x_dof];
  state.plate_disp.resize(plates);
  state.plate_vel.resize(plates);
  for (int i = 0; i < plates; ++i) {
    state.plate_disp[i] = data->qpos[plate_qpos[i]];
    state.plate_vel[i] = data->qvel[plate_dof[i]];
  }
  return state;
}

MujocoWorld::MujocoWorld(const PhysicsPlan& plan, const MujocoSettings& settings, double table_start,
                         double table_vel_start)
    : impl_(std::make_unique<Impl>(plan, settings, table_start, table_vel_start)) {}

MujocoWorld::~MujocoWorld() = default;

WorldState MujocoWorld::Initial() const { return impl_->Read(); }

WorldState MujocoWorld::Step(const StepCommand& command) {
  Impl& m = *impl_;
  mjData* d = m.data;
  // The table at its position now, with the velocity that carries it to the next step's position. The
  // base's x coordinate is relative to the table: it gives back the change, so the base keeps its own
  // velocity (only the friction, or the weld, drags it; with the base's velocity carried by the
  // table instead, the fixed study's plates lost their forcing: plate acceleration NRMSE 0.036). The table's weight along the plane (on an incline) is
  // cancelled, so nothing but the body's reaction (1e-7 of its effect) moves it within the step.
  const double table_vel_change = command.table_vel - d->qvel[m.table_dof];
  d->qpos[m.table_qpos] = m.table_pos;
  d->qvel[m.table_dof] = command.table_vel;
  d->qvel[m.base_x_dof] -= table_vel_change;
  mju_zero(d->qfrc_applied, m.model->nv);
  d->qfrc_applied[m.table_dof] = -m.table_mass * m.plan.gravity[0];
  for (int i = 0; i < m.plates; ++i) d->qfrc_applied[m.plate_dof[i]] = command.plate_force[i];
  m.model->dof_frictionloss[m.base_x_dof] = m.FrictionLimit(command.friction_coefficient, m.normal_force);

  // mj_step with the Euler integrator, split so that the forces are read from the step's own solve.
  mj_forward(m.model, d);
  // The constraint forces on the base's two joints: the dry friction (or weld) along x, the contact
  // along z.
  const double along = d->qfrc_constraint[m.base_x_dof];
  const double normal = d->qfrc_constraint[m.base_z_dof];
  bool touching = false;
  for (int c = 0; c < d->ncon; ++c) {
    if (d->contact[c].geom1 == m.base_geom || d->contact[c].geom2 == m.base_geom) touching = true;
  }
  touching = touching && normal > 0.0;
  m.normal_force = normal;
  mj_Euler(m.model, d);
  // Land the table exactly on the prescribed position.
  m.table_pos = command.table_disp_next;
  d->qpos[m.table_qpos] = m.table_pos;

  WorldState state = m.Read();
  state.interface_force = along;
  state.normal_force = normal;
  state.in_contact = touching;
  return state;
}

}  // namespace slidelab
