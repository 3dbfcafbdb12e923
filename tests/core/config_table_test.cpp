// A configuration table on a struct of its own: reading, bounds, rules, writing back, the described print.

#include "core/config_table.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

enum class Colour { red, blue };
inline constexpr EnumNames<Colour, 2> kColourNames{{{{Colour::red, "red"}, {Colour::blue, "blue"}}}, "colour"};

struct Inner {
  int count = 3;
};

struct Settings {
  double length_m = 0.5;
  float share = 0.3f;
  std::size_t window = 10;
  bool on = false;
  std::string name;
  Colour colour = Colour::red;
  Inner inner;
};

const ConfigTable<Inner>& inner_fields() {
  static const ConfigTable<Inner> table = [] {
    ConfigTable<Inner> t;
    t.value("count", "", "how many", &Inner::count, Bound::at_least_one);
    return t;
  }();
  return table;
}

const ConfigTable<Settings>& fields() {
  static const ConfigTable<Settings> table = [] {
    ConfigTable<Settings> t;
    t.value("length_m", "m", "how long", &Settings::length_m, Bound::positive)
        .value("share", "", "a part of it", &Settings::share, Bound::fraction)
        .value("window", "", "samples", &Settings::window)
        .value("on", "", "switched on", &Settings::on)
        .value("name", "", "what it is called", &Settings::name)
        .choice("colour", kColourNames, "its colour", &Settings::colour)
        .section(
            "inner", inner_fields(), "the inner part", [](auto& s) -> auto& { return s.inner; })
        .check([](const Settings& s) {
          if (s.on && s.name.empty()) throw std::invalid_argument("a switched-on thing needs a name");
        });
    return t;
  }();
  return table;
}

std::string error_of(const char* text) {
  try {
    fields().from_json(nlohmann::json::parse(text), "f.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_config);
    return e.what();
  }
  return "";
}

TEST(ConfigTable, ReadsWhatTheSectionHoldsAndKeepsTheRest) {
  const Settings s = fields().from_json(
      nlohmann::json::parse(R"({"length_m": 2, "colour": "blue", "inner": {"count": 7}, "on": true, "name": "x"})"),
      "f.json");
  EXPECT_DOUBLE_EQ(s.length_m, 2.0);
  EXPECT_EQ(s.colour, Colour::blue);
  EXPECT_EQ(s.inner.count, 7);
  EXPECT_FLOAT_EQ(s.share, 0.3f);
  EXPECT_EQ(s.window, 10u);
}

TEST(ConfigTable, EveryMistakeNamesTheFileTheSectionAndTheKey) {
  EXPECT_EQ(error_of(R"({"lenght_m": 2})"), "f.json: unknown key 'lenght_m'");
  EXPECT_EQ(error_of(R"({"length_m": 0})"), "f.json: 'length_m' must be > 0");
  EXPECT_EQ(error_of(R"({"length_m": "2"})"), "f.json: 'length_m' must be a number");
  EXPECT_EQ(error_of(R"({"share": 1.5})"), "f.json: 'share' must be 0..1");
  EXPECT_EQ(error_of(R"({"window": -1})"), "f.json: 'window' must not be negative");
  EXPECT_EQ(error_of(R"({"window": 1.5})"), "f.json: 'window' must be an integer");
  EXPECT_EQ(error_of(R"({"inner": {"count": 4294967297}})"), "f.json: inner: 'count' is out of range");
  EXPECT_EQ(error_of(R"({"inner": {"count": -4294967297}})"), "f.json: inner: 'count' is out of range");
  EXPECT_EQ(error_of(R"({"share": 1e300})"), "f.json: 'share' is out of range");
  EXPECT_EQ(error_of(R"({"on": 1})"), "f.json: 'on' must be true or false");
  EXPECT_EQ(error_of(R"({"colour": "green"})"), "f.json: 'colour' unknown colour 'green' (expected red or blue)");
  EXPECT_EQ(error_of(R"({"inner": {"count": 0}})"), "f.json: inner: 'count' must be >= 1");
  EXPECT_EQ(error_of(R"({"inner": 3})"), "f.json: inner: must be a JSON object");
  EXPECT_EQ(error_of(R"({"on": true})"), "f.json: a switched-on thing needs a name");
}

TEST(ConfigTable, WritesBackWhatItReads) {
  Settings s;
  s.length_m = 1.25;
  s.colour = Colour::blue;
  s.inner.count = 9;
  const nlohmann::json j = fields().to_json(s);
  EXPECT_EQ(j.at("share"), 0.3);  // the float's shortest decimal, not 0.30000001192092896
  EXPECT_EQ(fields().to_json(fields().from_json(j, "back")), j);
}

TEST(ConfigTable, TheDescribedPrintReadsBackAndSaysEachFieldsUnitAndBound) {
  const std::string text = commented_json(fields().describe(Settings{}));
  EXPECT_NE(text.find("  // how long (> 0) [m]\n  \"length_m\": 0.5,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  // its colour (red or blue)\n  \"colour\": \"red\",\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  \"inner\": {\n    // how many (>= 1)\n    \"count\": 3\n  }\n}"), std::string::npos) << text;
  const nlohmann::json back = nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  EXPECT_EQ(back, fields().to_json(Settings{}));
}

TEST(ConfigTable, SettingsAreFoundByTheirDottedPath) {
  const nlohmann::json described = fields().describe(Settings{});
  ASSERT_NE(find_setting(described, "inner.count"), nullptr);
  EXPECT_EQ(find_setting(described, "inner.count")->at("value"), 3);
  EXPECT_TRUE(find_setting(described, "inner")->contains("section"));
  EXPECT_EQ(find_setting(described, "inner.cont"), nullptr);
  EXPECT_EQ(find_setting(described, "length_m.x"), nullptr);
  EXPECT_EQ(find_setting(described, ""), nullptr);
}

TEST(ConfigTable, AKeyTwiceIsRefusedWhenTheTableIsBuilt) {
  ConfigTable<Settings> t;
  t.value("length_m", "m", "how long", &Settings::length_m);
  EXPECT_THROW(t.value("length_m", "m", "again", &Settings::length_m), std::logic_error);
  EXPECT_THROW(t.section("length_m", inner_fields(), "a section", &Settings::inner), std::logic_error);
}

}  // namespace
}  // namespace swoop
