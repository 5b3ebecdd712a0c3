# Fuzz targets for every reader and for validate() + mesh (fuzz_read.cpp, fuzz_mesh.cpp). ctest
# replays each target's corpus (corpus/<target>/: the seeds and every crasher found, kept as
# regression tests) through replay_main.cpp, with any compiler. With clang and
# FRONTMESH_FUZZ=ON, fuzz_<target> are the libFuzzer binaries: scripts/fuzz.sh runs them.
set(FRONTMESH_FUZZ_READERS poly .poly node .node ele .ele msh .msh fmproj .fmproj trace .jsonl
  geojson .geojson svg .svg)

function(frontmesh_fuzz_target name source)
  cmake_parse_arguments(ARG "" "EXTENSION" "" ${ARGN})
  set(targets replay_${name})
  if(FRONTMESH_FUZZ)
    list(APPEND targets fuzz_${name})
  endif()
  foreach(target ${targets})
    if(target MATCHES "^replay_")
      add_executable(${target} ${source} replay_main.cpp)
    else()
      add_executable(${target} ${source})
      target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    endif()
    target_link_libraries(${target} PRIVATE frontmesh_core)
    target_compile_options(${target} PRIVATE ${FRONTMESH_WARNINGS})
    if(ARG_EXTENSION)
      target_compile_definitions(${target} PRIVATE FUZZ_EXTENSION="${ARG_EXTENSION}")
    endif()
  endforeach()
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

while(FRONTMESH_FUZZ_READERS)
  list(POP_FRONT FRONTMESH_FUZZ_READERS name extension)
  frontmesh_fuzz_target(${name} fuzz_read.cpp EXTENSION ${extension})
endwhile()
frontmesh_fuzz_target(mesh fuzz_mesh.cpp)
