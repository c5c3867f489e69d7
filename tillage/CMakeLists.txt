# Tillage experiments on top of dem/ and blades/: soil presets, soil bins,
# virtual tillage tests, and their metrics (pure functions over particle
# snapshots and force/torque time series).
biotill_add_library(tillage
  SOURCES
    src/checks.cpp
    src/bin_size_text.cpp
    src/torque.cpp
    src/kinematics.cpp
    src/resistance.cpp
    src/disturbed_area.cpp
    src/soil_throw.cpp
    src/disturbance.cpp
    src/mixing.cpp
    src/fragmentation.cpp
    src/wear_regions.cpp
    src/summary.cpp
    src/presets.cpp
    src/soil_bin.cpp
    src/bed_cache.cpp
    src/rotary.cpp
    src/rotary_report.cpp
    src/rotary_write.cpp
    src/rotary_plots.cpp
    src/rotary_liggghts.cpp
    src/blade_regions.cpp
    src/vtk_recorder.cpp
    src/calib_util.cpp
    src/chisel.cpp
    src/shear_box.cpp
    src/slide_plate.cpp
    src/repose_test.cpp
  DEPS biotill_dem biotill_blades biotill_plot biotill_geometry biotill_common nlohmann_json::nlohmann_json fmt::fmt)
