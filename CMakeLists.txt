cmake_minimum_required(VERSION 3.22)
project(scarab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# The Python module links the libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)

# Unity build: a target's sources compiled SCARAB_UNITY_BATCH files at a
# time, so that the heavy headers (CLI11, nlohmann/json, yaml-cpp,
# GoogleTest) are parsed, and their inline code generated, once a batch
# rather than once a file: a clean build on 2 cores took 2 min 58 s against
# 4 min 7 s file by file (2026-12-18). -DSCARAB_UNITY_BUILD=OFF builds
# file by file, which shows a file that does not include what it uses.
option(SCARAB_UNITY_BUILD "Compile each target's sources in batches" ON)
set(SCARAB_UNITY_BATCH 4 CACHE STRING "Source files per unity batch")
function(scarab_unity)
  if(SCARAB_UNITY_BUILD)
    set_target_properties(${ARGV} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SCARAB_UNITY_BATCH})
  endif()
endfunction()

# `make sanitize`: everything built and tested with AddressSanitizer and
# UndefinedBehaviorSanitizer. `make fuzz`: clang's libFuzzer on the packet
# parser (coverage instrumentation everywhere, the fuzzer's main in
# fuzz_protocol2 only).
option(SCARAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SCARAB_FUZZ "Build the libFuzzer target (clang)" OFF)
if(SCARAB_SANITIZE)
  # -O1 -g1 after the build type's -O2 -g (the last wins): ASan's advice,
  # line tables for its reports, and a third of -O2 -g's compile time (a
  # trial's translation unit 14 s against 39 s), which keeps CI in time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SCARAB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(mujoco 2.2.2 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(glfw3 3.3 REQUIRED)
find_package(TBB REQUIRED)
# MPI is optional: used where found (`mpirun -np N scarab sweep`); threads
# and shards (--jobs, --shard I/N) always work.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_compile_definitions(SCARAB_HAVE_MPI=1)
else()
  add_compile_definitions(SCARAB_HAVE_MPI=0)
  message(STATUS "MPI not found: scarab sweeps over threads and shards only")
endif()
find_package(Threads REQUIRED)

# Controller core: the paper's neural control. Links nothing heavy.
add_library(scarab_core
  src/core/legs.cpp
  src/core/cpg.cpp
  src/core/pfn.cpp
  src/core/roc.cpp
  src/core/imu.cpp
  src/core/controller_params.cpp
  src/core/controller.cpp
  src/core/gait.cpp
  src/core/robot_description.cpp
  src/core/safety.cpp
  src/core/plant.cpp
  src/core/servo_profile.cpp)
target_include_directories(scarab_core PUBLIC src)

# YAML reading/writing of typed parameter structs. The committed robot files
# are compiled in (the default robot is the file, not C++ defaults); editing
# one reconfigures the build.
# The committed robot and task files, compiled in (config/builtin_files.hpp).
foreach(builtin IN ITEMS "ALPHA_ROBOT;robots/alpha.yaml" "ROLLING_TASK;tasks/rolling.yaml" "WALKING_TASK;tasks/walking.yaml")
  list(GET builtin 0 builtin_name)
  list(GET builtin 1 builtin_path)
  file(READ ${CMAKE_SOURCE_DIR}/configs/${builtin_path} SCARAB_${builtin_name}_FILE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/configs/${builtin_path})
endforeach()
configure_file(src/config/builtin_files.hpp.in ${CMAKE_BINARY_DIR}/generated/config/builtin_files.hpp @ONLY)
add_library(scarab_config src/config/yaml_io.cpp src/config/controller_yaml.cpp
  src/config/robot_yaml.cpp src/config/task_files.cpp)
