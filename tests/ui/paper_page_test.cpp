// `slalom-bench paper --small` (tests/bench/bench_paper.cpp) writes the page that reproduces the paper:
// every section, every image it links, and every image with real content.
#include "../support/run_command.hpp"

#include <QImage>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// Distinct colours, and the share of pixels that differ from the most common one (the background).
struct ImageContent {
  std::size_t colours = 0;
  double non_background = 0.0;
};

ImageContent content(const QImage& image) {
  std::map<QRgb, std::size_t> histogram;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ++histogram[image.pixel(x, y)];
  std::size_t background = 0;
  for (const auto& [rgb, n] : histogram) background = std::max(background, n);
  const double pixels = static_cast<double>(image.width()) * image.height();
  return {histogram.size(), 1.0 - static_cast<double>(background) / pixels};
}

TEST(PaperPage, SmallSettingWritesEverySectionAndNonBlankImages) {
  const fs::path dir = fs::temp_directory_path() / ("slalom_paper_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // DISPLAY removed: the page is made headless (EGL for the 3D views, Qt's offscreen platform for text).
  const auto r = slalom::test::run_command("env -u DISPLAY " + std::string(SLALOM_BENCH) + " paper --small --out " +
                                           dir.string() + " --images img");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream md(dir / "paper.md");
  ASSERT_TRUE(md) << "no paper.md";
  std::stringstream text;
  text << md.rdbuf();
  const std::string page = text.str();
  for (const char* heading : {"## Table I", "## Fig. 7", "## Fig. 8", "## Fig. 9", "## Fig. 10"})
    EXPECT_NE(page.find(heading), std::string::npos) << heading;
  for (const char* row : {"| Euclidean |", "| h* (9x9x9) |", "| obstacle-aware (9x9x9) |", "| h1 |", "| h2 |",
                          "| local_detour |"})
    EXPECT_NE(page.find(row), std::string::npos) << row;

  const std::regex link(R"(!\[[^\]]*\]\(([^)]+)\))");
  std::set<std::string> images;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), link); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1].str());
  EXPECT_EQ(images, (std::set<std::string>{"img/fig7.png", "img/fig8.png", "img/fig9-trees.png",
                                           "img/fig9-histogram.png", "img/fig10-iso.png", "img/fig10-top.png"}));
  for (const std::string& name : images) {
    const QImage image(QString::fromStdString((dir / name).string()));
    ASSERT_FALSE(image.isNull()) << name << " is missing or not a PNG";
    EXPECT_LE(image.width(), 1000) << name;
    EXPECT_LE(image.height(), 1000) << name;
    const ImageContent c = content(image);
    // A cleared frame has one colour; a render or a chart has its lines, text and shading.
    EXPECT_GT(c.colours, 40u) << name;
    EXPECT_GT(c.non_background, 0.02) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
