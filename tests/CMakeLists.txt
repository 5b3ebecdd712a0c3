# Every tests/core/test_*.cpp and tests/ui/test_*.cpp is one QtTest executable and one ctest entry.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

set(FRONTMESH_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(FRONTMESH_SAMPLES ${PROJECT_SOURCE_DIR}/samples)

function(frontmesh_add_tests dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${FRONTMESH_WARNINGS})
    target_compile_definitions(${name} PRIVATE
      FRONTMESH_TEST_DATA="${FRONTMESH_TEST_DATA}" FRONTMESH_SAMPLES="${FRONTMESH_SAMPLES}"
      FRONTMESH_CLI="$<TARGET_FILE:frontmesh-cli>")
    add_dependencies(${name} frontmesh-cli)
    add_test(NAME ${name} COMMAND ${name})
    # A scratch folder of its own (QDir::tempPath() follows TMPDIR): tests write files by fixed
    # names, and two runs of the suite at once must not share them.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
    file(MAKE_DIRECTORY ${scratch})
    set_tests_properties(${name} PROPERTIES LABELS ${dir} TIMEOUT 600 ENVIRONMENT "TMPDIR=${scratch}")
  endforeach()
endfunction()

frontmesh_add_tests(core LIBS frontmesh_core PkgConfig::GMPXX TBB::tbb)
if(FRONTMESH_BUILD_GUI)
  frontmesh_add_tests(ui LIBS frontmesh_ui)
endif()

add_subdirectory(stress)
add_subdirectory(fuzz)

if(FRONTMESH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
