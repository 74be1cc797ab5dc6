# The Debian package (cpack -G DEB in the build folder; tests/packaging/deb_test.sh builds,
# installs and runs it): the two programs in /usr/bin, the lessons and seed content under
# /usr/share/handcode, the desktop entry, AppStream metadata and icon, the licence as
# /usr/share/doc/handcode/copyright. Nothing else is installed: no tests, benchmarks or tools.
include(GNUInstallDirs)

set(HANDCODE_PACKAGE_MAINTAINER "The Handcode developers <handcode@users.noreply.github.com>"
    CACHE STRING "The Maintainer field of the Debian package")

# Debian's machine-readable copyright file, with the licence text of LICENSE.
file(READ ${PROJECT_SOURCE_DIR}/LICENSE HANDCODE_LICENCE_TEXT)
string(REGEX REPLACE "^.*Copyright[^\n]*\n\n" "" HANDCODE_LICENCE_TEXT
       "${HANDCODE_LICENCE_TEXT}") # the permission text, after the copyright line
string(STRIP "${HANDCODE_LICENCE_TEXT}" HANDCODE_LICENCE_TEXT)
string(REPLACE "\n\n" "\n.\n" HANDCODE_LICENCE_TEXT "${HANDCODE_LICENCE_TEXT}")
string(REPLACE "\n" "\n " HANDCODE_LICENCE_TEXT " ${HANDCODE_LICENCE_TEXT}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/LICENSE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/copyright.in ${PROJECT_BINARY_DIR}/packaging/copyright
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/copyright
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handcode)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME handcode)
set(CPACK_PACKAGE_VENDOR "The Handcode developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ASL handshapes on a 3D hand posed by letter codes")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "Handcode is courseware for American Sign Language handshapes and hand\n"
  "gestures. A 3D hand with 26 degrees of freedom is posed from the keyboard,\n"
  "each letter moving one joint one step; the keystrokes reduce to a compact\n"
  "code that can be keyframed, kept in a library and shared as text. It\n"
  "fingerspells words, and its student mode has lessons, quizzes, a review\n"
  "queue and progress charts. handcode-cli converts codes, manages the\n"
  "library, runs lessons and renders pictures.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON) # the debug information stays in the build folder
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # handcode_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${HANDCODE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE https://github.com/handcode/handcode)
# The libraries the programs link (Qt, SQLite, Lua, libarchive for lesson packs), found by
# dpkg-shlibdeps (dpkg-dev) ...
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# ... and what Qt 3D loads at run time, which no linker records: the glTF scene parser every
# renderer loads, and Mesa's OpenGL drivers (the files the programs load are checked against
# the package's dependencies by tests/packaging/deb_test.sh).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-3d-gltfsceneio-plugin, libgl1-mesa-dri")

include(CPack)
