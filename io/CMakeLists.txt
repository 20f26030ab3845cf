# kinema_io: file formats, devices and reports on top of kinema_core.
file(GLOB KINEMA_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(kinema_io STATIC ${KINEMA_IO_SOURCES})
target_include_directories(kinema_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_io PUBLIC kinema_core nlohmann_json::nlohmann_json PRIVATE FastFloat::fast_float kinema_warnings)
# Built-in data (norm sets, demo curve sets) compiled in, so the command line needs no install paths.
target_compile_definitions(kinema_io PUBLIC KINEMA_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
