cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's VTK config (via MPI) needs it.
project(FrontMesh VERSION 0.1.0 LANGUAGES C CXX)

option(FRONTMESH_BUILD_GUI "Build the Qt6/VTK editor (frontmesh_ui, frontmesh)" ON)
option(FRONTMESH_BUILD_TESTS "Build the QtTest suites" ON)
option(FRONTMESH_BUILD_BENCH "Build the benchmarks in tests/bench" OFF)
option(FRONTMESH_STRICT "Treat compiler warnings as errors (CI builds this way)" OFF)
set(FRONTMESH_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address,undefined")
option(FRONTMESH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; core with coverage)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(FRONTMESH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(FRONTMESH_STRICT)
  list(APPEND FRONTMESH_WARNINGS -Werror)
endif()
if(FRONTMESH_SANITIZE)
  # A report ends the program, so that it fails the test that made it.
  add_compile_options(-fsanitize=${FRONTMESH_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FRONTMESH_SANITIZE})
endif()

if(FRONTMESH_FUZZ)
  # The whole build records coverage for libFuzzer; the fuzz_* targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)

if(FRONTMESH_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
  # Debian's VTK 9.1 config needs MPI's C component looked up first.
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingFreeType
    RenderingAnnotation RenderingLabel RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
    InteractionStyle IOXML IOImage FiltersCore FiltersSources FiltersVerdict)
  add_subdirectory(ui)
elseif(FRONTMESH_BUILD_TESTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Test)
endif()

add_subdirectory(app)

if(FRONTMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
