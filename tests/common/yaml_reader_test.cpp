#include "common/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "case_file_fixture.hpp"
#include "common/error.hpp"

namespace rw::input {
namespace {

using test::expect_error;

MapReader reader_for(const std::string& text, std::shared_ptr<Document>& doc) {
  doc = std::make_shared<Document>();
  doc->file = "job.yaml";
  return MapReader::root(load_string(text, "job.yaml"), doc);
}

TEST(YamlReader, ConvertsFileUnitsToSiAndRecordsDefaults) {
  std::shared_ptr<Document> doc;
  MapReader r = reader_for("angle: 90\nspeed: 12.5\n", doc);
  EXPECT_DOUBLE_EQ(r.number("angle", unit::deg, any()), 3.14159265358979323846 / 2);
  EXPECT_DOUBLE_EQ(r.number("speed", unit::m_s, positive()), 12.5);
  EXPECT_DOUBLE_EQ(r.number("density", unit::kg_m3, positive(), 1.2), 1.2);
  r.finish();
  std::ostringstream out;
  doc->resolved->write(out);
  EXPECT_EQ(out.str(), "angle: 90  # deg\nspeed: 12.5  # m/s\ndensity: 1.2  # kg/m^3\n");
}

TEST(YamlReader, NonPhysicalValueNamesLineColumnAndKey) {
  std::shared_ptr<Document> doc;
  MapReader root = reader_for("rotor:\n  radius: -2\n", doc);
  MapReader rotor = root.map("rotor");
  expect_error<InputError>([&] { rotor.number("radius", unit::m, positive()); },
                           {"job.yaml:2:11", "rotor.radius", "positive", "found -2"});
}

TEST(YamlReader, WrongTypeIsReported) {
  std::shared_ptr<Document> doc;
  MapReader r = reader_for("blades: four\nr: [1, x]\n", doc);
  expect_error<InputError>([&] { r.integer("blades", 1, 12); },
                           {"job.yaml:1:9", "blades", "integer", "'four'"});
  expect_error<InputError>([&] { r.numbers("r", unit::m, positive()); },
                           {"job.yaml:2:4", "'x' at item 2"});
}

TEST(YamlReader, MissingRequiredKeyNamesTheSection) {
  std::shared_ptr<Document> doc;
  MapReader root = reader_for("rotor:\n  blades: 2\n", doc);
  MapReader rotor = root.map("rotor");
  expect_error<InputError>([&] { rotor.number("radius", unit::m, positive()); },
                           {"job.yaml:2:3", "rotor", "missing required key 'radius'"});
}

TEST(YamlReader, UnknownKeySuggestsTheClosestKnownOne) {
  std::shared_ptr<Document> doc;
  MapReader r = reader_for("radius: 2\nbalde_count: 4\n", doc);
  r.number("radius", unit::m, positive());
  r.integer("blade_count", 1, 12, 2);
  expect_error<InputError>([&] { r.finish(); },
                           {"job.yaml:2:1", "balde_count", "unknown key", "did you mean 'blade_count'"});
}

TEST(YamlReader, ChoiceSuggestsAndListsTheAlternatives) {
  std::shared_ptr<Document> doc;
  MapReader r = reader_for("kernel: gausian\n", doc);
  expect_error<InputError>([&] { r.choice("kernel", {"winckelmans_leonard", "gaussian"}); },
                           {"job.yaml:1:9", "one of winckelmans_leonard, gaussian",
                            "did you mean 'gaussian'"});
}

TEST(YamlReader, SyntaxErrorHasLineAndColumn) {
  const auto path = test::write_temp("broken.yaml", "rotor:\n  radius: [1, 2\n");
  expect_error<InputError>([&] { load_file(path.string()); }, {"broken.yaml:", "YAML syntax error"});
}

TEST(YamlReader, OverridesReplaceValuesAndAreNamedInMessages) {
  auto doc = std::make_shared<Document>();
  doc->file = "job.yaml";
  YAML::Node tree = load_string("rotor:\n  radius: 2\n", "job.yaml");
  apply_override(tree, "rotor.radius=3.5", *doc);
  apply_override(tree, "wake.kernel=gaussian", *doc);
  MapReader root = MapReader::root(tree, doc);
  MapReader rotor = root.map("rotor");
  EXPECT_DOUBLE_EQ(rotor.number("radius", unit::m, positive()), 3.5);
  MapReader wake = root.map("wake");
  EXPECT_EQ(wake.text("kernel"), "gaussian");

  apply_override(tree, "rotor.radius=-1", *doc);
  MapReader again = MapReader::root(tree, doc).map("rotor");
  expect_error<InputError>([&] { again.number("radius", unit::m, positive()); },
                           {"--set rotor.radius=-1", "rotor.radius", "found -1"});
  expect_error<InputError>([&] { apply_override(tree, "novalue", *doc); }, {"key.path=value"});
}

TEST(YamlReader, ClosestMatchIgnoresFarCandidates) {
  EXPECT_EQ(closest_match("radus", {"radius", "blades"}), "radius");
  EXPECT_EQ(closest_match("zzzzzz", {"radius", "blades"}), "");
}

}  // namespace
}  // namespace rw::input
