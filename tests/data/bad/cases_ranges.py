# Every number has a range (core/scene/input_ranges.h has the table); out of it is exit 2 naming
# the key and line, or the option. Huge but finite numbers used to abort (exit 134) in the
# planner, leaving an empty -o folder. The scene file's own limits (a special file, a size
# cap) need inputs git cannot hold: tests/tools/special_input_test.cpp makes them at run time.
# Exec'd by make_cases.py (case, scene_case, edit, SCENE, CFG, GOOD, ... in scope).

RANGE = "must be at most"  # the start of a scene-size limit's message (input_ranges.h)

# --- the scene file: lengths, a multiple of the scene's size ----------------------------
scene_case("range_goal_1e200", "a goal at 1e200", edit("position: [0, 0, 5]", "position: [0, 0, 1e200]"),
           "{dir}/scene.yaml:11: robot.goal.position[2]: " + RANGE)
scene_case("range_bounds_1e300", "bounds of -1e300 to 1e300",
           edit("  min: [-10, -10, -10]\n  max: [10, 10, 10]", "  min: [-1e300, -10, -10]\n  max: [1e300, 10, 10]"),
           "{dir}/scene.yaml:21: bounds.min[0]: " + RANGE)
scene_case("range_part_position", "a part placed at 1e12 times the scene's size",
           edit("pose: {position: [3, 0, 0]}", "pose: {position: [3, 2e12, 0]}"),
           "{dir}/scene.yaml:15: parts[0].pose.position[1]: " + RANGE)
scene_case("range_play_1e300", "a play of 1e300", edit("play: 0.5", "play: 1e300"),
           "{dir}/scene.yaml:19: parts[1].play: " + RANGE)
scene_case("range_play_underflow", "a play of 1e-400, which used to read as 0 (passive)",
           edit("play: 0.5", "play: 1e-400"),
           '{dir}/scene.yaml:19: parts[1].play: must be 0 or at least 2.2e-308 in magnitude')
scene_case("range_position_denormal", "a coordinate of 1e-310 (a denormal)",
           edit("position: [0, 0, -5]", "position: [1e-310, 0, -5]"),
           "{dir}/scene.yaml:8: robot.start.position[0]: must be 0 or at least 2.2e-308")

# --- the scene file: scale, angles ----------------------------------------------------
scene_case("range_scale_1e300", "a robot scale of 1e300", edit("  name: peg\n", "  name: peg\n  scale: 1e300\n"),
           "{dir}/scene.yaml:6: robot.scale: must be a non-zero number or a list [sx, sy, sz] of non-zero "
           'numbers, from 1e-06 to 1e+06 in magnitude, got "1e300"')
scene_case("range_scale_tiny", "a part scale of 1e-9 (beyond any unit conversion)",
           edit("    pose: {position: [3, 0, 0]}", "    pose: {position: [3, 0, 0]}\n    scale: [1, 1e-9, 1]"),
           "{dir}/scene.yaml:16: parts[0].scale[1]: must be a non-zero number from 1e-06 to 1e+06 in magnitude")
case("range_scaled_mesh_coordinates", "a mesh of 1e12 scaled by 1e6: coordinates of 1e18",
     {"scene.yaml": edit("  mesh: ../_meshes/box.obj\n  start:", "  mesh: huge.obj\n  scale: 1e6\n  start:"),
      "huge.obj": box_obj(1e12)}, scene_runs(),
     "{dir}/scene.yaml:7: robot.scale: scaled by [1e+06, 1e+06, 1e+06], {dir}/huge.obj has a coordinate of "
     "1e+18: mesh coordinates must be at most 1e+15 in magnitude")
case("range_mesh_coordinates_1e20", "a mesh with coordinates of 1e20",
     {"scene.yaml": edit("mesh: ../_meshes/box.stl", "mesh: far.obj"), "far.obj": box_obj(1e20)},
     scene_runs(), "{dir}/scene.yaml:14: parts[0].mesh: {dir}/far.obj has a coordinate of 1e+20")
