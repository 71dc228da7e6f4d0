# The imported targets nhms's libraries link to that have no CMake package of their own, or need a
# fix: mujoco::mujoco (2.2.2) and lcm::lcm (1.3.1). Used by nhms's build and by its installed
# package config, so a consumer links what nhms was built against.
if(NOT TARGET mujoco::mujoco)
  find_package(mujoco 2.2.2 REQUIRED)
  # Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
  # mujoco::mujoco but does not depend on qhull's headers (MuJoCo's API does not need them), and
  # CMake refuses imported targets with missing include directories: keep the ones that exist.
  get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mujoco_existing_includes)
  foreach(_dir IN LISTS _mujoco_includes)
    if(EXISTS "${_dir}")
      list(APPEND _mujoco_existing_includes "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
    "${_mujoco_existing_includes}")
endif()

if(NOT TARGET lcm::lcm)
  # Debian's LCM 1.3.1 ships no CMake package: the header and library by path, glib beside them.
  find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
  find_library(LCM_LIBRARY lcm REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
  add_library(lcm::lcm INTERFACE IMPORTED)
  target_include_directories(lcm::lcm INTERFACE ${LCM_INCLUDE_DIR})
  target_link_libraries(lcm::lcm INTERFACE ${LCM_LIBRARY} PkgConfig::GLIB)
endif()

if(NOT TARGET OpenSSL::Crypto)
  # HMAC-SHA-256 of the messages (transport/message_authenticator.h): Debian's libssl-dev.
  find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
endif()
