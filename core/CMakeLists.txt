# The core: one static library per folder, each linking only the layers below it, so that an
# include from a higher layer fails the build (check_core_layers) instead of growing a cycle.
# No Qt, no VTK. frontmesh_core is the whole, for the CLI, the editor and the tests.

set(FRONTMESH_CORE_LAYERS "")

# frontmesh_core_layer(folder [DEPENDS lower folders...] [PUBLIC libs...] [PRIVATE libs...])
function(frontmesh_core_layer folder)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  set(target frontmesh_${folder})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  set(deps "")
  set(allowed ${folder})
  foreach(dep ${ARG_DEPENDS})
    if(NOT TARGET frontmesh_${dep})
      message(FATAL_ERROR "core/${folder} depends on core/${dep}, which is not a layer below it")
    endif()
    list(APPEND deps frontmesh_${dep})
    get_property(below GLOBAL PROPERTY FRONTMESH_LAYER_${dep})
    list(APPEND allowed ${dep} ${below})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY FRONTMESH_LAYER_${folder} ${allowed})
  target_link_libraries(${target} PUBLIC ${deps} ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(${target} PRIVATE ${FRONTMESH_WARNINGS})
  add_dependencies(${target} check_core_layers)
  string(REPLACE ";" "," allowed_list "${allowed}")
  set(FRONTMESH_CORE_LAYERS "${FRONTMESH_CORE_LAYERS};${folder}=${allowed_list}" PARENT_SCOPE)
endfunction()

frontmesh_core_layer(geometry PUBLIC Eigen3::Eigen)
frontmesh_core_layer(domain DEPENDS geometry)
frontmesh_core_layer(mesh DEPENDS domain PRIVATE TBB::tbb)
frontmesh_core_layer(operation DEPENDS mesh)
frontmesh_core_layer(sizing DEPENDS domain)
frontmesh_core_layer(quality DEPENDS mesh PRIVATE TBB::tbb)
frontmesh_core_layer(front DEPENDS operation sizing quality)
frontmesh_core_layer(partition DEPENDS front PRIVATE TBB::tbb Threads::Threads)
frontmesh_core_layer(improve DEPENDS operation quality PRIVATE TBB::tbb)
frontmesh_core_layer(delaunay DEPENDS operation)
frontmesh_core_layer(hybrid DEPENDS improve delaunay sizing)
frontmesh_core_layer(refine DEPENDS operation quality)
frontmesh_core_layer(pipeline DEPENDS partition improve delaunay hybrid PRIVATE TBB::tbb)
frontmesh_core_layer(io DEPENDS pipeline PUBLIC nlohmann_json::nlohmann_json PRIVATE TBB::tbb)

# Runs at every build: each folder includes only the layers below it, and nothing includes Qt or
# VTK. A failure names the file, the include and the layer it breaks.
string(REPLACE ";" "|" layers "${FRONTMESH_CORE_LAYERS}")
add_custom_target(check_core_layers
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR} "-DLAYERS=${layers}"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_core_layers.cmake
  COMMENT "Checking the core's layers" VERBATIM)

# The predicates' floating-point filter (inline in its header) is only exact without contraction
# into fused multiply-adds, wherever it is compiled.
target_compile_options(frontmesh_geometry PUBLIC -ffp-contract=off)

add_library(frontmesh_core INTERFACE)
target_link_libraries(frontmesh_core INTERFACE frontmesh_io frontmesh_refine)
