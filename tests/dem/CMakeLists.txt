biotill_add_test(test_dem
  SOURCES
    test_materials.cpp
    test_contact_laws.cpp
    test_neighbor.cpp
    test_impact.cpp
    test_mesh.cpp
    test_mesh_bins.cpp
    test_mesh_loads.cpp
    test_mesh_topology.cpp
    test_determinism.cpp
    test_extra_pairs.cpp
    test_clump.cpp
    test_bond.cpp
    test_state.cpp
    test_run.cpp
    test_validation.cpp
  DEPS biotill_dem)

biotill_add_test(test_dem_deck
  SOURCES
    test_size_distribution.cpp
    test_insertion.cpp
    test_deck.cpp
    test_deck_docs.cpp
    test_deck_bonds_wear.cpp
  DEPS biotill_dem)
# Angle of repose: the heap-profile analysis and the poured-heap case.
biotill_add_test(test_dem_repose
  SOURCES
    test_heap_angle.cpp
    test_repose.cpp
  DEPS biotill_dem)
# SIMD pair batch vs the scalar kernel, bitwise: both compiled here with the
# dem library's floating-point flags (no FMA contraction).
biotill_add_test(test_dem_pair_batch
  SOURCES test_pair_batch.cpp
  DEPS biotill_dem)
target_compile_options(test_dem_pair_batch PRIVATE ${BIOTILL_DEM_FP_FLAGS})
# LIGGGHTS 3.8 export and runner (the runs skip without liggghts on PATH).
biotill_add_test(test_dem_liggghts
  SOURCES test_liggghts.cpp
  DEPS biotill_dem nlohmann_json::nlohmann_json)
