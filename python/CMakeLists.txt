# The Python package `varplan`: pure-Python modules over the compiled varplan._varplan.
# Build tree: ${PROJECT_BINARY_DIR}/python (PYTHONPATH=build/release/python); installed into
# PREFIX/lib/python3/dist-packages/varplan (Debian's layout), found beside the core library.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(VARPLAN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/varplan)
set(VARPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages/varplan)  # Debian's path, whatever LIBDIR is

pybind11_add_module(_varplan MODULE
  src/module.cpp
  src/planner_session.cpp
  src/problem_source.cpp
  src/queries.cpp)
target_link_libraries(_varplan PRIVATE varplan_cli)
file(RELATIVE_PATH cli_from_libdir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/varplan)
target_compile_definitions(_varplan PRIVATE VARPLAN_CLI_FROM_LIBDIR="${cli_from_libdir}")
# From the package's folder to LIBDIR, where libvarplan_core and the plugins are.
file(RELATIVE_PATH core_from_package ${CMAKE_INSTALL_PREFIX}/${VARPLAN_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_varplan PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${VARPLAN_PYTHON_DIR}
  INSTALL_RPATH "$ORIGIN/${core_from_package}")

set(VARPLAN_PYTHON_SOURCES __init__.py _problem.py _result.py bench.py)
foreach(file ${VARPLAN_PYTHON_SOURCES})
  configure_file(varplan/${file} ${VARPLAN_PYTHON_DIR}/${file} COPYONLY)
endforeach()
list(TRANSFORM VARPLAN_PYTHON_SOURCES PREPEND varplan/)

install(TARGETS _varplan LIBRARY DESTINATION ${VARPLAN_PYTHON_INSTALL_DIR})
install(FILES ${VARPLAN_PYTHON_SOURCES} DESTINATION ${VARPLAN_PYTHON_INSTALL_DIR})

if(VARPLAN_BUILD_TESTS)
  # One CTest per test class (they run in parallel); the repository is the working directory.
  set(python_test_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/tests"
    "VARPLAN_CLI=$<TARGET_FILE:varplan>")
  foreach(suite PlanTest ProblemInCodeTest DistanceTest ErrorTest PlannerTest ThreadTest ViewTest QueryTest)
    add_test(NAME Python.${suite}
             COMMAND ${Python3_EXECUTABLE} -m unittest -v test_varplan.${suite}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT "${python_test_environment}")
  endforeach()
  add_test(NAME Python.Example
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/plan_and_inspect.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.Example PROPERTIES ENVIRONMENT "${python_test_environment}"
                       )
  # The Dask bench: a real scheduler and two workers on 127.0.0.1, one killed mid-run.
  add_test(NAME Python.DaskBench
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_dask_bench.py -v
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.DaskBench PROPERTIES ENVIRONMENT "${python_test_environment}"
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
  # `cmake --install` into a fresh prefix, then the package imported from there alone.
  add_test(NAME Python.Installed
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/python-install-test
                   -DPYTHON=${Python3_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed_package.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
