# Resolutions too fine for the scene (issue 18, point 1; core/analysis/motion_limits.h): every
# motion of the scene must be checkable at kMaxMotionPoses poses or fewer at the 10x finer
# re-verification, so each of these is refused before anything is planned or written,
# naming what set the resolution. The base scene's longest motion is 40.1 mm (the bounds'
# diagonal 34.6 + pi x the peg's radius 1.73), so its finest resolution is 4.01e-06 mm.
# (Exec'd by make_cases.py with its names in scope.)

_FINEST = "the finest resolution for this scene is 4.01e-06 mm"


def _line_of(text, line):
    return text.split("\n").index(line) + 1


def _runs_with(extra):
    return [("plan {dir}/scene.yaml -o {out} " + extra).strip(),
            ("min-play {dir}/scene.yaml -o {out} " + extra).strip()]


case("motion_resolution_option_too_fine", "--resolution 1e-9: a motion would need 4e11 poses",
     {"scene.yaml": SCENE}, _runs_with("--resolution 1e-9"),
     ["--resolution: 1e-09 mm is too fine for this scene", _FINEST])
case("motion_resolution_option_far_too_fine", "--resolution 1e-300: a ratio past every integer type",
     {"scene.yaml": SCENE}, _runs_with("--resolution 1e-300"),
     ["--resolution: 1e-300 mm is too fine for this scene", _FINEST])
case("motion_resolution_study_too_fine", "study --resolution 1e-12",
     {"scene.yaml": SCENE},
     ["study {dir}/scene.yaml --plays 0.5 --runs 1 --time-limit 1 -o {out} --resolution 1e-12"],
     ["--resolution: 1e-12 mm is too fine for this scene", _FINEST], requires="study")

_key = edit("  seed: 1\n", "  seed: 1\n  resolution: 1e-9\n")
case("motion_resolution_key_too_fine", "planner.resolution: 1e-9 in the scene",
     {"scene.yaml": _key}, scene_runs() + _runs_with("")[1:],
     ["{dir}/scene.yaml:%d: planner.resolution: 1e-09 mm is too fine" % _line_of(_key, "  resolution: 1e-9"),
      _FINEST])

_play = edit("    play: 0.5\n", "    play: 1e-12\n")
case("motion_play_too_fine", "an active part's play of 1e-12: the default resolution play / 10",
     {"scene.yaml": _play}, scene_runs() + _runs_with("")[1:],
     ['{dir}/scene.yaml:%d: parts[1].play: the default resolution, play / 10 of part "tab"'
      % _line_of(_play, "    play: 1e-12"), _FINEST])

case("motion_active_play_too_fine", "--active tab:1e-12: the default resolution play / 10",
     {"scene.yaml": SCENE},
     ["check {dir}/scene.yaml --active tab:1e-12"] + _runs_with("--active tab:1e-12"),
     ['--active: the default resolution, play / 10 of part "tab"', _FINEST])

case("motion_study_play_too_fine", "study --plays 1e-12: the level's default resolution play / 10",
     {"scene.yaml": SCENE}, ["study {dir}/scene.yaml --plays 1e-12 --runs 1 --time-limit 1 -o {out}"],
     ['--plays: the default resolution, play / 10 of part "tab"', "is too fine for this scene"],
     requires="study")

# The peg scaled to 1e-6, the smallest scale accepted: its radius sets the default
# resolution R / 100 = 1.7e-8 mm. The longest motion is then the diagonal alone.
_scale = edit("  mesh: ../_meshes/box.obj\n  start:", "  mesh: ../_meshes/box.obj\n  scale: 1e-6\n  start:")
case("motion_robot_scale_too_fine", "the robot scaled by 1e-6 (the smallest scale accepted): the default resolution R / 100",
     {"scene.yaml": _scale}, scene_runs() + _runs_with("")[1:],
     ["{dir}/scene.yaml:%d: robot.scale: the default resolution, the robot's bounding radius"
      % _line_of(_scale, "  scale: 1e-6"), "the finest resolution for this scene is 3.47e-06 mm"])
# The issue's own case, the robot scaled by 1e-7: below the scale range (core/scene/input_ranges.h),
# refused by the reader before any resolution is worked out.
_scale7 = edit("  mesh: ../_meshes/box.obj\n  start:", "  mesh: ../_meshes/box.obj\n  scale: 1e-7\n  start:")
case("motion_robot_scale_1e_minus_7", "the robot scaled by 1e-7: below the scale range",
     {"scene.yaml": _scale7}, scene_runs(),
     "{dir}/scene.yaml:%d: robot.scale: must be a non-zero number" % _line_of(_scale7, "  scale: 1e-7"))
