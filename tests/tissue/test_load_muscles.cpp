// The muscle-set loader: the bundled set, and every kind of malformed file refused with a message naming
// the muscle, frame or field.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "robossis/tissue/load_muscles.hpp"

namespace robossis {
namespace {

std::string bundled_text() {
  std::ifstream in(ROBOSSIS_URDF_DIR "/thigh_muscles.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void expect_refused(const std::string& json, const std::string& needle) {
  try {
    (void)parse_muscle_set(json, {}, "test.json");
    ADD_FAILURE() << "expected an error naming '" << needle << "'";
  } catch (const std::exception& e) {  // InvalidArgument or FileError
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(LoadMuscleSet, TheBundledSetHasTwelveUnitsSpanningTheFracture) {
  const MuscleSet set = load_muscle_set(ROBOSSIS_URDF_DIR "/thigh_muscles.json");
  ASSERT_EQ(set.muscles.size(), 12u);
  EXPECT_EQ(set.resting_activation, 0.0);
  for (const Muscle& m : set.muscles) {
    EXPECT_FALSE(m.source.empty()) << m.parameters.name;
    EXPECT_GE(m.path.size(), 2u);
  }
  // Numbers as gait2392 lists them (rectus femoris: 1169 N, 0.114 m, 0.31 m, 5 deg).
  const std::size_t rf = set.find("rectus_femoris");
  ASSERT_LT(rf, set.muscles.size());
  EXPECT_EQ(set.muscles[rf].parameters.max_isometric_force, 1169.0);
  EXPECT_EQ(set.muscles[rf].parameters.optimal_fiber_length, 0.114);
  EXPECT_EQ(set.muscles[rf].parameters.tendon_slack_length, 0.31);
  EXPECT_NEAR(set.muscles[rf].parameters.pennation_angle, 5.0 * M_PI / 180.0, 1e-7);
  EXPECT_EQ(set.curves.max_lengthening_force, 1.8);
}

TEST(LoadMuscleSet, PlacesTheFemurAlongTheShaftOfTheBoxFemur) {
  // The hip centre sits 0.396 m above the tibia origin, which the file puts at the condyle box's end
  // (z_F = 0.350 m at home): the pelvis-side origin of the rectus femoris must be proximal (z_F < 0), its
  // tibial insertion distal, in {M} (z_M = z_F - 0.25 at home).
  const MuscleSet set = load_muscle_set(ROBOSSIS_URDF_DIR "/thigh_muscles.json");
  const Muscle& rf = set.muscles[set.find("rectus_femoris")];
  EXPECT_EQ(rf.path.front().body, MuscleBody::kProximal);
  EXPECT_LT(rf.path.front().position.z(), 0.0);
  EXPECT_EQ(rf.path.back().body, MuscleBody::kDistal);
  EXPECT_NEAR(rf.path.back().position.z() + 0.25, 0.350 - 0.020984, 1e-9);  // tibia y = 0.021 m above its origin
}

TEST(LoadMuscleSet, AppliesTheFragmentMounts) {
  FragmentMounts mounts;
  mounts.X_M_distal.position = Vector3d(0.01, 0, 0);
  const MuscleSet plain = parse_muscle_set(bundled_text());
  const MuscleSet moved = parse_muscle_set(bundled_text(), mounts);
  const Muscle& a = plain.muscles[0];
  const Muscle& b = moved.muscles[0];
  EXPECT_NEAR((b.path.back().position - a.path.back().position - Vector3d(0.01, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(b.path.front().position, a.path.front().position);
  FragmentMounts bad;
  bad.X_F_proximal.rotation(0, 0) = 2.0;
  try {
    (void)parse_muscle_set(bundled_text(), bad, "test.json");
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mount of proximal_bone"), std::string::npos) << e.what();
  }
}

TEST(LoadMuscleSet, RefusesMalformedFilesNamingWhatIsWrong) {
  const std::string ok = bundled_text();
  expect_refused("{", "not valid JSON");
  expect_refused("[]", "expected a JSON object");
  expect_refused(replaced(ok, "\"robossis-muscle-set\"", "\"other\""), "format");
  expect_refused(replaced(ok, "\"version\": 1", "\"version\": 2"), "version");
  expect_refused(replaced(ok, "\"max_isometric_force\": 1169.0", "\"max_isometric_forse\": 1169.0"),
                 "unknown key 'max_isometric_forse'");
  expect_refused(replaced(ok, "\"max_isometric_force\": 1169.0", "\"max_isometric_force\": -1169.0"),
                 "'rectus_femoris': max_isometric_force");
  expect_refused(replaced(ok, "\"max_isometric_force\": 1169.0", "\"max_isometric_force\": \"1169\""),
                 "expected a number");
  expect_refused(replaced(ok, "\"max_isometric_force\": 1169.0", "\"max_isometric_force\": 1e999"), "");
  expect_refused(replaced(ok, "\"optimal_fiber_length\": 0.114", "\"optimal_fiber_length\": 114"),
                 "optimal_fiber_length");
  expect_refused(replaced(ok, "\"link\": \"distal_bone\"", "\"link\": \"tibia_bone\""), "tibia_bone");
  expect_refused(replaced(ok, "\"frame\": \"tibia\"", "\"frame\": \"fibula\""), "fibula");
  expect_refused(replaced(ok, "\"name\": \"vastus_lateralis\"", "\"name\": \"rectus_femoris\""), "appears twice");
  expect_refused(replaced(ok, "\"resting_activation\": 0.0", "\"resting_activation\": 1.5"), "resting_activation");
  expect_refused(replaced(ok, "\"active_shape\": 0.5", "\"active_shape\": 0"), "active_shape");
  expect_refused(replaced(ok, "\"muscles\": [", "\"muscles\": [], \"unused\": ["), "unknown key 'unused'");
}

TEST(LoadMuscleSet, RefusesAUnitThatDoesNotSpanTheFracture) {
  // The adductor longus runs pelvis -> distal femur; moving its insertion to the proximal femur leaves it
  // on one fragment.
  std::string json = bundled_text();
  const auto at = json.find("\"name\": \"adductor_longus\"");
  ASSERT_NE(at, std::string::npos);
  const auto insertion = json.find("\"frame\": \"femur_distal\"", at);
  json.replace(insertion, std::string("\"frame\": \"femur_distal\"").size(), "\"frame\": \"femur_proximal\"");
  expect_refused(json, "'adductor_longus': every path point is on the proximal fragment");
}

TEST(LoadMuscleSet, AMissingFileIsAFileErrorNamingThePath) {
  const std::string path = (std::filesystem::temp_directory_path() / "robossis_no_such_muscles.json").string();
  std::remove(path.c_str());
  try {
    (void)load_muscle_set(path);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(LoadMuscleSet, TheDefaultPathFindsTheBundledFile) {
  EXPECT_TRUE(std::filesystem::exists(default_muscle_set_path())) << default_muscle_set_path();
  EXPECT_EQ(load_default_muscle_set().muscles.size(), 12u);
}

}  // namespace
}  // namespace robossis

namespace robossis {
namespace {

TEST(LoadMuscleSet, ANumberBeyondADoubleIsAnErrorNotACrash) {
  // nlohmann-json reports 1e999 as out_of_range, not parse_error (found by fuzz_muscle_set).
  try {
    (void)parse_muscle_set("{\"format\": 66666E666666666666}", {}, "test.json");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("test.json: not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace robossis
