# The window's translations (issue 6, "Languages"; docs/translations.md).
# The .ts files here are the source of truth: `update_translations` runs
# lupdate over the window (ui/, app/, app/link/, app/export/; not app/cli/,
# the command line stays English) and merges new strings in; the build runs
# lrelease and compiles the .qm files into footnav_ui's resources under
# :/footnav/i18n/, where ui/i18n.cpp loads them.
file(GLOB FOOTNAV_I18N_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.hpp
     ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp
     ${PROJECT_SOURCE_DIR}/app/link/*.cpp ${PROJECT_SOURCE_DIR}/app/link/*.hpp
     ${PROJECT_SOURCE_DIR}/app/export/*.cpp ${PROJECT_SOURCE_DIR}/app/export/*.hpp)
# The parameter table's labels, units and help texts (context footnav::ParamTable):
# nav/ has no Qt, so param_table.cpp marks its class with FOOTNAV_TR_CONTEXT, which
# lupdate reads as Q_DECLARE_TR_FUNCTIONS.
list(APPEND FOOTNAV_I18N_SOURCES ${PROJECT_SOURCE_DIR}/nav/param_table.cpp)

qt_add_translations(footnav_ui
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/footnav_en.ts ${CMAKE_CURRENT_SOURCE_DIR}/footnav_zh_CN.ts
  RESOURCE_PREFIX /footnav/i18n
  SOURCES ${FOOTNAV_I18N_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  # Relative locations keep the diffs small while several people edit the
  # window; strings that left the sources are dropped, not kept as obsolete.
  LUPDATE_OPTIONS -locations relative -no-obsolete
                  -tr-function-alias Q_DECLARE_TR_FUNCTIONS+=FOOTNAV_TR_CONTEXT
  LRELEASE_OPTIONS -silent)
