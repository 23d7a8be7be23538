// What the vehicle did, measured on the ground truth alone, as the simulator counts it in
// flight.json (sim::FlightStats): speed in the horizontal plane, turn rate about world z.
#pragma once

#include "metrics/trajectory.h"

namespace nodlab::metrics {

struct FlightFigures {
  double max_speed_mps = 0.0;        // horizontal, between consecutive samples
  double max_turn_rate_radps = 0.0;  // |world-z component of the angular rate|, the yaw rate
};

// Over the whole trajectory (not just the span an estimate covers). At 200 Hz the differences
// between samples average over 5 ms, so the figures sit a little below flight.json's instantaneous
// ones.
FlightFigures MeasureFlight(const Trajectory& ground_truth);

}  // namespace nodlab::metrics
