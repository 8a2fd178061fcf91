#include "airplane/io/csv.hpp"

#include <sstream>

#include "airplane/report/sweep_csv.hpp"
#include "support/test_support.hpp"

namespace airplane::test {

TEST(FlightCsv, HeaderNamesEveryColumnWithItsUnit) {
  std::ostringstream out;
  FlightCsvWriter w(out);
  std::string header = out.str();
  EXPECT_EQ(header.substr(0, 30), "t_s,p_rad_s,q_rad_s,r_rad_s,ph");
  for (const char* c : flight_columns) {
    const std::string name(c);
    const auto unit = name.substr(name.find('_') + 1);
    EXPECT_FALSE(unit.empty()) << name;
  }
}

TEST(FlightCsv, RowsAreInTheColumnsUnits) {
  State x;
  x.p_n = Vec3(100 * units::ft, -50 * units::ft, -5000 * units::ft);
  x.q_nb = quat_from_euler({5 * units::deg, -3 * units::deg, 20 * units::deg});
  x.v_b = Vec3(140, 0, -4) * units::ft_s;
  x.omega_b = Vec3(0.01, -0.02, 0.03);
  const auto v = flight_row(12.5, x);
  const auto col = [&](const char* name) {
    for (std::size_t i = 0; i < flight_columns.size(); ++i)
      if (std::string(flight_columns[i]) == name) return v[i];
    return std::nan("");
  };
  EXPECT_EQ(col("t_s"), 12.5);
  EXPECT_EQ(col("r_rad_s"), 0.03);
  EXPECT_TRUE(near(col("phi_deg"), 5, 1e-12));
  EXPECT_TRUE(near(col("psi_deg"), 20, 1e-12));
  EXPECT_TRUE(near(col("altitude_ft"), 5000, 1e-12));
  EXPECT_TRUE(near(col("x_ft"), 100, 1e-12));
  EXPECT_TRUE(near(col("y_ft"), -50, 1e-12));
  EXPECT_TRUE(near(col("u_ft_s"), 140, 1e-12));
  EXPECT_TRUE(near(col("alpha_deg"), std::atan2(-4.0, 140.0) / units::deg, 1e-12));
  EXPECT_TRUE(near(col("tas_kt"), std::hypot(140.0, 4.0) * units::ft_s / units::kt, 1e-12));
  EXPECT_LT(col("cas_kt"), col("tas_kt"));
}

}  // namespace airplane::test

namespace airplane::test {

TEST(Csv, QuotesOnlyFieldsThatNeedIt) {
  EXPECT_EQ(csv_quote("plain"), "plain");
  EXPECT_EQ(csv_quote(""), "");
  EXPECT_EQ(csv_quote("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_quote("say \"no\""), "\"say \"\"no\"\"\"");
  EXPECT_EQ(csv_quote("two\nlines"), "\"two\nlines\"");
}

// A sweep's CSV: one header naming the value's key, then one line per case with as many
// fields, a failed case included (with its reason, quoted when it holds a comma).
TEST(SweepCsv, HasOneLinePerCaseWithTheHeadersFields) {
  const auto fields = [](const std::string& line) {
    std::size_t n = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  for (bool neutral : {false, true}) {
    const std::string header =
        sweep_csv_header(neutral ? "panel.x.area_ft2" : "dihedral_deg", neutral);
    ASSERT_EQ(header.back(), '\n');
    CaseResult failed;
    failed.value = 3.5;
    failed.error = "no trim: the pitching moment never vanishes, CG too far aft";
    const std::string row = sweep_csv_row(failed, neutral);
    EXPECT_EQ(fields(header), fields(row)) << header << row;
    EXPECT_EQ(row.rfind("3.5,false,", 0), 0u) << row;
    EXPECT_NE(row.find("\"no trim: the pitching moment never vanishes, CG too far aft\""),
              std::string::npos);
    EXPECT_EQ(header.find("neutral_dihedral_deg") != std::string::npos, neutral);
  }
}

}  // namespace airplane::test
