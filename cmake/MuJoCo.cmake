find_package(mujoco 2.2.2 REQUIRED)

# Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
# mujoco::mujoco but does not depend on qhull's headers (MuJoCo's API does not need them), and CMake
# refuses imported targets with missing include directories: keep only the ones that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes)
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing_includes "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
  "${_mujoco_existing_includes}")
