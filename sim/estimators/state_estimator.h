#pragma once
// StateEstimator: the state the controller flies on, from the sensor's readings (sim/sensors/). reset()
// gets the first reading, update() each later one with the time since the last. A complementary filter
// or an EKF derives from this class and keeps its estimate and covariance as members (clone() copies
// them for run snapshots).
#include <memory>

#include "sim/control/controller.h"

namespace rotorlab {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  virtual void reset(const State& first_reading) = 0;
  virtual State update(const State& reading, double dt_s) = 0;
  virtual std::unique_ptr<StateEstimator> clone() const = 0;
};

// No estimation: the estimate is the reading (with the perfect sensor, the true state).
class PassThroughEstimator : public StateEstimator {
 public:
  void reset(const State& /*first_reading*/) override {}
  State update(const State& reading, double /*dt_s*/) override { return reading; }
  std::unique_ptr<StateEstimator> clone() const override { return std::make_unique<PassThroughEstimator>(*this); }
};

}  // namespace rotorlab
