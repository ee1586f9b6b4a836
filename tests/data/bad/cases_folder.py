# The -o folder (core/report/output_folder.h, core/report/report_folder.h): exec'd by make_cases.py.
# The output folders are in the case folder ({dir}/out), since what is wrong is in them;
# every run is refused before it writes anything there. A second run into a folder that
# a run holds needs two processes: tests/tools/output_folder_test.cpp.
_MIN_PLAY = "min-play %s --max-iterations 100 -o {dir}/out" % GOOD
_STUDY = "study %s --plays 1 --runs 1 --max-iterations 100 --time-limit 0 -o {dir}/out" % GOOD

case("cli_output_dangling_symlink", "-o naming a symbolic link to a folder that does not exist",
     {"out": Symlink("gone")},
     ["plan %s -o {dir}/out" % GOOD, _MIN_PLAY, _STUDY],
     "--output: {dir}/out is a symbolic link to gone, which does not exist: create that folder, or "
     "remove the link")
case("cli_output_below_dangling_symlink", "-o naming a folder below a symbolic link to nothing",
     {"out": Symlink("gone")},
     ["plan %s -o {dir}/out/run1" % GOOD],
     "--output: {dir}/out is a symbolic link to gone, which does not exist")
case("cli_output_users_report_html", "-o a folder holding the user's own report.html (not nudge's)",
     {"out/report.html": "<p>my own notes on this assembly</p>\n"},
     ["plan %s -o {dir}/out" % GOOD, _MIN_PLAY],
     "--output: {dir}/out/report.html exists and nudge did not write it (it is not in "
     "{dir}/out/.nudge-files): move it away, or choose another folder")
case("cli_output_users_picture", "-o an earlier report folder holding a picture nudge did not write",
     {"out/.nudge-files": "# The files nudge's last run wrote into this folder; the next run "
                          "replaces or removes them (and only them).\npath.csv\nreport.json\n",
      "out/report.json": "{}\n", "out/path.csv": "index,x,y,z,qw,qx,qy,qz\n",
      "out/closeup-tab.png": "the user's photo of the tab\n"},
     ["plan %s -o {dir}/out --seed 1 --max-iterations 100" % GOOD],
     "--output: {dir}/out/closeup-tab.png exists and nudge did not write it")