scene_case("range_rpy_1e300", "a roll of 1e300 degrees",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {rpy_deg: [0, 0, 1e300]}"),
           "{dir}/scene.yaml:9: robot.start.rotation.rpy_deg[2]: must be a number of degrees, at most 1e+06 in "
           "magnitude")
scene_case("range_angle_deg_1e300", "an axis_angle of 1e300 degrees",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {axis_angle: {axis: [0, 0, 1], angle_deg: -1e300}}"),
           "{dir}/scene.yaml:9: robot.start.rotation.axis_angle.angle_deg: must be a number of degrees")

# --- the scene file: planner settings -------------------------------------------------
def planner_case(name, what, line, message):
    scene_case(name, what, edit("  seed: 1", "  seed: 1\n  " + line),
               "{dir}/scene.yaml:26: planner." + line.split(":")[0] + ": " + message)


planner_case("range_obstacle_weight_1e300", "planner.obstacle_weight: 1e300", "obstacle_weight: 1e300",
             'must be a number from 1e-12 to 1e+12, got "1e300"')
planner_case("range_obstacle_weight_tiny", "planner.obstacle_weight: 1e-300", "obstacle_weight: 1e-300",
             "must be a number from 1e-12 to 1e+12")
planner_case("range_threads_100000", "planner.threads: 100000 (std::system_error before)", "threads: 100000",
             'must be an integer >= 1, at most 256, got "100000"')
planner_case("range_threads_2e9", "planner.threads: 2000000000 (bad_alloc before)", "threads: 2000000000",
             "must be an integer >= 1, at most 256")
planner_case("range_resolution_1e300", "planner.resolution: 1e300", "resolution: 1e300",
             "must be a positive number, at most 1e+30")
planner_case("range_range_1e300", "planner.range: 1e300", "range: 1e300", "must be a positive number, at most 1e+30")
planner_case("range_max_iterations_2_64", "planner.max_iterations: 2^64", "max_iterations: 18446744073709551616",
             "must be an integer >= 1, at most 18446744073709551615 (2^64 - 1)")
planner_case("range_max_nodes_2_64", "planner.max_nodes: 2^64", "max_nodes: 18446744073709551616",
             "must be an integer >= 1, at most 18446744073709551615 (2^64 - 1)")
scene_case("range_seed_2_64", "planner.seed: 2^64", edit("seed: 1", "seed: 18446744073709551616"),
           "{dir}/scene.yaml:25: planner.seed: must be a non-negative integer, at most 18446744073709551615 (2^64 - 1)")
scene_case("range_time_limit_1e300", "planner.time_limit_s: 1e300", edit("time_limit_s: 1", "time_limit_s: 1e300"),
           "{dir}/scene.yaml:24: planner.time_limit_s: must be a positive number of seconds, at most 1e+09")

# --- the scene file: what yaml-cpp cannot read, in words ---------------------------------
# 100,000 levels of [ (the parser recursed until the stack overflowed): refused on line 3.
scene_case("yaml_nested_100000_deep", "YAML lists nested 100,000 deep",
           "format: 1\nunits: mm\nrobot: " + "[" * 100000 + "]" * 100000 + "\n",
           "{dir}/scene.yaml:3: lists and maps are nested more than 100 levels deep here")
scene_case("yaml_nested_block_sequences", "YAML block lists nested 1,000 deep (- - - ...)",
           "format: 1\nunits: mm\nparts:\n" + "- " * 1000 + "x\n",
           "{dir}/scene.yaml:4: lists and maps are nested more than 100 levels deep here")
# CR-only line ends (old Mac files) are line breaks: read, with the lines counted right.
scene_case("cr_line_ends_play_negative", "CR-only line ends and a negative play on line 19",
           edit("play: 0.5", "play: -2").replace("\n", "\r"),
           '{dir}/scene.yaml:19: parts[1].play: must be a non-negative number, got "-2"')

