#include "ga/problems/registry.hpp"

#include "ga/config_error.hpp"
#include "ga/problems/binh_korn.hpp"
#include "ga/problems/constr_ex.hpp"
#include "ga/problems/dtlz2.hpp"
#include "ga/problems/zdt.hpp"

namespace sptune::ga {

std::vector<std::string> test_problem_names() {
  return {"zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz2", "binh_korn", "constr_ex"};
}

std::unique_ptr<TestProblem> make_test_problem(std::string_view name) {
  for (int id : {1, 2, 3, 4, 6})
    if (name == "zdt" + std::to_string(id)) return std::make_unique<Zdt>(id);
  if (name == "dtlz2") return std::make_unique<Dtlz2>();
  if (name == "binh_korn") return std::make_unique<BinhKorn>();
  if (name == "constr_ex") return std::make_unique<ConstrEx>();
  std::string names;
  for (const auto& n : test_problem_names()) names += (names.empty() ? "" : ", ") + n;
  throw ConfigError("problem '" + std::string(name) + "': allowed values are " + names);
}

}  // namespace sptune::ga
