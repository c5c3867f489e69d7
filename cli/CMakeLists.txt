# The biotill executable, written to build/biotill. Every src/cmd_*.cpp
# registers one subcommand (see commands.hpp).
file(GLOB BIOTILL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(biotill ${BIOTILL_CLI_SOURCES})
foreach(layer ${BIOTILL_LAYERS})
  if(TARGET biotill_${layer})
    target_link_libraries(biotill PRIVATE biotill_${layer})
  endif()
endforeach()
target_link_libraries(biotill PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
target_compile_options(biotill PRIVATE -Wall -Wextra)
set_target_properties(biotill PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