# --- OMPL.app .cfg --------------------------------------------------------------------
cfg_case("cfg_range_start_z", "start.z = -5e300", cfg_edit("start.z = -5", "start.z = -5e300"),
         "{dir}/problem.cfg:7: start.z: " + RANGE)
cfg_case("cfg_range_volume", "volume.max.y = 1e300", cfg_edit("volume.max.y = 10", "volume.max.y = 1e300"),
         "{dir}/problem.cfg:23: volume.max.y: " + RANGE)
cfg_case("cfg_range_theta", "start.theta = 1e300 radians",
         cfg_edit("start.theta = 0", "start.theta = 1e300"),
         "{dir}/problem.cfg:8: start.theta: must be an angle of at most 20000 radians in magnitude")
cfg_case("cfg_range_underflow", "goal.x = 1e-400", cfg_edit("goal.x = 0", "goal.x = 1e-400"),
         "{dir}/problem.cfg:12: goal.x: expected a number 0 or at least 2.2e-308 in magnitude")
cfg_case("cfg_cr_line_ends_bad_number", "CR-only line ends and a bad number on line 6",
         cfg_edit("start.y = 0", "start.y = zero").replace("\n", "\r"), "{dir}/problem.cfg:6: start.y:")

# --- the command line -----------------------------------------------------------------
def plan_flag_case(name, what, flag, message):
    case(name, what, {}, ["plan %s -o {out} %s" % (GOOD, flag)], message)


plan_flag_case("cli_obstacle_weight_1e160", "--obstacle-weight 1e160 (aborted before)",
               "--obstacle-weight 1e160", '--obstacle-weight: expected a number from 1e-12 to 1e+12, got "1e160"')
plan_flag_case("cli_seed_2_64", "--seed 2^64", "--seed 18446744073709551616",
               '"18446744073709551616" is out of range: expected a whole number from 0 to 18446744073709551615 (2^64 - 1)')
plan_flag_case("cli_threads_100000", "--threads 100000", "--threads 100000",
               '--threads: "100000" is out of range: expected a whole number from 1 to 256')
plan_flag_case("cli_time_limit_1e300", "--time-limit 1e300", "--time-limit 1e300",
               "--time-limit: expected a number of seconds from 0 to 1e+09")
plan_flag_case("cli_range_1e300", "--range 1e300", "--range 1e300", "--range: expected a number > 0 and at most 1e+30")
plan_flag_case("cli_resolution_underflow", "--resolution 1e-400", "--resolution 1e-400",
               "--resolution: expected a number > 0 and at most 1e+30, got \"1e-400\": a number must be 0 or at "
               "least 2.2e-308")
plan_flag_case("cli_goal_bias_underflow", "--goal-bias 1e-400", "--goal-bias 1e-400",
               "--goal-bias: expected a probability from 0 to 1, got \"1e-400\": a number must be 0 or at least")
plan_flag_case("cli_max_iterations_2_64", "--max-iterations 2^64", "--max-iterations 18446744073709551616",
               "--max-iterations: \"18446744073709551616\" is out of range")
case("cli_active_play_1e300", "--active with a play of 1e300", {},
     ["check %s --active tab:1e300" % GOOD, "plan %s -o {out} --active tab:1e300" % GOOD],
     '--active: play of "tab" must be at most')
case("cli_active_play_underflow", "--active with a play of 1e-400", {},
     ["check %s --active tab:1e-400" % GOOD, "plan %s -o {out} --active tab:1e-400" % GOOD],
     '--active: play of "tab" must be 0 or at least 2.2e-308 in magnitude')
case("cli_scene_is_a_folder", "a folder as the scene file", {},
     ["check {dir}", "plan {dir} -o {out}"], "{dir}: cannot read scene file: it is a folder, not a regular file")
