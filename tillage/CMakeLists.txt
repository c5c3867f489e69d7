# Tillage experiments: soil presets, soil bins, virtual tillage tests.
biotill_add_library(tillage
  SOURCES
    src/presets.cpp
    src/soil_bin.cpp
    src/bed_cache.cpp
    src/rotary.cpp
  DEPS biotill_dem biotill_blades biotill_geometry biotill_common nlohmann_json::nlohmann_json)
