// write_file_atomically: a file appears whole or not at all; a rename that
// fails (the target is a folder that is not empty) and a write that fails
// (the folder is gone) are errors naming the file, and leave no temporary.
#include "lib/config/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"

namespace sptune {
namespace {

std::filesystem::path fresh_dir(const std::string& tag) {
  auto d = std::filesystem::temp_directory_path() / ("sptune-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_only(const std::filesystem::path& dir, const std::vector<std::string>& names) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(dir)) found.push_back(e.path().filename().string());
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, names);
}

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  const auto dir = fresh_dir("atomic");
  write_file_atomically(dir / "a.json", "{\"x\": 1}\n");
  write_file_atomically(dir / "a.json", "{\"x\": 2}\n");
  EXPECT_EQ(slurp(dir / "a.json"), "{\"x\": 2}\n");
  expect_only(dir, {"a.json"});
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFailedRenameIsAnErrorNamingTheFileAndLeavesNoTemporary) {
  const auto dir = fresh_dir("atomic-rename");
  std::filesystem::create_directories(dir / "taken" / "inside");  // a non-empty folder under the file's name
  try {
    write_file_atomically(dir / "taken", "text");
    FAIL() << "replacing a folder with a file succeeded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "taken").string()), std::string::npos) << what;
    EXPECT_NE(what.find("cannot replace"), std::string::npos) << what;
  }
  expect_only(dir, {"taken"});
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken" / "inside"));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFolderThatIsGoneIsAnErrorNamingTheFile) {
  const auto dir = fresh_dir("atomic-gone");
  const auto target = dir / "missing" / "a.json";
  try {
    write_file_atomically(target, "text");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  expect_only(dir, {});
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune
