// MuJoCo's bare loop: the adapter's MJCF (engines/mujoco/mujoco_world.cc: the table on a slide joint
// whose position and velocity are set each step, the base hanging from it on slide joints z and x, a
// frictionless contact for the normal force, the base-table friction as the x joint's dry friction, the
// plates on slide joints x) loaded from a string and stepped with MuJoCo's calls only. The dry
// friction's limit, mu times the last step's normal force, is set each step: MuJoCo needs it to hold a
// Coulomb friction with this mapping.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bare_loop.h"
#include "engines/mujoco/mujoco_settings.h"

namespace slidelab {

namespace {

constexpr double kTableMassRatio = 1e7;  // the adapter's

std::string Num(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

std::string Model(const PhysicsPlan& plan, const MujocoSettings& s, double table_mass) {
  const auto& ts = plan.table_size;
  const auto& bs = plan.base_size;
  const char* solver = s.solver == "newton" ? "Newton" : s.solver == "cg" ? "CG" : "PGS";
  std::ostringstream x;
  x << "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"true\"/>"
    << "<option timestep=\"" << Num(plan.step) << "\" gravity=\"" << Num(plan.gravity[0]) << " "
    << Num(plan.gravity[1]) << " " << Num(plan.gravity[2]) << "\" integrator=\"Euler\" solver=\"" << solver
    << "\" iterations=\"" << s.iterations << "\" tolerance=\"" << Num(s.tolerance) << "\" noslip_iterations=\""
    << s.noslip_iterations << "\" noslip_tolerance=\"1e-12\"><flag warmstart=\"enable\" filterparent=\"disable\"/>"
    << "</option><worldbody><body name=\"table\" pos=\"0 0 " << Num(-0.5 * ts[2]) << "\">"
    << "<joint name=\"table_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\" armature=\"0\"/>"
    << "<geom type=\"box\" size=\"" << Num(0.5 * ts[0]) << " " << Num(0.5 * ts[1]) << " " << Num(0.5 * ts[2])
    << "\" mass=\"" << Num(table_mass) << "\" condim=\"1\"/>"
    << "<body name=\"base\" pos=\"0 0 " << Num(0.5 * ts[2] + 0.5 * bs[2]) << "\">"
    << "<joint name=\"base_z\" type=\"slide\" axis=\"0 0 1\" damping=\"0\"/>"
    << "<joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\" frictionloss=\""
    << Num(plan.static_friction * plan.normal_force) << "\" solreffriction=\"" << Num(s.friction_timeconst)
    << " 1\" solimpfriction=\"" << Num(s.friction_impedance) << " " << Num(s.friction_impedance) << " 0.001\"/>"
    << "<geom name=\"base\" type=\"box\" size=\"" << Num(0.5 * bs[0]) << " " << Num(0.5 * bs[1]) << " "
    << Num(0.5 * bs[2]) << "\" mass=\"" << Num(plan.base_mass) << "\" condim=\"1\" solref=\""
    << Num(s.contact_timeconst) << " 1\"/>";
  for (std::size_t i = 0; i < plan.plates.size(); ++i) {
    const PlanPlate& p = plan.plates[i];
    x << "<body pos=\"0 0 " << Num(0.5 * bs[2] + p.height) << "\"><joint name=\"plate" << i + 1
      << "\" type=\"slide\" axis=\"1 0 0\" damping=\"0\"/><geom type=\"cylinder\" size=\"" << Num(p.radius) << " "
      << Num(0.5 * p.thickness) << "\" mass=\"" << Num(p.mass) << "\" contype=\"0\" conaffinity=\"0\"/></body>";
  }
  x << "</body></body></worldbody></mujoco>";
  return x.str();
}

BareEnd RunMujoco(const BareInput& in, const MujocoSettings& settings) {
  const PhysicsPlan& plan = in.plan;
  const int n = static_cast<int>(plan.plates.size());
  const double h = plan.step;
  const double table_mass = kTableMassRatio * plan.total_mass;
  const std::string xml = Model(plan, settings, table_mass);
  auto vfs = std::make_unique<mjVFS>();  // megabytes: not on the stack
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "bare.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[mj_findFileVFS(vfs.get(), "bare.xml")]));
  char error[1000] = "";
  mjModel* m = mj_loadXML("bare.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
  mjData* d = mj_makeData(m);
  auto dof = [&](const std::string& joint) { return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())]; };
  auto qpos = [&](const std::string& joint) { return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())]; };
  const int table_dof = dof("table_x"), table_q = qpos("table_x");
  const int x_dof = dof("base_x"), x_q = qpos("base_x"), z_dof = dof("base_z"), z_q = qpos("base_z");
  std::vector<int> plate_dof(n), plate_q(n);
  for (int i = 0; i < n; ++i) {
    plate_dof[i] = dof("plate" + std::to_string(i + 1));
    plate_q[i] = qpos("plate" + std::to_string(i + 1));
  }
  d->qpos[table_q] = in.table_pos[0];
  d->qvel[table_dof] = (in.table_pos[1] - in.table_pos[0]) / h;
  for (int i = 0; i < n; ++i) d->qpos[plate_q[i]] = plan.initial_plate_disp[i];
  // The base at the depth where the soft contact carries its weight (bisection, as the adapter).
  double shallow = 0.0, deep = 1e-2;
  while (deep - shallow > 1e-15) {
    const double mid = 0.5 * (shallow + deep);
    d->qpos[z_q] = -mid;
    mj_forward(m, d);
    (d->qacc[z_dof] > 0.0 ? deep : shallow) = mid;
  }
  d->qpos[z_q] = -0.5 * (shallow + deep);
  mj_forward(m, d);
  double normal = d->qfrc_constraint[z_dof];

  std::vector<double> k(plan.stiffness.data(), plan.stiffness.data() + n * n);  // symmetric
  std::vector<double> c(plan.damping.data(), plan.damping.data() + n * n);      // symmetric
  const double x0 = in.table_pos[0];
  BareEnd end;
  for (long s = 0; s <= plan.steps; ++s) {
    if (s == plan.steps) {
      end.sliding = (d->qpos[table_q] + d->qpos[x_q] - x0) - (in.table_pos[s] - x0);
      end.top_plate = n > 0 ? d->qpos[plate_q[n - 1]] : 0.0;
    }
    const double table_vel = (in.table_pos[s + 1] - in.table_pos[s]) / h;
    d->qpos[table_q] = in.table_pos[s];
    d->qvel[x_dof] -= table_vel - d->qvel[table_dof];
    d->qvel[table_dof] = table_vel;
    mju_zero(d->qfrc_applied, m->nv);
    d->qfrc_applied[table_dof] = -table_mass * plan.gravity[0];
    for (int i = 0; i < n; ++i) {
      double f = 0.0;
      for (int j = 0; j < n; ++j) f -= k[i * n + j] * d->qpos[plate_q[j]] + c[i * n + j] * d->qvel[plate_dof[j]];
      d->qfrc_applied[plate_dof[i]] = f;
    }
    m->dof_frictionloss[x_dof] = plan.static_friction * normal;
    mj_forward(m, d);
    normal = d->qfrc_constraint[z_dof];
    mj_Euler(m, d);
    d->qpos[table_q] = in.table_pos[s + 1];
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return end;
}

}  // namespace

BareLoop PrepareMujocoBareLoop(const Scenario& scenario) {
  const MujocoSettings settings = ReadMujocoSettings(scenario);
  auto input = std::make_shared<BareInput>(MakeBareInput(scenario, settings.step, "engines.mujoco.step"));
  return [input, settings] { return RunMujoco(*input, settings); };
}

}  // namespace slidelab
