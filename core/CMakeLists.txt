# core: plain C++20 + GLM. No Qt, SQLite or Lua here (STYLE.md).
file(GLOB HANDCODE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_core STATIC ${HANDCODE_CORE_SOURCES})
target_include_directories(handcode_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GLM is header-only; Debian installs it under /usr/include.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(handcode_core SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
target_compile_definitions(handcode_core PUBLIC GLM_ENABLE_EXPERIMENTAL)

# The manual alphabet of the built-in ASL table comes from the library's seed file.
set(HANDCODE_LETTER_SEED ${PROJECT_SOURCE_DIR}/db/seed/fingerspelling.tsv)
set(HANDCODE_LETTERS_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_letters.inc)
add_custom_command(OUTPUT ${HANDCODE_LETTERS_INC}
  COMMAND ${CMAKE_COMMAND} -DSEED=${HANDCODE_LETTER_SEED} -DOUTPUT=${HANDCODE_LETTERS_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_letters.cmake
  DEPENDS ${HANDCODE_LETTER_SEED} ${CMAKE_CURRENT_SOURCE_DIR}/embed_letters.cmake
  COMMENT "Embedding the manual alphabet from db/seed/fingerspelling.tsv")
target_sources(handcode_core PRIVATE ${HANDCODE_LETTERS_INC})
target_include_directories(handcode_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
