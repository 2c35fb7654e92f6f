// The report library: its text helpers, charts and CSV reading by their
// properties, and the pages of a design and a verify folder built from copies
// of the committed results, good and damaged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "lib/config/input_error.hpp"
#include "optim/report/html_text.hpp"
#include "optim/report/output_files.hpp"
#include "optim/report/run_report.hpp"
#include "optim/report/svg_chart.hpp"

namespace fs = std::filesystem;
using namespace sptune;
using namespace sptune::report;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] == '%' && i + 2 < s.size()) out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)), i += 2;
    else out += s[i];
  return out;
}

// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class ReportFolders : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp = fs::temp_directory_path() / ("sptune-report-test-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const fs::path results = fs::path(SPTUNE_SOURCE_DIR) / "results";
    fs::copy(results / "default-design", tmp / "design");
    fs::copy(results / "verify-task-ismc" / "thesis-delay1", tmp / "verify");
  }
  void TearDown() override { fs::remove_all(tmp); }
  fs::path tmp;
};

}  // namespace

TEST(HtmlText, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(escape("plain text 1.5"), "plain text 1.5");
}

TEST(HtmlText, NumbersHaveNoNegativeZero) {
  EXPECT_EQ(number(-0.0), "0");
  EXPECT_EQ(number(1234567.0, 3), "1.23e+06");
  EXPECT_EQ(number(NAN), "nan");
}

TEST(HtmlText, DataUrlDecodesToTheSameBytes) {
  std::string bytes;
  for (int c = 0; c < 256; ++c) bytes += static_cast<char>(c);
  bytes += "<svg>\n\t<g id=\"a#b\">100%</g></svg>";
  const std::string url = data_url(bytes, "image/svg+xml");
  ASSERT_EQ(url.rfind("data:image/svg+xml,", 0), 0u);
  const std::string body = url.substr(std::string("data:image/svg+xml,").size());
  // Nothing in it ends a quoted attribute or is dropped by a URL parser.
  for (char c : body) {
    EXPECT_FALSE(c == '"' || c == '\'' || c == '<' || c == '>' || c == '&' || c == '#' || static_cast<unsigned char>(c) < 0x20)
        << static_cast<int>(c);
  }
  EXPECT_EQ(percent_decode(body), bytes);
}

TEST(SvgChart, ALineKeepsItsExtremesWhenThinned) {
  // 20 000 samples of a fast oscillation on a 700-pixel axis: the path is
  // thinned, its lowest and highest points are those of the samples.
  std::vector<double> t, y;
  for (int i = 0; i < 20000; ++i) t.push_back(i * 1e-4), y.push_back(std::sin(i * 2.1) * (1.0 + i * 1e-4));
  SvgChart chart(760, 300, "test");
  chart.line(t, y, "y", 0);
  const std::string svg = chart.render("c");
  const std::regex point("[ML]([0-9.]+),([0-9.]+)");
  double top = 1e9, bottom = -1e9;
  int n = 0;
  const std::string d = svg.substr(svg.find(" d=\"") + 4);
  for (auto it = std::sregex_iterator(d.begin(), d.begin() + static_cast<long>(d.find('"')), point); it != std::sregex_iterator(); ++it) {
    const double py = std::stod((*it)[2]);
    top = std::min(top, py), bottom = std::max(bottom, py);
    ++n;
  }
  EXPECT_LT(n, 4 * 700 + 10);  // at most four samples per pixel column
  EXPECT_GT(n, 700);
  // The frame spans y0 = 254 (bottom) to y1 = 30; the data fill it up to the 4 % margins.
  const double span = 254.0 - 30.0, margin = span * 0.04 / 1.08;
  EXPECT_NEAR(top, 30.0 + margin, 0.6);
  EXPECT_NEAR(bottom, 254.0 - margin, 0.6);
}

TEST(SvgChart, AMarkerOutsideAFixedRangeIsDrawnAtTheEdgeAndSaysSo) {
  SvgChart chart(400, 300, "t");
  chart.x_range(0, 1);
  chart.y_range(0, 1);
  chart.marker({0.5, 0.5, "point in", "inside", {}, 3});
  chart.marker({50.0, 0.5, "point far", "far", {}, 3});
  const std::string svg = chart.render();
  EXPECT_NE(svg.find("class=\"point in\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"point far offscale\""), std::string::npos);
  EXPECT_NE(svg.find("far\n(outside the axes"), std::string::npos);
}

