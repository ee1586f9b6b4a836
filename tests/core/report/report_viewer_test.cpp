// The report page's 3D viewer: the glb as base64 in path-glb.js, the three.js files copied
// beside the page, and the section that loads them in order.

#include "core/report/report_viewer.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/core/file_text.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

TEST(ReportViewer, GlbScriptIsBase64) {
  // RFC 4648's test vectors, and every byte value.
  EXPECT_NE(ViewerGlbScript("").find("window.nudgePathGlb = '';"), std::string::npos);
  EXPECT_NE(ViewerGlbScript("f").find("= 'Zg==';"), std::string::npos);
  EXPECT_NE(ViewerGlbScript("fo").find("= 'Zm8=';"), std::string::npos);
  EXPECT_NE(ViewerGlbScript("foobar").find("= 'Zm9vYmFy';"), std::string::npos);
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  const std::string script = ViewerGlbScript(all);
  EXPECT_NE(script.find("= 'AAECAwQFBgcICQoLDA0ODxAREhMUFRYXGBkaGxwdHh8g"), std::string::npos);
  EXPECT_NE(script.find("+fr7/P3+/w==';"), std::string::npos);
}

TEST(ReportViewer, FilesBesideThePageAndTheSectionLoadsThem) {
  const std::vector<std::string> names = ViewerFileNames();
  EXPECT_EQ(names, (std::vector<std::string>{"path-glb.js", "three.min.js", "three-GLTFLoader.js",
                                             "three-OrbitControls.js"}));
  const std::string section = ViewerSection("");
  std::size_t at = 0;
  for (const char* script : {"three.min.js", "three-GLTFLoader.js", "three-OrbitControls.js", "path-glb.js"}) {
    const std::size_t found = section.find("<script src=\"" + std::string(script) + "\">");
    ASSERT_NE(found, std::string::npos) << script;
    EXPECT_GT(found, at) << script << " in order";
    at = found;
  }
  for (const char* control : {"id=\"nudge-play\"", "id=\"nudge-time\"", "id=\"nudge-viewer-parts\"", "OrbitControls"})
    EXPECT_NE(section.find(control), std::string::npos) << control;
  const std::string none = ViewerSection("three.js not found in /nowhere");
  EXPECT_NE(none.find("No 3D view here: three.js not found in /nowhere"), std::string::npos);
  EXPECT_NE(none.find("href=\"path.glb\""), std::string::npos);
  EXPECT_EQ(none.find("<script"), std::string::npos);
}

TEST(ReportViewer, WritesTheScriptsWhenThreeJsIsThere) {
  const std::string why = ViewerUnavailableReason();
  if (!why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fs::temp_directory_path() / ("nudge_report_viewer_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<fs::path> announced;
  const std::vector<fs::path> files =
      WriteViewerFiles(dir, "glTF", [&](const fs::path& f) { announced.push_back(f); });
  EXPECT_EQ(files, announced);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_NE(test::ReadFileText(dir / "path-glb.js").find("= 'Z2xURg==';"), std::string::npos);
  EXPECT_NE(test::ReadFileText(dir / "three-GLTFLoader.js").find("GLTFLoader"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "three.min.js"), 100000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge
