# Installing Kinema and its Debian package (docs/install.md). `cmake --install` puts, under GNUInstallDirs:
#   bin/kinema                                       the program (it finds its data at ../share/kinema)
#   share/kinema/{norms,demos,gait}                  the built-in data (resources/)
#   share/kinema/translations/*.qm                   the compiled translations (target kinema_translations)
#   share/kinema/guide/                              the user guide Help > User guide opens (README.md, docs/)
#   share/doc/kinema/                                README.md, docs/*.md, copyright, changelog.gz
#   share/man/man1/kinema.1.gz                       the man page, made from the program's --help
#   share/applications, share/metainfo, share/mime/packages, share/icons/hicolor   desktop integration
# `cpack` (tools/package.sh) makes kinema_<version>_amd64.deb of the same tree under /usr.

set(KINEMA_APP_ID io.github.kinema.Kinema)
# Placeholders until the project has a public home and a contact: the package, the metainfo and the
# copyright file take them from here.
set(KINEMA_HOMEPAGE "https://github.com/kinema/kinema")
set(KINEMA_MAINTAINER "Kinema developers <kinema@example.org>")
# Dates honour SOURCE_DATE_EPOCH, so the package can be rebuilt bit for bit.
string(TIMESTAMP KINEMA_RELEASE_DATE "%Y-%m-%d" UTC)
string(TIMESTAMP KINEMA_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)

set(gen ${CMAKE_CURRENT_BINARY_DIR})
set(data ${CMAKE_INSTALL_DATADIR}/kinema)
# share/doc/kinema: Debian names the folder after the package (GNUInstallDirs would use the project, Kinema).
set(doc ${CMAKE_INSTALL_DATAROOTDIR}/doc/kinema)

# The program and its data. Linked with full RELRO (all symbols bound at start, then read-only), as Debian's
# hardening asks; lintian's other hardening note (no _FORTIFY_SOURCE) would need it in every object's flags.
target_link_options(kinema PRIVATE "LINKER:-z,relro,-z,now")
install(TARGETS kinema RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/norms ${PROJECT_SOURCE_DIR}/resources/demos
        ${PROJECT_SOURCE_DIR}/resources/gait DESTINATION ${data})

# The compiled translations: the .qm files the target kinema_translations makes (translations/ names them in
# KINEMA_QM_FILES; without that list, every .qm of the build tree). The target may be defined after this
# folder, so the check waits for the end of the configuration (in the top folder: only cache variables here).
function(kinema_install_translations)
  if(NOT TARGET kinema_translations)
    return()
  endif()
  if(KINEMA_QM_FILES)
    install(FILES ${KINEMA_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/kinema/translations)
  else()
    install(CODE "
      file(GLOB_RECURSE qm LIST_DIRECTORIES false \"${PROJECT_BINARY_DIR}/*.qm\")
      list(FILTER qm EXCLUDE REGEX \"/_CPack_Packages/\")
      file(INSTALL \${qm} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/kinema/translations\")")
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL kinema_install_translations)

# The user guide the program opens, with its pictures; the texts also in the documentation folder.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${data}/guide)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${data}/guide)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${doc})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${doc}/docs FILES_MATCHING PATTERN "*.md" PATTERN images EXCLUDE)

# Debian's documentation files: the machine-readable copyright and the changelog (compressed, no time stamp).
configure_file(copyright.in ${gen}/copyright @ONLY)
configure_file(changelog.in ${gen}/changelog @ONLY)
find_program(GZIP_PROGRAM gzip REQUIRED)
add_custom_command(OUTPUT ${gen}/changelog.gz
  COMMAND ${GZIP_PROGRAM} -9nc ${gen}/changelog > ${gen}/changelog.gz
  DEPENDS ${gen}/changelog ${CMAKE_CURRENT_SOURCE_DIR}/changelog.in VERBATIM)
install(FILES ${gen}/copyright ${gen}/changelog.gz DESTINATION ${doc})

# The suit's udev rule (docs/suit-protocol.md): the user at the seat may open its hidraw node. In
# /usr/lib/udev/rules.d with the package (a merged /usr: udev reads it there); re-plug the suit after installing.
install(FILES ${PROJECT_SOURCE_DIR}/resources/udev/70-kinema-suit.rules DESTINATION lib/udev/rules.d)

# The man page, from `kinema --help` and every `kinema <command> --help` (make-manpage.sh, help2man).
find_program(HELP2MAN_PROGRAM help2man)
if(HELP2MAN_PROGRAM)
  add_custom_command(OUTPUT ${gen}/kinema.1.gz
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make-manpage.sh $<TARGET_FILE:kinema> ${PROJECT_VERSION} ${gen}/kinema.1
    COMMAND ${GZIP_PROGRAM} -9nf ${gen}/kinema.1
    DEPENDS kinema ${CMAKE_CURRENT_SOURCE_DIR}/make-manpage.sh ${CMAKE_CURRENT_SOURCE_DIR}/kinema.h2m
    COMMENT "Writing the man page from kinema --help" VERBATIM)
  install(FILES ${gen}/kinema.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  set(manpage ${gen}/kinema.1.gz)
else()
  message(WARNING "help2man not found (Debian: help2man, tools/packages.txt): no man page is made or installed")
  set(manpage)
endif()
add_custom_target(kinema_package_files ALL DEPENDS ${gen}/changelog.gz ${manpage})

# Desktop integration: the menu entry, the file types, the icon in every hicolor size, AppStream metainfo.
configure_file(${KINEMA_APP_ID}.metainfo.xml.in ${gen}/${KINEMA_APP_ID}.metainfo.xml @ONLY)
install(FILES ${KINEMA_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${gen}/${KINEMA_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${KINEMA_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME ${KINEMA_APP_ID}.xml)
install(FILES icons/${KINEMA_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 22 24 32 48 64 128 256 512)
  install(FILES icons/hicolor/${size}x${size}/apps/${KINEMA_APP_ID}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# The Debian package. Its dependencies are found from the binary (dpkg-shlibdeps), plus what the binary
# loads without linking: Qt's SVG image plugin (the icons). Xvfb lets the drawing commands (report,
# snapshot, animate) run without a display; xdg-utils opens exported files.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kinema)
set(CPACK_PACKAGE_VENDOR "The Kinema authors")
set(CPACK_PACKAGE_CONTACT "${KINEMA_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "clinical joint angles and gait from motion capture")
set(CPACK_PACKAGE_DESCRIPTION [=[
Kinema shows how a person walks, in the numbers a physiotherapist reads. It
opens motion-capture files (BVH, from an inertial suit or any exporter), draws
the moving skeleton, computes clinical joint angles (hip, knee, ankle,
shoulder, elbow), compares them with published range-of-motion norms and the
normal gait band, and says which joints leave their normal range, by how much
and when.

It finds gait events and cycles, cadence, speed, stance and the Gait Profile
Score, writes PDF reports and images, and has built-in demo gaits whose
joint-angle curves teachers edit with Bezier handles. Every job also runs from
the command line (kinema info, analyze, gait, report, ...).]=])
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${KINEMA_HOMEPAGE}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt5svg5")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb, xauth, xdg-utils")
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_SOURCE_GENERATOR "")
include(CPack)
