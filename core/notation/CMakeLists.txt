# notation: what a code, a profile and an animation are. Standard library only (no GLM).
file(GLOB HANDCODE_NOTATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_notation STATIC ${HANDCODE_NOTATION_SOURCES})
target_include_directories(handcode_notation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The manual alphabet of the built-in ASL table comes from the library's seed file.
set(HANDCODE_LETTER_SEED ${PROJECT_SOURCE_DIR}/db/seed/fingerspelling.tsv)
set(HANDCODE_LETTERS_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_letters.inc)
add_custom_command(OUTPUT ${HANDCODE_LETTERS_INC}
  COMMAND ${CMAKE_COMMAND} -DSEED=${HANDCODE_LETTER_SEED} -DOUTPUT=${HANDCODE_LETTERS_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_letters.cmake
  DEPENDS ${HANDCODE_LETTER_SEED} ${CMAKE_CURRENT_SOURCE_DIR}/embed_letters.cmake
  COMMENT "Embedding the manual alphabet from db/seed/fingerspelling.tsv")
target_sources(handcode_notation PRIVATE ${HANDCODE_LETTERS_INC})
target_include_directories(handcode_notation PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
