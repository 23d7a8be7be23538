# The simulator: world and vehicle model, flight controller, trajectory and the lockstep loop.
add_library(nodlab_sim
  collision_monitor.cc
  contact_culler.cc
  flight_controller.cc
  rotor_mixer.cc
  route_check.cc
  scratch_dir.cc
  servo_motor.cc
  simulation.cc
  trajectory.cc
  trapezoid_profile.cc
  vehicle.cc
  world_model.cc
)
nodlab_target_options(nodlab_sim)
target_link_libraries(nodlab_sim PUBLIC mujoco::mujoco Eigen3::Eigen PRIVATE tinyxml2::tinyxml2)
