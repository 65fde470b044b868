#include "planning/ompl_adapters.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/base/SpaceInformation.h>

namespace walkmate::planning_detail {

namespace ob = ompl::base;

FieldValidityChecker::FieldValidityChecker(const ob::SpaceInformationPtr& si, const FootprintValidity* fv)
    : ob::StateValidityChecker(si), fv_(fv) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool FieldValidityChecker::isValid(const ob::State* s) const {
  return si_->satisfiesBounds(s) && fv_->valid(to_pose(s));
}

double FieldValidityChecker::clearance(const ob::State* s) const {
  return fv_->clearance_lower_bound(to_pose(s).position()) - fv_->margin();
}

FieldMotionValidator::FieldMotionValidator(const ob::SpaceInformationPtr& si, const FootprintValidity* fv)
    : ob::MotionValidator(si), fv_(fv) {}

double FieldMotionValidator::valid_until(const ob::State* s1, const ob::State* s2) const {
  const Pose2 a = to_pose(s1), b = to_pose(s2);
  const double len = norm(b.position() - a.position());
  const double dyaw = std::fabs(wrap_angle(b.yaw - a.yaw));
  // Per unit of t no footprint point moves farther than `sweep` (translation plus rotation).
  const double sweep = len + fv_->circumscribed() * dyaw;
  if (sweep <= 0.0) return si_->satisfiesBounds(s1) && fv_->valid(a) ? 1.0 : -1.0;
  const double h = kMotionCheckStep * fv_->field()->resolution();
  ob::State* tmp = si_->allocState();
  double t = 0.0, last_ok = -1.0;
  while (true) {
    si_->getStateSpace()->interpolate(s1, s2, t, tmp);
    const Pose2 p = to_pose(tmp);
    // Sphere tracing: with slack (clearance beyond the margin) at this check, no footprint
    // point can reach the margin before moving by the slack, so the next check may be that far.
    double slack = fv_->clearance_lower_bound(p.position()) - fv_->margin();
    if (slack <= 0.0) {
      if (!si_->satisfiesBounds(tmp)) break;
      slack = fv_->slack(p);
      if (slack < 0.0) break;
    }
    last_ok = t;
    if (t >= 1.0) break;
    // Below kMotionCheckStep cells of slack the check becomes a fixed march of that step.
    t = std::min(1.0, t + std::max(slack, h) / sweep);
  }
  si_->freeState(tmp);
  return last_ok;
}

bool FieldMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = valid_until(s1, s2) >= 1.0;
  if (ok) ++valid_;
  else ++invalid_;
  return ok;
}

bool FieldMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& last_valid) const {
  const double t = valid_until(s1, s2);
  if (t >= 1.0) {
    ++valid_;
    return true;
  }
  // Back off one band step from the first invalid check so the reported state is valid.
  const double safe = std::max(0.0, t);
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, safe, last_valid.first);
  last_valid.second = safe;
  ++invalid_;
  return false;
}

ClearanceCostObjective::ClearanceCostObjective(const ob::SpaceInformationPtr& si, const FootprintValidity* fv,
                                               double weight, double preferred)
    : ob::StateCostIntegralObjective(si, false), fv_(fv), weight_(weight), preferred_(preferred) {
  description_ = "walkmate clearance cost";
}

ob::Cost ClearanceCostObjective::stateCost(const ob::State* s) const {
  const double c = fv_->clearance_lower_bound(to_pose(s).position()) - fv_->margin();
  return ob::Cost(weight_ * std::max(0.0, 1.0 - std::max(0.0, c) / preferred_));
}

}  // namespace walkmate::planning_detail
