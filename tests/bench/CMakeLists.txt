# Benchmarks: built with -DFRONTMESH_BUILD_BENCH=ON (preset "bench"), never part of ctest.
# Boost.Geometry (libboost-dev) is optional: bench_af compares the front's bucket grid with its
# R-tree when the headers are there.
find_path(FRONTMESH_BOOST_GEOMETRY_INCLUDE boost/geometry/index/rtree.hpp)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE frontmesh_core TBB::tbb)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${FRONTMESH_WARNINGS})
  if(FRONTMESH_BOOST_GEOMETRY_INCLUDE)
    target_include_directories(${name} SYSTEM PRIVATE ${FRONTMESH_BOOST_GEOMETRY_INCLUDE})
    target_compile_definitions(${name} PRIVATE FRONTMESH_HAVE_BOOST_GEOMETRY)
  endif()
endforeach()

# The editor's frame rates (the stepper, the Improve dock's animation) need the editor (Qt, VTK,
# a display: run them under xvfb-run).
if(FRONTMESH_BUILD_GUI)
  file(GLOB ui_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/bench_*.cpp)
  foreach(source ${ui_bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE frontmesh_ui)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_options(${name} PRIVATE ${FRONTMESH_WARNINGS})
  endforeach()
endif()
