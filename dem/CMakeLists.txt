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
    src/validation/setup.cpp
    src/validation/registry.cpp
    src/validation/impact.cpp
    src/validation/mesh.cpp
    src/validation/contact_laws.cpp
    src/validation/incline.cpp
    src/validation/energy.cpp
  DEPS biotill_common OpenMP::OpenMP_CXX)
