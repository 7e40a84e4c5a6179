# hrlnav_test(NAME SOURCES ... DEPS ...): one GoogleTest binary per library.
function(hrlnav_test name)
  # SERIAL: tests that use every core (training with all threads) run alone: two of
  # them side by side oversubscribe OpenMP and each runs many times slower.
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    HRLNAV_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    HRLNAV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name} RUN_SERIAL ${ARG_SERIAL})
endfunction()

hrlnav_test(core SOURCES core/random_test.cpp core/atomic_file_test.cpp core/file_reading_test.cpp core/thread_pool_test.cpp core/progress_test.cpp DEPS hrlnav::core)
hrlnav_test(geometry SOURCES geometry/shapes_test.cpp DEPS hrlnav::geometry)
hrlnav_test(map SOURCES map/gray_image_test.cpp map/ros_map_test.cpp map/distance_transform_test.cpp
  map/cost_map_test.cpp map/grid_planner_test.cpp map/procedural_worlds_test.cpp map/rooms_world_test.cpp
  map/slam_artifacts_test.cpp DEPS hrlnav::map PNG::PNG)
hrlnav_test(planning SOURCES planning/route_guide_test.cpp DEPS hrlnav::planning)
hrlnav_test(sensor SOURCES sensor/grid_ray_caster_test.cpp sensor/real_map_ray_caster_test.cpp sensor/lidar_test.cpp sensor/scan_noise_test.cpp sensor/scan_change_test.cpp DEPS hrlnav::sensor)
hrlnav_test(sim SOURCES sim/robot_test.cpp sim/nav_env_test.cpp sim/vec_env_test.cpp DEPS hrlnav::sim)
hrlnav_test(render SOURCES render/scene_renderer_test.cpp render/gif_writer_test.cpp DEPS hrlnav::render PNG::PNG)

# The CLI, end to end.
add_test(NAME cli.map_info_json COMMAND hrlnav map info ${CMAKE_CURRENT_SOURCE_DIR}/data/small_map.yaml --json)
set_tests_properties(cli.map_info_json PROPERTIES PASS_REGULAR_EXPRESSION "\"width_cells\": 8")
add_test(NAME cli.map_info_bad_resolution COMMAND hrlnav map info ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_resolution.yaml)
set_tests_properties(cli.map_info_bad_resolution PROPERTIES WILL_FAIL OFF
  PASS_REGULAR_EXPRESSION "bad_resolution.yaml: resolution: must be positive")
