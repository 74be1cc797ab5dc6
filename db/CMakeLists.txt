# db: the SQLite library (schema, migrations, seeds, import/export). No Qt here (docs/style.md).
find_package(SQLite3 REQUIRED)

file(GLOB HANDCODE_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Every db/seed/*.tsv is embedded, so the lead can add seed files without touching CMake.
file(GLOB HANDCODE_DB_SEEDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seed/*.tsv)
list(SORT HANDCODE_DB_SEEDS)

set(HANDCODE_DB_SEED_CPP ${CMAKE_CURRENT_BINARY_DIR}/seed_data.cpp)
add_custom_command(
  OUTPUT ${HANDCODE_DB_SEED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${HANDCODE_DB_SEED_CPP} "-DSEEDS=${HANDCODE_DB_SEEDS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_seeds.cmake
  DEPENDS ${HANDCODE_DB_SEEDS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_seeds.cmake
          ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding library seed files"
  VERBATIM)

add_library(handcode_db STATIC ${HANDCODE_DB_SOURCES} ${HANDCODE_DB_SEED_CPP})
target_include_directories(handcode_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_db PUBLIC handcode_core PRIVATE SQLite::SQLite3)
