// Builds the MuJoCo model of a run: a world file of static geometry plus the vehicle model.
//
// The world is any MJCF file whose bodies carry no joints; it is checked, then included beside the
// vehicle in a generated wrapper so that the world's own file needs no change. On a private copy,
// angles in degrees (MuJoCo's default) are converted to radians, since the combined model compiles
// in radians, and the world's own physics options are dropped: the scenario sets those.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include <mujoco/mujoco.h>

namespace nodlab::sim {

// How the servo carries the LiDAR: nodding about the body's pitch axis (the paper's rig), or
// turning about the sensor's forward axis (LOAM's back-and-forth rig).
enum class ServoAxis { kNod, kTurn };

class WorldModel {
 public:
  // Throws SimError naming the file on a missing or invalid world or vehicle file. The vehicle's
  // servo hinge `uav_servo` is set to turn about `servo_axis`.
  static WorldModel Load(const std::string& world_path, const std::string& vehicle_path,
                         ServoAxis servo_axis = ServoAxis::kNod);

  const mjModel* model() const { return model_.get(); }
  const std::string& world_path() const { return world_path_; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  WorldModel(mjModel* model, std::string world_path)
      : model_(model, ModelDeleter{}), world_path_(std::move(world_path)) {}

  std::shared_ptr<mjModel> model_;
  std::string world_path_;
};

}  // namespace nodlab::sim
