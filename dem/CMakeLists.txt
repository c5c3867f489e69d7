find_package(OpenMP REQUIRED)
biotill_add_library(dem
  SOURCES
    src/materials.cpp
    src/contact_registry.cpp
    src/contact_table.cpp
    src/timestep.cpp
    src/particles.cpp
    src/neighbor_list.cpp
    src/walls.cpp
    src/mesh_wall.cpp
    src/integrator.cpp
    src/simulation.cpp
    src/size_distribution.cpp
    src/insertion.cpp
    src/deck/keys.cpp
    src/deck/yaml_reader.cpp
    src/deck/parse.cpp
    src/deck/time_step.cpp
    src/deck/mesh_load.cpp
    src/deck/build.cpp
  DEPS biotill_common biotill_geometry OpenMP::OpenMP_CXX)
# yaml-cpp only in src/deck/ (decks); not exposed by any public header.
target_link_libraries(biotill_dem PRIVATE yaml-cpp)
