# nhms_identification: model parameters fitted to a recorded experiment by simulation error, the
# plant replayed under the record's voltages; Ceres' least squares (Debian's libceres-dev).
find_package(Ceres REQUIRED)
add_library(nhms_identification
  fit.cc
  fitted_model.cc
  identification_report.cc
  record.cc
  replay.cc
)
target_link_libraries(nhms_identification PUBLIC nhms_core nhms_plant nhms_experiment Eigen3::Eigen
  nlohmann_json::nlohmann_json PRIVATE nhms_monitor Ceres::ceres)
