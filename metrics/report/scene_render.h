// An off-screen picture of a MuJoCo scene: OSMesa's software renderer (no X, no GPU), MuJoCo's
// own renderer into its off-screen buffer, PNG out. llvmpipe renders the same pixels every time,
// so the same state gives the same PNG bytes.
#pragma once

#include <string>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace nodlab::metrics::report {

// MuJoCo's free camera: it looks at lookat_m from distance_m, its viewing direction given by
// azimuth (about world z, from +x) and elevation (negative looks down) [deg].
struct FreeCameraView {
  Eigen::Vector3d lookat_m = Eigen::Vector3d::Zero();
  double distance_m = 3.0;
  double azimuth_deg = 0.0;
  double elevation_deg = -18.0;
};

// A view of a body from behind (looking along its heading yaw_rad) and above, pulled in so that
// no static geometry (a wall, the ceiling) stands between the camera and the body. data must be
// forward-computed; the body's own moving geoms are ignored.
FreeCameraView ChaseView(const mjModel* model, const mjData* data, const Eigen::Vector3d& p_world_m,
                         double yaw_rad, double preferred_distance_m = 2.5,
                         double elevation_deg = -18.0);

// The scene in the state of data, seen from the view, as PNG bytes of width × height pixels.
// Neither argument is changed (both are copied). Throws std::runtime_error when no OSMesa context
// can be made.
std::string RenderScenePng(const mjModel* model, const mjData* data, const FreeCameraView& view,
                           int width_px, int height_px);

}  // namespace nodlab::metrics::report
