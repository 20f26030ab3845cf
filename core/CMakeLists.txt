# kinema_core: C++17 and GLM only (no Qt, no VTK, no hidapi; tests/core/LayerRuleTest checks it).
file(GLOB KINEMA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(kinema_core STATIC ${KINEMA_CORE_SOURCES})
target_include_directories(kinema_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(kinema_core PUBLIC glm::glm Threads::Threads PRIVATE kinema_warnings)
# The version is written once, in project() at the top level (core/Version.h).
target_compile_definitions(kinema_core PUBLIC GLM_FORCE_XYZW_ONLY KINEMA_VERSION="${PROJECT_VERSION}")
