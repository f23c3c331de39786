/// The URDF loaders on hostile text: element nesting deeper than the documented 64 levels is refused as
/// bad input (InvalidArgument naming the source, line, element and depth) before any recursive parser
/// runs, and markup that does not nest (comments, CDATA, processing instructions, declarations,
/// self-closing siblings, '>' inside attribute values) is not counted, however much of it there is.
#include <string>

#include <gtest/gtest.h>

#include "robossis/core/check.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "support/robossis_test_util.hpp"

namespace {

using namespace robossis;

constexpr int kDocumentedMaxDepth = 64;  // the loaders' limit (src/urdf/urdf_reader.hpp)
constexpr int kHostileDepth = 50000;     // ~350 KB of <a>: overflowed the stack inside TinyXML

std::string robossis_text() { return robossis::test::read_text(robossis::test::bundled_urdf_path()); }
std::string sigma7_text() { return robossis::test::read_text(std::string(ROBOSSIS_URDF_DIR) + "/sigma7.urdf"); }

/// `levels` nested elements, one start tag per line, then the end tags on one line.
std::string nested(int levels, const std::string& tag = "a") {
  std::string open, close;
  for (int k = 0; k < levels; ++k) {
    open += "<" + tag + ">\n";
    close += "</" + tag + ">";
  }
  return open + close + "\n";
}

/// `text` with `insert` right after the line of the <robot ...> start tag.
std::string inside_robot(const std::string& text, const std::string& insert) {
  const auto robot = text.find("<robot ");
  const auto eol = text.find('\n', robot);
  return text.substr(0, eol + 1) + insert + text.substr(eol + 1);
}

/// 1-based line of character `pos`, counted independently of the loader.
int line_of(const std::string& text, std::size_t pos) {
  int line = 1;
  for (std::size_t k = 0; k < pos; ++k) line += text[k] == '\n';
  return line;
}

std::string message_of_robossis(const std::string& xml) {
  try {
    (void)load_robossis_from_string(xml, "deep.urdf");
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no InvalidArgument)";
}

TEST(UrdfHardening, HostileNestingIsRefusedByBothLoaders) {
  const std::string deep = "<robot name=\"r\">\n" + nested(kHostileDepth) + "</robot>\n";
  ASSERT_GT(deep.size(), 300000u);
  const std::string m = message_of_robossis(deep);
  // <robot> is level 1, so the 64th <a> is the first beyond the limit; it starts on line 65.
  EXPECT_NE(m.find("deep.urdf:65:"), std::string::npos) << m;
  EXPECT_NE(m.find("element <a> is nested 65 elements deep"), std::string::npos) << m;
  EXPECT_NE(m.find("expected at most 64"), std::string::npos) << m;
  EXPECT_THROW((void)load_sigma7_from_string(deep, "deep.urdf"), InvalidArgument);
  // Inside the real files too, deep below a link.
  const std::string r = robossis::test::replaced(robossis_text(), "<link name=\"fixed_ring\"/>",
                                                 "<link name=\"fixed_ring\">" + nested(kHostileDepth, "x") + "</link>");
  EXPECT_THROW((void)load_robossis_from_string(r), InvalidArgument);
  EXPECT_THROW((void)load_sigma7_from_string(inside_robot(sigma7_text(), nested(kHostileDepth, "x"))), InvalidArgument);
}

TEST(UrdfHardening, TheLimitIsExactly64Levels) {
  const std::string text = robossis_text();
  const RobossisModel bundled = load_robossis_from_string(text);
  // <robot> + 63 extension elements = 64 levels: accepted, and urdfdom ignores the unknown elements.
  const RobossisModel at_limit = load_robossis_from_string(inside_robot(text, nested(kDocumentedMaxDepth - 1, "ext")));
  EXPECT_EQ(at_limit.home_position, bundled.home_position);
  EXPECT_EQ(at_limit.legs[2].platform_anchor, bundled.legs[2].platform_anchor);
  // One more level: refused, at the line of the 64th <ext>.
  const std::string over = inside_robot(text, nested(kDocumentedMaxDepth, "ext"));
  std::size_t pos = over.find("<robot ");
  for (int k = 0; k < kDocumentedMaxDepth; ++k) pos = over.find("<ext>", pos + 1);
  const std::string m = message_of_robossis(over);
  EXPECT_NE(m.find("deep.urdf:" + std::to_string(line_of(over, pos)) + ": element <ext> is nested 65"),
            std::string::npos)
      << m;
  // The sigma.7 loader applies the same limit.
  const std::string s7 = sigma7_text();
  EXPECT_NO_THROW((void)load_sigma7_from_string(inside_robot(s7, nested(kDocumentedMaxDepth - 1, "ext"))));
  EXPECT_THROW((void)load_sigma7_from_string(inside_robot(s7, nested(kDocumentedMaxDepth, "ext"))), InvalidArgument);
}

TEST(UrdfHardening, MarkupThatDoesNotNestIsNotCounted) {
  const std::string text = robossis_text();
  const RobossisModel bundled = load_robossis_from_string(text);
  std::string many_open;
  for (int k = 0; k < kHostileDepth; ++k) many_open += "<a>";
  std::string many_unclosed;  // '<' without '>': a processing instruction or declaration ends at the first '>'
  for (int k = 0; k < kHostileDepth; ++k) many_unclosed += "<a ";
  std::string siblings;
  for (int k = 0; k < kHostileDepth; ++k) siblings += "<ext note=\"1 > 0\"/>";
  const std::string cases[] = {
      "<!-- " + many_open + " -->\n",
      "<ext><![CDATA[" + many_open + "]]></ext>\n",
      "<?robossis-test " + many_unclosed + "?>\n",
      "<!ELEMENT " + many_unclosed + ">\n",
      siblings + "\n",
      // '>' in attribute values (both quote styles) closes no tag; the nested pair still counts as 2 levels.
      "<ext a='x>y'><ext c=\"/>\">" + nested(kDocumentedMaxDepth - 3, "e") + "</ext></ext>\n",
  };
  for (const std::string& insert : cases) {
    SCOPED_TRACE(insert.substr(0, 40));
    const std::string xml = inside_robot(text, insert);
    RobossisModel m;
    ASSERT_NO_THROW(m = load_robossis_from_string(xml));
    EXPECT_EQ(m.home_position, bundled.home_position);
    EXPECT_EQ(m.legs[0].base_anchor, bundled.legs[0].base_anchor);
  }
  // A processing instruction ends at its first '>' for the XML parser, so start tags after it count.
  EXPECT_NE(message_of_robossis(inside_robot(text, "<?robossis-test " + many_open + " ?>\n")).find("is nested 65"),
            std::string::npos);
  // The same quoted '>' case one level deeper crosses the limit: the quotes did not hide a real level.
  const std::string over =
      inside_robot(text, "<ext a='x>y'><ext c=\"/>\">" + nested(kDocumentedMaxDepth - 2, "e") + "</ext></ext>\n");
  EXPECT_NE(message_of_robossis(over).find("is nested 65 elements deep"), std::string::npos);
}

/// A robot of `n` links in one chain of fixed joints, l0 the root, plus `extra` before </robot>.
std::string chain(int n, const std::string& extra = "") {
  std::string xml = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int k = 1; k < n; ++k) {
    const std::string l = "l" + std::to_string(k), p = "l" + std::to_string(k - 1);
    xml += "<link name=\"" + l + "\"/><joint name=\"j" + std::to_string(k) + "\" type=\"fixed\"><parent link=\"" + p +
           "\"/><child link=\"" + l + "\"/></joint>\n";
  }
  return xml + extra + "</robot>\n";
}

