# frontmesh_core: the mesher and everything it needs. No Qt, no VTK.
file(GLOB_RECURSE FRONTMESH_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(frontmesh_core STATIC ${FRONTMESH_CORE_SOURCES})
target_include_directories(frontmesh_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(frontmesh_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb Threads::Threads)
target_compile_options(frontmesh_core PRIVATE ${FRONTMESH_WARNINGS})
# The predicates' floating-point filter (inline in its header) is only exact without contraction
# into fused multiply-adds, wherever it is compiled.
target_compile_options(frontmesh_core PUBLIC -ffp-contract=off)
