// ga/ knows nothing of platforms: no file in it includes lib/ or optim/, and
// headers stay small (STYLE.md: one idea per file, well under 200 lines).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(GaArchitecture, GaIncludesNothingFromLibOrOptim) {
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(SPTUNE_GA_SOURCE_DIR)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp" && ext != ".txt") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      EXPECT_EQ(line.find("#include \"lib/"), std::string::npos) << entry.path() << ": " << line;
      EXPECT_EQ(line.find("#include \"optim/"), std::string::npos) << entry.path() << ": " << line;
      if (line.find("target_link_libraries") != std::string::npos) {
        EXPECT_EQ(line.find("sptune_core"), std::string::npos) << entry.path() << ": " << line;
        EXPECT_EQ(line.find("sptune_optim"), std::string::npos) << entry.path() << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 20);
}

TEST(GaArchitecture, HeadersStayWellUnder200Lines) {
  for (const auto& entry : fs::recursive_directory_iterator(SPTUNE_GA_SOURCE_DIR)) {
    if (entry.path().extension() != ".hpp") continue;
    std::ifstream in(entry.path());
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    EXPECT_LT(lines, 150) << entry.path();
  }
}

}  // namespace
