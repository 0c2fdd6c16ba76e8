// Robot files: robots/puma600.toml loads as written, and every kind of bad file is rejected
// with "FILE:LINE: FIELD: what is wrong". The bad files are in tests/data/bad/, each with a
// comment saying what is wrong and on which line; a few cases build their text inline.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "dyngen/robot_file.hpp"

namespace {

using dyngen::LoadOptions;
using dyngen::RobotFileError;

const std::string kPuma = std::string(DYNGEN_SOURCE_DIR) + "/robots/puma600.toml";

std::string bad_file(const std::string& name) { return std::string(DYNGEN_TEST_DATA) + "/bad/" + name; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The message of the RobotFileError that `load` throws; "" and a test failure if it throws none.
template <class F> std::string error_of(F&& load) {
  try {
    load();
  } catch (const RobotFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RobotFileError was thrown";
  return "";
}

/// The message starts with "FILE:LINE: FIELD: " and contains the key phrase.
::testing::AssertionResult reads(const std::string& message, const std::string& file, int line,
                                 const std::string& field, const std::string& phrase) {
  const std::string prefix = file + ":" + std::to_string(line) + ": " + field + ": ";
  if (message.rfind(prefix, 0) != 0) {
    return ::testing::AssertionFailure() << "message does not start with \"" << prefix << "\": " << message;
  }
  if (!contains(message, phrase)) {
    return ::testing::AssertionFailure() << "message lacks \"" << phrase << "\": " << message;
  }
  return ::testing::AssertionSuccess() << message;
}

/// Loading tests/data/bad/NAME fails at LINE, on FIELD, saying PHRASE.
::testing::AssertionResult rejects(const std::string& name, int line, const std::string& field,
                                   const std::string& phrase) {
  const std::string path = bad_file(name);
  return reads(error_of([&] { dyngen::load_robot_file(path); }), path, line, field, phrase);
}

/// A valid one-link robot, one key per line, so that a test can change one line and know its number.
class RobotText {
 public:
  std::string str() const {
    std::string out;
    for (const auto& l : lines_) out += l + "\n";
    return out;
  }
  /// The 1-based line of "KEY = ...".
  int line(std::string_view key) const {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i].rfind(std::string(key) + " = ", 0) == 0) return static_cast<int>(i + 1);
    }
    ADD_FAILURE() << "no key " << key;
    return 0;
  }
  RobotText& set(std::string_view key, const std::string& value) {
    lines_[static_cast<std::size_t>(line(key) - 1)] = std::string(key) + " = " + value;
    return *this;
  }

 private:
  std::vector<std::string> lines_{
      "name = \"inline\"",
      "convention = \"standard\"",
      "gravity = [0.0, 0.0, -9.80665]",
      "[[links]]",
      "joint = \"revolute\"",
      "alpha = 90.0",
      "a = 0.5",
      "d = 0.1",
      "theta = 0.0",
      "mass = 2.0",
      "com = [0.25, 0.0, 0.0]",
      "inertia = [0.01, 0.05, 0.05, 0.0, 0.0, 0.0]",
      "viscous = 0.1",
  };
};

const std::string kInline = "inline.toml";

std::string parse_error_of(const RobotText& text, const LoadOptions& options = {}) {
  return error_of([&] { dyngen::parse_robot(text.str(), kInline, options); });
}

/// Line numbers of the lines of a file that start with PREFIX.
std::vector<int> lines_starting_with(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::vector<int> out;
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    if (l.rfind(prefix, 0) == 0) out.push_back(n);
  }
  return out;
}

// ---- The PUMA-600 file --------------------------------------------------------------------------

TEST(RobotFile, Puma600LoadsSixLinksWithTheFilesValues) {
  const dyngen::LoadResult r = dyngen::load_robot_file(kPuma);
  const dyngen::RobotDescription& robot = r.robot;
  EXPECT_EQ(robot.name, "puma600");
  EXPECT_EQ(robot.source, kPuma);
  EXPECT_EQ(robot.convention, dyngen::Convention::standard);
  ASSERT_EQ(robot.dof(), 6);
  EXPECT_EQ(robot.gravity[2], -9.80665);
  EXPECT_EQ(robot.links[0].alpha_deg, -90.0);
  EXPECT_EQ(robot.links[0].inertia[1], 0.35);
  EXPECT_EQ(robot.links[1].a, 0.4318);
  EXPECT_EQ(robot.links[1].mass, 17.4);
  EXPECT_EQ(robot.links[1].com[0], -0.3638);
  EXPECT_EQ(robot.links[2].d, 0.1253998);
  EXPECT_EQ(robot.links[2].inertia[2], 0.0125);
  EXPECT_EQ(robot.links[5].inertia[2], 0.04e-3);
  for (const auto& link : robot.links) EXPECT_EQ(link.joint, dyngen::JointType::revolute);
}

