// Pictures of 2-D charts: the SVG writer on its own and `--svg` end to end.
#include "interlock/apps/chart_svg.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "interlock/io/input_files.h"
#include "support/cli.h"

namespace interlock {
namespace {

using testing::CliRun;
using testing::run_cli;

std::string example(const std::string& name) { return std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + name; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Parse-level check of an XML document: one root element named `root`,
// every tag closed in order, attribute values quoted. Returns the names of
// the elements in document order (empty when malformed, with a failure).
std::vector<std::string> element_names(const std::string& xml, const std::string& root) {
  std::vector<std::string> names, open;
  std::size_t at = 0;
  if (xml.compare(0, 5, "<?xml") == 0) at = xml.find("?>") + 2;
  bool root_closed = false;
  for (;;) {
    const std::size_t lt = xml.find('<', at);
    if (lt == std::string::npos) break;
    EXPECT_FALSE(root_closed) << "content after the root element at " << lt;
    const std::size_t gt = xml.find('>', lt);
    if (gt == std::string::npos) {
      ADD_FAILURE() << "unterminated tag at " << lt;
      return {};
    }
    const std::string tag = xml.substr(lt + 1, gt - lt - 1);
    at = gt + 1;
    if (tag.empty()) {
      ADD_FAILURE() << "empty tag at " << lt;
      return {};
    }
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) {
        ADD_FAILURE() << "</" << tag.substr(1) << "> closes " << (open.empty() ? "nothing" : open.back());
        return {};
      }
      open.pop_back();
      root_closed = open.empty();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (names.empty() && name != root) {
      ADD_FAILURE() << "root element " << name;
      return {};
    }
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) {
      ADD_FAILURE() << "unbalanced quotes in <" << tag << ">";
      return {};
    }
    names.push_back(name);
    if (tag.back() != '/')
      open.push_back(name);
    else
      root_closed = open.empty();
  }
  EXPECT_TRUE(open.empty()) << open.size() << " elements left open";
  return names;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::size_t drawn_polygons(const ChartView& view) {
  std::size_t n = 0;
  for (const ChartPolygon& polygon : view.polygons) n += polygon.vertices.empty() ? 0 : 1;
  return n;
}

TEST(ChartSvg, OneElementPerPolygonAndPointWithEscapedNames) {
  ContactSet a;
  a.parts = {"peg <1> & \"co\"", "block"};
  a.contacts.push_back(Contact{0, 1, {0, 0, 0}, {0, 0, 1}});
  a.contacts.push_back(Contact{0, 1, {0, 0, 0}, {1, 0, 0}});
  a.contacts.push_back(Contact{0, 1, {0, 0, 0}, {-1, 0, 0}});
  const ChartView view = chart_view(a, PartitionOptions{}, 1);
  ASSERT_EQ(drawn_polygons(view), 2u);  // two segments on vx = 0
  const std::string svg = chart_svg(view, a.parts, "title & more");
  ASSERT_FALSE(element_names(svg, "svg").empty());
  EXPECT_EQ(count(svg, "class=\"polytope\""), 2u);
  EXPECT_EQ(count(svg, "<path class=\"polytope\""), 2u);  // segments are strokes
  EXPECT_EQ(count(svg, "class=\"point\""), view.points.size());
  EXPECT_NE(svg.find("{peg &lt;1&gt; &amp; &quot;co&quot;} moving against {block}"), std::string::npos) << svg;
  EXPECT_NE(svg.find("<title>title &amp; more</title>"), std::string::npos);
  EXPECT_NE(svg.find("chart 1: vy = 1"), std::string::npos);
  EXPECT_NE(svg.find("horizontal: vx, vertical: vz"), std::string::npos);
  EXPECT_EQ(svg, chart_svg(view, a.parts, "title & more"));
}

TEST(ChartSvg, PartitionWritesTheChartOfTheSeparatingTwist) {
  const std::string out = ::testing::TempDir() + "peg_chart.svg";
  const CliRun r = run_cli("partition " + example("contacts/peg_in_hole.json") + " --svg " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string svg = read_text(out);
  // The peg rises along +z: chart 2, where its polygon is the point (0, 0).
  const ChartView view = chart_view(read_contacts_file(example("contacts/peg_in_hole.json")), PartitionOptions{}, 2);
  const std::vector<std::string> names = element_names(svg, "svg");
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(std::count(names.begin(), names.end(), "svg"), 1);
  EXPECT_EQ(count(svg, "class=\"polytope\""), drawn_polygons(view));
  EXPECT_EQ(count(svg, "class=\"point\""), view.points.size());
  EXPECT_NE(svg.find("chart 2: vz = 1"), std::string::npos);
  EXPECT_NE(svg.find("moves with the twist: {peg}"), std::string::npos) << svg;
}

TEST(ChartSvg, ChosenChartsOfPartitionAndSolve) {
  const std::string out = ::testing::TempDir() + "frame_chart.svg";
  CliRun r = run_cli("partition " + example("contacts/square_in_frame_2d.json") + " --motion rigid --svg " + out +
                     " --svg-chart 0");
  ASSERT_EQ(r.status, 0) << r.out;
  PartitionOptions rigid;
  rigid.motion = MotionKind::rigid;
  const ChartView frame = chart_view(read_contacts_file(example("contacts/square_in_frame_2d.json")), rigid, 0);
  std::string svg = read_text(out);
  ASSERT_FALSE(element_names(svg, "svg").empty());
  EXPECT_EQ(count(svg, "class=\"polytope\""), drawn_polygons(frame));
  EXPECT_EQ(count(svg, "class=\"point\""), frame.points.size());
  EXPECT_NE(svg.find("horizontal: vy, vertical: w"), std::string::npos);

  r = run_cli("solve " + example("meshes/pinwheel/assembly.json") + " --svg " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  svg = read_text(out);
  ASSERT_FALSE(element_names(svg, "svg").empty());
  EXPECT_NE(svg.find("chart 0: vx = 1"), std::string::npos);  // interlocked: chart 0
  EXPECT_EQ(count(svg, "fill=\"#d62728\"><title>"), 0u);      // and no point separates
  EXPECT_GT(count(svg, "class=\"point\""), 0u);
}

TEST(ChartSvg, OnlyThreeDimensionalMotionSpacesHaveCharts) {
  const std::string out = ::testing::TempDir() + "no_chart.svg";
  CliRun r = run_cli("partition " + example("contacts/peg_in_hole.json") + " --motion rigid --svg " + out);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--svg: charts can be drawn only when twists have 3 components"), std::string::npos) << r.out;
  r = run_cli("partition " + example("contacts/square_in_frame_2d.json") + " --svg " + out);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("translation motion in 2-D has 2"), std::string::npos) << r.out;
  r = run_cli("solve " + example("meshes/dovetail/assembly.json") + " --motion rigid --svg " + out);
  EXPECT_EQ(r.status, 2) << r.out;
  r = run_cli("partition " + example("contacts/peg_in_hole.json") + " --svg " + out + " --svg-chart 3");
  EXPECT_EQ(r.status, 2) << r.out;
}

}  // namespace
}  // namespace interlock
