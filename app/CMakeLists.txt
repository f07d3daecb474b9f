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
target_link_libraries(footnav_app PUBLIC footnav_link footnav_nav Qt6::Core Qt6::Gui Qt6::SerialPort Qt6::Concurrent Qt6::Svg
                      PRIVATE footnav_warnings)

# footnav_plots: offscreen chart rendering footnav-cli needs (analyze --plot),
# kept apart from the window's library so the CLI does not link the window.
file(GLOB FOOTNAV_PLOT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/allan_plot.cpp)
add_library(footnav_plots STATIC ${FOOTNAV_PLOT_SOURCES} ${PROJECT_SOURCE_DIR}/ui/allan_plot.hpp)
target_include_directories(footnav_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_plots PUBLIC footnav_nav Qt6::Widgets Qt6::Charts Qt6::Svg
                      PRIVATE footnav_warnings)

# footnav_report: the pipeline run and metrics of `process` and `live`
# (cli/report.*), a library so `figures` and the window's paper-figure export
# compute Table 4 exactly as `process --json` does.
add_library(footnav_report STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/report.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/report.hpp)
target_include_directories(footnav_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_report PUBLIC footnav_app PRIVATE footnav_warnings)
target_compile_definitions(footnav_report PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")

# footnav_figures: the seed paper's Figures 8-17 and Tables 2-4 (ui/figures),
# QPainter on QtGui only (no widgets), shared by footnav-cli and the window.
file(GLOB FOOTNAV_FIGURE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/figures/*.cpp
     ${PROJECT_SOURCE_DIR}/ui/figures/*.hpp)
add_library(footnav_figures STATIC ${FOOTNAV_FIGURE_SOURCES})
target_include_directories(footnav_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_figures PUBLIC footnav_report Qt6::Gui Qt6::Svg PRIVATE footnav_warnings)

# footnav-cli: a thin main; each subcommand registers itself (cli/command.hpp).
file(GLOB FOOTNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.hpp)
list(FILTER FOOTNAV_CLI_SOURCES EXCLUDE REGEX "/cli/report\\.(cpp|hpp)$")
qt_add_executable(footnav-cli ${FOOTNAV_CLI_SOURCES})
target_link_libraries(footnav-cli PRIVATE footnav_app footnav_report footnav_figures footnav_plots
                      footnav_warnings)
target_compile_definitions(footnav-cli PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")
set_target_properties(footnav-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS footnav-cli RUNTIME DESTINATION bin)
