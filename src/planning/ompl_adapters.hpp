#pragma once
// The OMPL side of the planner: state validity, motion validation and the objective, all
// answered from the distance field through FootprintValidity. Internal (OMPL stays in src/).
#include <cstdint>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "planning/footprint_validity.hpp"

namespace walkmate::planning_detail {

inline Pose2 to_pose(const ompl::base::State* s) {
  const auto* se2 = s->as<ompl::base::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

/// The three-band footprint rule. Its clearance is the yaw-independent lower bound beyond the
/// margin, so OMPL is told it is approximate.
class FieldValidityChecker : public ompl::base::StateValidityChecker {
 public:
  FieldValidityChecker(const ompl::base::SpaceInformationPtr& si, const FootprintValidity* fv);
  bool isValid(const ompl::base::State* s) const override;
  double clearance(const ompl::base::State* s) const override;

 private:
  const FootprintValidity* fv_;
};

/// Checks straight SE(2) motions by sphere tracing: the clearance beyond the margin at one check
/// (the circumscribed disc's, or the footprint polygon's inside the ambiguous band) bounds how far
/// the footprint may sweep before the next check; below kMotionCheckStep cells it marches that.
/// Where the slack is smaller, motions are checked at this fraction of a field cell.
inline constexpr double kMotionCheckStep = 0.1;

class FieldMotionValidator : public ompl::base::MotionValidator {
 public:
  FieldMotionValidator(const ompl::base::SpaceInformationPtr& si, const FootprintValidity* fv);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  /// Largest t in [0, 1] up to which the motion is valid (1 when all of it is), -1 when s1 isn't.
  double valid_until(const ompl::base::State* s1, const ompl::base::State* s2) const;
  const FootprintValidity* fv_;
};

/// Cost of a state: clearance_weight * (1 - c / preferred) for footprint clearance c beyond the
/// margin below `preferred`, 0 above; integrated along motions and added to path length.
class ClearanceCostObjective : public ompl::base::StateCostIntegralObjective {
 public:
  ClearanceCostObjective(const ompl::base::SpaceInformationPtr& si, const FootprintValidity* fv, double weight,
                         double preferred);
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;

 private:
  const FootprintValidity* fv_;
  double weight_, preferred_;
};

/// Uniform SE(2) sampling like OMPL's own, but from an RNG seeded per sampler: OMPL seeds each
/// new sampler from one process-wide sequence, so with several runs in parallel threads a
/// run's samples depended on the other threads. seed 0 keeps OMPL's seeding.
class SeededSE2Sampler : public ompl::base::StateSampler {
 public:
  SeededSE2Sampler(const ompl::base::StateSpace* space, std::uint_fast32_t seed);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double std_dev) override;
};

/// Makes every sampler the space allocates a SeededSE2Sampler, the k-th seeded seed + k, so a
/// planner's samples depend only on the seed and how many samplers it made before.
void seed_samplers(ompl::base::SE2StateSpace& space, unsigned long seed);

}  // namespace walkmate::planning_detail