TEST(RobotFile, Puma600WarnsThatLinks1And3ViolateTheTriangleInequality) {
  const dyngen::LoadResult r = dyngen::load_robot_file(kPuma);
  const std::vector<int> inertia_lines = lines_starting_with(kPuma, "inertia =");
  ASSERT_EQ(inertia_lines.size(), 6u);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_TRUE(reads(r.warnings[0], kPuma, inertia_lines[0], "links[1].inertia", "triangle inequality"));
  EXPECT_TRUE(contains(r.warnings[0], "0, 0, 0.35")) << r.warnings[0];
  EXPECT_TRUE(contains(r.warnings[0], "no rigid body")) << r.warnings[0];
  EXPECT_TRUE(reads(r.warnings[1], kPuma, inertia_lines[2], "links[3].inertia", "triangle inequality"));
  EXPECT_TRUE(contains(r.warnings[1], "0.0125, 0.066, 0.086")) << r.warnings[1];
}

TEST(RobotFile, StrictModeMakesPuma600TriangleWarningAnErrorNamingLink1) {
  LoadOptions strict;
  strict.strict = true;
  const std::string message = error_of([&] { dyngen::load_robot_file(kPuma, strict); });
  const int line = lines_starting_with(kPuma, "inertia =").at(0);
  EXPECT_TRUE(reads(message, kPuma, line, "links[1].inertia", "triangle inequality"));
  EXPECT_TRUE(contains(message, "strict")) << message;
}

// ---- Valid input that must be accepted ----------------------------------------------------------

