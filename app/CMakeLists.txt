file(GLOB FRONTMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(frontmesh-cli ${FRONTMESH_CLI_SOURCES})
target_link_libraries(frontmesh-cli PRIVATE frontmesh_core)
target_compile_options(frontmesh-cli PRIVATE ${FRONTMESH_WARNINGS})

if(FRONTMESH_BUILD_GUI)
  add_executable(frontmesh frontmesh_main.cpp)
  target_link_libraries(frontmesh PRIVATE frontmesh_ui)
  target_compile_options(frontmesh PRIVATE ${FRONTMESH_WARNINGS})
endif()
