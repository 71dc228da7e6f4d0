# A controller of your own on an installed nhms: registered with the library, run on the paper
# scenario in process, its figures of merit printed as nhms-run prints them.
cmake_minimum_required(VERSION 3.22)
project(nhms_own_controller LANGUAGES CXX)

find_package(nhms 0.1 REQUIRED)

add_executable(pd_feedforward pd_feedforward.cc)
target_link_libraries(pd_feedforward PRIVATE nhms::experiment nhms::figures)
target_compile_features(pd_feedforward PRIVATE cxx_std_17)
target_compile_definitions(pd_feedforward PRIVATE
  NHMS_MODEL="${nhms_DATA_DIR}/models/nhms.xml"
  NHMS_CONFIG="${nhms_DATA_DIR}/config/controllers.yaml")
