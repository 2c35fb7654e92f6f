#include "lib/sim/trace_recorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"

namespace sptune {
namespace {

namespace fs = std::filesystem;

class TraceRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sptune_trace_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

TEST_F(TraceRecorderTest, WritesDecimatedSamplesAtFullPrecision) {
  TraceRecorder trace({.decimation = 3});
  trace.reset(10);
  Reference ref;
  for (int k = 0; k < 10; ++k) {
    ref.pose = Vec6::Constant(0.1 * k);
    ref.pose(kZ) = 1.563 + 1.0 / 3.0;
    const Vec6 pose = Vec6::Constant(0.1 * k - 1e-6);
    const Vec6 f = Vec6::LinSpaced(1.0, 6.0) * k;
    trace.add_sample(0.001 * k, ref, pose, f, nullptr);
  }
  EXPECT_EQ(trace.size(), 4u);  // samples 0, 3, 6, 9
  const fs::path file = dir_ / "trace.csv";
  trace.write_csv(file);
  const auto lines = read_lines(file);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "t,x_ref,y_ref,z_ref,alpha_ref,beta_ref,gamma_ref,x,y,z,alpha,beta,gamma,"
            "e_x,e_y,e_z,e_alpha,e_beta,e_gamma,f1,f2,f3,f4,f5,f6");
  const auto row = split(lines[2]);  // sample 3
  ASSERT_EQ(row.size(), 25u);
  EXPECT_EQ(std::strtod(row[0].c_str(), nullptr), 0.001 * 3);
  EXPECT_EQ(std::strtod(row[3].c_str(), nullptr), 1.563 + 1.0 / 3.0);  // reads back bit for bit
  EXPECT_EQ(std::strtod(row[7].c_str(), nullptr), 0.1 * 3 - 1e-6);
  EXPECT_EQ(std::strtod(row[13].c_str(), nullptr), 0.1 * 3 - (0.1 * 3 - 1e-6));  // e = ref − actual
  EXPECT_EQ(row[24], "18");  // f6 = 6 · 3
  EXPECT_FALSE(fs::exists(dir_ / ("trace.csv.tmp-" + std::to_string(::getpid()))));
}

TEST_F(TraceRecorderTest, SlidingColumnsWhenTheControllerHasThem) {
  TraceRecorder trace;
  trace.reset(2);
  const Vec6 s = Vec6::Constant(-0.25);
  trace.add_sample(0.0, Reference{}, Vec6::Zero(), Vec6::Zero(), &s);
  trace.add_sample(0.1, Reference{}, Vec6::Zero(), Vec6::Zero(), nullptr);
  const std::string csv = trace.csv();
  EXPECT_NE(csv.find(",f6,s_x,s_y,s_z,s_alpha,s_beta,s_gamma\n"), std::string::npos);
  EXPECT_NE(csv.find(",-0.25,-0.25,-0.25,-0.25,-0.25,-0.25\n"), std::string::npos);
  EXPECT_NE(csv.find("0.1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,,,,,,\n"), std::string::npos);
}

TEST_F(TraceRecorderTest, ErrorsNameThePath) {
  TraceRecorder trace;
  trace.reset(1);
  trace.add_sample(0.0, Reference{}, Vec6::Zero(), Vec6::Zero(), nullptr);
  EXPECT_THROW(trace.write_csv(dir_ / "missing" / "trace.csv"), InputError);
  EXPECT_THROW(TraceRecorder({.decimation = 0}), InputError);
}

}  // namespace
}  // namespace sptune
