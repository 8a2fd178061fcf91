#include "airplane/io/text_file.hpp"

#include <gmock/gmock.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/test_support.hpp"

namespace airplane::test {
using ::testing::HasSubstr;

TEST(TextFile, RefusesWhatIsNotAFileOfText) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_THAT(input_error_of([&] { read_text_file(dir); }),
              HasSubstr("expected a file, found a directory"));
  EXPECT_THAT(input_error_of([] { read_text_file("no/such/file.toml"); }),
              HasSubstr("no/such/file.toml: no such file"));
  EXPECT_THAT(input_error_of([] { check_text(std::string("a\nb\0c", 5), "x.toml"); }),
              HasSubstr("x.toml:2: expected a text file, found a NUL byte"));
  // An overlong encoding of '/' and a lone continuation byte are not UTF-8.
  EXPECT_THAT(input_error_of([] { check_text("\xC0\xAF", "x.toml"); }),
              HasSubstr("x.toml:1: expected UTF-8 text, found the byte 0xC0"));
  EXPECT_THAT(input_error_of([] { check_text("ok\n\x80", "x.toml"); }),
              HasSubstr("x.toml:2: expected UTF-8 text, found the byte 0x80"));
  EXPECT_EQ(input_error_of([] { check_text("caf\xC3\xA9 \xE2\x82\xAC", "x.toml"); }), "");
}

TEST(TextFile, RefusesAnEndlessFile) {
  // A device that never ends is read up to the limit, not until memory runs out.
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  EXPECT_THAT(input_error_of([] { read_text_file("/dev/zero"); }),
              HasSubstr("/dev/zero: expected a text file of at most 64 MiB, found a larger one"));
}

TEST(TextFile, ReadsAWholeFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("airplane-text-file-test-" + std::to_string(::getpid()) + ".txt");
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "line " + std::to_string(i) + "\n";  // > one chunk
  std::ofstream(path, std::ios::binary) << text;
  EXPECT_EQ(read_text_file(path), text);
  std::filesystem::remove(path);
}

}  // namespace airplane::test
