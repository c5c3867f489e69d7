biotill_add_test(test_tillage_bin
  SOURCES test_presets.cpp test_soil_bin.cpp
  DEPS biotill_tillage)
biotill_add_test(test_tillage_rotary
  SOURCES test_rotary.cpp
  DEPS biotill_tillage)
