// nudge: finds why a part of an assembly cannot be mounted or removed, by letting suspect
// parts (active obstacles) get out of the way within a play, and reporting which had to
// move, where and by how much.

#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "collision/bullet_self_check.h"
#include "tools/nudge/check_command.h"
#include "tools/nudge/cli_help.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/export_command.h"
#include "tools/nudge/import_command.h"
#include "tools/nudge/min_play_command.h"
#include "tools/nudge/plan_command.h"
#include "tools/nudge/render_command.h"
#include "tools/nudge/study_command.h"

int main(int argc, char** argv) {
  using namespace nudge::cli;
  CLI::App app{
      "nudge: design-error analysis for assembly paths. Mark suspect parts active with a "
      "play; nudge finds a path in which they get out of the way and reports which parts "
      "had to move, in which direction and by how much.",
      "nudge"};
  app.formatter(std::make_shared<HelpFormatter>());  // before the commands: they copy it
  app.set_version_flag("--version", std::string("nudge ") + NUDGE_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 not solved, 2 bad input, 3 invalid start or goal, "
      "4 broken installation, 130 interrupted.\nRun 'nudge COMMAND --help' for a command's "
      "options.");

  CheckCommand check;
  check.Register(app);
  PlanCommand plan;
  plan.Register(app);
  RenderCommand render;
  render.Register(app);
  StudyCommand study;
  study.Register(app);
  MinPlayCommand min_play;
  min_play.Register(app);
  ExportCommand export_command;
  export_command.Register(app);
  ImportCommand import_command;
  import_command.Register(app);

  // CLI11 reports a mistyped command as "A subcommand is required"; name the word instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
      found = found || command->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + command->get_name();
    }
    if (!found) {
      std::cerr << "nudge: unknown command \"" << argv[1] << "\" (commands: " << known
                << ")\nRun 'nudge --help' for usage.\n";
      return kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Said by the command the line is for ("nudge plan: ..."), with the nearest option to
    // each unknown one, pointing to that command's help.
    const CLI::App* command = nullptr;
    for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; }))
      if (argc > 1 && c->get_name() == argv[1]) command = c;
    const std::string who = command != nullptr ? "nudge " + command->get_name() : "nudge";
    // An unknown option is said once, as such, with the nearest known one: not also in
    // CLI11's words ("The following arguments were not expected: 3 --timelimit", the
    // option's value first).
    const std::vector<std::string> unknown =
        command != nullptr ? UnknownOptions(*command, argc, argv) : std::vector<std::string>{};
    if (unknown.empty() || dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) std::cerr << who << ": " << e.what() << "\n";
    for (const std::string& option : unknown) {
      const std::string near = NearestOption(option, LongOptionNames(*command));
      std::cerr << who << ": unknown option " << option << (near.empty() ? "" : ": did you mean " + near + "?") << "\n";
    }
    std::cerr << "Run '" << who << " --help' for usage.\n";
    return kExitBadInput;
  }

  if (const std::string problem = nudge::collision::BulletBuildProblem(); !problem.empty()) {
    std::cerr << "nudge: broken installation: " << problem << "\n";
    return kExitInternal;
  }

  // A command reports bad input itself; what escapes it is a fault of nudge or of its
  // installation (e.g. its OpenCASCADE module missing): said, with exit code 4, never an abort.
  try {
    if (check.Chosen()) return check.Run();
    if (plan.Chosen()) return plan.Run();
    if (render.Chosen()) return render.Run();
    if (study.Chosen()) return study.Run();
    if (import_command.Chosen()) return import_command.Run();
    if (min_play.Chosen()) return min_play.Run();
    if (export_command.Chosen()) return export_command.Run();
  } catch (const std::exception& e) {
    std::cerr << "nudge " << argv[1] << ": " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitBadInput;
}
