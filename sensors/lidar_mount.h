// Reads the LiDAR mount's extrinsic calibration from the vehicle model, so the sensor simulation
// and the SLAM configuration use the geometry MuJoCo flies.
#pragma once

#include <mujoco/mujoco.h>

#include "sensors/sensor_types.h"
#include "sim/vehicle.h"

namespace nodlab::sensors {

// Throws SimError unless the servo is a hinge whose child body carries the optical site.
LidarMount MountFromModel(const mjModel* m, const sim::VehicleLayout& vehicle);

}  // namespace nodlab::sensors
