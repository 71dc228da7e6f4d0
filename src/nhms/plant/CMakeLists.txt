# nhms_plant: the MJCF load stepped by MuJoCo with the hydraulic and LuGre plugins.

add_library(nhms_plant
  actuator_plugin.cc
  callback_registry.cc
  cylinder_parts.cc
  hydraulic_actuator.cc
  lugre_friction.cc
  mujoco_warnings.cc
  plant.cc
  plant_overrides.cc
  plant_parameters.cc
  sensor_noise.cc
)
target_link_libraries(nhms_plant PUBLIC nhms_core mujoco::mujoco PRIVATE Threads::Threads)
