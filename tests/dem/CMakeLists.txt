biotill_add_test(test_dem
  SOURCES
    test_materials.cpp
    test_contact_laws.cpp
    test_neighbor.cpp
    test_impact.cpp
    test_energy.cpp
    test_incline.cpp
    test_mesh.cpp
    test_determinism.cpp
  DEPS biotill_dem)
# Angle of repose: the heap-profile analysis and the poured-heap case.
biotill_add_test(test_dem_repose
  SOURCES
    test_heap_angle.cpp
    test_repose.cpp
  DEPS biotill_dem)
