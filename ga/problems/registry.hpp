#pragma once
// Test problems by name, for `sptune ga-bench` and the benchmarks.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ga/problems/test_problem.hpp"

namespace sptune::ga {

// zdt1, zdt2, zdt3, zdt4, zdt6, dtlz2, binh_korn, constr_ex.
std::vector<std::string> test_problem_names();
// Standard dimensions; throws ConfigError listing the names for an unknown one.
std::unique_ptr<TestProblem> make_test_problem(std::string_view name);

}  // namespace sptune::ga
