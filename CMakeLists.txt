cmake_minimum_required(VERSION 3.18)
project(torquesize VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)  # fast_float's templates stay inside the library
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TS_BUILD_TESTS "Build the tests" ON)
option(TS_NATIVE "Build for this machine's CPU (-march=native), for benchmarks" OFF)
option(TS_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
include(CheckIncludeFileCXX)
check_include_file_cxx(fast_float/fast_float.h TS_HAVE_FAST_FLOAT)
if(NOT TS_HAVE_FAST_FLOAT)
  message(FATAL_ERROR "fast_float/fast_float.h not found: install Debian's libfast-float-dev")
endif()
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
pkg_check_modules(FMT REQUIRED IMPORTED_TARGET fmt)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(XML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)  # the modes' generalized eigenproblem
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

set(TS_WARNINGS -Wall -Wextra -Wpedantic -Wvla -Wmissing-prototypes -Wshadow
  $<$<C_COMPILER_ID:GNU>:-Wno-format-truncation> -Werror)
set(TS_FLAGS -ffp-contract=off)
if(TS_NATIVE)
  list(APPEND TS_FLAGS -march=native)
  set(TS_BUILD_FLAGS "${CMAKE_BUILD_TYPE}, -march=native")
else()
  set(TS_BUILD_FLAGS "${CMAKE_BUILD_TYPE}, generic ${CMAKE_SYSTEM_PROCESSOR}")
endif()
if(TS_SANITIZE)
  # -O1, as AddressSanitizer's documentation advises: a third of -O0's time, the same checks
  list(APPEND TS_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
       -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

set(TS_SOURCES
  src/status.c
  src/model.c
  src/yaml_doc.c
  src/model_yaml.c
  src/drivetrain.c
  src/drivetrain_yaml.c
  src/model_write.c
  src/model_urdf.c
  src/dynamics.c
  src/trajectory.c
  src/spline.c
  src/sizing.c
  src/modes.c
  src/stiffness.c
  src/forward.c
  src/simulate.c
  src/stop.c
  src/worst.c
  src/reach.c
  src/search_util.c
  src/budget.c
  src/csv_util.c
  src/catalog.c
  src/parts.c
  src/select.c
  src/select_parts.c
  src/model_path.c
  src/optimize.c
  src/waypoints.c
  src/ik.c
  src/sweep.c
  src/regressor.c
  src/montecarlo.c
  src/design_eval.c
  src/report_json.c
  src/report.c
  src/plot.c
  src/text_util.c
  src/number_parse.cc
)

# The one-sample dynamics run 10 % faster without the compiler's SLP vectoriser, which packs their
# 3-vectors into half-used registers; the batches use vector types, which it does not touch.
set_source_files_properties(src/dynamics.c PROPERTIES COMPILE_OPTIONS
  "$<$<C_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>;$<$<C_COMPILER_ID:Clang>:-fno-slp-vectorize>")

# one set of objects, linked into the static and the shared library
add_library(ts_objects OBJECT ${TS_SOURCES})
target_include_directories(ts_objects PUBLIC include PRIVATE src)
target_compile_options(ts_objects PRIVATE
  $<$<COMPILE_LANGUAGE:C>:${TS_WARNINGS}>
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti> ${TS_FLAGS})
set_target_properties(ts_objects PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_compile_definitions(ts_objects PRIVATE TS_SHARED_BUILD)
target_link_libraries(ts_objects PUBLIC PkgConfig::FYAML PkgConfig::PLPLOT PkgConfig::NLOPT PkgConfig::XML2 PkgConfig::LAPACKE Threads::Threads m)

add_library(torquesize_static STATIC $<TARGET_OBJECTS:ts_objects>)
set_target_properties(torquesize_static PROPERTIES OUTPUT_NAME torquesize)
target_include_directories(torquesize_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(torquesize_static PUBLIC PkgConfig::FYAML PkgConfig::PLPLOT PkgConfig::NLOPT PkgConfig::XML2 PkgConfig::LAPACKE Threads::Threads m)

add_library(torquesize SHARED $<TARGET_OBJECTS:ts_objects>)
set_target_properties(torquesize PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(torquesize PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(torquesize PRIVATE PkgConfig::FYAML PkgConfig::PLPLOT PkgConfig::NLOPT PkgConfig::XML2 PkgConfig::LAPACKE Threads::Threads m)

# the command-line tool
add_executable(torquesize_cli
  src/cli/main.c
  src/cli/cli_util.c
  src/cli/cli_run.c
  src/cli/cmd_torque.c
  src/cli/cmd_bench.c
  src/cli/cmd_check.c
  src/cli/cmd_select.c
  src/cli/cmd_report.c
  src/cli/cmd_optimize.c
  src/cli/cmd_traj.c
  src/cli/cmd_convert.c
  src/cli/cmd_modes.c
  src/cli/cmd_simulate.c
  src/cli/cmd_stop.c
  src/cli/cmd_worst.c
  src/cli/cmd_reach.c
  src/cli/cmd_sweep.c
  src/cli/cmd_montecarlo.c
  src/cli/fmt_double.cc
  src/cli/bench_mujoco.c
)
set_target_properties(torquesize_cli PROPERTIES OUTPUT_NAME torquesize)
target_include_directories(torquesize_cli PRIVATE src src/cli)
target_compile_options(torquesize_cli PRIVATE
  $<$<COMPILE_LANGUAGE:C>:${TS_WARNINGS}> $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Werror>
  ${TS_FLAGS})
set_target_properties(torquesize_cli PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_compile_definitions(torquesize_cli PRIVATE
  TS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TS_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/torquesize/data"
  TS_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/bench"
  TS_BUILD_FLAGS="${TS_BUILD_FLAGS}")
target_link_libraries(torquesize_cli PRIVATE torquesize_static PkgConfig::FMT)
# the peer comparison of `bench`, when MuJoCo is there (Debian: libmujoco-dev)
find_package(mujoco QUIET)
if(mujoco_FOUND)
  message(STATUS "MuJoCo ${mujoco_VERSION}: bench compares torquesize with it")
  target_compile_definitions(torquesize_cli PRIVATE TS_HAVE_MUJOCO=1)
  target_link_libraries(torquesize_cli PRIVATE mujoco::mujoco)
else()
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): bench runs without the peer comparison")
endif()

install(TARGETS torquesize torquesize_static torquesize_cli
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/torquesize DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data trajectories DESTINATION ${CMAKE_INSTALL_DATADIR}/torquesize)
# the .pc finds its prefix from where it is installed, so `cmake --install --prefix X` works
file(RELATIVE_PATH TS_PC_RELATIVE_PREFIX "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig"
  "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" TS_PC_RELATIVE_PREFIX "${TS_PC_RELATIVE_PREFIX}")
configure_file(cmake/torquesize.pc.in torquesize.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/torquesize.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(TS_BUILD_TESTS)
  enable_testing()
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
  # one executable per module; one CTest entry per cmocka case (found in the source)
  foreach(mod model model_write geometry urdf urdf_data trajectory waypoints ik dynamics external sizing find_speed drivetrain drivetrain_yaml modes forward simulate stop worst reach catalog select select_parts plot optimize sweep montecarlo fmt edge cli)
    add_executable(test_${mod} tests/test_${mod}.c)
    target_include_directories(test_${mod} PRIVATE src)
    target_compile_options(test_${mod} PRIVATE
      $<$<COMPILE_LANGUAGE:C>:${TS_WARNINGS}> $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Werror> ${TS_FLAGS})
    target_compile_definitions(test_${mod} PRIVATE
      TS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests"
      TS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      TS_CLI="$<TARGET_FILE:torquesize_cli>")
    target_link_libraries(test_${mod} PRIVATE torquesize_static PkgConfig::CMOCKA m)
    add_dependencies(test_${mod} torquesize_cli)
    if(mod STREQUAL "cli")
      target_link_libraries(test_cli PRIVATE PkgConfig::XML2)  # JUnit output must parse
    endif()
    if(mod STREQUAL "fmt")  # the CLI's number formatter
      target_sources(test_fmt PRIVATE src/cli/fmt_double.cc)
      target_link_libraries(test_fmt PRIVATE PkgConfig::FMT)
    endif()
    file(STRINGS tests/test_${mod}.c cases REGEX "cmocka_unit_test(_setup_teardown)?\\([a-z0-9_]+")
    foreach(line ${cases})
      string(REGEX REPLACE ".*cmocka_unit_test(_setup_teardown)?\\(([a-z0-9_]+).*" "\\2" case "${line}")
      add_test(NAME ${mod}.${case} COMMAND test_${mod} ${case})
    endforeach()
  endforeach()
  # a one-node Slurm runs tests/slurm/job.sh as a 4-task array: the merged shards must equal the
  # unsharded sweep and study byte for byte (skipped, exit 77, without slurm-wlm, munge or root)
  add_test(NAME slurm.array COMMAND bash tests/slurm_array.sh ${CMAKE_CURRENT_BINARY_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(slurm.array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK slurm)
  # the fuzz harnesses' regression inputs and seed corpora, replayed without libFuzzer
  include(tests/fuzz/replay.cmake)
  # the README's library example
  add_executable(example_api tests/example_api.c)
  target_link_libraries(example_api PRIVATE torquesize_static)
  add_test(NAME readme.example_api COMMAND example_api WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # a smoke test: the example builds, loads the bundled files and prints (numbers are tested in
  # test_dynamics and test_cli)
  set_tests_properties(readme.example_api PROPERTIES
    PASS_REGULAR_EXPRESSION "^j2: tau = [-0-9.e]+ N m, gravity [-0-9.e]+ N m")
endif()

if(TS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
