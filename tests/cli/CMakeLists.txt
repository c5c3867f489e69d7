file(GLOB BIOTILL_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
biotill_add_test(test_cli SOURCES ${BIOTILL_CLI_TESTS} DEPS biotill_imaging biotill_dem nlohmann_json::nlohmann_json)
add_dependencies(test_cli biotill)
