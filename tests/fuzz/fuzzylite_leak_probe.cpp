// Checks the harnesses' leak suppression (lsan.supp) both ways: fuzzylite's
// own leak on a refused file is suppressed, an engine the caller forgets to
// delete is not. Each argument is a fuzzy-system harness input (first byte:
// format, as in fuzzy_system_fuzzer.cpp) given straight to fuzzylite, without
// sptune's text checks, which refuse the regression inputs before fuzzylite
// sees them. With --forget-engine the engines that load are not deleted.
#include <fl/Headers.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  bool forget = false;
  int refused = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--forget-engine") {
      forget = true;
      continue;
    }
    std::ifstream in(arg, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) continue;
    const std::string text = bytes.substr(1);
    try {
      std::unique_ptr<fl::Engine> engine(bytes[0] % 2 ? fl::FisImporter().fromString(text)
                                                      : fl::FllImporter().fromString(text));
      if (forget) (void)engine.release();
    } catch (const std::exception&) {
      ++refused;
    }
  }
  std::cout << refused << " refused by fuzzylite" << std::endl;  // before the leak report at exit
  return 0;
}
