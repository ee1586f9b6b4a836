#include "core/scene/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "core/util/input_error.h"
#include "core/scene/input_ranges.h"
#include "core/util/isolated_call.h"
#include "core/scene/ompl_cfg.h"
#include "core/scene/scene_file.h"

namespace nudge {

ActiveOverride ParseActiveOverride(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw InputError("", std::nullopt, "--active",
                     "expected NAME:PLAY (for example screw_b:2.5), got \"" + text + "\"");
  ActiveOverride out;
  out.name = text.substr(0, colon);
  const std::string number = text.substr(colon + 1);
  // Plain decimal or scientific notation only (no '+', spaces, hex or "inf").
  const ranges::NumberText read = ranges::ParseNumberText(number, out.play);
  if (read == ranges::NumberText::kNotANumber || read == ranges::NumberText::kNotFinite || out.play < 0.0)
    throw InputError("", std::nullopt, "--active",
                     "play of \"" + out.name + "\" must be a finite number >= 0, got \"" +
                         number + "\"");
  if (read == ranges::NumberText::kUnderflow)
    throw InputError("", std::nullopt, "--active",
                     "play of \"" + out.name + "\" must be " + ranges::UnderflowText() + ", got \"" +
                         number + "\"");
  out.play = std::abs(out.play);  // "-0" is 0
  return out;
}

void ApplyActiveOverrides(Scene& scene, const std::vector<ActiveOverride>& overrides) {
  for (const auto& o : overrides) {
    const int index = scene.FindPart(o.name);
    if (index < 0) {
      std::string names;
      for (const auto& part : scene.parts) names += (names.empty() ? "" : ", ") + part.name;
      throw InputError(scene.source_file.string(), std::nullopt, "--active",
                       "no part named \"" + o.name + "\" (parts: " + names + ")");
    }
    if (!(o.play <= ranges::MaxSceneLength(scene)))
      throw InputError(scene.source_file.string(), std::nullopt, "--active",
                       "play of \"" + o.name + "\" must be " + ranges::SceneLengthLimitText(scene) +
                           ", got " + ranges::FormatNumber(o.play));
    scene.parts[static_cast<std::size_t>(index)].play = o.play;
    scene.origins["parts[" + std::to_string(index) + "].play"] = {"--active", std::nullopt};
  }
}

double ParseSuspectsAll(const std::string& text) {
  const std::string prefix = "all:";
  double play = 0.0;
  const std::string number = text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : std::string();
  const ranges::NumberText read =
      number.empty() ? ranges::NumberText::kNotANumber : ranges::ParseNumberText(number, play);
  if (read != ranges::NumberText::kNumber || !(play > 0.0))
    throw InputError("", std::nullopt, "--suspects",
                     "expected all:PLAY with PLAY a number > 0 (for example all:2), got \"" + text + "\"");
  return play;
}

void ApplySuspectsAll(Scene& scene, double play) {
  if (!(play <= ranges::MaxSceneLength(scene)))
    throw InputError(scene.source_file.string(), std::nullopt, "--suspects",
                     "the play must be " + ranges::SceneLengthLimitText(scene) + ", got " + ranges::FormatNumber(play));
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    Part& part = scene.parts[i];
    if (std::find(scene.suspects_except.begin(), scene.suspects_except.end(), part.name) !=
        scene.suspects_except.end())
      continue;
    part.play = play;
    scene.origins["parts[" + std::to_string(i) + "].play"] = {"--suspects", std::nullopt};
  }
}

Scene LoadScene(const std::filesystem::path& file, const StopSignal& stop) {
  const IsolationStop isolation_stop(stop);
  std::string extension = file.extension().string();
  for (char& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (extension == ".cfg") return LoadOmplCfg(file);
  return LoadSceneFile(file);
}

}  // namespace nudge
