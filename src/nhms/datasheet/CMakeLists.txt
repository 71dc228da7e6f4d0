# nhms_datasheet: a rig's datasheet figures, in their units, made into an MJCF model of the plant.
add_library(nhms_datasheet
  datasheet.cc
  mjcf_writer.cc
  units.cc
)
target_link_libraries(nhms_datasheet PUBLIC nhms_core PRIVATE yaml-cpp)
