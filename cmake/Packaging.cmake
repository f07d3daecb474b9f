# Install layout and the Debian package (issue 7; docs/packaging.md).
#
# The binaries install themselves (app/ and ui/ CMakeLists.txt); this file adds
# what makes footnav a desktop program under one application id,
# io.github.footnav.Footnav: desktop entry, AppStream metainfo, the MIME type
# of walk logs, hicolor icons, man pages and the copyright file. The test data
# in tests/data keep their own licences and are never installed.
#
#   cmake --build build --target package   ->  build/footnav_<version>_amd64.deb
include(GNUInstallDirs)

set(FOOTNAV_APP_ID "io.github.footnav.Footnav")
set(FOOTNAV_PKG_DIR "${PROJECT_SOURCE_DIR}/packaging")

if(FOOTNAV_BUILD_GUI)
  install(FILES "${FOOTNAV_PKG_DIR}/${FOOTNAV_APP_ID}.desktop"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  install(FILES "${FOOTNAV_PKG_DIR}/${FOOTNAV_APP_ID}.metainfo.xml"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
  # shared-mime-info wants <id>.xml in mime/packages; its dpkg trigger rebuilds the cache.
  install(FILES "${FOOTNAV_PKG_DIR}/${FOOTNAV_APP_ID}.mime.xml"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME "${FOOTNAV_APP_ID}.xml")
  # The window's own icon is the single source of the artwork; the PNGs are
  # rendered from it by packaging/render-icons.sh and committed.
  install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/footnav.svg"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps"
          RENAME "${FOOTNAV_APP_ID}.svg")
  foreach(size 16 22 24 32 48 64 128 256)
    install(FILES "${FOOTNAV_PKG_DIR}/icons/${size}/${FOOTNAV_APP_ID}.png"
            DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
  endforeach()
  # Man pages ship gzip-compressed (Debian policy 12.1); gzip -n keeps the
  # archive byte-identical between builds.
  set(man_gz)
  foreach(page footnav footnav-cli)
    set(gz "${PROJECT_BINARY_DIR}/man/${page}.1.gz")
    add_custom_command(
      OUTPUT "${gz}"
      COMMAND "${CMAKE_COMMAND}" -E copy "${FOOTNAV_PKG_DIR}/${page}.1" "${PROJECT_BINARY_DIR}/man/${page}.1"
      COMMAND gzip -9nf "${PROJECT_BINARY_DIR}/man/${page}.1"
      DEPENDS "${FOOTNAV_PKG_DIR}/${page}.1"
      COMMENT "Compressing the man page ${page}.1" VERBATIM)
    list(APPEND man_gz "${gz}")
  endforeach()
  add_custom_target(footnav_man ALL DEPENDS ${man_gz})
  install(FILES ${man_gz} DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endif()
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}"
        RENAME copyright)

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "footnav")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "footnav developers")
set(CPACK_PACKAGE_CONTACT "footnav developers <dev@footnav.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ground station for foot-mounted inertial navigation")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/footnav/footnav")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # footnav_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "footnav developers <dev@footnav.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# The extended description; CPack puts the summary on the first line, indents
# these lines by one space and writes the empty line as " ." (deb-control(5)).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "footnav turns the stream of a shoe-mounted 9-axis IMU into a walked track on
a floor plan, live from the foot module's serial port or replayed from a
recorded walk. It implements the Optimal Enhanced Kalman Filter (OEKF)
pipeline for pedestrian indoor positioning: sensor error analysis (Allan
deviation, wavelet variance), wavelet denoising, PI complementary attitude
fusion, multi-condition zero-velocity detection, and strapdown INS corrected
by a Kalman filter and by the OEKF.

The package holds the Qt window (footnav) and the batch tool footnav-cli.")
# Library dependencies come from dpkg-shlibdeps; Qt loads the platform (xcb)
# plugin at run time, which no ELF dependency reveals, so it is named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
# The triggers of the first three refresh the icon, MIME and desktop caches.
# The window speaks Simplified Chinese, and a Debian system without a CJK font
# shows it as boxes: WenQuanYi Micro Hei (1.6 MB) has every character of
# translations/footnav_zh_CN.ts but ᵀ ▸ ⚠, which DejaVu (Qt's fallback,
# installed with fontconfig) has; Noto Sans CJK (56 MB, what Debian's Chinese
# desktop task installs) satisfies it too (docs/packaging.md).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "hicolor-icon-theme, shared-mime-info, desktop-file-utils, fonts-wqy-microhei | fonts-noto-cjk")
include(CPack)
