# Studies on top of the virtual tests: parallel cached jobs and the
# calibration pipeline of seed 000 §5 (screening -> steepest ascent -> CCD ->
# response surface -> target -> validation), with reports.
find_package(Threads REQUIRED)
biotill_add_library(studies
  SOURCES
    src/jobs.cpp
    src/engine.cpp
    src/soil_parameters.cpp
    src/virtual_tests.cpp
    src/sample_virtual_tests.cpp
    src/params_file.cpp
    src/calibration.cpp
    src/report.cpp
    src/bed_pool.cpp
    src/model_extensions.cpp
    src/condition_simulator.cpp
    src/measured_data.cpp
    src/residual_analysis.cpp
    src/candidate_causes.cpp
    src/diagnosis.cpp
    src/diagnosis_report.cpp
    src/blade_comparison.cpp
  DEPS biotill_tillage biotill_blades biotill_doe biotill_plot biotill_common yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
