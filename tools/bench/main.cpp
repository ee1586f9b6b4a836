// nudge-bench: benchmarks of nudge's parts, one subcommand each: `collision`, `plan` (the
// paper's ablation), `render`, `ompl` (nudge vs OMPL RRTConnect), `study`, `analysis`, `decoys`,
// `load` (peak memory of loading a million-triangle part), `suspects` (every part a suspect) and
// `gearbox-step`, the generator of the bundled STEP assembly (models/gearbox).

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "collision/bullet_self_check.h"
#include "tools/bench/analysis_benchmark.h"
#include "tools/bench/decoy_benchmark.h"
#include "tools/bench/gearbox_model.h"
#include "tools/bench/collision_command.h"
#include "tools/bench/load_benchmark.h"
#include "tools/bench/ompl_benchmark.h"
#include "tools/bench/plan_benchmark.h"
#include "tools/bench/render_benchmark.h"
#include "tools/bench/study_benchmark.h"
#include "tools/bench/suspects_benchmark.h"

int main(int argc, char** argv) {
  CLI::App app{"nudge-bench: benchmarks of nudge's collision layer, planners and reports", "nudge-bench"};
  app.set_version_flag("--version", std::string("nudge-bench ") + NUDGE_VERSION);
  app.require_subcommand(1);

  nudge::bench::CollisionCommand collision;
  collision.Register(app);
  nudge::bench::PlanCommand plan;
  plan.Register(app);
  nudge::bench::RenderCommand render;
  render.Register(app);
  nudge::bench::StudyBenchCommand study;
  study.Register(app);
  nudge::bench::OmplCommand ompl;
  ompl.Register(app);

  nudge::bench::AnalysisCommand analysis;
  analysis.Register(app);
  nudge::bench::DecoyCommand decoys;
  decoys.Register(app);
  nudge::bench::LoadCommand load;
  load.Register(app);
  nudge::bench::SuspectsCommand suspects;
  suspects.Register(app);
  nudge::bench::GearboxStepCommand gearbox;
  gearbox.Register(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (const std::string problem = nudge::collision::BulletBuildProblem(); !problem.empty()) {
    std::cerr << "nudge-bench: broken installation: " << problem << "\n";
    return 4;
  }
  if (collision.Chosen()) return collision.Run();
  if (plan.Chosen()) return plan.Run();
  if (render.Chosen()) return render.Run();
  if (study.Chosen()) return study.Run();
  if (ompl.Chosen()) return ompl.Run();
  if (analysis.Chosen()) return analysis.Run();
  if (decoys.Chosen()) return decoys.Run();
  if (load.Chosen()) return load.Run();
  if (suspects.Chosen()) return suspects.Run();
  if (gearbox.Chosen()) return gearbox.Run();
  return 2;
}
