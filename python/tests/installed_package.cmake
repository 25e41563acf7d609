# Installs the build into PREFIX and imports varplan from PREFIX alone: the package, its
# compiled module's RPATH to the core library and the plugins beside it.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                OUTPUT_QUIET RESULT_VARIABLE installed)
if(NOT installed EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${installed})")
endif()
set(ENV{PYTHONPATH} ${PREFIX}/lib/python3/dist-packages)
execute_process(
  COMMAND ${PYTHON} -c "import varplan; print(varplan.__file__); print(varplan.plan('problems/planar/six_link_five_obstacles.yaml').status)"
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE ran)
message(STATUS "${out}${err}")
if(NOT ran EQUAL 0 OR NOT out MATCHES "^${PREFIX}/lib/python3/dist-packages/varplan/__init__.py\nsuccess\n$")
  message(FATAL_ERROR "the installed package did not plan from ${PREFIX}")
endif()
file(REMOVE_RECURSE ${PREFIX})
