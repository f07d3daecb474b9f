# footnav_app: the Qt non-widget layer (sources, walk store, worker, recorder,
# export, settings). Nothing here includes QtWidgets or anything from ui/.
# footnav_link: the link to the foot module (serial port, virtual module,
# recording). Qt Core + SerialPort only, so the CLI and the worker share it.
file(GLOB FOOTNAV_LINK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/link/*.hpp)
add_library(footnav_link STATIC ${FOOTNAV_LINK_SOURCES})
target_include_directories(footnav_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_link PUBLIC footnav_nav Qt6::Core Qt6::SerialPort PRIVATE footnav_warnings)

file(GLOB FOOTNAV_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
# export/: track CSV, GeoJSON/GPX/KML, the PDF report, PNG/SVG screenshots.
file(GLOB FOOTNAV_APP_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/export/*.hpp)
list(APPEND FOOTNAV_APP_SOURCES ${FOOTNAV_APP_EXPORT_SOURCES})
add_library(footnav_app STATIC ${FOOTNAV_APP_SOURCES})
target_include_directories(footnav_app PUBLIC ${PROJECT_SOURCE_DIR})
# The run host (run_host.*) names the version in the track files it writes.
target_compile_definitions(footnav_app PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")
target_link_libraries(footnav_app PUBLIC footnav_link footnav_nav Qt6::Core Qt6::Gui Qt6::SerialPort Qt6::Concurrent Qt6::Svg
                      PRIVATE footnav_warnings)

# footnav_figures: the seed paper's Figures 8-17 and Tables 2-4 and the Allan
# plot of `analyze --plot` (ui/figures), QPainter on QtGui only (no widgets),
# shared by footnav-cli and the window.
file(GLOB FOOTNAV_FIGURE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/figures/*.cpp
     ${PROJECT_SOURCE_DIR}/ui/figures/*.hpp)
add_library(footnav_figures STATIC ${FOOTNAV_FIGURE_SOURCES})
target_include_directories(footnav_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_figures PUBLIC footnav_app Qt6::Gui Qt6::Svg PRIVATE footnav_warnings)

# footnav-cli: a thin main; each subcommand registers itself (cli/command.hpp).
file(GLOB FOOTNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.hpp)
qt_add_executable(footnav-cli ${FOOTNAV_CLI_SOURCES})
target_link_libraries(footnav-cli PRIVATE footnav_app footnav_figures
                      footnav_warnings)
target_compile_definitions(footnav-cli PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")
set_target_properties(footnav-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS footnav-cli RUNTIME DESTINATION bin)
