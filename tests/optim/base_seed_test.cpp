// Why a design's base parameters do not seed the GA is said with the value
// and the reason (a first-hour question: "a searched value is missing ...
// or outside its range" named neither).
#include <gtest/gtest.h>

#include "lib/config/json_loader.hpp"
#include "optim/gain_layout.hpp"

namespace sptune {
namespace {

DesignSpec design_of(const char* text) {
  return load_from_json<DesignSpec>(nlohmann::json::parse(text), JsonPath{"d.json", "/design"});
}

std::string why_not(const char* text) {
  const GainLayout layout(design_of(text), "d.json");
  std::string why;
  EXPECT_TRUE(layout.from_base(&why).empty());
  return why;
}

TEST(BaseSeed, TheNoteNamesTheValueAndTheReason) {
  EXPECT_EQ(why_not(R"({"controller": "task_ismc",
      "params": {"g1": [1, 2, 3, 4, 5, 6], "k": 1000, "kp": 4e4, "kd": 200, "phi": 0.1},
      "search": {"g1": {"lower": 0.5, "upper": 10}}, "objectives": [{"metric": "rms_error"}]})"),
            "design.params gives \"g1\" six different values [1,2,3,4,5,6] and it is searched as one shared gene "
            "(\"per_axis\": true searches six)");
  EXPECT_EQ(why_not(R"({"controller": "task_ismc",
      "params": {"g1": 117, "k": 1000, "kp": 4e4, "kd": 200, "phi": 0.1},
      "search": {"kp": {"lower": 5e4, "upper": 1e5}}, "objectives": [{"metric": "rms_error"}]})"),
            "kp = 40000.0 in design.params lies outside its search range [50000.0, 100000.0]");
  // Inside the range, it seeds.
  const GainLayout ok(design_of(R"({"controller": "task_ismc",
      "params": {"g1": 117, "k": 1000, "kp": 4e4, "kd": 200, "phi": 0.1},
      "search": {"kp": {"lower": 1e3, "upper": 1e5}}, "objectives": [{"metric": "rms_error"}]})"));
  std::string why;
  EXPECT_EQ(ok.from_base(&why), std::vector<double>{4e4});
  EXPECT_EQ(why, "");
}

}  // namespace
}  // namespace sptune
