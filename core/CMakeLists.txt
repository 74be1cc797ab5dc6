# core: plain C++20 + GLM. No Qt, SQLite or Lua here (STYLE.md).
file(GLOB HANDCODE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_core STATIC ${HANDCODE_CORE_SOURCES})
target_include_directories(handcode_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GLM is header-only; Debian installs it under /usr/include.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(handcode_core SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
target_compile_definitions(handcode_core PUBLIC GLM_ENABLE_EXPERIMENTAL)
