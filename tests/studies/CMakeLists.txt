biotill_add_test(test_studies
  SOURCES test_jobs.cpp test_params.cpp test_calibration.cpp test_calibrate_cli.cpp
  DEPS biotill_studies)
add_dependencies(test_studies biotill)
