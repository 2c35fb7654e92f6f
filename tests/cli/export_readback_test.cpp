// What `sptune export` writes, read back: for every committed design, the
// JSON export's numbers are the gains file's, and the C++ header, compiled
// into a program that prints its constants, gives the same numbers bit for
// bit (%.17g round-trips a double).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const char* kDesigns[] = {"default-design", "two-case-design", "fuzzy-pid-design",
                          "fsmc-pi-design", "nfsmc-design",    "hybrid-design"};

std::filesystem::path committed(const std::string& design) {
  return std::filesystem::path(SPTUNE_SOURCE_DIR) / "results" / design / "gains.json";
}

// "name[i][j] value" lines of every number in the parameters, in order.
void flatten(const std::string& name, const json& v, std::vector<std::pair<std::string, double>>& out) {
  if (v.is_number()) {
    out.emplace_back(name, v.get<double>());
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) flatten(name + "[" + std::to_string(i) + "]", v[i], out);
  }
}

TEST(ExportReadBack, TheJsonExportHoldsTheGainsFilesNumbers) {
  for (const char* design : kDesigns) {
    const json gains = json::parse(read_file(committed(design)));
    const auto r = run_sptune("export " + committed(design).string() + " -f json");
    ASSERT_EQ(r.exit_status, 0) << design << ": " << r.err;
    const json exported = json::parse(r.out);
    EXPECT_EQ(exported["controller"], gains["controller"]["type"]) << design;
    const json& params = gains["controller"]["params"];
    for (auto it = params.begin(); it != params.end(); ++it) {
      if (!it->is_number() && !it->is_array()) continue;
      ASSERT_TRUE(exported["parameters"].contains(it.key())) << design << ": " << it.key() << " not exported";
      EXPECT_EQ(exported["parameters"][it.key()], *it) << design << ": " << it.key();
    }
  }
}

TEST(ExportReadBack, TheCompiledHeaderGivesTheGainsFilesNumbersBitForBit) {
  const auto dir = make_temp_dir("export-header");
  for (const char* design : kDesigns) {
    const json gains = json::parse(read_file(committed(design)));
    const auto r = run_sptune("export " + committed(design).string() + " -f header");
    ASSERT_EQ(r.exit_status, 0) << design << ": " << r.err;
    write_file(dir / "gains.hpp", r.out);
    // A program that prints every numeric constant the header should have.
    std::vector<std::pair<std::string, double>> expected;
    std::ostringstream main;
    main << "#include <cstdio>\n#include \"gains.hpp\"\nint main() {\n"
         << "  std::printf(\"kController %s\\n\", sptune_gains::kController);\n";
    const json& params = gains["controller"]["params"];
    for (auto it = params.begin(); it != params.end(); ++it) {
      const std::size_t before = expected.size();
      flatten(it.key(), *it, expected);
      for (std::size_t k = before; k < expected.size(); ++k)
        main << "  std::printf(\"" << expected[k].first << " %.17g\\n\", sptune_gains::" << expected[k].first << ");\n";
    }
    main << "}\n";
    write_file(dir / "main.cpp", main.str());
    const std::string exe = (dir / "print_gains").string();
    const std::string compile = std::string(SPTUNE_CXX) + " -std=c++17 -o " + exe + " " + (dir / "main.cpp").string() +
                                " 2> " + (dir / "compile.log").string();
    ASSERT_EQ(std::system(compile.c_str()), 0) << design << ": the header does not compile:\n"
                                               << read_file(dir / "compile.log") << "\n" << r.out;
    FILE* pipe = ::popen(exe.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string printed;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) printed += buf;
    ASSERT_EQ(::pclose(pipe), 0);
    std::istringstream lines(printed);
    std::string word, controller;
    lines >> word >> controller;
    EXPECT_EQ(controller, gains["controller"]["type"].get<std::string>()) << design;
    for (const auto& [name, value] : expected) {
      std::string printed_name, text;
      ASSERT_TRUE(lines >> printed_name >> text) << design << ": " << name << " missing";
      EXPECT_EQ(printed_name, name);
      EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << design << ": " << name;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
