find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets 3DCore 3DRender 3DExtras 3DInput)
set(CMAKE_AUTOMOC ON)

# Order matters: the CLI links the view library when it exists.
foreach(dir session view desktop)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)

# Installed beside the binaries (bin/handcode, bin/handcode-cli, installed by their folders;
# the lessons by scripting/): the seed content under share/handcode, the desktop entry, its
# AppStream metadata and the icon where desktops and software centres look for them.
include(GNUInstallDirs)
file(GLOB HANDCODE_SEEDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/db/seed/*.tsv)
install(FILES ${HANDCODE_SEEDS} DESTINATION ${CMAKE_INSTALL_DATADIR}/handcode/seed)
if(TARGET handcode)
  set(HANDCODE_APP_ID io.github.handcode.Handcode)
  install(FILES desktop/data/${HANDCODE_APP_ID}.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES desktop/data/${HANDCODE_APP_ID}.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES desktop/data/${HANDCODE_APP_ID}.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
