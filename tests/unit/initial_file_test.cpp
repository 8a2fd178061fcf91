#include "airplane/io/initial_file.hpp"

#include <gmock/gmock.h>

#include "support/test_support.hpp"

namespace airplane::test {
using ::testing::HasSubstr;

TEST(InitialFile, ReadsTheStateInFileUnits) {
  const State x = parse_initial(R"(
velocity_body_ft_s = [140, 2, -4]
rates_body_deg_s = [1, 0, -2]
euler_deg = [10, -3, 90]
altitude_ft = 5000
)",
                                "i.toml");
  EXPECT_TRUE(near_all(x.v_b, Vec3(140, 2, -4) * units::ft, 1e-15));
  EXPECT_TRUE(near_all(x.omega_b, Vec3(1, 0, -2) * units::deg, 1e-15));
  EXPECT_TRUE(near(altitude(x), 5000 * units::ft, 1e-15));
  const EulerAngles e = euler_from_quat(x.q_nb);
  EXPECT_TRUE(near(e.phi, 10 * units::deg, 1e-12));
  EXPECT_TRUE(near(e.psi, 90 * units::deg, 1e-12));
}

TEST(InitialFile, AcceptsSIKeys) {
  const State x = parse_initial(R"(
velocity_body_m_s = [40, 0, 1]
rates_body_rad_s = [0, 0.1, 0]
euler_rad = [0, 0.05, 0]
altitude_m = 1000
position_ne_m = [10, -20]
)",
                                "i.toml");
  EXPECT_TRUE(near_all(x.p_n, Vec3(10, -20, -1000), 1e-15));
  EXPECT_TRUE(near(x.omega_b.y(), 0.1, 1e-15));
}

TEST(InitialFile, ErrorsNameTheKey) {
  const auto err = [](const char* text) {
    return input_error_of([&] { parse_initial(text, "i.toml"); });
  };
  EXPECT_THAT(err("rates_body_deg_s = [0,0,0]\neuler_deg = [0,0,0]\naltitude_ft = 1\n"),
              HasSubstr("initial state: missing key velocity_body_ft_s, velocity_body_m_s or "
                        "velocity_body_kt"));
  EXPECT_THAT(err("velocity_body_ft_s = [1,0,0]\nrates_body_deg_s = [0,0,0]\n"
                  "euler_deg = [0,0,0]\naltitude_ft = 1\nspeed = 3\n"),
              HasSubstr("i.toml:5:1: initial state: unknown key 'speed'"));
  EXPECT_THAT(err("velocity_body_ft_s = [1,0]\n"), HasSubstr("i.toml:1:22"));
  EXPECT_THAT(err("# nothing\n"),
              HasSubstr("i.toml: the file is empty: expected an initial state"));
  EXPECT_THAT(err("velocity_body_ft_s = [1,0,0]\nrates_body_deg_s = [0,0,0]\n"
                  "euler_deg = [0,0,0]\naltitude_ft = 300000\n"),
              HasSubstr("i.toml:4:15: initial state: altitude_ft: expected a value within the "
                        "standard atmosphere, -5 km ... 80 km (-16404 ... 262467 ft), "
                        "found 300000"));
  EXPECT_THAT(err("velocity_body_ft_s = [1,0,0]\nrates_body_deg_s = [0,0,0]\n"
                  "euler_deg = [0,0,0]\naltitude_ft = 1\nposition_ne_m = [1, 2, 3]\n"),
              HasSubstr("i.toml:5:17: initial state: position_ne_m: expected an array of 2 numbers "
                        "[north, east], found an array of 3"));
  EXPECT_THAT(err("velocity_body_ft_s = [1,0,0]\nrates_body_deg_s = [0,inf,0]\n"
                  "euler_deg = [0,0,0]\naltitude_ft = 1\n"),
              HasSubstr("i.toml:2:23: initial state: rates_body_deg_s: expected a finite number, "
                        "found inf"));
}

}  // namespace airplane::test
