# The navigation core: plain C++20 + Eigen (+ nlohmann_json for parameter
# files). Nothing here may include Qt. One static library per area so each
# builds and tests on its own; footnav_nav is all of them.
function(footnav_nav_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(srcs)
  foreach(d ${ARG_DIRS})
    file(GLOB s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${ARG_DEPS}
                        PRIVATE footnav_warnings)
  target_compile_definitions(${name} PUBLIC EIGEN_MPL2_ONLY)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # sqrt and friends never set errno here (nothing reads it), so GCC may inline
  # them as single instructions: results are unchanged, the hot loops faster.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
endfunction()

footnav_nav_library(footnav_nav_io DIRS io)
footnav_nav_library(footnav_nav_analysis DIRS analysis DEPS footnav_nav_io)
footnav_nav_library(footnav_nav_sim DIRS sim DEPS footnav_nav_io)
target_compile_definitions(footnav_nav_sim PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)  # Pipeline's second filter thread
footnav_nav_library(footnav_nav_core DIRS . attitude zupt ins filters eval DEPS footnav_nav_analysis
                    Threads::Threads)
# Map matching against a floor plan (a post-stage of the pipeline).
footnav_nav_library(footnav_nav_map DIRS map DEPS footnav_nav_core footnav_nav_sim)

add_library(footnav_nav INTERFACE)
target_link_libraries(footnav_nav INTERFACE footnav_nav_map footnav_nav_core footnav_nav_sim footnav_nav_analysis
                      footnav_nav_io)
