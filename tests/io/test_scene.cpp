// Scene files: every kind of bad input gives one clear line; a good scene
// round-trips through write_resolved.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io/scene.hpp"
#include "test_support.hpp"

namespace biofsi::io {
namespace {

using testing::channel_schema;
using testing::TempDir;

std::string load_error(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    Scene::load(channel_schema(), file, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

// The "# expect: ..." first line of a bad scene file.
std::string expected_fragment(const std::filesystem::path& file) {
  const std::string text = testing::read_text(file);
  const std::string tag = "# expect: ";
  EXPECT_EQ(text.rfind(tag, 0), 0u) << file << " has no '# expect:' first line";
  return text.substr(tag.size(), text.find('\n') - tag.size());
}

TEST(SceneErrors, EveryBadSceneFileGivesItsExpectedOneLineMessage) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(testing::source_dir() / "bad-scenes"))
    if (e.path().extension() == ".ini") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 20u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::string message = load_error(file);
    EXPECT_EQ(message.rfind("scene " + file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(expected_fragment(file)), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneErrors, MissingFile) {
  EXPECT_EQ(load_error("no/such/missing.ini"), "scene no/such/missing.ini: cannot open the file");
}

TEST(SceneErrors, FolderInsteadOfAFile) {
  testing::TempDir dir;
  EXPECT_EQ(load_error(dir.path()), "scene " + dir.path().string() + ": is a folder, not a scene file");
}

TEST(SceneErrors, ExactMessageFormat) {
  const auto dir = testing::source_dir() / "bad-scenes";
  EXPECT_EQ(load_error(dir / "tau_below_open_bound.ini"),
            "scene " + (dir / "tau_below_open_bound.ini").string() +
                ": key 'fluid.tau' = '0.4' is out of range: allowed (0.5, inf)");
}

struct OverrideCase {
  std::vector<std::string> overrides;
  std::string expected;  // the whole message
};

TEST(SceneErrors, BadOverridesNameTheOverrideInsteadOfTheFile) {
  const auto good = testing::source_dir() / "scenes" / "channel.ini";
  const std::vector<OverrideCase> cases = {
      {{"fluid.tau=0.4"}, "--set fluid.tau=0.4: key 'fluid.tau' = '0.4' is out of range: allowed (0.5, inf)"},
      {{"fluid.tua=1"}, "--set fluid.tua=1: unknown key 'fluid.tua' (did you mean 'fluid.tau'?)"},
      {{"fluid.tau"}, "--set fluid.tau: expected key=value"},
      {{"=3"}, "--set =3: expected key=value"},
      {{"domain.nx = 1.5"}, "--set domain.nx = 1.5: key 'domain.nx' = '1.5' is not an integer: allowed [1, inf)"},
      {{"fluid.tau=fast"}, "--set fluid.tau=fast: key 'fluid.tau' = 'fast' is not a real number: allowed (0.5, inf)"},
      {{"collision.model=trt"}, "--set collision.model=trt: key 'collision.model' = 'trt' is not one of: bgk, mrt"},
      {{"title=a # b"}, "--set title=a # b: key 'title' = 'a # b' cannot contain '#' or a line break"},
      {{"fluid.tau=0.9", "fluid.tau=1.0"}, "--set fluid.tau=1.0: key 'fluid.tau' is set twice by --set"},
  };
  for (const auto& c : cases) EXPECT_EQ(load_error(good, c.overrides), c.expected);
}

TEST(SceneErrors, CallerCrossChecksUseTheSameFormat) {
  const auto good = testing::source_dir() / "scenes" / "channel.ini";
  const Scene scene = Scene::load(channel_schema(), good, {"output.every=7"});
  const auto message = [&](const std::string& key) {
    try {
      scene.fail(key, "must divide domain.nx = 40");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("domain.nx"), "scene " + good.string() + ": key 'domain.nx' = '40' must divide domain.nx = 40");
  EXPECT_EQ(message("output.every"), "--set output.every=7: key 'output.every' = '7' must divide domain.nx = 40");
  EXPECT_EQ(message("domain.nz"),
            "scene " + good.string() + ": key 'domain.nz' = '32' (default) must divide domain.nx = 40");
}

TEST(SceneSchema, SuggestsTheNearestKeyOrNone) {
  const SceneSchema s = channel_schema();
  EXPECT_EQ(s.suggest("fluid.tua"), "fluid.tau");
  EXPECT_EQ(s.suggest("domain.nxx"), "domain.nx");
  EXPECT_EQ(s.suggest("boundary.zmn.type"), "boundary.zmin.type");
  EXPECT_EQ(s.suggest("output.vkt"), "output.vtk");
  EXPECT_EQ(s.suggest("nu"), "fluid.nu");  // right name, wrong section
  EXPECT_EQ(s.suggest("completely.different"), std::nullopt);
}

TEST(SceneSchema, DeclarationMistakesAreLogicErrors) {
  SceneSchema s;
  s.real("a.x", 1.0, "", "");
  EXPECT_THROW(s.real("a.x", 1.0, "", ""), std::logic_error);                            // twice
  EXPECT_THROW(s.integer("a..y", 1, "", ""), std::logic_error);                          // malformed name
  EXPECT_THROW(s.real("a.z", 0.5, "", "", Range::greater_than(0.5)), std::logic_error);  // default out of range
  EXPECT_THROW(s.choice("a.c", "x", {"y", "z"}, ""), std::logic_error);                  // default not a choice
  EXPECT_THROW(s.choice("a.d", std::nullopt, {}, ""), std::logic_error);                 // no choices
}

TEST(SceneSchema, RangeDescriptionsAndBounds) {
  EXPECT_EQ(Range::greater_than(0.5).describe(), "(0.5, inf)");
  EXPECT_EQ(Range::at_least(1).describe(), "[1, inf)");
  EXPECT_EQ(Range::between(0, 1).describe(), "[0, 1]");
  EXPECT_EQ(Range::less_than(3).describe(), "(-inf, 3)");
  EXPECT_EQ(Range::at_most(1e-6).describe(), "(-inf, 1e-06]");
  EXPECT_EQ((Range{0.0, 1.0, false, true}).describe(), "(0, 1]");
  EXPECT_FALSE(Range::greater_than(0.5).contains(0.5));
  EXPECT_TRUE(Range::greater_than(0.5).contains(0.5000001));
  EXPECT_TRUE(Range::between(0, 1).contains(0) && Range::between(0, 1).contains(1));
  EXPECT_FALSE(Range::less_than(3).contains(3));
  EXPECT_TRUE(Range{}.contains(-1e300));
}

TEST(SceneSchema, HelpTextListsEveryKeyWithTypeDefaultUnitAndRange) {
  const SceneSchema s = channel_schema();
  const std::string help = s.help_text();
  std::istringstream lines(help);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("key", 0), 0u);
  for (const auto& spec : s.keys()) {
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.rfind(spec.key + " ", 0), 0u) << line;
    EXPECT_NE(line.find(to_string(spec.type)), std::string::npos) << line;
  }
  EXPECT_NE(help.find("(required)"), std::string::npos);
  EXPECT_NE(help.find("(0.5, inf)"), std::string::npos);
  EXPECT_NE(help.find("one of: bgk, mrt"), std::string::npos);
  EXPECT_NE(help.find("m^2/s"), std::string::npos);
  // The columns are aligned: "type" starts at the same place on every line.
  const auto column = header.find("type");
  std::istringstream again(help);
  std::getline(again, header);
  for (std::string line; std::getline(again, line);) EXPECT_EQ(line[column - 1], ' ') << line;
}

TEST(Scene, TypedValuesDefaultsAndOverrides) {
  const auto good = testing::source_dir() / "scenes" / "channel.ini";
  const Scene s = Scene::load(channel_schema(), good, {"domain.nz=16", "boundary.zmax.type = periodic"});
  EXPECT_EQ(s.name(), "channel");
  EXPECT_EQ(s.text("title"), "oscillating channel, Table 4.1 baseline");
  EXPECT_EQ(s.integer("domain.nx"), 40);
  EXPECT_EQ(s.integer("domain.nz"), 16);
  EXPECT_EQ(s.real("fluid.tau"), 3.0000000000000004);
  EXPECT_EQ(s.real("fluid.nu"), 1.2e-6);
  EXPECT_EQ(s.choice("collision.model"), "mrt");
  EXPECT_EQ(s.vector3("forcing.direction"), (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(s.choice("boundary.zmax.type"), "periodic");
  EXPECT_TRUE(s.flag("output.vtk"));
  EXPECT_EQ(s.integer("output.every"), 100);
  EXPECT_TRUE(s.given("domain.nx") && s.given("domain.nz") && s.given("output.vtk"));
  EXPECT_FALSE(s.given("output.every") || s.given("forcing.phase"));
  EXPECT_THROW(s.real("domain.nx"), std::logic_error);   // wrong type: a caller bug
  EXPECT_THROW(s.integer("no.such"), std::logic_error);  // undeclared
}

// Some editors begin a UTF-8 file with a byte order mark: it is not part of the first key.
TEST(Scene, AByteOrderMarkIsNotPartOfTheFirstLine) {
  const TempDir dir;
  const auto file = dir.path() / "bom.ini";
  const std::string channel = testing::read_text(testing::source_dir() / "scenes" / "channel.ini");
  std::ofstream(file) << "\xEF\xBB\xBF" << channel;
  const auto plain = dir.path() / "plain.ini";
  std::ofstream(plain) << channel;
  EXPECT_EQ(Scene::load(channel_schema(), file).integer("domain.nx"),
            Scene::load(channel_schema(), plain).integer("domain.nx"));
  EXPECT_EQ(Scene::load(channel_schema(), file).text("title"), "oscillating channel, Table 4.1 baseline");
}

TEST(Scene, OverrideReplacesTheFileValue) {
  const auto good = testing::source_dir() / "scenes" / "channel.ini";
  EXPECT_EQ(Scene::load(channel_schema(), good, {"domain.nx=12"}).integer("domain.nx"), 12);
}

TEST(Scene, ResolvedSceneLoadsBackToTheSameValues) {
  TempDir dir;
  const auto good = testing::source_dir() / "scenes" / "channel.ini";
  const Scene first = Scene::load(channel_schema(), good, {"forcing.phase=0.1", "fluid.nu=1.2000000000000002e-6"});
  std::ostringstream resolved;
  first.write_resolved(resolved);
  const std::string text = resolved.str();
  EXPECT_NE(text.find("every = 100  # default"), std::string::npos) << text;
  EXPECT_NE(text.find("phase = 0.1  # --set"), std::string::npos) << text;
  EXPECT_NE(text.find("[boundary.zmin]\ntype = bounce_back\n"), std::string::npos) << text;
  testing::write_text(dir / "channel.ini", text);

  const Scene second = Scene::load(channel_schema(), dir / "channel.ini");
  const SceneSchema schema = channel_schema();
  for (const auto& spec : schema.keys()) {
    EXPECT_EQ(second.value_text(spec.key), first.value_text(spec.key)) << spec.key;
    EXPECT_TRUE(second.given(spec.key)) << spec.key;
  }
  // Bit-exact reals, including ones whose shortest form is long.
  EXPECT_EQ(second.real("fluid.tau"), 3.0000000000000004);
  EXPECT_EQ(second.real("fluid.nu"), 1.2000000000000002e-6);
  EXPECT_EQ(second.real("forcing.phase"), 0.1);
  EXPECT_EQ(second.vector3("forcing.direction"), first.vector3("forcing.direction"));
  EXPECT_EQ(second.text("title"), first.text("title"));
  // And writing it again gives the same file, apart from the origin comments.
  std::ostringstream again;
  second.write_resolved(again);
  const auto strip = [](std::string s) {
    for (const std::string& tag : std::vector<std::string>{"  # default", "  # --set"})
      for (auto p = s.find(tag); p != std::string::npos; p = s.find(tag)) s.erase(p, tag.size());
    return s.substr(s.find("\n# Every"));
  };
  EXPECT_EQ(strip(again.str()), strip(text));
}

TEST(Scene, VectorsAcceptCommasOrBlanks) {
  TempDir dir;
  testing::write_text(dir / "v.ini", "[domain]\nnx=1\nny=1\n[forcing]\ndirection = 1.5,-2, +3e-1\n");
  EXPECT_EQ(Scene::load(channel_schema(), dir / "v.ini").vector3("forcing.direction"),
            (std::array<double, 3>{1.5, -2, 0.3}));
  testing::write_text(dir / "w.ini", "[domain]\nnx=1\nny=1\n[forcing]\ndirection = 1.5\t-2  0.3\n");
  EXPECT_EQ(Scene::load(channel_schema(), dir / "w.ini").vector3("forcing.direction"),
            (std::array<double, 3>{1.5, -2, 0.3}));
}

}  // namespace
}  // namespace biofsi::io