TEST(RobotFile, IntegersAreAcceptedWhereFloatsAreExpected) {
  RobotText text;
  text.set("gravity", "[0, 0, -10]").set("alpha", "90").set("a", "1").set("d", "2").set("theta", "-45");
  text.set("mass", "3").set("com", "[1, 0, 0]").set("inertia", "[1, 2, 2, 0, 0, 0]").set("viscous", "4");
  const dyngen::LoadResult r = dyngen::parse_robot(text.str(), kInline);
  const dyngen::LinkDescription& link = r.robot.links.at(0);
  EXPECT_EQ(r.robot.gravity[2], -10.0);
  EXPECT_EQ(link.alpha_deg, 90.0);
  EXPECT_EQ(link.a, 1.0);
  EXPECT_EQ(link.d, 2.0);
  EXPECT_EQ(link.theta_deg, -45.0);
  EXPECT_EQ(link.mass, 3.0);
  EXPECT_EQ(link.com[0], 1.0);
  EXPECT_EQ(link.inertia[1], 2.0);
  EXPECT_EQ(link.viscous, 4.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(RobotFile, ModifiedConventionAndPrismaticJointAreRead) {
  RobotText text;
  text.set("convention", "\"modified\"").set("joint", "\"prismatic\"");
  const dyngen::LoadResult r = dyngen::parse_robot(text.str(), kInline);
  EXPECT_EQ(r.robot.convention, dyngen::Convention::modified);
  EXPECT_EQ(r.robot.links.at(0).joint, dyngen::JointType::prismatic);
  EXPECT_EQ(r.robot.source, kInline);
}

TEST(RobotFile, MotorTermsAreOptionalAndReadWhenGiven) {
  RobotText text;
  const auto plain = dyngen::parse_robot(text.str(), kInline).robot.links[0];
  EXPECT_EQ(plain.armature, 0.0);
  EXPECT_EQ(plain.coulomb[0], 0.0);
  EXPECT_EQ(plain.coulomb[1], 0.0);
  text.set("viscous", "0.1\narmature = 0.75\ncoulomb = [1.5, -2]");
  const auto motor = dyngen::parse_robot(text.str(), kInline).robot.links[0];
  EXPECT_EQ(motor.armature, 0.75);
  EXPECT_EQ(motor.coulomb[0], 1.5);
  EXPECT_EQ(motor.coulomb[1], -2.0);
}

TEST(RobotFile, Puma560CarriesTheToolboxsReflectedMotorTerms) {
  const auto r = dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma560.toml").robot;
  ASSERT_EQ(r.dof(), 6);
  // Joint 1: G = -62.6111, Jm = 200e-6, B = 1.48e-3, Tc = [0.395, -0.435] (mdl_puma560.m).
  const double G = -62.6111;
  EXPECT_NEAR(r.links[0].armature, G * G * 200e-6, 1e-12);
  EXPECT_NEAR(r.links[0].viscous, G * G * 1.48e-3, 1e-12);
  EXPECT_NEAR(r.links[0].coulomb[0], -G * 0.395, 1e-12);
  EXPECT_NEAR(r.links[0].coulomb[1], -G * -0.435, 1e-12);
}

TEST(RobotFile, RodPointMassAndPlateOnTheTriangleBoundaryGiveNoWarning) {
  for (const std::string inertia : {"[0.0, 0.2, 0.2, 0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
                                    "[0.15, 0.1, 0.05, 0.0, 0.0, 0.0]"}) {
    RobotText text;
    text.set("inertia", inertia);
    LoadOptions strict;
    strict.strict = true;
    EXPECT_TRUE(dyngen::parse_robot(text.str(), kInline, strict).warnings.empty()) << inertia;
  }
}

TEST(RobotFile, TriangleWarningUsesPrincipalMomentsOfARotatedTensor) {
  // diag(1, 1, 3) rotated 45 degrees about z: Ixx = Iyy = 1, Izz = 3, and 1 + 1 < 3.
  RobotText text;
  text.set("inertia", "[1.0, 1.0, 3.0, 0.0, 0.0, 0.0]");
  EXPECT_EQ(dyngen::parse_robot(text.str(), kInline).warnings.size(), 1u);
  text.set("inertia", "[2.0, 2.0, 1.0, 1.0, 0.0, 0.0]");  // principal moments 1, 1, 3
  const auto warnings = dyngen::parse_robot(text.str(), kInline).warnings;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(reads(warnings[0], kInline, text.line("inertia"), "links[1].inertia", "1, 1, 3"));
}

// ---- Files that cannot be read ------------------------------------------------------------------

TEST(RobotFileErrors, SyntaxErrorReportsTomlDescriptionLineAndColumn) {
  const std::string path = bad_file("syntax_error.toml");
  const std::string message = error_of([&] { dyngen::load_robot_file(path); });
  EXPECT_TRUE(contains(message, path + ":20:8: TOML syntax error: ")) << message;
  EXPECT_TRUE(contains(message, "floating-point")) << message;  // toml++'s own description
}

TEST(RobotFileErrors, MissingFileIsNamed) {
  const std::string path = bad_file("does_not_exist.toml");
  const std::string message = error_of([&] { dyngen::load_robot_file(path); });
  EXPECT_EQ(message.rfind(path + ": cannot open robot file", 0), 0u) << message;
  EXPECT_TRUE(contains(message, "No such file")) << message;
}

TEST(RobotFileErrors, DirectoryIsNamedAsUnreadable) {
  const std::string path = bad_file("");
  const std::string message = error_of([&] { dyngen::load_robot_file(path); });
  EXPECT_EQ(message.rfind(path + ": cannot read robot file: is a directory", 0), 0u) << message;
}

// ---- Keys ---------------------------------------------------------------------------------------

TEST(RobotFileErrors, MissingTopLevelKeyIsReportedAtLine1) {
  EXPECT_TRUE(rejects("missing_top_key.toml", 1, "gravity", "missing key 'gravity'"));
}

TEST(RobotFileErrors, MissingLinkKeyIsReportedAtTheLinksTableHeader) {
  EXPECT_TRUE(rejects("missing_link_key.toml", 17, "links[2].mass", "missing key 'mass'"));
}

TEST(RobotFileErrors, UnknownTopLevelKeyIsNamed) {
  EXPECT_TRUE(rejects("unknown_top_key.toml", 5, "dof", "unknown key 'dof'"));
}

TEST(RobotFileErrors, UnknownLinkKeyIsNamed) {
  EXPECT_TRUE(rejects("unknown_link_key.toml", 27, "links[2].friction", "unknown key 'friction'"));
}

// ---- Types and lengths --------------------------------------------------------------------------

TEST(RobotFileErrors, NegativeArmature) {
  RobotText text;
  text.set("viscous", "0.1\narmature = -0.5");
  EXPECT_TRUE(reads(parse_error_of(text), kInline, 14, "links[1].armature", "must not be negative, got -0.5"));
}

TEST(RobotFileErrors, CoulombFrictionThatPushesInsteadOfOpposing) {
  RobotText text;
  text.set("viscous", "0.1\ncoulomb = [-1.0, 2.0]");
  EXPECT_TRUE(reads(parse_error_of(text), kInline, 14, "links[1].coulomb", "must oppose the motion"));
}

TEST(RobotFileErrors, CoulombFrictionNeedsTwoNumbers) {
  RobotText text;
  text.set("viscous", "0.1\ncoulomb = [1.0]");
  const std::string e = parse_error_of(text);
  EXPECT_TRUE(contains(e, "inline.toml:14") && contains(e, "links[1].coulomb")) << e;
}

TEST(RobotFileErrors, StringWhereANumberIsExpected) {
  EXPECT_TRUE(rejects("string_for_number.toml", 20, "links[2].a", "expected a number, got a string"));
}

TEST(RobotFileErrors, NumberWhereAStringIsExpected) {
  EXPECT_TRUE(rejects("number_for_string.toml", 18, "links[2].joint", "expected a string, got an integer"));
}

TEST(RobotFileErrors, TableWhereAnArrayIsExpected) {
  EXPECT_TRUE(rejects("table_for_array.toml", 24, "links[2].com", "expected an array of 3 numbers, got a table"));
}

TEST(RobotFileErrors, LinksAsASingleTableInsteadOfAnArray) {
  EXPECT_TRUE(rejects("links_not_array.toml", 6, "links", "expected an array of [[links]] tables, got a table"));
}

TEST(RobotFileErrors, LinkThatIsNotATable) {
  const std::string text = "name = \"x\"\nconvention = \"standard\"\ngravity = [0, 0, -9.8]\nlinks = [1]\n";
  EXPECT_TRUE(reads(error_of([&] { dyngen::parse_robot(text, kInline); }), kInline, 4, "links[1]",
                    "expected a table, got an integer"));
}

TEST(RobotFileErrors, ArrayElementOfWrongType) {
  RobotText text;
  text.set("gravity", "[0.0, 0.0, \"down\"]");
  EXPECT_TRUE(reads(parse_error_of(text), kInline, 3, "gravity[3]", "expected a number, got a string"));
}

TEST(RobotFileErrors, ComNeedsThreeElements) {
  EXPECT_TRUE(rejects("com_length.toml", 24, "links[2].com", "expected an array of 3 numbers, got 2 elements"));
}

TEST(RobotFileErrors, InertiaNeedsSixElements) {
  EXPECT_TRUE(rejects("inertia_length.toml", 25, "links[2].inertia", "expected an array of 6 numbers, got 5"));
}

TEST(RobotFileErrors, GravityNeedsThreeElements) {
  EXPECT_TRUE(rejects("gravity_length.toml", 4, "gravity", "expected an array of 3 numbers, got 4"));
}

// ---- Values -------------------------------------------------------------------------------------

TEST(RobotFileErrors, UnknownJointType) {
  EXPECT_TRUE(rejects("unknown_joint.toml", 18, "links[2].joint", "unknown joint type 'rotary'"));
}

TEST(RobotFileErrors, UnknownConvention) {
  EXPECT_TRUE(rejects("unknown_convention.toml", 3, "convention", "unknown convention 'craig'"));
}

TEST(RobotFileErrors, NameThatIsNotACIdentifier) {
  EXPECT_TRUE(rejects("bad_name.toml", 2, "name", "'two-link' is not a C identifier"));
}

TEST(RobotFileErrors, EmptyOrDigitLeadingOrNonAsciiNamesAreNotCIdentifiers) {
  for (const std::string name : {"", "6dof", "my arm", "arm\u00e9", "a.b"}) {
    RobotText text;
    text.set("name", "\"" + name + "\"");
    EXPECT_TRUE(reads(parse_error_of(text), kInline, 1, "name", "'" + name + "' is not a C identifier"));
  }
  for (const std::string name : {"_", "_arm2", "Puma_560"}) {
    RobotText text;
    text.set("name", "\"" + name + "\"");
    EXPECT_EQ(dyngen::parse_robot(text.str(), kInline).robot.name, name);
  }
}

TEST(RobotFileErrors, NegativeMass) {
  EXPECT_TRUE(rejects("negative_mass.toml", 23, "links[2].mass", "must not be negative, got -2"));
}

TEST(RobotFileErrors, NegativeViscousFriction) {
  EXPECT_TRUE(rejects("negative_viscous.toml", 26, "links[2].viscous", "must not be negative, got -0.1"));
}

TEST(RobotFileErrors, NanInAFile) {
  EXPECT_TRUE(rejects("nonfinite_theta.toml", 22, "links[2].theta", "must be a finite number, got nan"));
}

TEST(RobotFileErrors, InfinityInAnArrayElement) {
  EXPECT_TRUE(rejects("nonfinite_gravity.toml", 4, "gravity[3]", "must be a finite number, got -inf"));
}

TEST(RobotFileErrors, NonFiniteNumbersAreRejectedInEveryNumericField) {
  struct Array {
    std::string key;
    std::vector<std::string> values;
  };
  const std::vector<std::string> scalars{"alpha", "a", "d", "theta", "mass", "viscous"};
  const std::vector<Array> arrays{{"gravity", {"0.0", "0.0", "-9.8"}},
                                  {"com", {"0.25", "0.0", "0.0"}},
                                  {"inertia", {"0.01", "0.05", "0.05", "0.0", "0.0", "0.0"}}};
  int cases = 0;
  for (const std::string literal : {"inf", "+inf", "-inf", "nan", "-nan"}) {
    for (const auto& key : scalars) {
      SCOPED_TRACE(key + " = " + literal);
      RobotText text;
      text.set(key, literal);
      EXPECT_TRUE(reads(parse_error_of(text), kInline, text.line(key), "links[1]." + key, "must be a finite number"));
      ++cases;
    }
    for (const auto& array : arrays) {
      for (std::size_t k = 0; k < array.values.size(); ++k) {
        std::vector<std::string> values = array.values;
        values[k] = literal;
        std::string value = "[";
        for (std::size_t j = 0; j < values.size(); ++j) value += (j ? ", " : "") + values[j];
        value += "]";
        SCOPED_TRACE(array.key + " = " + value);
        RobotText text;
        text.set(array.key, value);
        const std::string field = (array.key == "gravity" ? "" : "links[1].") + array.key + "[" +
                                  std::to_string(k + 1) + "]";
        EXPECT_TRUE(reads(parse_error_of(text), kInline, text.line(array.key), field, "must be a finite number"));
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 5 * (6 + 3 + 3 + 6));
}

TEST(RobotFileErrors, InertiaNotPositiveSemiDefiniteNamesLinkAndEigenvalues) {
  EXPECT_TRUE(rejects("inertia_not_psd.toml", 25, "links[2].inertia",
                      "not positive semi-definite (eigenvalues -1, 1, 3)"));
}

TEST(RobotFileErrors, InertiaSlightlyIndefiniteWithinToleranceIsAccepted) {
  RobotText text;
  text.set("inertia", "[0.0, 0.0, 0.0, 1e-14, 0.0, 0.0]");  // eigenvalues -1e-14, 0, 1e-14
  EXPECT_NO_THROW(dyngen::parse_robot(text.str(), kInline));
  text.set("inertia", "[0.0, 0.0, 0.0, 1e-10, 0.0, 0.0]");
  EXPECT_TRUE(reads(parse_error_of(text), kInline, text.line("inertia"), "links[1].inertia",
                    "not positive semi-definite"));
}

// ---- Number of links ----------------------------------------------------------------------------

TEST(RobotFileErrors, EmptyLinksArray) {
  EXPECT_TRUE(rejects("no_links.toml", 5, "links", "no links: a robot needs 1 to 10"));
}

TEST(RobotFileErrors, MissingLinksKey) {
  EXPECT_TRUE(rejects("missing_links.toml", 1, "links", "missing key 'links'"));
}

TEST(RobotFileErrors, MoreLinksThanKMaxDofIsReportedAtTheFirstExtraLink) {
  EXPECT_TRUE(rejects("too_many_links.toml", 16, "links", "too many links: 11, at most 10"));
}

}  // namespace
