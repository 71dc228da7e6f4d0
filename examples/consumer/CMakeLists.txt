# An outside project on an installed nhms: loads the model, holds 1 V on the valve for 1 s and
# prints the load's position. Configure with -DCMAKE_PREFIX_PATH=<nhms install prefix>.
cmake_minimum_required(VERSION 3.22)
project(nhms_consumer LANGUAGES CXX)

find_package(nhms 0.1 REQUIRED)

add_executable(hold_one_volt hold_one_volt.cc)
target_link_libraries(hold_one_volt PRIVATE nhms::plant)
target_compile_features(hold_one_volt PRIVATE cxx_std_17)
# The installed model, as a default the program can be told otherwise.
target_compile_definitions(hold_one_volt PRIVATE
  NHMS_MODEL="${nhms_DATA_DIR}/models/nhms.xml")

# The same in a shared object: the libraries are position-independent, so a plugin of another
# program (a Python extension, a Simulink S-function) can link them.
add_library(hold_one_volt_plugin MODULE hold_one_volt_plugin.cc)
target_link_libraries(hold_one_volt_plugin PRIVATE nhms::plant)
target_compile_features(hold_one_volt_plugin PRIVATE cxx_std_17)
