find_package(GTest REQUIRED)
include(GoogleTest)
# Tests that share simulations through build/test-cache (LOCK in
# biotill_add_test) start each ctest run from an empty one.
add_test(NAME FreshTestCache COMMAND ${CMAKE_COMMAND} -E rm -rf ${PROJECT_BINARY_DIR}/test-cache)
set_tests_properties(FreshTestCache PROPERTIES FIXTURES_SETUP fresh_test_cache)
foreach(layer ${BIOTILL_LAYERS} cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
