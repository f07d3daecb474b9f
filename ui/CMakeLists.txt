# footnav_ui: main window, docks, dialogs, plots. The window's main.cpp is the
# one place that starts a QApplication with widgets.
file(GLOB FOOTNAV_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER FOOTNAV_UI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(footnav_ui STATIC ${FOOTNAV_UI_SOURCES})
target_include_directories(footnav_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(footnav_ui PUBLIC footnav_app footnav_figures Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::PrintSupport
                      PRIVATE footnav_warnings)

# Icons and the demo floor plan, compiled in under :/footnav/.
file(GLOB FOOTNAV_UI_RESOURCES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/resources
     ${PROJECT_SOURCE_DIR}/resources/*.svg ${PROJECT_SOURCE_DIR}/resources/icons/*.svg)
set(FOOTNAV_UI_RESOURCES_ABS)
foreach(f ${FOOTNAV_UI_RESOURCES})
  list(APPEND FOOTNAV_UI_RESOURCES_ABS ${PROJECT_SOURCE_DIR}/resources/${f})
endforeach()
if(FOOTNAV_UI_RESOURCES)
  qt_add_resources(footnav_ui "footnav_resources" PREFIX "/footnav"
                   BASE ${PROJECT_SOURCE_DIR}/resources
                   FILES ${FOOTNAV_UI_RESOURCES_ABS})
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  qt_add_executable(footnav ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  target_link_libraries(footnav PRIVATE footnav_ui footnav_warnings)
  target_compile_definitions(footnav PRIVATE FOOTNAV_VERSION="${PROJECT_VERSION}")
  set_target_properties(footnav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS footnav RUNTIME DESTINATION bin)
endif()
