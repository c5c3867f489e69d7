biotill_add_test(test_tillage_metrics
  SOURCES
    test_torque.cpp
    test_kinematics.cpp
    test_resistance.cpp
    test_disturbed_area.cpp
    test_soil_throw.cpp
    test_disturbance.cpp
    test_mixing.cpp
    test_fragmentation.cpp
    test_wear_regions.cpp
    test_summary.cpp
  DEPS biotill_tillage)
biotill_add_test(test_tillage_bin
  SOURCES test_presets.cpp test_soil_bin.cpp
  DEPS biotill_tillage)
biotill_add_test(test_tillage_rotary
  SOURCES test_rotary.cpp test_blade_regions.cpp test_rotary_liggghts.cpp
  DEPS biotill_tillage)
biotill_add_test(test_tillage_calib
  SOURCES test_chisel.cpp test_shear_box.cpp test_slide_plate.cpp test_repose_test.cpp
  DEPS biotill_tillage)
