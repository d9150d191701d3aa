// The case-file reader of the blade structure: a BO105 blade written in the file's units reads
// back as the built-in model, and bad input names file, line and key.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "cpu/beam/beam_model_reader.hpp"
#include "cpu/beam/bo105_blade.hpp"

namespace rw::beam {
namespace {

const char* kBlade = R"(structure:
  stations: [0.44, 2.0]
  elements: 20
  precone: 2.5
  rotor_speed: 1050
  twist: [0.0, -6.24]
  mass: [0.948, 0.948]
  I11: [6.23e-4, 6.23e-4]
  I22: [8.89e-6, 8.89e-6]
  I33: [6.10e-4, 6.10e-4]
  EA: [1.64e6, 1.64e6]
  GJ: [250, 250]
  EI_flap: [190, 190]
  EI_lag: [4710, 4710]
)";

BeamModel read(const std::string& text) {
  auto doc = std::make_shared<input::Document>();
  doc->file = "blade.yaml";
  input::MapReader root = input::MapReader::root(input::load_string(text, "blade.yaml"), doc);
  input::MapReader s = root.map("structure");
  BeamModel m = read_beam_model(s);
  root.finish();
  return m;
}

TEST(BeamModelReader, ReadsTheBo105BladeInFileUnits) {
  const BeamModel a = read(kBlade), b = bo105_model(20);
  ASSERT_EQ(a.r.size(), b.r.size());
  EXPECT_NEAR(a.precone, b.precone, 1e-15);
  EXPECT_NEAR(a.omega, b.omega, 1e-12);
  // The twist was written as -4 deg/m over 1.56 m = -6.24 deg, exact to the digits given.
  EXPECT_NEAR(a.twist[1], b.twist[1], 1e-12);
  EXPECT_DOUBLE_EQ(a.sections[1].EI3, b.sections[1].EI3);
  EXPECT_DOUBLE_EQ(a.sections[0].I22, b.sections[0].I22);
  EXPECT_DOUBLE_EQ(a.sections[0].GA2, 1e12);  // default: shear-rigid
}

TEST(BeamModelReader, BadInputNamesFileLineAndKey) {
  std::string bad = kBlade;
  bad.replace(bad.find("EI_lag: [4710, 4710]"), 20, "EI_lag: [4710]");
  try {
    read(bad);
    FAIL() << "no error";
  } catch (const rw::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("blade.yaml:14"), std::string::npos) << w;
    EXPECT_NE(w.find("structure.EI_lag"), std::string::npos) << w;
    EXPECT_NE(w.find("one value per station"), std::string::npos) << w;
  }
  std::string neg = kBlade;
  neg.replace(neg.find("GJ: [250, 250]"), 14, "GJ: [250, -1]");
  EXPECT_THROW(read(neg), rw::InputError);
  std::string typo = kBlade;
  typo.replace(typo.find("EI_flap"), 7, "EI_flop");
  EXPECT_THROW(read(typo), rw::InputError);
}

}  // namespace
}  // namespace rw::beam
