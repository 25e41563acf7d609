# libFuzzer targets, one per input surface (docs/reliability.md). Built only with
# -DVARPLAN_BUILD_FUZZERS=ON and clang (Debian's clang-16 with libclang-rt-16-dev), which
# instruments core and plugins too, so coverage guides the fuzzer through the loaders.
set(fuzz_targets problem set planar_robot world urdf moveit result_json)
foreach(name IN LISTS fuzz_targets)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE varplan_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_planar_robot PRIVATE varplan_planar_chain_model)
target_link_libraries(fuzz_urdf PRIVATE varplan_urdf_model)
target_link_libraries(fuzz_moveit PRIVATE varplan_cli varplan_urdf_model)
target_link_libraries(fuzz_result_json PRIVATE varplan_cli)

# CI: each target replays its committed corpus, then fuzzes VARPLAN_FUZZ_RUNS inputs from a
# fixed seed (repeatable); a crash, leak, timeout or runaway allocation fails the test and
# leaves the input in the build tree.
set(VARPLAN_FUZZ_RUNS 20000 CACHE STRING "inputs each fuzz.* test tries after its corpus")
foreach(name IN LISTS fuzz_targets)
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${name}>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/found/${name}
            ${VARPLAN_FUZZ_RUNS})
endforeach()
