#pragma once
// Tracking figures of a follow run against the simulator's ground truth. Neither Controller
// nor SharedController exposes its follower, so a ShadowFollower wraps the controller under
// test: it forwards every step unchanged and feeds the very same StepInput to a Follower
// configured as the bench configures the controllers' (FollowerConfig defaults, max speed from
// the scenario), designating the same way (the external observation while nobody is
// designated). Its target estimate is therefore the controller's own, as long as the
// controller's follower runs on every cycle (both controllers step it each cycle in follow mode).
#include <memory>
#include <vector>

#include "walkmate/control/controller.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::followsim {

/// The shadow's view of one cycle.
struct ShadowSample {
  double t = 0.0;
  TargetState state = TargetState::none;
  int track_id = 0;
  Vec2 estimate;  ///< the target's position estimate (map), predicted to t
};

class ShadowFollower final : public Controller {
 public:
  ShadowFollower(std::unique_ptr<Controller> inner, const Scenario& s, const SensorLayout& layout);
  const char* name() const noexcept override { return inner_->name(); }
  void set_route(const std::vector<Vec2>& route) override { inner_->set_route(route); }
  Status step(const StepInput& in, StepOutput& out) noexcept override;
  const std::vector<ShadowSample>& samples() const noexcept { return samples_; }

 private:
  std::unique_ptr<Controller> inner_;
  Follower follower_;
  FollowerConfig config_;
  std::vector<ShadowSample> samples_;
};

struct TrackingFigures {
  double tracking_fraction = 0.0;     ///< of the cycles after designation, target state tracking
  double mean_error_m = 0.0;          ///< estimate to the true person, while tracking
  double p95_error_m = 0.0;
  int id_switches = 0;                ///< the followed track id changed (re-acquisitions included)
  double id_switches_per_min = 0.0;
  double wrong_person_fraction = 0.0; ///< tracking, but the estimate is > 0.6 m off the person
  int losses = 0;                     ///< tracking -> lost or none
};

/// Matches the shadow's samples to the run's records by time.
TrackingFigures tracking_figures(const std::vector<ShadowSample>& shadow, const sim::RunLog& log);

}  // namespace walkmate::followsim
