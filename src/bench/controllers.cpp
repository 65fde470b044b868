// The controllers the benchmark can run, built from a scenario. The therapist has unlocked
// motion before the run starts (intent supervision.start_locked = false) and nobody touches the
// robot during its first second (the estimator's no-touch calibration; the simulated person
// starts pushing after SimConfig::person_start_s).
#include <functional>
#include <utility>

#include "walkmate/bench/runner.hpp"
#include "walkmate/control/baseline_controllers.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::bench {

namespace {

intent::PatientProfile profile_for(const Scenario& s) {
  intent::PatientProfile p;
  p.name = to_string(s.user.profile);
  p.contact = s.user.contact;
  switch (s.user.contact) {
    case ContactPoint::back:
    case ContactPoint::count:
      break;
    case ContactPoint::front_shoulders:
      p.reversed = true;  // the person stands in front: the base drives reversed (finding 3)
      break;
    case ContactPoint::neck:
      // The hemiplegic patient's neck input (finding 4), as config/patients/neck_hemiplegic.yaml:
      // the push reaches the legs through the torso, forward from the knee and hip pitch (a lean
      // on the head cancels in their difference), sideways from the hip roll. Not the head
      // joints: the head pitch's lever is a few centimetres (a lean outweighs the push there),
      // and a forward push off the head's middle twists the head yaw as a sideways push would.
      for (std::size_t j = 0; j < p.inputs.size(); ++j) p.inputs[j].enabled = false;
      p.inputs[static_cast<std::size_t>(JointId::knee_pitch)].enabled = true;
      p.inputs[static_cast<std::size_t>(JointId::hip_pitch)].enabled = true;
      p.inputs[static_cast<std::size_t>(JointId::hip_roll)].enabled = true;
      break;
  }
  return p;
}

BaselineConfig baseline_config(const ControllerSetup& setup) {
  BaselineConfig c;
  c.limits.max_speed = setup.scenario.limits.max_speed;
  c.limits.max_accel = setup.scenario.limits.max_accel;
  c.intent.supervision.start_locked = false;
  c.profile = profile_for(setup.scenario);
  c.layout = setup.layout;
  return c;
}

SharedControllerConfig blend_config(const ControllerSetup& setup) {
  SharedControllerConfig c;
  c.mode = setup.scenario.mode;
  c.planner.limits.max_speed = setup.scenario.limits.max_speed;
  c.planner.limits.max_accel = setup.scenario.limits.max_accel;
  c.intent.supervision.start_locked = false;
  c.patient = profile_for(setup.scenario);
  c.layout = setup.layout;
  // The simulation runs faster than real time: plan inline at 5 Hz of simulated time, so that
  // every run is deterministic and sees the planner as a robot would (see SharedControllerConfig).
  c.inline_planning = true;
  // Seeded sampling, and a budget the grid route's shortcutting always finishes in, so that the
  // machine's load does not change the corridor.
  c.planning.seed = static_cast<unsigned long>(setup.scenario.seed) + 1;
  c.planning.time_budget = 0.1;
  // The blend's evaluation cap bounds its work; its wall-clock safety net would make a run depend
  // on the machine's load when the simulation shares it (on the robot the step's thread has it).
  c.blend.max_time_s = 1.0;
  return c;
}

std::unique_ptr<Controller> shared_controller(const ControllerSetup& setup, const SharedControllerConfig& config) {
  auto c = std::make_unique<SharedController>();
  c->configure(config, std::make_shared<const OccupancyGrid>(setup.prior_map));
  return c;
}

// A row of the blend with some options changed.
ControllerFactory blend_with(void (*change)(SharedControllerConfig&)) {
  return [change](const ControllerSetup& s) {
    SharedControllerConfig config = blend_config(s);
    change(config);
    return shared_controller(s, config);
  };
}

struct Entry {
  std::string name;
  ControllerFactory make;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"blend", [](const ControllerSetup& s) { return shared_controller(s, blend_config(s)); }},
      // The blend's two solvers side by side (blend: the configured default).
      {"blend_exact", blend_with([](SharedControllerConfig& c) { c.blend.solver = BlendSolver::exact; })},
      {"blend_slsqp", blend_with([](SharedControllerConfig& c) { c.blend.solver = BlendSolver::slsqp; })},
      // The robot's configuration: the planner on its own thread, the step never blocks nor
      // allocates. Runs differ with the machine's load (the simulation outpaces the wall clock).
      {"blend_threaded", blend_with([](SharedControllerConfig& c) { c.inline_planning = false; })},
      // A planner that answers every 5 s of step time, as one starved of CPU does (the threaded
      // row at sixty times real time): the loop must walk on a late corridor.
      {"blend_late_corridor", blend_with([](SharedControllerConfig& c) { c.inline_planning_period_s = 5.0; })},
      // The window following the OctoMap world model (local_clearance.world_model).
      {"blend_octomap", blend_with([](SharedControllerConfig& c) { c.clearance.world_model = WorldModel::octomap; })},
      // The design's whole pipeline: the OctoMap world model and the SLSQP blend with the
      // rotation-aware rule (both options; the defaults did better on the campaigns).
      {"blend_octomap_slsqp", blend_with([](SharedControllerConfig& c) {
         c.clearance.world_model = WorldModel::octomap;
         c.blend.solver = BlendSolver::slsqp;
       })},
      {"non_assisted",
       [](const ControllerSetup& s) {
         auto c = std::make_unique<NonAssistedController>();
         c->configure(baseline_config(s));
         return std::unique_ptr<Controller>(std::move(c));
       }},
      {"reactive",
       [](const ControllerSetup& s) {
         auto c = std::make_unique<ReactiveController>();
         c->configure(baseline_config(s), s.prior_map);
         return std::unique_ptr<Controller>(std::move(c));
       }},
      {"follow_reactive",
       [](const ControllerSetup& s) {
         auto c = std::make_unique<FollowReactiveController>();
         c->configure(baseline_config(s), s.prior_map);
         return std::unique_ptr<Controller>(std::move(c));
       }},
  };
  return entries;
}

}  // namespace

std::vector<std::string> controller_names() {
  std::vector<std::string> n;
  for (const Entry& e : registry()) n.push_back(e.name);
  return n;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup) {
  for (const Entry& e : registry()) {
    if (e.name == name) return e.make(setup);
  }
  std::string list;
  for (const Entry& e : registry()) list += (list.empty() ? "" : " | ") + e.name;
  throw InputError("", "controller", name, "unknown controller; expected one of: " + list);
}

std::string default_controller(const Scenario& s) {
  // The shared controller runs every mode (its non_assisted loop is the study's); the
  // baselines are for comparison (--controller).
  (void)s;
  return "blend";
}

}  // namespace walkmate::bench
