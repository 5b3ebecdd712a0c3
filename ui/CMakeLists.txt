set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
# frontmesh_ui: Qt6 Widgets and VTK views over the core.
file(GLOB_RECURSE FRONTMESH_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(frontmesh_ui STATIC ${FRONTMESH_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/frontmesh.qrc)
target_include_directories(frontmesh_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(frontmesh_ui
  PUBLIC frontmesh_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets ${VTK_LIBRARIES}
  PRIVATE TBB::tbb)
target_compile_options(frontmesh_ui PRIVATE ${FRONTMESH_WARNINGS})
vtk_module_autoinit(TARGETS frontmesh_ui MODULES ${VTK_LIBRARIES})
