// The one JSON reader: errors name the file and the exact place, in the two
// wordings (labelled for our data files, sentences for hand-edited maps), and
// text that says two things or holds numbers beyond a double is refused.
#include "common/json_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/errors.hpp"

namespace dancevo {
namespace {

// The problem of the InputError `read` throws, or a failure when it throws none.
template <typename Read>
std::string problem_of(Read read) {
  try {
    read();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("f.json"));
    return error.problem();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

const std::filesystem::path kFile = "f.json";

TEST(JsonReader, LabelledPlacesAreFollowedByAColon) {
  const nlohmann::json document = parse_json(R"({"a": {"b": [1, "x"]}})", kFile);
  const JsonReader root(document, kFile);
  EXPECT_EQ(problem_of([&] { root.field("a").field("b").element(1).finite_number(); }),
            "a.b[1]: must be a number, not a string");
  EXPECT_EQ(problem_of([&] { root.field("a").field("c"); }), "a: missing field \"c\"");
  EXPECT_EQ(problem_of([&] { root.field("a").field("b").element(2); }), "a.b: has no element 2");
  EXPECT_EQ(problem_of([&] { root.field("a").string(); }), "a: must be a string, not an object");
  // At the top there is no place to name.
  EXPECT_EQ(problem_of([&] { root.field("z"); }), "missing field \"z\"");
  EXPECT_EQ(problem_of([&] { root.array_size(); }), "must be an array, not an object");
}

TEST(JsonReader, SentencesReadAsOneSentenceButOtherProblemsKeepTheColon) {
  const nlohmann::json document =
      parse_json(R"({"channels": [{"name": "", "min": "low", "extra": 1}]})", kFile);
  const JsonReader root(document, kFile, "", JsonWording::sentences);
  const JsonReader channel = root.field("channels").element(0);
  EXPECT_EQ(problem_of([&] { channel.field("min").finite_number(); }),
            "channels[0].min must be a number, not a string");
  EXPECT_EQ(problem_of([&] { channel.field("name").non_empty_string(); }),
            "channels[0].name must not be empty");
  EXPECT_EQ(problem_of([&] { channel.field("max"); }), "channels[0]: missing field \"max\"");
  EXPECT_EQ(problem_of([&] {
              channel.only_fields({"name", "min"});
            }),
            "channels[0]: unknown field \"extra\"");
  EXPECT_EQ(problem_of([&] { channel.noted("\"hips\"").field("min").boolean(); }),
            "channels[0] (\"hips\").min must be true or false, not a string");
  EXPECT_EQ(problem_of([&] { channel.fail("it is wrong"); }), "channels[0]: it is wrong");
}

TEST(JsonReader, OptionalFieldsAndTheirPresence) {
  const nlohmann::json document = parse_json(R"({"a": null})", kFile);
  const JsonReader root(document, kFile);
  EXPECT_TRUE(root.has_field("a"));
  EXPECT_FALSE(root.has_field("b"));
  EXPECT_TRUE(root.optional_field("a").has_value());
  EXPECT_FALSE(root.optional_field("b").has_value());
  EXPECT_NO_THROW(root.only_fields({"a"}));
}

TEST(JsonReader, NumbersAndWords) {
  const nlohmann::json document =
      parse_json(R"({"n": -1, "big": 7, "f": 2.5, "w": "00000000000000ff", "bad": "xyz"})", kFile);
  const JsonReader root(document, kFile);
  EXPECT_EQ(problem_of([&] { root.field("n").unsigned_integer(); }),
            "n: must be a whole number >= 0, not the number -1");
  EXPECT_EQ(problem_of([&] { root.field("big").unsigned_integer(5); }), "big: must be at most 5");
  EXPECT_EQ(root.field("big").unsigned_integer(7), 7u);
  EXPECT_DOUBLE_EQ(root.field("f").finite_number(), 2.5);
  EXPECT_EQ(root.field("w").hex_word(), 255u);
  EXPECT_EQ(problem_of([&] { root.field("bad").hex_word(); }),
            "bad: must be 16 hexadecimal digits");
}

TEST(ParseJson, SyntaxErrorsGiveLineAndColumnAfterTheCallersWords) {
  const std::string problem = problem_of([] { parse_json("{\n  \"a\": ,\n}", kFile); });
  EXPECT_EQ(problem.rfind("not JSON (line 2, column 8): ", 0), 0u) << problem;
  const std::string worded =
      problem_of([] { parse_json("{\"format\": ", kFile, "not valid JSON"); });
  EXPECT_EQ(worded.rfind("not valid JSON (line 1, column 12): ", 0), 0u) << worded;
}

TEST(ParseJson, RefusesRepeatedKeysAndNumbersBeyondADouble) {
  EXPECT_EQ(problem_of([] { parse_json(R"({"a": 1, "b": {"c": 1, "c": 2}})", kFile); }),
            "the key \"c\" appears twice in one object");
  EXPECT_EQ(problem_of([] { parse_json("{\"a\": [1, 1e999]}", kFile); }),
            "a[1]: the number 1e999 (line 1, column 11) is too large: numbers must be finite");
  // The same key in two objects is fine.
  EXPECT_NO_THROW(parse_json(R"([{"a": 1}, {"a": 2}])", kFile));
}

TEST(ReadTextFile, AMissingFileNamesIt) {
  try {
    read_text_file("/nonexistent/f.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("/nonexistent/f.json"));
    EXPECT_EQ(error.problem().rfind("cannot open: ", 0), 0u) << error.problem();
  }
}

}  // namespace
}  // namespace dancevo
