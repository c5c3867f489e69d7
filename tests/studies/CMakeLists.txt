biotill_add_test(test_studies
  SOURCES test_jobs.cpp test_params.cpp test_calibration.cpp test_calibrate_cli.cpp test_diagnosis_units.cpp test_rotary_virtual_test.cpp test_blade_comparison.cpp
  DEPS biotill_studies)
add_dependencies(test_studies biotill)
biotill_add_test(test_diagnosis_hidden
  SOURCES hidden_effects.cpp test_diagnosis_hidden.cpp test_diagnose_cli.cpp
  DEPS biotill_studies fmt::fmt
  LOCK diagnosis_runs)
add_dependencies(test_diagnosis_hidden biotill)
biotill_add_test(test_studies_liggghts
  SOURCES test_studies_liggghts.cpp
  DEPS biotill_studies)
add_dependencies(test_studies_liggghts biotill)
