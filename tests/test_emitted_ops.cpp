// The operation counts in the generated files are what the emitted text does: every function's
// "// ops:" comment against a count of the operators in its body.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

struct Counted {
  long mul = 0, add = 0, div = 0, sin = 0, cos = 0;
};

// Counts binary operators and trig calls in C++ text; numbers (1e-05f) are skipped whole, a
// minus is binary when it follows an operand (a name, a number or a closing bracket). With
// --trig builtin a sine is a value read from the kernel's output, `= trig_s[j]` (its
// declaration and the kernel call are not reads).
Counted count_text(const std::string& body) {
  Counted n;
  bool after_operand = false;
  char previous = 0;  // the last character that is not a space
  for (std::size_t i = 0; i < body.size();) {
    const char ch = body[i];
    if (std::isdigit(static_cast<unsigned char>(ch)) || (ch == '.' && i + 1 < body.size() && std::isdigit(body[i + 1]))) {
      while (i < body.size() && (std::isalnum(static_cast<unsigned char>(body[i])) || body[i] == '.' ||
                                 ((body[i] == '-' || body[i] == '+') && (body[i - 1] == 'e' || body[i - 1] == 'E'))))
        ++i;
      after_operand = true;
      previous = '0';
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
      std::size_t j = i;
      while (j < body.size() && (std::isalnum(static_cast<unsigned char>(body[j])) || body[j] == '_' || body[j] == ':')) ++j;
      const std::string word = body.substr(i, j - i);
      const bool read = previous == '=' && j < body.size() && body[j] == '[';
      if (word == "std::sin" || (word == "trig_s" && read)) ++n.sin;
      if (word == "std::cos" || (word == "trig_c" && read)) ++n.cos;
      previous = 'a';
      after_operand = word != "const" && word != "double" && word != "float" && word != "void";
      i = j;
      continue;
    }
    if (ch == '*') ++n.mul;
    if (ch == '/') ++n.div;
    if (ch == '+') ++n.add;
    if (ch == '-' && after_operand) ++n.add;
    if (!std::isspace(static_cast<unsigned char>(ch))) after_operand = ch == ')' || ch == ']', previous = ch;
    ++i;
  }
  return n;
}

TEST(EmittedOps, EveryOpsCommentMatchesACountOfItsFunctionBody) {
  const std::regex ops(R"(// ops: (\d+) mul, (\d+) add, (\d+) div, (\d+) sin, (\d+) cos)");
  int functions = 0;
  for (const auto& dir : std::filesystem::directory_iterator(DYNGEN_GENERATED_DIR)) {
    for (const auto& file : std::filesystem::directory_iterator(dir.path())) {
      if (file.path().extension() != ".cpp") continue;
      std::ifstream in(file.path());
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      for (std::sregex_iterator m(s.begin(), s.end(), ops), end; m != end; ++m) {
        const std::size_t open = s.find('{', static_cast<std::size_t>(m->position()));
        const std::size_t close = s.find("\n}\n", open);
        ASSERT_NE(close, std::string::npos) << file.path();
        // The body minus its comments and its "(void)x;" lines, which are casts, not arithmetic.
        std::string body = std::regex_replace(s.substr(open + 1, close - open), std::regex(R"(//[^\n]*)"), "");
        body = std::regex_replace(body, std::regex(R"(\(void\)\w+;)"), "");
        const Counted c = count_text(body);
        const std::string where = file.path().filename().string() + " at offset " + std::to_string(m->position());
        EXPECT_EQ(c.mul, std::stol((*m)[1])) << where;
        EXPECT_EQ(c.add, std::stol((*m)[2])) << where;
        EXPECT_EQ(c.div, std::stol((*m)[3])) << where;
        EXPECT_EQ(c.sin, std::stol((*m)[4])) << where;
        EXPECT_EQ(c.cos, std::stol((*m)[5])) << where;
        ++functions;
      }
    }
  }
  EXPECT_GT(functions, 0);
}

TEST(EmittedOps, TheTextCounterSeesBinaryOperatorsOnly) {
  const Counted c = count_text("const double t1 = -(2.5e-05 * x[0] - y) + 3.0f * -z / w - std::sin(q[0]);");
  EXPECT_EQ(c.mul, 2);
  EXPECT_EQ(c.add, 3);
  EXPECT_EQ(c.div, 1);
  EXPECT_EQ(c.sin, 1);
  // --trig builtin: the reads of the kernel's outputs, not its declaration or its call.
  const Counted k = count_text("double trig_s[4], trig_c[4];\n  dyngen_sincos(trig_q, trig_s, trig_c);\n"
                               "  const double s2 = trig_s[0];\n  const double c2 = trig_c[0];\n  const double s3 = trig_s[1];");
  EXPECT_EQ(k.sin, 2);
  EXPECT_EQ(k.cos, 1);
  EXPECT_EQ(k.mul + k.add + k.div, 0);
}

}  // namespace