TEST(UrdfHardening, ALongChainOfLinksIsATreeAndACycleBesideItIsFound) {
  // 20,000 links deep as a kinematic chain (flat as XML): the structure check accepts the tree (the model
  // is then refused for lacking the Robossis links, past that check), and still finds a cycle.
  std::string m;
  try {
    (void)load_robossis_from_string(chain(20000), "chain.urdf");
  } catch (const InvalidArgument& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("chain.urdf: missing link 'fixed_ring'"), std::string::npos) << m;
  const std::string cycle =
      "<link name=\"c1\"/><link name=\"c2\"/>"
      "<joint name=\"x1\" type=\"fixed\"><parent link=\"c2\"/><child link=\"c1\"/></joint>"
      "<joint name=\"x2\" type=\"fixed\"><parent link=\"c1\"/><child link=\"c2\"/></joint>\n";
  m.clear();
  try {
    (void)load_robossis_from_string(chain(20000, cycle), "chain.urdf");
  } catch (const InvalidArgument& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("link 'c1' is in a cycle of joints"), std::string::npos) << m;
}

/// `text` with the first occurrence of `from` replaced by `to` (the test fails if `from` is absent).
std::string replaced_once(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

std::string load_error(const std::string& text) {
  try {
    (void)load_robossis_from_string(text, "edited.urdf");
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(UrdfHardening, JointLimitsThatMakeNoPhysicalSenseAreRefused) {
  const std::string text = robossis_text();
  const std::string linear = R"(<limit lower="0.18" upper="0.33" effort="500" velocity="0.05"/>)";
  const std::string rotary =
      R"(<limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="50" velocity="1.0"/>)";
  struct Case {
    std::string from, to, expected;
  };
  const Case cases[] = {
      {linear, R"(<limit lower="0.18" upper="0.33" effort="-500" velocity="0.05"/>)",
       "<limit effort=\"-500\">: expected a finite rating >= 0"},
      {linear, R"(<limit lower="0.18" upper="0.33" effort="0" velocity="0.05"/>)",
       "<limit effort=\"0\">: expected > 0 (the actuator's rating)"},
      {linear, R"(<limit lower="0.18" upper="1e300" effort="500" velocity="0.05"/>)",
       "<limit upper=\"1e+300\">: expected |upper| <= 10 m"},
      {linear, R"(<limit lower="0.18" upper="0.33" effort="500" velocity="-1"/>)",
       "<limit velocity=\"-1\">: expected a finite rating >= 0"},
      {rotary, R"(<limit lower="-1e6" upper="0.6108652381980153" effort="50" velocity="1.0"/>)",
       "<limit lower=\"-1e+06\">: expected |lower| <= 6.28319 rad (one turn)"},
      {rotary, R"(<limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="inf" velocity="1.0"/>)",
       "effort=\"inf\": 'inf' is not a finite number"},  // refused already by the attribute reader
  };
  for (const Case& c : cases) {
    const std::string msg = load_error(replaced_once(text, c.from, c.to));
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_NE(msg.find("edited.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint 'leg1_"), std::string::npos) << msg;
  }
  // The bundled values themselves are accepted, and a limit right at one turn is a range, not an error.
  EXPECT_NO_THROW((void)load_robossis_from_string(text));
}

}  // namespace
