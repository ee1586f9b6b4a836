// Tests of core/scene/scene_loader.cpp: the `--active NAME:PLAY` option, parsed and applied.

#include "core/scene/scene_loader.h"

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

InputError ExpectInputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError was thrown";
  return InputError("", std::nullopt, "", "<no error>");
}

TEST(ParseActiveOverrideTest, ReadsNameAndPlay) {
  const ActiveOverride a = ParseActiveOverride("screw_b:2.5");
  EXPECT_EQ(a.name, "screw_b");
  EXPECT_EQ(a.play, 2.5);

  const ActiveOverride zero = ParseActiveOverride("tab:0");
  EXPECT_EQ(zero.name, "tab");
  EXPECT_EQ(zero.play, 0.0);

  EXPECT_EQ(ParseActiveOverride("tab:1e-3").play, 0.001);
  EXPECT_EQ(ParseActiveOverride("tab:.5").play, 0.5);
}

TEST(ParseActiveOverrideTest, TheLastColonSeparatesThePlay) {
  const ActiveOverride a = ParseActiveOverride("housing:left:3");
  EXPECT_EQ(a.name, "housing:left");
  EXPECT_EQ(a.play, 3.0);
}

TEST(ParseActiveOverrideTest, MalformedValuesNameTheOption) {
  for (const std::string& text : std::vector<std::string>{"tab", ":2", "tab:", ""}) {
    const InputError e = ExpectInputError([&] { ParseActiveOverride(text); });
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(e.line(), std::nullopt);
    EXPECT_EQ(e.key(), "--active");
    EXPECT_EQ(e.message(), "expected NAME:PLAY (for example screw_b:2.5), got \"" + text + "\"");
    EXPECT_EQ(std::string(e.what()),
              "--active: expected NAME:PLAY (for example screw_b:2.5), got \"" + text + "\"");
  }
}

TEST(ParseActiveOverrideTest, BadPlayIsRejected) {
  struct Case {
    std::string text;
    std::string play;
  };
  for (const Case& c : std::vector<Case>{{"tab:-1", "-1"},
                                         {"tab:abc", "abc"},
                                         {"tab:nan", "nan"},
                                         {"tab:inf", "inf"},
                                         {"tab:-inf", "-inf"},
                                         {"tab:1e999", "1e999"},
                                         {"tab:1.5mm", "1.5mm"},
                                         {"tab:1.5 ", "1.5 "}}) {
    const InputError e = ExpectInputError([&] { ParseActiveOverride(c.text); });
    EXPECT_EQ(e.key(), "--active") << c.text;
    EXPECT_EQ(e.message(), "play of \"tab\" must be a finite number >= 0, got \"" + c.play + "\"")
        << c.text;
  }
}

Scene TwoPartScene() {
  Scene scene;
  scene.source_file = "assembly/scene.yaml";
  scene.robot.name = "peg";
  scene.parts.resize(3);
  scene.parts[0].name = "frame";
  scene.parts[1].name = "tab";
  scene.parts[1].play = 1.5;
  scene.parts[2].name = "clip";
  return scene;
}

TEST(ApplyActiveOverridesTest, SetsThePlayOfEachNamedPart) {
  Scene scene = TwoPartScene();
  ApplyActiveOverrides(scene, {{"frame", 0.25}, {"tab", 0.0}});
  EXPECT_EQ(scene.parts[0].play, 0.25);
  EXPECT_TRUE(scene.parts[0].Active());
  EXPECT_EQ(scene.parts[1].play, 0.0);  // 0 makes an active part passive
  EXPECT_FALSE(scene.parts[1].Active());
  EXPECT_EQ(scene.parts[2].play, 0.0);  // untouched
  EXPECT_EQ(scene.ActivePartIndices(), std::vector<std::size_t>{0});
}

TEST(ApplyActiveOverridesTest, LaterOverridesWin) {
  Scene scene = TwoPartScene();
  ApplyActiveOverrides(scene, {ParseActiveOverride("clip:1"), ParseActiveOverride("clip:4")});
  EXPECT_EQ(scene.parts[2].play, 4.0);
}

TEST(ApplyActiveOverridesTest, NoOverridesChangeNothing) {
  Scene scene = TwoPartScene();
  ApplyActiveOverrides(scene, {});
  EXPECT_EQ(scene.parts[1].play, 1.5);
  EXPECT_EQ(scene.ActivePartIndices(), std::vector<std::size_t>{1});
}

TEST(ApplyActiveOverridesTest, UnknownPartNameListsTheParts) {
  Scene scene = TwoPartScene();
  const InputError e = ExpectInputError([&] { ApplyActiveOverrides(scene, {{"tub", 1.0}}); });
  EXPECT_EQ(e.file(), "assembly/scene.yaml");
  EXPECT_EQ(e.line(), std::nullopt);
  EXPECT_EQ(e.key(), "--active");
  EXPECT_EQ(e.message(), "no part named \"tub\" (parts: frame, tab, clip)");
  EXPECT_EQ(std::string(e.what()),
            "assembly/scene.yaml: --active: no part named \"tub\" (parts: frame, tab, clip)");
}

TEST(ApplyActiveOverridesTest, TheRobotIsNotAPart) {
  Scene scene = TwoPartScene();
  const InputError e = ExpectInputError([&] { ApplyActiveOverrides(scene, {{"peg", 1.0}}); });
  EXPECT_EQ(e.message(), "no part named \"peg\" (parts: frame, tab, clip)");
}

}  // namespace
}  // namespace nudge
