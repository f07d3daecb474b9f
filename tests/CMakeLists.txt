# Every test runs through CTest. nav/: GoogleTest; app/ and ui/: Qt Test
# offscreen; e2e/: the CLI and pseudo-terminals; bench/: Google Benchmark
# (built, not run as tests: speed is reported, never asserted).
find_package(GTest REQUIRED)
include(GoogleTest)

set(FOOTNAV_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

# One GoogleTest program per nav/ area (tests/nav/<area>/*.cpp).
foreach(area core io analysis sim map)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nav/${area}/*.cpp)
  if(srcs)
    add_executable(footnav_${area}_tests ${srcs})
    target_link_libraries(footnav_${area}_tests PRIVATE footnav_nav_${area} GTest::gtest GTest::gtest_main
                          footnav_warnings)
    target_compile_definitions(footnav_${area}_tests PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}")
    gtest_discover_tests(footnav_${area}_tests DISCOVERY_TIMEOUT 120 TEST_PREFIX "nav.${area}."
                         PROPERTIES LABELS "nav" TIMEOUT 900)
  endif()
endforeach()

# The robustness suite (docs/robustness.md): a library of the walk design and
# its scoring, the footnav_robustness command over it, and a fixed subset of
# it among the accuracy tests.
add_library(footnav_robustness_suite STATIC ${CMAKE_CURRENT_SOURCE_DIR}/robustness/suite.cpp)
target_include_directories(footnav_robustness_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/robustness)
target_link_libraries(footnav_robustness_suite PUBLIC footnav_nav PRIVATE footnav_warnings)
add_executable(footnav_robustness ${CMAKE_CURRENT_SOURCE_DIR}/robustness/main.cpp)
target_link_libraries(footnav_robustness PRIVATE footnav_robustness_suite footnav_warnings)
# footnav_simcal: the simulator against the real walks (docs/simulator.md).
add_executable(footnav_simcal ${CMAKE_CURRENT_SOURCE_DIR}/robustness/calibrate.cpp)
target_link_libraries(footnav_simcal PRIVATE footnav_nav footnav_warnings)
target_compile_definitions(footnav_simcal PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}")
set_target_properties(footnav_robustness footnav_simcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/bin)

# Accuracy and determinism of the whole pipeline: simulated walks and the real
# recordings in tests/data (links every nav/ library).
file(GLOB FOOTNAV_ACCURACY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nav/accuracy/*.cpp)
if(FOOTNAV_ACCURACY_SOURCES)
  add_executable(footnav_accuracy_tests ${FOOTNAV_ACCURACY_SOURCES})
  target_link_libraries(footnav_accuracy_tests PRIVATE footnav_nav footnav_robustness_suite
                        GTest::gtest GTest::gtest_main footnav_warnings)
  target_compile_definitions(footnav_accuracy_tests PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}")
  gtest_discover_tests(footnav_accuracy_tests DISCOVERY_TIMEOUT 120 TEST_PREFIX "nav.accuracy."
                       PROPERTIES LABELS "nav;slow" TIMEOUT 900)
endif()

# The real-walk table (README "Accuracy"): a program, not a test.
add_executable(footnav_realwalks ${CMAKE_CURRENT_SOURCE_DIR}/tools/realwalks.cpp)
target_link_libraries(footnav_realwalks PRIVATE footnav_nav footnav_warnings)
target_compile_definitions(footnav_realwalks PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}")

# The CI script's reading of the machine's apt sources (.ci/apt-mirrors.sh).
add_test(NAME ci.apt_mirrors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/apt_mirrors.sh)
set_tests_properties(ci.apt_mirrors PROPERTIES LABELS "ci" TIMEOUT 60)

if(FOOTNAV_BUILD_GUI)
  # Qt Test programs: every tst_*.cpp under app/ and ui/ is its own executable.
  function(footnav_add_qt_tests dir lib label)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/tst_*.cpp)
    foreach(src ${tests})
      get_filename_component(name ${src} NAME_WE)
      qt_add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE ${lib} Qt6::Test footnav_warnings)
      target_compile_definitions(${name} PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}"
                                 FOOTNAV_CLI="$<TARGET_FILE:footnav-cli>"
                                 FOOTNAV_GUI="$<TARGET_FILE:footnav>")
      add_test(NAME ${label}.${name} COMMAND ${name})
      set_tests_properties(${label}.${name} PROPERTIES LABELS "${label}" TIMEOUT 600
                           ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endforeach()
  endfunction()
  footnav_add_qt_tests(app footnav_app app)
  footnav_add_qt_tests(ui footnav_ui ui)
  # footnav --help / --version / a bad option without a display (no platform plugin).
  add_test(NAME ui.cli_no_display COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ui/cli_no_display.sh
                                          $<TARGET_FILE:footnav> ${PROJECT_VERSION})
  set_tests_properties(ui.cli_no_display PROPERTIES LABELS "ui" TIMEOUT 60)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
    add_subdirectory(e2e)
  endif()
endif()

if(FOOTNAV_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB FOOTNAV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
    foreach(src ${FOOTNAV_BENCH_SOURCES})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE footnav_nav benchmark::benchmark footnav_warnings)
      if(name MATCHES "^bench_(app|ui|serial|window)")
        target_link_libraries(${name} PRIVATE footnav_ui)
      endif()
      target_compile_definitions(${name} PRIVATE FOOTNAV_TEST_DATA="${FOOTNAV_TEST_DATA}")
    endforeach()
  endif()
endif()

if(FOOTNAV_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