add_test(NAME cli.render_outdoor COMMAND hrlnav render --world outdoor --seed 3 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_outdoor.png)
set_tests_properties(cli.render_outdoor PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*cli_outdoor.png")
add_test(NAME cli.render_scenario COMMAND hrlnav render --scenario mall --seed 3 --steps 5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_mall.png)
set_tests_properties(cli.render_scenario PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*cli_mall.png .*5 steps")

hrlnav_test(crowd SOURCES crowd/orca_test.cpp crowd/social_force_test.cpp crowd/pedestrians_test.cpp DEPS hrlnav::crowd)
hrlnav_test(scenario SOURCES scenario/scenario_test.cpp DEPS hrlnav::scenario)
hrlnav_test(agents SOURCES agents/agent_test.cpp agents/dwa_test.cpp agents/safety_shield_test.cpp agents/rotation_shim_test.cpp agents/back_up_recovery_test.cpp DEPS hrlnav::agents hrlnav::eval)
hrlnav_test(eval SOURCES eval/episode_test.cpp eval/evaluation_test.cpp DEPS hrlnav::eval hrlnav::crowd nlohmann_json::nlohmann_json)
hrlnav_test(report SOURCES report/report_test.cpp report/notable_moments_test.cpp DEPS hrlnav::report hrlnav::eval)

# Installed under a prefix, the binary finds its worlds and models there, from any directory.
set(HRLNAV_INSTALLED_PYTHON "")
if(HRLNAV_HAVE_PYTHON)
  set(HRLNAV_INSTALLED_PYTHON -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${HRLNAV_PYTHON_DIR})
endif()
add_test(NAME cli.installed_binary_finds_its_data COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed ${HRLNAV_INSTALLED_PYTHON} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(cli.installed_binary_finds_its_data PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "mall: 1 episodes of 'hrl:models/high.pt:models/skills.pt'")
add_test(NAME cli.sim_with_the_social_force_crowd COMMAND hrlnav sim --scenario mall --crowd social-force --agent straight
  --episodes 1 --seed 1 --max-steps 20)
set_tests_properties(cli.sim_with_the_social_force_crowd PROPERTIES PASS_REGULAR_EXPRESSION "mall: 1 episodes of 'straight'")
add_test(NAME cli.sim_with_the_learned_crowd COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --crowd learned:${PROJECT_SOURCE_DIR}/models/long.pt)
set_tests_properties(cli.sim_with_the_learned_crowd PROPERTIES PASS_REGULAR_EXPRESSION "mall: 1 episodes of 'straight'")
add_test(NAME cli.learned_crowd_of_the_wrong_kind COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --crowd learned:${PROJECT_SOURCE_DIR}/models/skills.pt)
set_tests_properties(cli.learned_crowd_of_the_wrong_kind PROPERTIES PASS_REGULAR_EXPRESSION "models/skills.pt: info.kind")
add_test(NAME cli.unknown_crowd_model COMMAND hrlnav sim --scenario mall --crowd boids --agent straight)
set_tests_properties(cli.unknown_crowd_model PROPERTIES PASS_REGULAR_EXPRESSION "--crowd: unknown crowd model \\(orca, social-force, learned:")
add_test(NAME cli.eval_max_steps COMMAND hrlnav eval --scenario mall --agent idle --episodes 1 --max-steps 5 --json --quiet)
set_tests_properties(cli.eval_max_steps PROPERTIES PASS_REGULAR_EXPRESSION "\"max_steps\": 5,")
add_test(NAME cli.eval_max_steps_zero COMMAND hrlnav eval --scenario mall --agent idle --episodes 1 --max-steps 0)
set_tests_properties(cli.eval_max_steps_zero PROPERTIES PASS_REGULAR_EXPRESSION "--max-steps: Value 0 not in range 1 to 1000000")
add_test(NAME cli.sim_corridor_random COMMAND hrlnav sim --scenario corridor --agent random --episodes 2 --seed 1
  --gif ${CMAKE_CURRENT_BINARY_DIR}/cli_corridor.gif --png ${CMAKE_CURRENT_BINARY_DIR}/cli_corridor.png)
set_tests_properties(cli.sim_corridor_random PROPERTIES PASS_REGULAR_EXPRESSION "corridor: 2 episodes of 'random'")
# The paper's scenarios name maps we do not ship: without them, a clear error; with
# them (../shared/maps, where present), an episode on the building's real map.
add_test(NAME cli.sim_paper_map_missing COMMAND ${CMAKE_COMMAND} -E env --unset=HRLNAV_MAP_PATH
  $<TARGET_FILE:hrlnav> sim --scenario paper-mall --agent straight)
set_tests_properties(cli.sim_paper_map_missing PROPERTIES
  PASS_REGULAR_EXPRESSION "map.file: map file 'atc.yaml' not found in .*--map-path DIR or HRLNAV_MAP_PATH.*leekwoon/hrl-nav")
set(HRLNAV_PAPER_MAPS "${PROJECT_SOURCE_DIR}/../shared/maps")
if(EXISTS "${HRLNAV_PAPER_MAPS}/asl_office_j.yaml")
  add_test(NAME cli.sim_paper_building_real_map COMMAND hrlnav sim --scenario paper-building --map-path ${HRLNAV_PAPER_MAPS}
    --agent dwa --episodes 1 --max-steps 150 --seed 3)
  set_tests_properties(cli.sim_paper_building_real_map PROPERTIES TIMEOUT 60
    PASS_REGULAR_EXPRESSION "paper-building: 1 episodes of 'dwa'")
endif()
add_test(NAME cli.sim_unknown_scenario COMMAND hrlnav sim --scenario atlantis)
set_tests_properties(cli.sim_unknown_scenario PROPERTIES PASS_REGULAR_EXPRESSION "atlantis: scenario: no built-in world")
add_test(NAME cli.sim_record_beyond_the_episodes COMMAND hrlnav sim --scenario mall --agent straight --episodes 2
  --record 3 --png ${CMAKE_CURRENT_BINARY_DIR}/cli_record_beyond.png)
set_tests_properties(cli.sim_record_beyond_the_episodes PROPERTIES
  PASS_REGULAR_EXPRESSION "--record: episode 3 is not among the 2 run")
add_test(NAME cli.sim_shim_angle_below_its_stop_angle COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --set rotation_shim.start_angle_rad=0.1)
set_tests_properties(cli.sim_shim_angle_below_its_stop_angle PROPERTIES
  PASS_REGULAR_EXPRESSION "none with rotation_shim.start_angle_rad=0.1: rotation_shim.start_angle_rad: must be in \\[stop_angle_rad, pi\\]")
add_test(NAME cli.sim_back_up_speed_zero COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --deploy full --set back_up.speed=0)
set_tests_properties(cli.sim_back_up_speed_zero PROPERTIES PASS_REGULAR_EXPRESSION "full with back_up.speed=0: back_up.speed: must be")
add_test(NAME cli.sim_deploy_unknown_key COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --set shield.margin=0.2)
set_tests_properties(cli.sim_deploy_unknown_key PROPERTIES PASS_REGULAR_EXPRESSION "shield.margin: unknown key")
add_test(NAME cli.sim_deploy_missing_file COMMAND hrlnav sim --scenario mall --agent straight --episodes 1
  --deploy /nonexistent/robot.yaml)
set_tests_properties(cli.sim_deploy_missing_file PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/robot.yaml")
hrlnav_test(deploy SOURCES deploy/deployment_profile_test.cpp DEPS hrlnav::deploy)
hrlnav_test(ros_bridge SOURCES ros_bridge/controller_core_test.cpp DEPS hrlnav::ros_bridge)
if(HRLNAV_HAVE_MPI)
  # Two local ranks over loopback: the same files as one process; a killed rank fails the run.
  add_test(NAME mpi.eval COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/distributed/mpi_eval.sh $<TARGET_FILE:hrlnav>
    ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_eval)
  set_tests_properties(mpi.eval PROPERTIES PASS_REGULAR_EXPRESSION "identical to one process" TIMEOUT 300)
endif()
hrlnav_test(learn SOURCES learn/runtime_test.cpp learn/tanh_gaussian_test.cpp learn/networks_test.cpp learn/replay_buffer_test.cpp
  learn/sac_test.cpp learn/ppo_test.cpp learn/policy_file_test.cpp learn/transition_log_test.cpp DEPS hrlnav::learn)
hrlnav_test(skills SOURCES skills/skill_vector_test.cpp skills/training_config_test.cpp skills/skill_trainer_test.cpp
  skills/skill_relabelling_test.cpp skills/distributed_training_test.cpp
  DEPS hrlnav::skills)
# SAC must learn to reach a near goal (about a minute on 2 cores; skipped under sanitizers).
hrlnav_test(learning SERIAL SOURCES skills/learning_test.cpp DEPS hrlnav::skills)
hrlnav_torch_pch(test_learn test_skills test_learning)
if(HRLNAV_HAVE_MPI)
  # The CI learning task on 2 local ranks: the success the single-process run must reach.
  add_executable(test_mpi_learning distributed/mpi_learning_test.cpp)
  target_link_libraries(test_mpi_learning PRIVATE hrlnav::distributed hrlnav::skills GTest::gtest)
  target_include_directories(test_mpi_learning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME mpi.learning COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:test_mpi_learning>)
  set_tests_properties(mpi.learning PROPERTIES LABELS learning RUN_SERIAL ON TIMEOUT 600
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # A killed rank ends a run; its checkpoint resumes on as many ranks.
  add_test(NAME mpi.train COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/distributed/mpi_train.sh $<TARGET_FILE:hrlnav>
    ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_train ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_ranks.yaml)
  set_tests_properties(mpi.train PROPERTIES PASS_REGULAR_EXPRESSION "resumes on 2 ranks to the end" TIMEOUT 300)
endif()

# Phase-1 training and a trained skill driving, end to end.
add_test(NAME cli.train_low_tiny COMMAND hrlnav train low --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_tiny.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_low --seed 4)
set_tests_properties(cli.train_low_tiny PROPERTIES FIXTURES_SETUP tiny_skills
  PASS_REGULAR_EXPRESSION "done after 2 epochs: 80 environment steps, 10 updates")
# Fine-tuning: a fresh run whose actor starts from the tiny family's policy.
add_test(NAME cli.train_low_init COMMAND hrlnav train low --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_tiny.yaml
  --init ${CMAKE_CURRENT_BINARY_DIR}/cli_train_low/policy.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_low_init --seed 6)
set_tests_properties(cli.train_low_init PROPERTIES FIXTURES_REQUIRED tiny_skills
  PASS_REGULAR_EXPRESSION "done after 2 epochs: 80 environment steps, 10 updates")
add_test(NAME cli.train_low_init_missing COMMAND hrlnav train low --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_tiny.yaml
  --init /nonexistent/policy.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_low_init_missing)
set_tests_properties(cli.train_low_init_missing PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/policy.pt: file:")
add_test(NAME cli.sim_skill_agent COMMAND hrlnav sim --scenario mall --episodes 1 --seed 2
  --agent skill:${CMAKE_CURRENT_BINARY_DIR}/cli_train_low/policy.pt:w=0.1,0.2,0,0.05,0.1)
set_tests_properties(cli.sim_skill_agent PROPERTIES FIXTURES_REQUIRED tiny_skills
  PASS_REGULAR_EXPRESSION "mall: 1 episodes of 'skill:")
# The weights shipped in models/ load as a matched pair and drive (what the README demo runs).
add_test(NAME cli.shipped_models_drive COMMAND hrlnav sim --scenario mall --episodes 1 --seed 1 --max-steps 40
  --agent hrl:${PROJECT_SOURCE_DIR}/models/high.pt:${PROJECT_SOURCE_DIR}/models/skills.pt)
set_tests_properties(cli.shipped_models_drive PROPERTIES PASS_REGULAR_EXPRESSION "mall: 1 episodes of 'hrl:")
# ... and navigate: the shipped pair reaches 86 % of mall goals (docs/experiments/2026-12-18-built-in-worlds-with-and-without-layers.md), so at
# least one arrival in four episodes (all four fail with < 0.1 % chance at that rate).
add_test(NAME cli.shipped_models_reach_mall_goals COMMAND hrlnav eval --scenario mall --episodes 4 --seed 1 --jobs 2
  --quiet --agent hrl:${PROJECT_SOURCE_DIR}/models/high.pt:${PROJECT_SOURCE_DIR}/models/skills.pt
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_mall)
set_tests_properties(cli.shipped_models_reach_mall_goals PROPERTIES PASS_REGULAR_EXPRESSION "success +[1-9][0-9.]* %")
# The longer pair (docs/experiments/2026-12-15-the-longer-pair.md: 80 % of random training-distribution goals, its
# skill family's goal-oriented skill 81 %) reaches goals: at least one in four
# episodes each (all four fail with ~0.2 % chance at those rates).
add_test(NAME cli.shipped_long_skills_reach_goals COMMAND hrlnav eval --scenario training --episodes 4 --seed 1
  --jobs 2 --quiet --agent skill:${PROJECT_SOURCE_DIR}/models/skills_long.pt:goal-oriented
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_long)
set_tests_properties(cli.shipped_long_skills_reach_goals PROPERTIES PASS_REGULAR_EXPRESSION "success +[1-9][0-9.]* %")
add_test(NAME cli.shipped_long_pair_reaches_goals COMMAND hrlnav eval --scenario training --episodes 4 --seed 1
  --jobs 2 --quiet --agent hrl:${PROJECT_SOURCE_DIR}/models/high_long.pt:${PROJECT_SOURCE_DIR}/models/skills_long.pt
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_long_pair)
set_tests_properties(cli.shipped_long_pair_reaches_goals PROPERTIES PASS_REGULAR_EXPRESSION "success +[1-9][0-9.]* %")
# The pair trained on the worlds with doors crosses the paper-scale building along a
# route (docs/experiments/2026-12-16-route-guide-and-wider-maps.md: 97 % of 100 episodes): at least two of four here (at that
# rate one or none with ~0.01 % chance).
add_test(NAME cli.shipped_doors_pair_crosses_building_wide COMMAND hrlnav eval --scenario building-wide --episodes 4
  --seed 1 --jobs 2 --quiet --set route=on
  --agent hrl:${PROJECT_SOURCE_DIR}/models/high_doors.pt:${PROJECT_SOURCE_DIR}/models/skills_doors.pt
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_doors_pair)
set_tests_properties(cli.shipped_doors_pair_crosses_building_wide PROPERTIES
  PASS_REGULAR_EXPRESSION "success +(5[0-9]|[6-9][0-9]|100)[0-9.]* %")
# The high level trained on far goals crosses the built-in corridor along a route
# behind the safety shield (docs/experiments/2026-12-17-a-safety-shield.md: 95 % of 100 episodes, no collision): at
# least two of four here.
add_test(NAME cli.shipped_far_pair_crosses_corridor COMMAND hrlnav eval --scenario corridor --episodes 4
  --seed 1 --jobs 2 --quiet --set route=on --set shield=on
  --agent hrl:${PROJECT_SOURCE_DIR}/models/high_doors_far.pt:${PROJECT_SOURCE_DIR}/models/skills_doors.pt
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_far_pair)
set_tests_properties(cli.shipped_far_pair_crosses_corridor PROPERTIES
  PASS_REGULAR_EXPRESSION "success +(5[0-9]|[6-9][0-9]|100)[0-9.]* %")
# The doors pair behind the deployment stack in the built-in building
# (docs/experiments/2026-12-18-the-back-up-recovery.md: 94 % of 100 episodes with all four layers); at least 4 of
# these 6 must arrive (5 here; 4 without the back-up recovery).
add_test(NAME cli.shipped_doors_pair_crosses_building_behind_the_stack COMMAND hrlnav eval --scenario building
  --episodes 6 --seed 1 --jobs 2 --quiet --deploy full --set shield.noise_margin_factor=0 --set back_up.people_wait_s=0
  --agent hrl:${PROJECT_SOURCE_DIR}/models/high_doors.pt:${PROJECT_SOURCE_DIR}/models/skills_doors.pt
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shipped_doors_pair_stack)
set_tests_properties(cli.shipped_doors_pair_crosses_building_behind_the_stack PROPERTIES
  PASS_REGULAR_EXPRESSION "success +(6[6-9]|[7-9][0-9]|100)[0-9.]* %")
add_test(NAME cli.train_low_bad_config COMMAND hrlnav train low --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_bad.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_bad)
set_tests_properties(cli.train_low_bad_config PROPERTIES PASS_REGULAR_EXPRESSION "train_low_bad.yaml: schedule.updates_per_epoch: must not be negative")
add_test(NAME cli.sim_skill_missing_policy COMMAND hrlnav sim --scenario mall --agent skill:/nonexistent/policy.pt:safe)
set_tests_properties(cli.sim_skill_missing_policy PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/policy.pt: file: does not exist")
add_test(NAME cli.bench_learn_json COMMAND hrlnav bench learn --json --min-time 0.05)
set_tests_properties(cli.bench_learn_json PROPERTIES PASS_REGULAR_EXPRESSION "\"sac_updates_per_s\"")
hrlnav_test(hierarchy SOURCES hierarchy/hierarchy_test.cpp hierarchy/travel_memory_test.cpp DEPS hrlnav::hierarchy)
hrlnav_test(baselines SOURCES baselines/baselines_test.cpp DEPS hrlnav::hierarchy)
hrlnav_torch_pch(test_hierarchy test_baselines)
add_test(NAME cli.train_long_tiny COMMAND hrlnav train long --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_long_tiny.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_long --seed 4)
set_tests_properties(cli.train_long_tiny PROPERTIES FIXTURES_SETUP tiny_long
  PASS_REGULAR_EXPRESSION "done after 2 iterations: 80 environment steps, 2 updates")
add_test(NAME cli.eval_long_tiny COMMAND hrlnav eval --scenario mall --episodes 1 --quiet
  --agent long:${CMAKE_CURRENT_BINARY_DIR}/cli_train_long/policy.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_long)
set_tests_properties(cli.eval_long_tiny PROPERTIES FIXTURES_REQUIRED tiny_long
  PASS_REGULAR_EXPRESSION "1 episodes")
# A skill family is not a LONG policy: the error names the file and the field.
add_test(NAME cli.eval_long_wrong_kind COMMAND hrlnav eval --scenario mall --episodes 1
  --agent long:${PROJECT_SOURCE_DIR}/models/skills.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_long_wrong)
set_tests_properties(cli.eval_long_wrong_kind PROPERTIES PASS_REGULAR_EXPRESSION "models/skills.pt: info.kind")
add_test(NAME cli.train_gring_tiny COMMAND hrlnav train gring --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_gring_tiny.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_gring --seed 4)
set_tests_properties(cli.train_gring_tiny PROPERTIES
  PASS_REGULAR_EXPRESSION "done after 2 iterations: 80 environment steps, 2 updates")
add_test(NAME cli.train_long_bad_config COMMAND hrlnav train long --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_low_tiny.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_long_bad)
set_tests_properties(cli.train_long_bad_config PROPERTIES PASS_REGULAR_EXPRESSION "train_low_tiny.yaml: sac: unknown key")
add_test(NAME cli.train_high_tiny COMMAND hrlnav train high --config ${CMAKE_CURRENT_SOURCE_DIR}/data/train_high_tiny.yaml
  --low ${CMAKE_CURRENT_BINARY_DIR}/cli_train_low/policy.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_train_high --seed 5)
set_tests_properties(cli.train_high_tiny PROPERTIES FIXTURES_REQUIRED tiny_skills FIXTURES_SETUP tiny_hierarchy
  PASS_REGULAR_EXPRESSION "done after 2 epochs: 80 environment steps, 10 updates")
add_test(NAME cli.eval_hrl_agent COMMAND hrlnav eval --scenario corridor --episodes 2 --jobs 2 --seed 1 --quiet
  --agent hrl:${CMAKE_CURRENT_BINARY_DIR}/cli_train_high/policy.pt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_hrl)
set_tests_properties(cli.eval_hrl_agent PROPERTIES FIXTURES_REQUIRED tiny_hierarchy PASS_REGULAR_EXPRESSION "corridor")

add_test(NAME cli.eval_shield COMMAND hrlnav eval --scenario building --agent straight --set shield=on --episodes 2 --jobs 2 --seed 1 --json --quiet)
# "straight" drives into the first wall; behind the shield it never does.
set_tests_properties(cli.eval_shield PROPERTIES PASS_REGULAR_EXPRESSION "\"collision_rate\": {[^}]*\"value\": 0.0.*\"safety_shield\": {")
add_test(NAME cli.eval_shield_bad_margin COMMAND hrlnav eval --scenario building --agent straight --set shield.margin_m=-1 --episodes 1)
set_tests_properties(cli.eval_shield_bad_margin PROPERTIES PASS_REGULAR_EXPRESSION "none with shield.margin_m=-1: shield.margin_m: must be a non-negative")
add_test(NAME cli.eval_back_up_people_wait_too_short COMMAND hrlnav eval --scenario corridor --agent straight
  --set back_up.people_wait_s=1 --episodes 1)
set_tests_properties(cli.eval_back_up_people_wait_too_short PROPERTIES
  PASS_REGULAR_EXPRESSION "back_up.people_wait_s: must be at least stuck_time_s")

# Hostile inputs at the command line: each is refused at once, naming the option or file
# (the whole campaign: scripts/hostile_inputs, docs/RELIABILITY.md).
function(hrlnav_cli_refuses name regex)
  add_test(NAME cli.refuses_${name} COMMAND hrlnav ${ARGN})
  set_tests_properties(cli.refuses_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" TIMEOUT 30)
endfunction()
hrlnav_cli_refuses(render_scenario_and_world "--scenario excludes --world" render --scenario mall --world indoor)
hrlnav_cli_refuses(unknown_as_lava "--unknown-as: lava not in" map info ${CMAKE_CURRENT_SOURCE_DIR}/data/small_map.yaml --unknown-as lava)
hrlnav_cli_refuses(negative_seed "--seed: expected a whole number" eval --seed -1 --episodes 1)
hrlnav_cli_refuses(seed_past_2_64 "--seed: expected a whole number" eval --seed 18446744073709551616 --episodes 1)
hrlnav_cli_refuses(jobs_past_bound "--jobs: .*not in range" eval --jobs 100000 --episodes 4)
hrlnav_cli_refuses(episodes_past_bound "--episodes: .*not in range" eval --episodes 2000000000)
hrlnav_cli_refuses(out_that_is_a_file "--out: .* exists and is not a folder" eval --episodes 1
  --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
hrlnav_cli_refuses(nan_scale "--scale: expected a finite number > 0" render --world indoor --scale nan
  --out ${CMAKE_CURRENT_BINARY_DIR}/never.png)
hrlnav_cli_refuses(scenario_device "/dev/zero: file: is a device" eval --scenario /dev/zero --episodes 1)
hrlnav_cli_refuses(model_device "/dev/zero: file: is a device" eval --agent skill:/dev/zero:safe --episodes 1)
hrlnav_cli_refuses(train_threads_past_bound "--threads: .*not in range" train low --threads 100000
  --out ${CMAKE_CURRENT_BINARY_DIR}/never_trained)
