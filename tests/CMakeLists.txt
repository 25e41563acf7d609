find_package(GTest REQUIRED)

include(GoogleTest)
# Sphere covers generated while testing stay in the build tree (see the end of this file).
set(test_cache ${CMAKE_CURRENT_BINARY_DIR}/cache)

set(test_defs
  VARPLAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VARPLAN_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems"
  VARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VARPLAN_TEST_BROKEN_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/broken_plugins")

# Libraries that claim to be plugins but are broken, for the loader's refusal tests.
foreach(broken broken_abi not_a_plugin throwing)
  set(source fixtures/${broken}_plugin.cpp)
  if(broken STREQUAL "not_a_plugin")
    set(source fixtures/not_a_plugin.cpp)
  endif()
  add_library(varplan_plugin_${broken} MODULE ${source})
  target_link_libraries(varplan_plugin_${broken} PRIVATE varplan_core)
  set_target_properties(varplan_plugin_${broken} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/broken_plugins CXX_VISIBILITY_PRESET hidden)
endforeach()

# Seed planners that abort or hang, on a plugin path of their own, for the bench survival test.
add_library(varplan_plugin_faulty_planner MODULE fixtures/faulty_planner_plugin.cpp)
target_link_libraries(varplan_plugin_faulty_planner PRIVATE varplan_core)
set_target_properties(varplan_plugin_faulty_planner PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/faulty_plugins CXX_VISIBILITY_PRESET hidden)

# The tests that run threads: multi-start's pool, the registry's lazy loading, the bench's
# watchdog. They are all a ThreadSanitizer build (VARPLAN_SANITIZE_THREAD) builds and runs.
# Multi-start through the CLI (two threads): alternatives and the per-run table in the JSON.
add_test(NAME cli.multi_start_json COMMAND sh -c "$<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/two_classes.yaml --quiet | grep -q '\"alternatives\": \\[' ")

# A small benchmark so that it never rots: one problem, one seed, the default pipelines
# (the paper's, OMPL alone and OMPL-seeded, the straight line with the smooth penalty).
add_test(NAME cli.bench_smoke COMMAND sh -c "$<TARGET_FILE:varplan> bench ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --seeds 1 --quiet --rows ${CMAKE_CURRENT_BINARY_DIR}/bench_rows.jsonl | grep -c '| six_link_five_obstacles | .* | 1/1 |' | grep -qx 4")
# A run that aborts or hangs costs its row, never the bench: the rows after it still run.
add_test(NAME cli.bench_survives_aborting_and_hanging_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_survives_test.sh $<TARGET_FILE:varplan>
          ${CMAKE_CURRENT_BINARY_DIR}/faulty_plugins ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/survival_rows.jsonl)
set_tests_properties(cli.bench_survives_aborting_and_hanging_runs PROPERTIES TIMEOUT 120)
# The audit backend differs from the planning one, and the formatters over bench rows run.
add_test(NAME cli.bench_audit_backend COMMAND sh -c "$<TARGET_FILE:varplan> bench ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --seeds 1 --quiet --pipelines sbl --backend planar_polygon --audit-backend fcl --rows ${CMAKE_CURRENT_BINARY_DIR}/audit_rows.jsonl > /dev/null && grep '\"audit_backend\":\"fcl\"' ${CMAKE_CURRENT_BINARY_DIR}/audit_rows.jsonl | grep -q '\"status\":\"success\"'")
# --shard and --merge: the shards' rows are the whole run's, each run once (docs/scale-out.md).
add_test(NAME cli.bench_shards_merge
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_shards_test.py $<TARGET_FILE:varplan>
          ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml
          ${PROJECT_SOURCE_DIR}/problems/planar/two_link_one_obstacle.yaml)
set_tests_properties(cli.bench_shards_merge PROPERTIES TIMEOUT 300)
# Results are the same whatever the threads (the worker pool of the continuous checks and the
# relaxation's residual): a planar plan and a Panda plan (spheres, bullet) with 1 and 4 threads,
# each a fraction of a second, so that the sanitizer builds meet no time limit either.
add_test(NAME cli.same_result_whatever_the_threads
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/threads_determinism_test.py $<TARGET_FILE:varplan>
          ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml
          ${CMAKE_CURRENT_SOURCE_DIR}/data/good/panda_sphere_file.yaml
          "${CMAKE_CURRENT_SOURCE_DIR}/data/good/panda_sphere_file.yaml|--set|plugins.collision=bullet")
set_tests_properties(cli.same_result_whatever_the_threads PROPERTIES TIMEOUT 300)
set(thread_test_sources core/multi_start_test.cpp core/plugin_registry_test.cpp core/worker_pool_test.cpp)
if(VARPLAN_SANITIZE_THREAD)
  add_executable(varplan_thread_tests ${thread_test_sources})
  target_include_directories(varplan_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(varplan_thread_tests PRIVATE ${test_defs})
  target_link_libraries(varplan_thread_tests PRIVATE varplan_core GTest::gtest_main)
  add_dependencies(varplan_thread_tests varplan_plugin_broken_abi varplan_plugin_not_a_plugin
    varplan_plugin_throwing varplan_plugin_faulty_planner varplan_plugins varplan)
  gtest_discover_tests(varplan_thread_tests DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${test_cache}")
  return()
endif()

add_executable(varplan_tests ${thread_test_sources}
  conformance/robot_model_conformance.cpp
  conformance/collision_backend_conformance.cpp
  conformance/seed_planner_conformance.cpp
  conformance/bvp_solver_conformance.cpp
  conformance/path_shortener_conformance.cpp
  core/adversarial_certificate_test.cpp
  core/path_checker_test.cpp
  core/path_utils_test.cpp
  core/query_context_test.cpp
  core/penetration_depth_test.cpp
  core/oriented_gap_test.cpp
  core/closest_pair_search_test.cpp
  core/self_pair_tree_test.cpp
  core/planar_geometry_test.cpp
  core/plugin_faults_test.cpp
  core/input_file_test.cpp
  core/problem_loader_test.cpp
  core/time_parametrization_test.cpp
  core/inverse_kinematics_test.cpp
  plugins/bullet_coarse_hull_test.cpp
  plugins/convex_distance_test.cpp
  plugins/distance_property_test.cpp
  plugins/fcl_hull_test.cpp
  plugins/mesh_cache_test.cpp
  plugins/planar_chain_test.cpp
  plugins/planar_polygon_backend_test.cpp
  plugins/sbl_test.cpp
  plugins/spheres_backend_test.cpp
  plugins/spatial_backend_test.cpp
  plugins/urdf_model_test.cpp
  plugins/bullet_hull_shape_test.cpp
  plugins/mesh_slabs_test.cpp
  core/variational_test.cpp
  core/push_out_test.cpp
  core/smooth_penalty_test.cpp
  cli/bundled_problems_test.cpp
  cli/cli_json_test.cpp
  cli/moveit_import_test.cpp
  cli/progress_line_test.cpp)
target_include_directories(varplan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(varplan_tests PRIVATE ${test_defs})
target_link_libraries(varplan_tests PRIVATE
  varplan_planar_chain_model varplan_planar_polygon_backend varplan_sbl_planner varplan_spheres_backend varplan_mesh_loader varplan_mesh_slabs
  varplan_bullet_backend varplan_fcl_backend varplan_urdf_model varplan_cli GTest::gtest_main)
# The bullet hull shape's test includes Bullet (double precision, as the plugin builds it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(varplan_tests PRIVATE PkgConfig::TEST_BULLET64)
add_dependencies(varplan_tests varplan_plugin_broken_abi varplan_plugin_not_a_plugin varplan_plugin_throwing
  varplan_plugin_faulty_planner  varplan_plugins)
gtest_discover_tests(varplan_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${test_cache}")

# The shape of the code (docs/architecture.md): no function over 60 lines, core includes no
# plugin or tool header, plugins include no other plugin; and the checker finds planted faults.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME structure.check COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-structure.py)
add_test(NAME structure.self_test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-structure.py --self-test)

# The C++ API example of docs/, built and run.
add_executable(plan_in_code ${PROJECT_SOURCE_DIR}/docs/examples/plan_in_code.cpp)
target_link_libraries(plan_in_code PRIVATE varplan_core)
add_test(NAME docs.plan_in_code COMMAND plan_in_code)

# Bad input through the real binary: exit code 2 and a message naming file, line and cause.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_input)
# Each case also within bounds: 30 s and 512 MB (the sanitizers' shadow memory and slowdown
# get more).
set(expect_script ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.py)
set(expect ${Python3_EXECUTABLE} ${expect_script})
if(VARPLAN_SANITIZE)
  set(expect ${CMAKE_COMMAND} -E env VARPLAN_EXPECT_MB=4096 VARPLAN_EXPECT_SECONDS=300 ${expect})
endif()
set(bad_input_cases
  "missing_problem_file|${bad}/no_such_file.yaml|no_such_file.yaml: file not found"
  "bad_yaml|${bad}/bad_yaml.yaml|bad_yaml.yaml:5:5: invalid YAML"
  "unknown_key|${bad}/unknown_key.yaml|unknown_key.yaml:5:1: unknown key 'strat'"
  "wrong_joint_count|${bad}/wrong_joint_count.yaml|wrong_joint_count.yaml:4:8: start has 3 values but the robot has 2 joints"
  "nan|${bad}/nan_start.yaml|nan_start.yaml:4:8 .element 2.: start: expected a finite number"
  "start_in_collision|${bad}/start_in_collision.yaml|start_in_collision.yaml:4:8: start is in collision .distance [-0-9.]+, link2 to obstacle 1"
  "goal_in_collision|${bad}/goal_in_collision.yaml|goal_in_collision.yaml:5:7: goal is in collision"
  "start_outside_limits|${bad}/start_outside_limits.yaml|start_outside_limits.yaml:4:8: start is outside the joint limits"
  "inverted_limit|${bad}/inverted_limit.yaml|inverted_limit_robot.yaml:3:17 .joint 2.: .*inverted"
  "degenerate_polygon|${bad}/degenerate_polygon.yaml|degenerate_world.yaml:2:3 .polygon 2.: the polygon has zero area"
  "self_intersecting_polygon|${bad}/self_intersecting_polygon.yaml|bowtie_world.yaml:2:3 .polygon 1.: the polygon is not simple"
  "missing_robot_file|${bad}/missing_robot_file.yaml|missing_robot_file.yaml:2:8: robot: robot file not found"
  "unknown_plugin|${bad}/unknown_plugin.yaml|unknown_plugin.yaml:7:9: unknown seed plugin 'straight_lin'. available: ompl, sbl, straight_line"
  "unknown_plugin_key|${bad}/unknown_plugin_key.yaml|unknown_plugin_key.yaml:11:5: unknown key 'seed_planner.straight_line.pionts'"
  "bad_angle_unit|${bad}/bad_angle_unit.yaml|bad_angle_unit.yaml:4:13: angle_unit: must be 'deg' or 'rad'"
  "future_format|${bad}/future_format.yaml|future_format.yaml:1:17: format_version: unsupported version 2"
  "negative_c1|${bad}/negative_c1.yaml|negative_c1.yaml:7:7: variational.c1: must be positive"
  "urdf_missing_mesh|${bad}/spatial/urdf_missing_mesh.yaml|arm_missing_mesh.urdf:4: link 'link1': mesh file not found"
  "urdf_bad_joint|${bad}/spatial/urdf_bad_joint.yaml|arm_bad_joint.urdf:7: joint 'j1' has unknown type 'hinge'"
  "urdf_no_geometry|${bad}/spatial/urdf_no_geometry.yaml|arm_no_geometry.urdf: no link has <collision> geometry"
  "urdf_malformed|${bad}/spatial/urdf_malformed.yaml|arm_malformed.urdf:4:1: not well-formed XML"
  "unknown_tip_link|${bad}/spatial/unknown_tip_link.yaml|arm.urdf: tip link 'gripper' is not a link of the robot"
  "urdf_wrong_joint_count|${bad}/spatial/urdf_wrong_joint_count.yaml|urdf_wrong_joint_count.yaml:5:8: start has 2 values but the robot has 1 joints"
  "unknown_shape|${bad}/spatial/unknown_shape.yaml|unknown_shape_world.yaml:3:25: objects.0..shape: unknown shape 'cone'"
  "duplicate_key|${bad}/duplicate_key.yaml|duplicate_key.yaml:7:1: duplicate key 'angle_unit' .first at line 4.: a key may appear only once"
  "duplicate_nested_key|${bad}/duplicate_nested_key.yaml|duplicate_nested_key.yaml:9:3: duplicate key 'seed' .first at line 7."
  "duplicate_world_key|${bad}/duplicate_world_key.yaml|duplicate_world_key_world.yaml:4:1: duplicate key 'bounds' .first at line 3."
  "robot_is_directory|${bad}/robot_is_directory.yaml|robot_is_directory.yaml:2:8: robot: .*good is a directory. a robot file was expected"
  "deep_nesting|${bad}/deep_nesting.yaml|deep_nesting.yaml:6: YAML nested more than 100 levels deep"
  "not_utf8|${bad}/not_utf8.yaml|not_utf8.yaml:3: is not UTF-8 text"
  "broken_world_mesh|${bad}/spatial/broken_world_mesh.yaml|not_a_mesh.stl: cannot read the mesh"
  "too_many_links|${bad}/too_many_links.yaml|too_many_links_robot.yaml:3:17: planar_chain.link_lengths: has 300 links. at most 256 are supported"
  "urdf_too_many_links|${bad}/spatial/urdf_too_many_links.yaml|too_many_links.urdf:3: the robot has 1100 links. at most 1024 are supported"
  "goal_and_goal_pose|${bad}/goal_and_goal_pose.yaml|goal_and_goal_pose.yaml:8:3: goal_pose: give either `goal` or `goal_pose`, not both"
  "goal_pose_unknown_link|${bad}/spatial/goal_pose_unknown_link.yaml|goal_pose_unknown_link.yaml:7:9: goal_pose.link: the robot has no link named 'gripper'"
  "goal_pose_not_unit|${bad}/spatial/goal_pose_not_unit.yaml|goal_pose_not_unit.yaml:9:16: goal_pose.orientation: must be a unit quaternion .x, y, z, w.. its norm is 2"
  "goal_pose_two_orientations|${bad}/spatial/goal_pose_two_orientations.yaml|goal_pose_two_orientations.yaml:10:8: goal_pose.rpy: give the orientation as either `orientation` or `rpy`"
  "trajectory_wrong_count|${bad}/trajectory_wrong_count.yaml|trajectory_wrong_count.yaml:7:17: trajectory.max_velocity has 3 values but the robot has 2 joints"
  "trajectory_unknown_key|${bad}/trajectory_unknown_key.yaml|trajectory_unknown_key.yaml:7:3: unknown key 'trajectory.max_vel'"
  "trajectory_negative_acceleration|${bad}/trajectory_negative_acceleration.yaml|trajectory_negative_acceleration.yaml:7:21: trajectory.max_acceleration: every value must be a positive finite number"
  "spheres_negative_overestimate|${bad}/spatial/spheres_negative_overestimate.yaml|spheres_negative_overestimate.yaml:11:23: collision_backend.spheres.max_overestimate: must be >= 0, got -0.01"
  "spheres_absurd_overestimate|${bad}/spatial/spheres_absurd_overestimate.yaml|spheres_absurd_overestimate.yaml:11:23: link 'base': covering it takes .+ voxels of edge")
foreach(case IN LISTS bad_input_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 pattern)
  add_test(NAME bad_input.check.${name} COMMAND ${expect} 2 "${pattern}" $<TARGET_FILE:varplan> check ${file})
  add_test(NAME bad_input.plan.${name} COMMAND ${expect} 2 "${pattern}" $<TARGET_FILE:varplan> plan ${file} --quiet)
endforeach()
# A sphere file (collision_backend.spheres.sphere_file) that is not spheres, names a link the
# robot lacks or one without geometry to check against, has a radius that is not a number, is
# not XML, or is not there.
set(sphere_file_cases
  "box|sphere_file_box.urdf|sphere_file_box.urdf:5: a sphere file's <collision> geometry must be a <sphere radius=...>"
  "unknown_link|sphere_file_unknown_link.urdf|sphere_file_unknown_link.urdf:9: link 'gripper_of_another_robot' is not a link of the robot"
  "link_without_geometry|sphere_file_link_without_geometry.urdf|sphere_file_link_without_geometry.urdf:3: link 'panda_link8' has no collision geometry in the robot"
  "nan_radius|sphere_file_nan_radius.urdf|sphere_file_nan_radius.urdf:5: <sphere radius> must be 1 positive finite number, got 'nan'"
  "malformed|sphere_file_malformed.urdf|sphere_file_malformed.urdf:5:1: not well-formed XML"
  "missing|no_such_spheres.urdf|sphere_file=.*: collision_backend.spheres.sphere_file: no such file")
foreach(case IN LISTS sphere_file_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 pattern)
  add_test(NAME bad_input.sphere_file.${name} COMMAND ${expect} 2 "${pattern}" $<TARGET_FILE:varplan> check
           ${CMAKE_CURRENT_SOURCE_DIR}/data/good/panda_sphere_file.yaml
           --set collision_backend.spheres.sphere_file=${bad}/${file})
endforeach()
# varplan view: a result that does not fit the problem is named, never drawn.
set(view_problem ${CMAKE_CURRENT_SOURCE_DIR}/data/good/crlf_bom.yaml)
set(view_cases
  "missing|no_such_result.json|RESULT .*no_such_result.json: file not found"
  "truncated|view_truncated.json|RESULT .*view_truncated.json: not valid JSON"
  "wrong_joint_count|view_wrong_joint_count.json|RESULT .*view_wrong_joint_count.json: path has 3 values but the robot has 2 joints"
  "no_path|view_no_path.json|RESULT .*view_no_path.json: it has no path to show .status no_seed.")
foreach(case IN LISTS view_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 pattern)
  add_test(NAME bad_input.view.${name} COMMAND ${expect} 2 "${pattern}" $<TARGET_FILE:varplan> view ${view_problem}
           ${bad}/${file} -o ${CMAKE_CURRENT_BINARY_DIR}/bad_view.html)
endforeach()
add_test(NAME bad_input.import_moveit.broken_scene COMMAND ${expect} 2 "broken_scene.yaml:4:20: primitive type 'cone' is not supported"
  $<TARGET_FILE:varplan> import-moveit ${bad}/spatial/broken_scene.yaml ${bad}/spatial/request.yaml
  --robot ${bad}/spatial/arm.urdf -o ${CMAKE_CURRENT_BINARY_DIR}/never_written.yaml)
add_test(NAME bad_input.import_moveit.negative_dimension COMMAND ${expect} 2 "negative_dimension_scene.yaml:5:44: primitive dimensions must be positive"
  $<TARGET_FILE:varplan> import-moveit ${bad}/spatial/negative_dimension_scene.yaml ${bad}/spatial/request.yaml
  --robot ${bad}/spatial/arm.urdf -o ${CMAKE_CURRENT_BINARY_DIR}/never_written.yaml)
add_test(NAME bad_input.compare_backends.unknown_backend COMMAND ${expect} 2 "--backends: unknown collision plugin 'ode'"
  $<TARGET_FILE:varplan> compare-backends ${PROJECT_SOURCE_DIR}/problems/spatial/seven_dof_shelf.yaml --backends fcl,ode)
add_test(NAME bad_input.set_argument COMMAND ${expect} 2 "--set variational.c2=oops: variational.c2: expected a number"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set variational.c2=oops)
add_test(NAME bad_input.set_hessian COMMAND ${expect} 2 "--set variational.hessian=exact: variational.hessian: must be 'finite_differences' or 'gauss_newton', got 'exact'"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set variational.hessian=exact)
add_test(NAME bad_input.set_duplicate_key COMMAND ${expect} 2 "--set variational.weights=.a: 1, a: 2.: the value: .*duplicate key 'a'"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set "variational.weights={a: 1, a: 2}")
add_test(NAME good_input.crlf_and_byte_order_mark COMMAND ${expect} 0 ".*"
  $<TARGET_FILE:varplan> check ${CMAKE_CURRENT_SOURCE_DIR}/data/good/crlf_bom.yaml)
foreach(limit IN ITEMS "variational.mesh_points=100000000|variational.mesh_points: must be from 0 to 2000, got 100000000"
                       "multi_start.seeds=100000|multi_start.seeds: must be from 1 to 1000, got 100000"
                       "multi_start.threads=4294967297|multi_start.threads: must be from 0 to 256, got 4294967297"
                       "format_version=4294967297|format_version: unsupported version 4294967297")
  string(REPLACE "|" ";" fields "${limit}")
  list(GET fields 0 setting)
  list(GET fields 1 pattern)
  string(REGEX REPLACE "[=.]" "_" name "${setting}")
  add_test(NAME bad_input.limit.${name} COMMAND ${expect} 2 "${pattern}"
    $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set ${setting})
endforeach()
add_test(NAME bad_input.limit.trajectory_velocity_tiny COMMAND ${expect} 2
  "--set trajectory.max_velocity=1e-9: trajectory.max_velocity: every value must be from 1e-06 to 1e.06"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --trajectory --set trajectory.max_velocity=1e-9)
add_test(NAME bad_input.limit.goal_pose_time_limit COMMAND ${expect} 2
  "--set goal_pose.time_limit=1e300: goal_pose.time_limit: must be at most 1e.06 s"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/seven_dof_pose.yaml --set goal_pose.time_limit=1e300)
add_test(NAME bad_input.name_too_long COMMAND ${expect} 2 "robot: .* cannot read the robot file: File name too long"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set robot=aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.yaml)
add_test(NAME bad_input.limit.max_step_negative COMMAND ${expect} 2 "--max-step: must be a positive number"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --max-step -1)
add_test(NAME bad_input.limit.max_step_tiny COMMAND ${expect} 2 "the path would have more than 1000000 points"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --max-step 1e-9)
# The band of the relaxation's Jacobian is estimated before it is allocated (plan only: check
# does not relax).
add_test(NAME bad_input.plan.jacobian_too_large COMMAND ${expect} 2
  "jacobian_too_large.yaml:13:16: variational.mesh_points: the relaxation's Jacobian would need 2739 MiB .399800 unknowns, bandwidth 299.. the limit is 1024 MiB"
  $<TARGET_FILE:varplan> plan ${bad}/jacobian_too_large.yaml --quiet)
# A mesh file over the size limit (a sparse 129 MiB file, made at test time) is refused
# before it is read.
set(huge ${CMAKE_CURRENT_BINARY_DIR}/huge_mesh)
add_test(NAME bad_input.mesh_file_too_large COMMAND sh -c "mkdir -p ${huge} && \
  sed 's/not_a_mesh.stl/huge.stl/' ${bad}/spatial/broken_mesh_world.yaml > ${huge}/world.yaml && \
  cp ${bad}/spatial/arm.urdf ${bad}/spatial/broken_world_mesh.yaml ${huge}/ && \
  sed -i 's/broken_mesh_world.yaml/world.yaml/' ${huge}/broken_world_mesh.yaml && \
  truncate -s 129M ${huge}/huge.stl && \
  ${Python3_EXECUTABLE} ${expect_script} 2 'huge.stl: is 135266304 bytes. the largest mesh file varplan reads is 134217728 bytes' $<TARGET_FILE:varplan> check ${huge}/broken_world_mesh.yaml")
add_test(NAME bad_input.weights_count COMMAND ${expect} 2 "--set variational.weights=.1, 2, 3.: variational.weights has 3 entries"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/free_move.yaml --set "variational.weights=[1, 2, 3]")

# An out-of-tree plugin built against the installed package and loaded by name.
add_test(NAME install.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_plugin_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
if(VARPLAN_SANITIZE)
  set_tests_properties(install.out_of_tree_plugin PROPERTIES
    ENVIRONMENT "VARPLAN_TEST_CXX_FLAGS=-fsanitize=address,undefined")
endif()

if(VARPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(planar_distance_benchmark benchmarks/planar_distance_benchmark.cpp)
  target_include_directories(planar_distance_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(planar_distance_benchmark PRIVATE
    varplan_planar_chain_model varplan_planar_polygon_backend benchmark::benchmark)
endif()
add_test(NAME bad_input.sbl_start_in_collision COMMAND ${expect} 2 "start_in_collision.yaml:4:8: start is in collision"
  $<TARGET_FILE:varplan> plan ${bad}/start_in_collision.yaml --quiet --set plugins.seed=sbl)
add_test(NAME bad_input.sbl_nonpositive_rho COMMAND ${expect} 2 "--set seed_planner.sbl.rho=0: seed_planner.sbl.rho: must be > 0 rad, got 0"
  $<TARGET_FILE:varplan> plan ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --quiet
  --set plugins.seed=sbl --set seed_planner.sbl.rho=0)
add_test(NAME bad_input.sbl_milestones_memory COMMAND ${expect} 2 "--set seed_planner.sbl.max_milestones=10000000: the milestones would need about 2441 MiB for 12 joints. the limit is 2048 MiB"
  $<TARGET_FILE:varplan> plan ${PROJECT_SOURCE_DIR}/problems/planar/twelve_link_four_obstacles.yaml --quiet
  --set plugins.seed=sbl --set seed_planner.sbl.max_milestones=10000000)
add_test(NAME sbl.no_path_is_exit_one COMMAND ${expect} 1 "no_seed: seed planner sbl found no path .milestone_limit"
  $<TARGET_FILE:varplan> plan ${CMAKE_CURRENT_SOURCE_DIR}/data/good/separate_components.yaml)
if(VARPLAN_BUILD_BENCHMARKS)
  add_executable(relaxation_benchmark benchmarks/relaxation_benchmark.cpp)
  target_include_directories(relaxation_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(relaxation_benchmark PRIVATE
    varplan_planar_chain_model varplan_planar_polygon_backend benchmark::benchmark)
  add_dependencies(relaxation_benchmark varplan_plugins)
  find_package(SUNDIALS 6 REQUIRED COMPONENTS nvecserial sunmatrixband sunlinsolband)
  add_executable(relaxation_parts_benchmark benchmarks/relaxation_parts_benchmark.cpp)
  target_include_directories(relaxation_parts_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(relaxation_parts_benchmark PRIVATE
    varplan_planar_chain_model varplan_planar_polygon_backend benchmark::benchmark
    SUNDIALS::nvecserial SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband)
  add_executable(spatial_distance_benchmark benchmarks/spatial_distance_benchmark.cpp)
  target_include_directories(spatial_distance_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(spatial_distance_benchmark PRIVATE ${test_defs})
  target_link_libraries(spatial_distance_benchmark PRIVATE varplan_cli benchmark::benchmark)
  add_dependencies(spatial_distance_benchmark varplan_plugins)
endif()

add_test(NAME tools.seed_benchmark_formatter COMMAND sh -c "${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/seed-benchmark.py --varplan $<TARGET_FILE:varplan> --seeds 2 ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml | grep -q '| six_link_five_obstacles | 6 | 2/2 |'")
add_test(NAME bad_input.unknown_shortener COMMAND ${expect} 2 "--set plugins.shortener=shortcat: unknown shortener plugin 'shortcat'. available: shortcut"
  $<TARGET_FILE:varplan> plan ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --quiet --set plugins.shortener=shortcat)
# --pipeline alone runs just that pipeline (the built-in default list only without one).
add_test(NAME cli.bench_custom_pipeline_alone COMMAND sh -c "$<TARGET_FILE:varplan> bench ${PROJECT_SOURCE_DIR}/problems/planar/two_link_one_obstacle.yaml --seeds 1 --quiet --pipeline alone=plugins.solver=none --rows ${CMAKE_CURRENT_BINARY_DIR}/alone_rows.jsonl > /dev/null && test $(grep -c '\"pipeline\":\"alone\"' ${CMAKE_CURRENT_BINARY_DIR}/alone_rows.jsonl) -eq 1 && test $(wc -l < ${CMAKE_CURRENT_BINARY_DIR}/alone_rows.jsonl) -eq 1")
add_test(NAME bad_input.bench.unknown_pipeline COMMAND ${expect} 2 "--pipelines rrt: unknown pipeline"
  $<TARGET_FILE:varplan> bench ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --pipelines rrt)
add_test(NAME bad_input.ompl.unknown_planner COMMAND ${expect} 2 "--set seed_planner.ompl.planner=RRTx: seed_planner.ompl.planner: must be one of: BITstar, BKPIECE1, BiEST"
  $<TARGET_FILE:varplan> plan ${PROJECT_SOURCE_DIR}/problems/planar/six_link_five_obstacles.yaml --quiet
  --set plugins.seed=ompl --set seed_planner.ompl.planner=RRTx)

# Spatial plans end to end, each path re-checked by the other 3D backend.
set(e2e ${CMAKE_CURRENT_SOURCE_DIR}/cli/spatial_end_to_end.sh)
# (RRTConnect, the default seed planner, takes about 3 s here in a release build and about 30 s
# under the sanitizers: they get more than the problem's 30 s, as the tests below.)
add_test(NAME spatial.seven_dof_shelf.fcl_checked_by_bullet
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${PROJECT_SOURCE_DIR}/problems/spatial/seven_dof_shelf.yaml fcl bullet
          --set seed_planner.time_limit=600)
add_test(NAME spatial.seven_dof_shelf.bullet_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${PROJECT_SOURCE_DIR}/problems/spatial/seven_dof_shelf.yaml bullet fcl
          --set seed_planner.time_limit=600)
# (SBL takes 12 s here in a release build: sanitizers need more than the problem's 30 s.)
add_test(NAME spatial.snake_16_window.bullet_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${PROJECT_SOURCE_DIR}/problems/spatial/snake_16_window.yaml bullet fcl
          --set seed_planner.time_limit=600)
add_test(NAME spatial.iiwa_shelf.bullet_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${PROJECT_SOURCE_DIR}/problems/spatial/iiwa_shelf.yaml bullet fcl
          --set seed_planner.time_limit=600)
# A MotionBenchMaker UR5 problem, imported at test time (the arm base 0.91 m up on its offset
# joint), seeded by SBL (the wrist turns from one end of its range to the other: SBL needs
# its grid to change projection here) and by the default pipeline.
set(ur5_mbm ${PROJECT_SOURCE_DIR}/problems/mbm/ur5/table_pick_ur5)
set(ur5 ${CMAKE_CURRENT_BINARY_DIR}/ur5_table_pick_0001.yaml)
add_test(NAME spatial.import_moveit.ur5
  COMMAND $<TARGET_FILE:varplan> import-moveit ${ur5_mbm}/scene0001.yaml ${ur5_mbm}/request0001.yaml
          --robot ${PROJECT_SOURCE_DIR}/robots/ur5_robotiq85/ur5.urdf
          --srdf ${PROJECT_SOURCE_DIR}/robots/ur5_robotiq85/ur5.srdf -o ${ur5})
set_tests_properties(spatial.import_moveit.ur5 PROPERTIES FIXTURES_SETUP ur5_problem)
add_test(NAME spatial.ur5_table_pick.sbl.bullet_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${ur5} bullet fcl --set pipeline=paper --set seed_planner.time_limit=600)
add_test(NAME spatial.ur5_table_pick.bullet_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${ur5} bullet fcl --set seed_planner.time_limit=600)
set_tests_properties(spatial.ur5_table_pick.sbl.bullet_checked_by_fcl spatial.ur5_table_pick.bullet_checked_by_fcl
  PROPERTIES FIXTURES_REQUIRED ur5_problem)
# A bundled MotionBenchMaker Panda problem, imported at test time. Every path is audited
# with fcl's exact meshes (bullet's hulls and the spheres contain them); a fcl path is not
# audited by bullet, whose hulls are coarser than the meshes it was certified against
# (docs/spatial.md).
set(mbm ${PROJECT_SOURCE_DIR}/problems/mbm/panda/table_pick_panda)
set(panda ${CMAKE_CURRENT_BINARY_DIR}/panda_table_pick_0001.yaml)
add_test(NAME spatial.import_moveit.panda
  COMMAND $<TARGET_FILE:varplan> import-moveit ${mbm}/scene0001.yaml ${mbm}/request0001.yaml
          --robot ${PROJECT_SOURCE_DIR}/robots/panda/panda.urdf
          --srdf ${PROJECT_SOURCE_DIR}/robots/panda/panda.srdf -o ${panda})
set_tests_properties(spatial.import_moveit.panda PROPERTIES FIXTURES_SETUP panda_problem)
foreach(pair "fcl;fcl" "bullet;fcl" "spheres;fcl")
  list(GET pair 0 planner)
  list(GET pair 1 checker)
  add_test(NAME spatial.panda_table_pick.${planner}_checked_by_${checker}
    COMMAND ${e2e} $<TARGET_FILE:varplan> ${panda} ${planner} ${checker})
  set_tests_properties(spatial.panda_table_pick.${planner}_checked_by_${checker}
    PROPERTIES FIXTURES_REQUIRED panda_problem)
endforeach()
# The Panda modelled by VAMP's spheres, completed where they leave a mesh uncovered, the
# file named relative to the problem: its path audited with fcl's exact meshes.
add_test(NAME spatial.panda_sphere_file.spheres_checked_by_fcl
  COMMAND ${e2e} $<TARGET_FILE:varplan> ${CMAKE_CURRENT_SOURCE_DIR}/data/good/panda_sphere_file.yaml spheres fcl)

# Every test keeps the sphere covers it generates in the build tree, never in the user's cache.
get_property(all_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${all_tests} APPEND PROPERTY ENVIRONMENT "XDG_CACHE_HOME=${test_cache}")
