# nhms_figures: what a run is worth and how it is shown: the figures of merit summary (JSON), the
# trace as CSV, the PNG figures, and where they are written.
add_library(nhms_figures
  figures.cc
  output_paths.cc
  run_report.cc
  run_summary.cc
  stability_judgement.cc
  trace_csv.cc
)
target_link_libraries(nhms_figures PUBLIC nhms_experiment nlohmann_json::nlohmann_json)
