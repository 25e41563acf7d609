cmake_minimum_required(VERSION 3.22)
project(varplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VARPLAN_WERROR "Treat compiler warnings as errors" OFF)
option(VARPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VARPLAN_SANITIZE_THREAD "Build with ThreadSanitizer; only the tests that run threads" OFF)
option(VARPLAN_BUILD_TESTS "Build the tests" ON)
option(VARPLAN_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(VARPLAN_BUILD_FUZZERS "Build the libFuzzer targets (clang only; instruments everything)" OFF)
option(VARPLAN_BUILD_PYTHON "Build the Python package (pybind11; not in sanitizer builds)" ON)
# Debian's interpreter, whose python3-dev and pybind11-dev the build uses, even where another
# python3 (pyenv, a venv) comes first on PATH; -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
endif()

include(GNUInstallDirs)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VARPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(VARPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and over-allocates with an
  # offset; libompl (built without ASan) then frees Eigen storage that our instantiation of
  # an Eigen template allocated (the symbol binds across libraries): "attempting free on
  # address which was not malloc()-ed". ASan's malloc is 16-byte aligned on x86-64, so keep
  # Eigen's allocation the same as the system libraries'.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VARPLAN_SANITIZE_THREAD)
  if(VARPLAN_SANITIZE OR VARPLAN_BUILD_FUZZERS)
    message(FATAL_ERROR "VARPLAN_SANITIZE_THREAD cannot be combined with AddressSanitizer builds")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(VARPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VARPLAN_BUILD_FUZZERS needs clang (CXX=clang++-16), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(VARPLAN_BUILD_TESTS OR VARPLAN_BUILD_BENCHMARKS)  # the fuzz build has only the reader plugins
    message(FATAL_ERROR "VARPLAN_BUILD_FUZZERS needs -DVARPLAN_BUILD_TESTS=OFF -DVARPLAN_BUILD_BENCHMARKS=OFF")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as for VARPLAN_SANITIZE, above
  add_link_options(-fsanitize=address,undefined)
endif()

# Build-tree layout mirrors the install layout, so the plugin loader finds the
# plugins beside the core library in both (lib/varplan/plugins).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(VARPLAN_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/varplan/plugins)
set(VARPLAN_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${VARPLAN_PLUGIN_SUBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(VARPLAN_PLUGIN_MANIFEST_TOOL varplan_plugin_manifest)  # defined in tools/

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(VarplanPlugin)

if(VARPLAN_BUILD_TESTS OR VARPLAN_BUILD_FUZZERS)
  enable_testing()  # before the folders whose CMakeLists add tests of their own (python, viewer)
endif()
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(tools)
if(NOT (VARPLAN_SANITIZE_THREAD OR VARPLAN_BUILD_FUZZERS))  # the ASan build checks varplan view too
  add_subdirectory(viewer)
endif()
# A sanitized module cannot load into an uninstrumented interpreter: no bindings there.
if(VARPLAN_BUILD_PYTHON AND NOT (VARPLAN_SANITIZE OR VARPLAN_SANITIZE_THREAD OR VARPLAN_BUILD_FUZZERS))
  add_subdirectory(python)
endif()
# What a user runs, without the tests: the CLI, the plugins, the Python package, the viewer.
add_custom_target(varplan_product DEPENDS varplan varplan_plugins)
foreach(part _varplan varplan_viewer)
  if(TARGET ${part})
    add_dependencies(varplan_product ${part})
  endif()
endforeach()

if(VARPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VARPLAN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/varplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/varplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/varplan)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/varplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/varplanConfig.cmake
              ${PROJECT_BINARY_DIR}/varplanConfigVersion.cmake
              cmake/VarplanPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/varplan)
install(EXPORT varplanTargets NAMESPACE varplan::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/varplan)
