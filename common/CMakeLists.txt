biotill_add_library(common
  SOURCES src/csv.cpp src/staging_dir.cpp src/atomic_write.cpp src/spelling.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
