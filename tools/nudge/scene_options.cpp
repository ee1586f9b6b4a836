#include "tools/nudge/scene_options.h"

#include "core/scene/scene_loader.h"
#include "tools/nudge/repeatable_option.h"

#include <optional>

namespace nudge::cli {

void SceneOptions::AddTo(CLI::App& command) {
  command.add_option("SCENE", scene_file, "Scene file: YAML scene or OMPL.app .cfg problem")
      ->required();
  cli::OneValuePerUse(command.add_option("--active", active,
                                         "Mark a part active with a play (NAME:PLAY, scene units; repeatable; "
                                         "PLAY 0 makes it passive)"),
                      "NAME:PLAY");
  AddSuspectsOption(command, suspects);
}

void AddSuspectsOption(CLI::App& command, std::string& suspects) {
  command.add_option("--suspects", suspects,
                     "Make every part active with this play (all:PLAY, scene units), except the parts "
                     "the scene's suspects.except names; --active then sets single parts")
      ->type_name("all:PLAY");
}

Scene SceneOptions::Load(const StopSignal& stop) const {
  std::vector<ActiveOverride> overrides;
  for (const auto& text : active) overrides.push_back(ParseActiveOverride(text));
  const std::optional<double> all = suspects.empty() ? std::nullopt : std::optional(ParseSuspectsAll(suspects));
  Scene scene = LoadScene(scene_file, stop);
  if (all) ApplySuspectsAll(scene, *all);
  ApplyActiveOverrides(scene, overrides);
  return scene;
}

}  // namespace nudge::cli
