file(GLOB FRONTMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(frontmesh-cli ${FRONTMESH_CLI_SOURCES})
target_link_libraries(frontmesh-cli PRIVATE frontmesh_core TBB::tbb)
target_compile_options(frontmesh-cli PRIVATE ${FRONTMESH_WARNINGS})

include(GNUInstallDirs)
install(TARGETS frontmesh-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(FRONTMESH_BUILD_GUI)
  add_executable(frontmesh frontmesh_main.cpp)
  target_link_libraries(frontmesh PRIVATE frontmesh_ui)
  target_compile_options(frontmesh PRIVATE ${FRONTMESH_WARNINGS})
  # The default sample: the source tree's when run from a build tree, else the installed copy
  # (SAMPLES_FROM_BIN, relative to the executable).
  file(RELATIVE_PATH samples_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/frontmesh/samples)
  target_compile_definitions(frontmesh PRIVATE
    FRONTMESH_SOURCE_SAMPLES="${PROJECT_SOURCE_DIR}/samples"
    FRONTMESH_SAMPLES_FROM_BIN="${samples_from_bin}")
  install(TARGETS frontmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/frontmesh/samples)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/frontmesh.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/frontmesh.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
