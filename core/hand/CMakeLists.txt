# hand: the kinematic hand over the notation layer (GLM).
file(GLOB HANDCODE_HAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_hand STATIC ${HANDCODE_HAND_SOURCES})
target_include_directories(handcode_hand PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GLM is header-only; Debian installs it under /usr/include.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(handcode_hand SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
target_compile_definitions(handcode_hand PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(handcode_hand PUBLIC handcode_notation)
