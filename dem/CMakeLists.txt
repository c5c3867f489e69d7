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
  DEPS biotill_common OpenMP::OpenMP_CXX)
# sqrt and friends without errno: lets the contact kernel use the hardware
# square root inline; results are bitwise unchanged (no -ffast-math).
target_compile_options(biotill_dem PRIVATE -fno-math-errno)
