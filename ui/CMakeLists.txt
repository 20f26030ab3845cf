# kinema_ui: the desktop program (Qt Widgets + VTK). VTK types stay inside this folder.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
# Debian's VTK 9.1 config needs the MPI::MPI_C target (hence C in project() and MPI first).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  GUISupportQt RenderingOpenGL2 RenderingCore RenderingFreeType RenderingAnnotation
  FiltersSources FiltersGeneral FiltersCore InteractionStyle IOGeometry IOImport CommonCore CommonDataModel)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB KINEMA_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(kinema_ui STATIC ${KINEMA_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/ui/kinema_ui.qrc)
target_include_directories(kinema_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_ui PUBLIC kinema_io Qt5::Widgets Qt5::Concurrent ${VTK_LIBRARIES} PRIVATE kinema_warnings)
vtk_module_autoinit(TARGETS kinema_ui MODULES ${VTK_LIBRARIES})
