#include "tools/nudge/scene_options.h"

#include "core/scene/scene_loader.h"

namespace nudge::cli {

void SceneOptions::AddTo(CLI::App& command) {
  command.add_option("SCENE", scene_file, "Scene file: YAML scene or OMPL.app .cfg problem")
      ->required();
  command.add_option("--active", active,
                     "Mark a part active with a play (NAME:PLAY, scene units; repeatable; "
                     "PLAY 0 makes it passive)")
      ->type_name("NAME:PLAY")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
}

Scene SceneOptions::Load(const StopSignal& stop) const {
  std::vector<ActiveOverride> overrides;
  for (const auto& text : active) overrides.push_back(ParseActiveOverride(text));
  Scene scene = LoadScene(scene_file, stop);
  ApplyActiveOverrides(scene, overrides);
  return scene;
}

}  // namespace nudge::cli
