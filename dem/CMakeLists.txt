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
    src/simulation_state.cpp
    src/mesh_wall_state.cpp
    src/run.cpp
    src/vtk.cpp
  DEPS biotill_common fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
