# The build identity is regenerated on every build (cmake/BuildId.cmake) and
# rewritten only when a source file, the compiler or the flags changed.
set(BIOTILL_BUILD_ID_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_id_generated.cpp)
add_custom_target(biotill_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BIOTILL_BUILD_ID_CPP}
          -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DFLAGS=${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildId.cmake
  BYPRODUCTS ${BIOTILL_BUILD_ID_CPP}
  COMMENT "build identity")
biotill_add_library(common
  SOURCES src/csv.cpp src/staging_dir.cpp src/atomic_write.cpp src/spelling.cpp src/build_id.cpp ${BIOTILL_BUILD_ID_CPP}
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(biotill_common biotill_build_id)
