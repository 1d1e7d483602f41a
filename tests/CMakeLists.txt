find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per area folder (tests/<area>/*.cpp, the areas of src/), and one per machine
# under tests/machines/<name>/ (test_<name>); tests/support holds shared helpers.
file(GLOB PKM_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
file(GLOB PKM_TEST_MACHINES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/machines/*)
foreach(area_dir ${PKM_TEST_AREAS} ${PKM_TEST_MACHINES})
  get_filename_component(area ${area_dir} NAME)
  if(NOT IS_DIRECTORY ${area_dir} OR area STREQUAL "data" OR area STREQUAL "support"
     OR area STREQUAL "cli" OR area STREQUAL "install")
    continue()
  endif()
  if(area STREQUAL "mujoco" AND NOT PKM_WITH_MUJOCO)
    continue()
  endif()
  file(GLOB area_sources CONFIGURE_DEPENDS ${area_dir}/*.cpp)
  if(NOT area_sources)
    continue()
  endif()
  add_executable(test_${area} ${area_sources})
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${area} PRIVATE pkm::pkm GTest::gtest_main GTest::gmock
                        nlohmann_json::nlohmann_json pkm_warnings)
  target_compile_definitions(test_${area} PRIVATE
    PKM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PKM_BINARY="$<TARGET_FILE:pkm_cli>"
    PKM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(area STREQUAL "mechanism")  # white-box tests of the closure's workspace (src/mechanism/work.hpp)
    target_include_directories(test_${area} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  endif()
  if(area STREQUAL "mujoco")
    target_include_directories(test_${area} PRIVATE ${MUJOCO_INCLUDE})
    target_link_libraries(test_${area} PRIVATE ${MUJOCO_LIB})
  endif()
  add_dependencies(test_${area} pkm_cli)
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
endforeach()

# CLI behaviour (exit codes, outputs): shell-level tests driven by tests/cli/*.sh
file(GLOB PKM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${PKM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:pkm_cli> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()

# The installed tree used by an outside project: cmake --install, find_package(pkm), run.
# The consumer is built as a user would build against this library: with the same compiler
# and the same compiler-line flags (an outside -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined"
# build instruments libpkm: a consumer compiled by another compiler, or without the flags, does
# not link against it or frees Eigen's aligned allocations with the wrong function; the
# installed target also exports the -fsanitize flags, see the top-level CMakeLists.txt).
set(PKM_CONSUMER_ARGS "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}")
if(PKM_SANITIZE)  # libpkm is instrumented: the consumer links the sanitizer runtimes
  list(APPEND PKM_CONSUMER_ARGS "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME install.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${PKM_CONSUMER_ARGS})
set_tests_properties(install.find_package PROPERTIES LABELS install)