TEST(SvgChart, LogAxisTicksAreDecades) {
  SvgChart chart(400, 300, "t");
  chart.x_axis("x", true);
  chart.line({1e-3, 1e3}, {0, 1}, "a", 0);
  const std::string svg = chart.render();
  for (const char* label : {">0.001<", ">0.01<", ">0.1<", ">1<", ">10<", ">100<", ">1000<"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
}

TEST_F(ReportFolders, CsvFieldsWithCommasAndATruncatedRow) {
  write(tmp / "a.csv", "name,\"worst rms_error[x,y,z]\",status\n1,2.5,completed\n2,\"3\",failed\n");
  const CsvTable t(tmp / "a.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.numbers("worst rms_error[x,y,z]")[1], 3.0);
  EXPECT_EQ(t.text("status")[1], "failed");
  EXPECT_TRUE(std::isnan(t.numbers("status")[0]));
  EXPECT_NE(input_error([&] { (void)t.numbers("nope"); }).find("no column \"nope\""), std::string::npos);
  write(tmp / "b.csv", "a,b,c\n1,2,3\n4,5\n");
  const std::string e = input_error([&] { CsvTable b(tmp / "b.csv"); });
  EXPECT_NE(e.find("b.csv: line 3"), std::string::npos) << e;
  write(tmp / "c.csv", "a,b\n1,\"2\n");
  EXPECT_NE(input_error([&] { CsvTable c(tmp / "c.csv"); }).find("not closed"), std::string::npos);
  write(tmp / "d.csv", "a,b\n1,2");  // cut before its last line break
  EXPECT_NE(input_error([&] { CsvTable d(tmp / "d.csv"); }).find("d.csv: the last line is not whole"), std::string::npos);
}

TEST_F(ReportFolders, AFolderThatIsNoSptuneOutputIsRefusedByName) {
  fs::create_directories(tmp / "empty");
  const std::string e = input_error([&] { (void)output_kind(tmp / "empty"); });
  EXPECT_NE(e.find((tmp / "empty").string() + ": not an sptune output folder"), std::string::npos) << e;
  EXPECT_NE(input_error([&] { (void)output_kind(tmp / "missing"); }).find("not a folder"), std::string::npos);
  EXPECT_EQ(output_kind(tmp / "design"), OutputKind::design);
  EXPECT_EQ(output_kind(tmp / "verify"), OutputKind::verify);
}

TEST_F(ReportFolders, DamagedFilesAreNamedAndNoPageIsLeft) {
  struct Damage {
    fs::path file;
    std::size_t keep;  // bytes kept
  };
  const Damage damages[] = {{tmp / "design" / "run.json", 2000},
                            {tmp / "design" / "pareto.json", 500},
                            {tmp / "design" / "history.csv", 60},
                            {tmp / "verify" / "verify.json", 3000},
                            {tmp / "verify" / "samples.csv", 5000}};
  for (const Damage& d : damages) {
    const std::string whole = read(d.file);
    write(d.file, whole.substr(0, d.keep));
    const fs::path dir = d.file.parent_path(), page = dir / "report.html";
    const std::string e = input_error([&] { write_report({dir}, page); });
    EXPECT_NE(e.find(d.file.string()), std::string::npos) << d.file << ": " << e;
    EXPECT_FALSE(fs::exists(page)) << d.file;
    write(d.file, whole);
  }
  // A run.json of valid JSON without what design writes.
  const std::string whole = read(tmp / "design" / "run.json");
  write(tmp / "design" / "run.json", "{\"seed\": 1}");
  const std::string e = input_error([&] { (void)report_html({tmp / "design"}, tmp); });
  EXPECT_NE(e.find("run.json"), std::string::npos) << e;
  write(tmp / "design" / "run.json", whole);
}

TEST_F(ReportFolders, PagesAreTheSameBytesEachTimeAndSelfContained) {
  for (const char* name : {"design", "verify"}) {
    const std::string a = report_html({tmp / name}, tmp), b = report_html({tmp / name}, tmp);
    EXPECT_EQ(a, b) << name;
    // Nothing that a browser would fetch: no src/href to another place, no url(), no @import.
    EXPECT_EQ(a.find(" src=\"http"), std::string::npos);
    EXPECT_EQ(a.find("url("), std::string::npos);
    EXPECT_EQ(a.find("@import"), std::string::npos);
    EXPECT_NE(a.find("Content-Security-Policy"), std::string::npos);
    const std::regex src(" src=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(a.begin(), a.end(), src); it != std::sregex_iterator(); ++it)
      EXPECT_EQ((*it)[1].str().rfind("data:", 0), 0u) << (*it)[1];
  }
}

TEST_F(ReportFolders, OnePageForSeveralFoldersLinksEach) {
  const std::string page = report_html({tmp / "design", tmp / "verify"}, tmp);
  EXPECT_NE(page.find("href=\"#r0\""), std::string::npos);
  EXPECT_NE(page.find("href=\"#r1\""), std::string::npos);
  EXPECT_NE(page.find("id=\"r0-gains\""), std::string::npos);
  EXPECT_NE(page.find("id=\"r1-rerun\""), std::string::npos);
  // Links to the folders' files are relative to the page.
  EXPECT_NE(page.find("href=\"design/gains.json\""), std::string::npos);
  EXPECT_NE(page.find("href=\"verify/samples.csv\""), std::string::npos);
}