target_include_directories(scarab_config PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(scarab_config PUBLIC scarab_core yaml-cpp)

# Simulation: MuJoCo world, model generation, offscreen rendering.
add_library(scarab_sim src/sim/model_builder.cpp src/sim/world.cpp src/sim/heightfield_contact.cpp src/sim/renderer.cpp
  src/sim/mujoco_robot.cpp src/sim/placement.cpp src/sim/viewer.cpp
  src/sim/video.cpp)
target_link_libraries(scarab_sim PUBLIC scarab_core mujoco::mujoco PRIVATE OpenGL::EGL OpenGL::OpenGL PNG::PNG glfw)

# Hardware: Dynamixel Protocol 2.0, the serial port, the bus emulator, IMU
# sources. Links only the core and POSIX.
# The one control loop and the fault decorators: the core's types only.
add_library(scarab_runtime src/runtime/control_loop.cpp src/runtime/plant_faults.cpp)
target_link_libraries(scarab_runtime PUBLIC scarab_core)

add_library(scarab_hw src/hw/protocol2.cpp src/hw/serial_port.cpp src/hw/bus_emulator.cpp
  src/hw/dynamixel_bus.cpp src/hw/imu_source.cpp src/hw/dynamixel_robot.cpp
  src/hw/realtime_clock.cpp)
target_link_libraries(scarab_hw PUBLIC scarab_core Threads::Threads)

# The trial: scenarios (with the tasks), the trial runner, its monitors and
# metrics, the stance strokes, records and result files.
add_library(scarab_trial src/trial/scenario.cpp src/trial/trial.cpp src/trial/results.cpp src/trial/stroke.cpp
  src/trial/wall.cpp src/trial/failure.cpp src/trial/record.cpp src/trial/measures.cpp)
target_link_libraries(scarab_trial PUBLIC scarab_runtime scarab_sim scarab_config nlohmann_json::nlohmann_json)
# Analysis: interval statistics and the paper's claims judged on records.
add_library(scarab_analysis src/analysis/statistics.cpp src/analysis/claims.cpp)
target_link_libraries(scarab_analysis PUBLIC scarab_trial)
# Batches: sweeps of trials (threads, shards; MPI in apps/parallel_sweep) and the sensitivity.
add_library(scarab_batch src/batch/sweep.cpp src/batch/sensitivity.cpp)
target_link_libraries(scarab_batch PUBLIC scarab_analysis scarab_trial scarab_hw PRIVATE TBB::tbb)
# The robot path: a session on the real robot and hardware in the loop.
add_library(scarab_robot src/robot/robot_session.cpp src/robot/hil_bridge.cpp src/robot/imu_check.cpp)
target_link_libraries(scarab_robot PUBLIC scarab_trial scarab_hw scarab_runtime)
scarab_unity(scarab_core scarab_config scarab_sim scarab_runtime scarab_hw scarab_trial scarab_analysis scarab_batch
  scarab_robot)
# Everything above, for the command and the tests that need it all.
add_library(scarab_experiments INTERFACE)
target_link_libraries(scarab_experiments INTERFACE scarab_trial scarab_analysis scarab_batch scarab_robot)

# A sweep's report (the replayed trial, scripts/report.py): for the
# `scarab` command and the Python module alike.
add_library(scarab_reports apps/report_replay.cpp apps/python_scripts.cpp)
target_compile_definitions(scarab_reports PRIVATE SCARAB_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts"
  SCARAB_CONFIGS_DIR="${CMAKE_SOURCE_DIR}/configs")
target_include_directories(scarab_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(scarab_reports PUBLIC scarab_batch CLI11::CLI11)

# The `scarab` command.
add_executable(scarab apps/scarab_main.cpp apps/scenario_options.cpp apps/signals_command.cpp
  apps/run_command.cpp apps/plot_command.cpp apps/view_command.cpp apps/sweep_command.cpp
  apps/report_command.cpp apps/robot_command.cpp
  apps/stroke_command.cpp apps/parallel_sweep.cpp apps/paper_command.cpp)
target_compile_definitions(scarab PRIVATE SCARAB_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts"
  SCARAB_CONFIGS_DIR="${CMAKE_SOURCE_DIR}/configs")
target_include_directories(scarab PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(scarab PRIVATE scarab_experiments scarab_reports CLI11::CLI11)
scarab_unity(scarab)
if(MPI_CXX_FOUND)
  target_link_libraries(scarab PRIVATE MPI::MPI_CXX)
endif()

enable_testing()
# Every test's time limit, s: the slowest takes about 27 s (sanitized, on
# 2 cores), so a test that hangs fails within 5 min, not CTest's default 25.
set(SCARAB_TEST_TIMEOUT_S 300)
include(GoogleTest)

# Under the sanitizers, programs that load the GPU driver (rendering) or
# Open MPI's plugins, which are unloaded before exit and leave allocations
# LeakSanitizer cannot attribute, run without the leak check; ASan and UBSan
# still check them.
set(SCARAB_THIRD_PARTY_PLUGIN_ENV "")
if(SCARAB_SANITIZE)
  set(SCARAB_THIRD_PARTY_PLUGIN_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# scarab_test(NAME LIBS <libraries> SOURCES <files>): each test program links
# only the layer it tests (the core's tests no MuJoCo, GL, TBB or JSON).
function(scarab_test name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  scarab_unity(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SCARAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SCARAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  if(name STREQUAL "test_media" OR name STREQUAL "test_sweep")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT ${SCARAB_TEST_TIMEOUT_S} ENVIRONMENT "${SCARAB_THIRD_PARTY_PLUGIN_ENV}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${SCARAB_TEST_TIMEOUT_S})
  endif()
endfunction()

scarab_test(test_core LIBS scarab_config SOURCES
  tests/core/test_cpg.cpp
  tests/core/test_pfn.cpp
  tests/core/test_roc.cpp
  tests/core/test_imu.cpp
  tests/core/test_units.cpp
  tests/core/test_controller.cpp
  tests/core/test_gait.cpp
  tests/core/test_safety.cpp
  tests/core/test_servo_profile.cpp)
scarab_test(test_alloc LIBS scarab_runtime scarab_config SOURCES tests/core/test_allocation.cpp tests/support/allocation_counter.cpp)
scarab_test(test_runtime LIBS scarab_runtime scarab_config SOURCES tests/runtime/test_control_loop.cpp)
scarab_test(test_config LIBS scarab_config SOURCES tests/config/test_controller_yaml.cpp tests/config/test_robot_yaml.cpp
  tests/config/test_field_list.cpp)
# The model's tests build scenarios (the trial's) to place the robot.
scarab_test(test_sim LIBS scarab_trial SOURCES
  tests/sim/test_world.cpp tests/sim/test_heightfield_contact.cpp tests/sim/test_lab_alpha.cpp)
scarab_test(test_hw LIBS scarab_hw SOURCES tests/hw/test_protocol2.cpp tests/hw/test_bus.cpp tests/hw/test_imu.cpp)
scarab_test(test_hw_alloc LIBS scarab_hw scarab_config SOURCES tests/hw/test_bus_allocation.cpp tests/support/allocation_counter.cpp)
scarab_test(test_trial LIBS scarab_trial SOURCES tests/trial/test_trial.cpp tests/trial/test_walking.cpp
  tests/trial/test_quadruped.cpp)
scarab_test(test_outcomes LIBS scarab_trial SOURCES tests/trial/test_outcomes.cpp tests/trial/test_stroke.cpp
  tests/trial/test_wall.cpp tests/trial/test_faults.cpp tests/trial/test_measures.cpp
  tests/trial/test_scenario.cpp tests/trial/test_failure.cpp tests/trial/test_record.cpp)
scarab_test(test_analysis LIBS scarab_analysis SOURCES tests/analysis/test_statistics.cpp tests/analysis/test_claims.cpp)
scarab_test(test_batch LIBS scarab_batch SOURCES tests/batch/test_sensitivity.cpp tests/batch/test_robot_file.cpp
  tests/batch/test_sweep.cpp)
scarab_test(test_robot_session LIBS scarab_robot SOURCES tests/robot/test_robot_session.cpp tests/robot/test_imu_check.cpp)
scarab_test(test_cli LIBS scarab_experiments SOURCES tests/apps/test_signals_command.cpp tests/apps/test_run_command.cpp
  tests/apps/test_robot_command.cpp)
add_dependencies(test_cli scarab)
scarab_test(test_media LIBS scarab_experiments SOURCES tests/apps/test_media.cpp)
scarab_test(test_sweep LIBS scarab_experiments SOURCES tests/apps/test_sweep_command.cpp)
add_dependencies(test_media scarab)
add_dependencies(test_sweep scarab)
# The Python package `scarab` (pybind11: Debian's pybind11-dev) in
# build/python/scarab: the extension _scarab and the package's Python files
# (apps/python/scarab). Built unless SCARAB_PYTHON is OFF, and not under the
# sanitizers (a sanitized module would need the sanitizer preloaded into
# python3). Its tests (tests/python, python3-pytest) run through CTest.
# `make install-python` (cmake --install build --component python) puts it
# in SCARAB_PYTHON_INSTALL_DIR, /usr/bin/python3's site directory unless set.
# For the system Python (/usr/bin/python3, which the module's tests and the
# report run), whatever python3 comes first on the PATH.
# Without pybind11 the configuration stops (its tests would vanish from
# CTest unseen) unless the module is switched off by name.
option(SCARAB_PYTHON "Build the Python module (pybind11)" ON)
set(PYTHON_EXECUTABLE /usr/bin/python3)
if(SCARAB_PYTHON AND NOT SCARAB_SANITIZE)
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found: apt install pybind11-dev (scripts/install-deps), or configure with -DSCARAB_PYTHON=OFF to build without the Python module and its tests")
  endif()
  set(SCARAB_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/scarab)
  # NO_EXTRAS: no link-time optimisation (minutes of a serial link on 2 cores for nothing the trial needs).
  pybind11_add_module(scarab_python NO_EXTRAS apps/python/scarab_module.cpp apps/python/py_scenario.cpp
    apps/python/py_trial.cpp apps/python/py_sweep.cpp apps/python/py_robot.cpp)
  set_target_properties(scarab_python PROPERTIES OUTPUT_NAME _scarab LIBRARY_OUTPUT_DIRECTORY ${SCARAB_PYTHON_PACKAGE})
  scarab_unity(scarab_python)
  target_link_libraries(scarab_python PRIVATE scarab_trial scarab_batch scarab_robot scarab_reports)
  file(GLOB SCARAB_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/python/scarab/*.py)
  foreach(python_file ${SCARAB_PYTHON_FILES})
    get_filename_component(python_name ${python_file} NAME)
    configure_file(${python_file} ${SCARAB_PYTHON_PACKAGE}/${python_name} COPYONLY)
  endforeach()
  execute_process(COMMAND /usr/bin/python3 -c "import sysconfig; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE SCARAB_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SCARAB_PYTHON_INSTALL_DIR "${SCARAB_PYTHON_SITE}" CACHE PATH "Where make install-python puts the package scarab")
  install(TARGETS scarab_python LIBRARY DESTINATION ${SCARAB_PYTHON_INSTALL_DIR}/scarab COMPONENT python)
  install(FILES ${SCARAB_PYTHON_FILES} DESTINATION ${SCARAB_PYTHON_INSTALL_DIR}/scarab COMPONENT python)
  add_test(NAME Python.Module COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(Python.Module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SCARAB_BIN=$<TARGET_FILE:scarab>;SCARAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  # The installed package, imported from outside the source and build trees.
  add_test(NAME Python.Install COMMAND sh ${CMAKE_SOURCE_DIR}/tests/python/install_check.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/python-install-check ${SCARAB_PYTHON_INSTALL_DIR})
endif()

# The importer of the lab's model (scripts/import_lab_usd.py) on an excerpt.
add_test(NAME Scripts.ImportLabUsdReproducesTheRobotFile
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_import_lab_usd.py -v)
# The quadruped's robot file is ALPHA's less its middle legs, as the script derives it.
add_test(NAME Scripts.QuadrupedFileIsDerivedFromAlpha
  COMMAND sh -c "/usr/bin/python3 scripts/derive_quadruped.py \"$1\" >/dev/null && cmp configs/robots/alpha-quadruped.yaml \"$1\"" sh ${CMAKE_BINARY_DIR}/alpha-quadruped.yaml
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The report's record keys (scripts/scarab_report/records.py) against a wall
# trial's result.json as scarab writes it.
add_test(NAME Scripts.ReportReadsTheKeysScarabWrites
  COMMAND sh -c "$<TARGET_FILE:scarab> run --terrain wall --set trial.time_limit_s=0.5 --out \"$1\" >/dev/null && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_report_records.py \"$1/result.json\" -v" sh ${CMAKE_BINARY_DIR}/report_records_trial)

set_tests_properties(Scripts.ImportLabUsdReproducesTheRobotFile Scripts.QuadrupedFileIsDerivedFromAlpha
  Scripts.ReportReadsTheKeysScarabWrites PROPERTIES TIMEOUT ${SCARAB_TEST_TIMEOUT_S})
if(TARGET scarab_python)
  set_tests_properties(Python.Module Python.Install PROPERTIES TIMEOUT ${SCARAB_TEST_TIMEOUT_S})
endif()

if(SCARAB_FUZZ)
  add_executable(fuzz_protocol2 fuzz/fuzz_protocol2.cpp)
  target_link_libraries(fuzz_protocol2 PRIVATE scarab_hw)
  target_link_options(fuzz_protocol2 PRIVATE -fsanitize=fuzzer)
endif()

# The benchmarks (`make bench`); a sanitized build times nothing, so it skips them.
if(NOT SCARAB_SANITIZE)
  add_executable(bench_controller bench/bench_controller.cpp)
  target_link_libraries(bench_controller PRIVATE scarab_config benchmark::benchmark)
  target_compile_definitions(bench_controller PRIVATE SCARAB_CONFIGS_DIR="${CMAKE_SOURCE_DIR}/configs")

  add_executable(bench_bus bench/bench_bus.cpp)
  target_link_libraries(bench_bus PRIVATE scarab_hw scarab_config benchmark::benchmark)

  add_executable(bench_trial bench/bench_trial.cpp)
  target_link_libraries(bench_trial PRIVATE scarab_experiments benchmark::benchmark)
endif()
