#pragma once
// The request of `sptune fk`: {"lengths":[6], "start":[6], "max_iterations",
// "tolerance"} -> a pose by Newton-Raphson, the network, or both. Apart from
// the command so the fuzz harness (tests/fuzz/) runs exactly this code.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "lib/model/platform.hpp"
#include "lib/nn/fk_network.hpp"

namespace sptune::cli {

struct FkAnswer {
  nlohmann::json out;  // what `sptune fk` prints
  bool converged = false;
};

// `method` is "nr", "nn" or "hybrid"; the last two need `net` (checked
// against the platform by the caller), named `net_source` in errors. Throws
// InputError for a malformed request or lengths outside the network's range.
FkAnswer solve_fk_request(const Platform& platform, const nlohmann::json& request, const std::string& source,
                          std::string_view method, const FkNetwork* net, const std::string& net_source);

}  // namespace sptune::cli
