#include "airplane/report/json.hpp"

#include "support/test_support.hpp"

namespace airplane::test {

TEST(Json, DumpsNestedValuesOnOneLine) {
  const Json j = {{"a", 1.5},
                  {"s", "x\"y\n"},
                  {"n", 3},
                  {"b", true},
                  {"v", to_json(Vec3(1, 2, 3))},
                  {"nan", std::nan("")},
                  {"list", Json::array({{{"k", 0.1}}})},
                  {"empty", Json::object()}};
  EXPECT_EQ(dump(j, 0), R"({"a":1.5,"s":"x\"y\n","n":3,"b":true,"v":[1, 2, 3],"nan":null,)"
                        R"("list":[{"k":0.1}],"empty":{}})");
}

TEST(Json, PrettyPrintsWithNumbersInline) {
  const Json j = {{"m", to_json(Mat3(Mat3::Identity()))}, {"e", Json::array()}};
  EXPECT_EQ(dump(j),
            "{\n  \"m\": [\n    [1, 0, 0],\n    [0, 1, 0],\n    [0, 0, 1]\n  ],\n"
            "  \"e\": []\n}");
}

TEST(Json, NumbersHaveTwelveSignificantDigitsAndIntegersStayIntegers) {
  const Json j =
      Json::array({0.1 + 0.2, 1.0 / 3.0, 2.0, 1e-7, 123456789012345.0, static_cast<long long>(-4),
                   std::size_t{5}, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(dump(j), "[0.3, 0.333333333333, 2, 1e-07, 1.23456789012e+14, -4, 5, null]");
}

TEST(Json, KeepsTheOrderOfTheKeys) {
  Json j = {{"z", 1}, {"a", 2}};
  j["m"] = 3;
  EXPECT_EQ(dump(j, 0), R"({"z":1,"a":2,"m":3})");
}

TEST(Json, QuotesControlCharacters) { EXPECT_EQ(dump(Json("\x01"), 0), "\"\\u0001\""); }

}  // namespace airplane::test
