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

namespace {

const ob::RealVectorBounds& xy_bounds(const ob::StateSpace* space) {
  return space->as<ob::SE2StateSpace>()->getBounds();
}

double wrap_so2(double yaw) {
  // OMPL's SO2 range is [-pi, pi).
  yaw = std::remainder(yaw, 2.0 * kPi);
  return yaw >= kPi ? -kPi : yaw;
}

}  // namespace

SeededSE2Sampler::SeededSE2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) {
  if (seed != 0) rng_.setLocalSeed(seed);
}

void SeededSE2Sampler::sampleUniform(ob::State* state) {
  const ob::RealVectorBounds& b = xy_bounds(space_);
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
  s->setYaw(rng_.uniformReal(-kPi, kPi));
}

void SeededSE2Sampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  const ob::RealVectorBounds& b = xy_bounds(space_);
  const auto* n = near->as<ob::SE2StateSpace::StateType>();
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  const double x = rng_.uniformReal(std::max(b.low[0], n->getX() - distance), std::min(b.high[0], n->getX() + distance));
  const double y = rng_.uniformReal(std::max(b.low[1], n->getY() - distance), std::min(b.high[1], n->getY() + distance));
  s->setXY(x, y);
  s->setYaw(distance >= kPi ? rng_.uniformReal(-kPi, kPi) : wrap_so2(n->getYaw() + rng_.uniformReal(-distance, distance)));
}

void SeededSE2Sampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  const ob::RealVectorBounds& b = xy_bounds(space_);
  const auto* m = mean->as<ob::SE2StateSpace::StateType>();
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(std::clamp(rng_.gaussian(m->getX(), std_dev), b.low[0], b.high[0]),
           std::clamp(rng_.gaussian(m->getY(), std_dev), b.low[1], b.high[1]));
  s->setYaw(wrap_so2(rng_.gaussian(m->getYaw(), std_dev)));
}

void seed_samplers(ob::SE2StateSpace& space, unsigned long seed) {
  if (seed == 0) return;
  auto made = std::make_shared<std::uint_fast32_t>(0);
  space.setStateSamplerAllocator([seed, made](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSE2Sampler>(s, static_cast<std::uint_fast32_t>(seed) + (*made)++);
  });
}

}  // namespace walkmate::planning_detail
