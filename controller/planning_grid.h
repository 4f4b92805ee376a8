// The one planning grid every stage samples on: horizon tau and sample step
// dt (paper, "Navigation Algorithm": controls are evaluated over tau, and
// trajectories, predictions and waypoints are sampled every dt). The planner
// owns one and passes it to the stages that need it (guiding path, traffic
// rules, stop sources, prediction, sampling, selection); no stage keeps a
// copy in its own config.
//
// tau = 3 s: the paper's horizon; at 30 m/s it spans 90 m, the braking
// distance from that speed at 5 m/s^2 (v^2 / 2a) with margin.
// dt = 0.1 s: the simulation step (SUMO's default step length is 1 s; the
// project runs SUMO at 0.1 s, DESIGN.md), so a sample falls on every step.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace autonovi {

struct PlanningGrid {
  double horizon_s = 3.0;  // tau
  double dt_s = 0.1;       // sample spacing

  // Number of intervals k = tau / dt (samples t_i = i dt, i = 0..k).
  int intervals() const { return static_cast<int>(std::lround(horizon_s / dt_s)); }
  // Throws std::invalid_argument unless tau, dt > 0 and tau is a multiple
  // (>= 2) of dt; `where` prefixes the message.
  void Validate(const char* where) const {
    const double ratio = horizon_s / dt_s;
    if (!(horizon_s > 0.0) || !(dt_s > 0.0) || !(std::abs(ratio - std::round(ratio)) <= 1e-6) ||
        ratio < 2.0) {
      throw std::invalid_argument(std::string(where) + ": horizon " + std::to_string(horizon_s) +
                                  " s must be a multiple (>= 2) of the sample step " +
                                  std::to_string(dt_s) + " s");
    }
  }
};

}  // namespace autonovi
