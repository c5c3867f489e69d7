# biotill_add_library(<folder> SOURCES ... DEPS ...)
# Creates biotill_<folder> from <folder>/src with public headers in
# <folder>/include (included as <biotill/<folder>/...>).
function(biotill_add_library folder)
  # LOCK: a ctest resource lock (tests sharing an expensive on-disk cache run
  # one at a time instead of computing the same simulations side by side).
  cmake_parse_arguments(ARG "" "LOCK" "SOURCES;DEPS" ${ARGN})
  set(target biotill_${folder})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(biotill::${folder} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# biotill_add_test(<name> SOURCES ... DEPS ...): one gtest executable, each
# TEST registered with ctest separately.
function(biotill_add_test name)
  # LOCK: a ctest resource lock (tests sharing an expensive on-disk cache run
  # one at a time instead of computing the same simulations side by side).
  cmake_parse_arguments(ARG "" "LOCK" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BIOTILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BIOTILL_BUILD_DIR="${PROJECT_BINARY_DIR}"
    BIOTILL_BINARY="${PROJECT_BINARY_DIR}/biotill")
  # Passive OpenMP waiting: ctest runs tests side by side on 2 cores, and
  # spinning threads of an oversubscribed team slow a step 10-20x.
  if(ARG_LOCK)
    # ... and start from an empty build/test-cache in every ctest run
    # (tests/CMakeLists.txt: FreshTestCache), so no run reads another's results.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive
                         RESOURCE_LOCK ${ARG_LOCK} FIXTURES_REQUIRED fresh_test_cache)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
  endif()
endfunction()
