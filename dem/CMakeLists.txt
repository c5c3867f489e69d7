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
    src/triangle_bins.cpp
    src/integrator.cpp
    src/clump.cpp
    src/clump_bodies.cpp
    src/simulation.cpp
    src/simulation_rebuild.cpp
    src/simulation_forces.cpp
    src/simulation_walls.cpp
    src/simulation_verlet.cpp
    src/simulation_extra_pairs.cpp
    src/simulation_bonds.cpp
    src/simulation_mesh.cpp
    src/mesh_loads.cpp
    src/mesh_topology.cpp
    src/archard.cpp
    src/simulation_state.cpp
    src/mesh_wall_state.cpp
    src/run.cpp
    src/particle_csv.cpp
    src/vtk.cpp
    src/validation/setup.cpp
    src/validation/registry.cpp
    src/validation/impact.cpp
    src/validation/mesh.cpp
    src/validation/contact_laws.cpp
    src/validation/incline.cpp
    src/validation/energy.cpp
    src/validation/clumps.cpp
    src/size_distribution.cpp
    src/insertion.cpp
    src/deck/keys.cpp
    src/deck/yaml_reader.cpp
    src/deck/parse.cpp
    src/deck/time_step.cpp
    src/deck/mesh_load.cpp
    src/deck/mesh_wear.cpp
    src/deck/bonds.cpp
    src/deck/particle_file.cpp
    src/deck/build.cpp
    src/heap_angle.cpp
    src/repose_case.cpp
    src/liggghts_export.cpp
    src/liggghts_run.cpp
  DEPS biotill_common biotill_geometry Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# yaml-cpp only in src/deck/ (decks); not exposed by any public header.
target_link_libraries(biotill_dem PRIVATE yaml-cpp)
# -fno-math-errno (below): sqrt and friends without errno let the contact
# kernel use the hardware square root inline; results are bitwise unchanged
# (no -ffast-math).
# No FMA contraction: the SIMD pair batch (detail/pair_batch.hpp) and the
# scalar contact kernel must round identically (bitwise equal results).
# -march=native (BIOTILL_NATIVE, default ON): the batch's 8 lanes in AVX-512 /
# AVX2 registers; turn it off to build binaries for another machine.
option(BIOTILL_NATIVE "Compile the DEM engine for this machine's CPU (-march=native)" ON)
set(BIOTILL_DEM_FP_FLAGS -ffp-contract=off -fno-math-errno)
if(BIOTILL_NATIVE)
  list(APPEND BIOTILL_DEM_FP_FLAGS -march=native)
endif()
set(BIOTILL_DEM_FP_FLAGS ${BIOTILL_DEM_FP_FLAGS} PARENT_SCOPE)
target_compile_options(biotill_dem PRIVATE ${BIOTILL_DEM_FP_FLAGS})
