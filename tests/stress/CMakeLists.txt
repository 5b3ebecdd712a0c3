# The stress suite: random domains of every family meshed by every algorithm, each result checked
# by verifyTopology. ctest runs the CI-sized set; `stress_mesh --long` runs 10,000 domains.
add_executable(stress_mesh stress_mesh.cpp)
target_link_libraries(stress_mesh PRIVATE frontmesh_core)
target_include_directories(stress_mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(stress_mesh PRIVATE ${FRONTMESH_WARNINGS})
# Under a sanitizer (several times slower) the CI run meshes 10 domains of each family.
if(FRONTMESH_SANITIZE)
  set(count --count 70)
endif()
add_test(NAME stress_mesh COMMAND stress_mesh ${count} --out ${CMAKE_CURRENT_BINARY_DIR}/failures)
set_tests_properties(stress_mesh PROPERTIES LABELS stress TIMEOUT 600)
