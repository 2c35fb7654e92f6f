#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ga/config_error.hpp"
#include "ga/gene.hpp"

namespace sptune::ga {
namespace {

std::string error_of(const std::vector<Gene>& genes) {
  try {
    validate_genes(genes);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GaGenes, SearchCoordinatesPerKind) {
  const SearchSpace s({Gene{-1.0, 2.0}, Gene{1e-3, 1e3, GeneKind::log}, Gene{0.2, 4.7, GeneKind::integer}});
  EXPECT_DOUBLE_EQ(s.lower(0), -1.0);
  EXPECT_DOUBLE_EQ(s.upper(0), 2.0);
  EXPECT_DOUBLE_EQ(s.lower(1), std::log(1e-3));
  EXPECT_DOUBLE_EQ(s.upper(1), std::log(1e3));
  // Integers 1..4, each owning a unit interval: [0.5, 4.5].
  EXPECT_DOUBLE_EQ(s.lower(2), 0.5);
  EXPECT_DOUBLE_EQ(s.upper(2), 4.5);
  EXPECT_NEAR(s.decode(1, s.encode(1, 10.0)), 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.decode(2, 2.49), 2.0);
  EXPECT_DOUBLE_EQ(s.decode(2, 4.5), 4.0);   // clamped to the largest integer
  EXPECT_DOUBLE_EQ(s.decode(0, 3.0), 2.0);   // clamped to the bound
  EXPECT_DOUBLE_EQ(s.decode(1, 100.0), 1e3);  // exp overflow region clamps too
}

TEST(GaGenes, LowerAboveUpperIsRejectedNamingTheGene) {
  const auto msg = error_of({Gene{0.0, 1.0}, Gene{2.0, 1.0}});
  EXPECT_NE(msg.find("genes[1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lower <= upper"), std::string::npos) << msg;
}

TEST(GaGenes, NonFiniteBoundsAreRejected) {
  EXPECT_NE(error_of({Gene{0.0, INFINITY}}).find("finite"), std::string::npos);
  EXPECT_NE(error_of({Gene{NAN, 1.0}}).find("genes[0]"), std::string::npos);
}

TEST(GaGenes, LogGeneNeedsPositiveLowerBound) {
  const auto msg = error_of({Gene{0.0, 10.0, GeneKind::log}});
  EXPECT_NE(msg.find("lower > 0"), std::string::npos) << msg;
}

TEST(GaGenes, IntegerGeneNeedsAnIntegerInRange) {
  const auto msg = error_of({Gene{0.2, 0.8, GeneKind::integer}});
  EXPECT_NE(msg.find("contains no integer"), std::string::npos) << msg;
}

TEST(GaGenes, EmptyGeneListIsRejected) { EXPECT_NE(error_of({}).find("at least 1"), std::string::npos); }

TEST(GaGenes, KindNamesRoundTrip) {
  for (auto k : {GeneKind::real, GeneKind::integer, GeneKind::log}) EXPECT_EQ(gene_kind_from_string(to_string(k)), k);
  EXPECT_THROW(gene_kind_from_string("binary"), ConfigError);
}

TEST(GaGenes, ConfigErrorIsAnInvalidArgument) {
  EXPECT_THROW(validate_genes({Gene{1.0, 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace sptune::ga
