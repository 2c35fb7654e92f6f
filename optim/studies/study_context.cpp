#include "optim/studies/study.hpp"

#include "lib/config/atomic_file.hpp"

namespace sptune {

void StudyContext::say(const std::string& line) const {
  if (progress) progress(line);
}

void StudyContext::write(StudyResult& result, const std::string& name, const std::string& contents) const {
  const std::filesystem::path path = dir / name;
  std::filesystem::create_directories(path.parent_path());  // a study may group its files in sub-folders
  write_file_atomically(path, contents);
  result.files.push_back(name);
}

void StudyContext::render(StudyResult& result, const std::string& name, const std::string& script) const {
  if (plot && plot(script, name)) result.files.push_back(name);
}

}  // namespace sptune
