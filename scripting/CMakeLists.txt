# scripting: the Lua 5.4 lesson runtime (sandbox, lesson API, driver). Uses core, never db/ or
# Qt: what a lesson needs from the library comes through LessonHost (lesson_host.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
include(GNUInstallDirs)

file(GLOB HANDCODE_SCRIPTING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_scripting STATIC ${HANDCODE_SCRIPTING_SOURCES})
target_include_directories(handcode_scripting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_scripting PUBLIC handcode_core PRIVATE PkgConfig::LUA)

set(HANDCODE_LESSONS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/handcode/lessons)
# Where shippedLessonsDir() looks (scripting/lesson_files.cpp): beside the running program's
# bin/, in the source tree, at the configured prefix.
target_compile_definitions(handcode_scripting PRIVATE
  HANDCODE_LESSONS_INSTALL_SUBDIR="${HANDCODE_LESSONS_INSTALL_DIR}"
  HANDCODE_LESSONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/lessons"
  HANDCODE_LESSONS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/handcode/lessons")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/lessons/ DESTINATION ${HANDCODE_LESSONS_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.lua" PATTERN "README.md")
