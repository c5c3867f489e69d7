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
    src/heap_angle.cpp
    src/repose_case.cpp
  DEPS biotill_common OpenMP::OpenMP_CXX)
