biotill_add_test(test_dem
  SOURCES
    test_materials.cpp
    test_contact_laws.cpp
    test_neighbor.cpp
    test_impact.cpp
    test_mesh.cpp
    test_determinism.cpp
    test_validation.cpp
  DEPS biotill_dem)
