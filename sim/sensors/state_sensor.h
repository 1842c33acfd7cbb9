#pragma once
// StateSensor: what the controller is given of the plant's true state at a controller tick. The run
// calls measure() with the true state (sim/run/multirotor_run.cc), an estimator (sim/estimators/) turns
// the reading into the state the controller flies on. The trajectory logs the true state either way.
//
// A new sensor (IMU, motion capture, GPS, barometer) derives from this class, keeps its own noise and
// bias states as members (clone() copies them, so a snapshot of a run replays the same noise), and
// draws its noise from a seeded, counter-based generator so a seed gives the same run everywhere.
#include <memory>

#include "sim/control/controller.h"

namespace rotorlab {

class StateSensor {
 public:
  virtual ~StateSensor() = default;
  // The reading at `truth.t_s`. Called once per controller tick, in time order.
  virtual State measure(const State& truth) = 0;
  // A copy with the same internal state (run snapshots).
  virtual std::unique_ptr<StateSensor> clone() const = 0;
};

// Perfect state feedback: the reading is the true state.
class PerfectStateSensor : public StateSensor {
 public:
  State measure(const State& truth) override { return truth; }
  std::unique_ptr<StateSensor> clone() const override { return std::make_unique<PerfectStateSensor>(*this); }
};

}  // namespace rotorlab
