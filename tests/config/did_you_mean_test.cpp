#include "lib/config/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace sptune {
namespace {

TEST(DidYouMean, SuggestsCloseNamesOnly) {
  const std::vector<std::string> keys = {"mass", "com", "inertia"};
  EXPECT_EQ(closest_name("masss", keys), "mass");
  EXPECT_EQ(closest_name("inerita", keys), "inertia");
  EXPECT_EQ(closest_name("cog", keys), "com");
  EXPECT_EQ(closest_name("velocity", keys), "");
  EXPECT_EQ(closest_name("x", {}), "");
}

}  // namespace
}  // namespace sptune
