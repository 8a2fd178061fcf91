#include "airplane/io/atomic_file.hpp"

#include <gmock/gmock.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace airplane::test {
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

// A fresh, empty folder of its own for each test.
struct Folder {
  fs::path path;
  explicit Folder(const char* name)
      : path(fs::temp_directory_path() / (std::string("airplane-atomic-file-test-") + name + "-" +
                                          std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {}));
  }
};

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  Folder dir("commit");
  const fs::path out = dir.path / "out.csv";
  {
    AtomicFile f(out);
    f.stream() << "row\n";
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(dir.entries(), 1u);  // the temporary file
    f.commit();
  }
  EXPECT_EQ(contents(out), "row\n");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, LeavesAnEarlierFileAloneWhenNotCommitted) {
  Folder dir("abandon");
  const fs::path out = dir.path / "out.csv";
  std::ofstream(out) << "earlier\n";
  {
    AtomicFile f(out);
    f.stream() << "half a ro";
  }  // an exception, an error: destroyed without commit()
  EXPECT_EQ(contents(out), "earlier\n");
  EXPECT_EQ(dir.entries(), 1u);  // no temporary file left
}

TEST(AtomicFile, RefusesAMissingFolderOrAFolder) {
  Folder dir("refuse");
  EXPECT_THAT(input_error_of([&] { AtomicFile f(dir.path / "missing" / "out.csv"); }),
              HasSubstr("cannot write here: the folder"));
  EXPECT_THAT(input_error_of([&] { AtomicFile f(dir.path); }),
              HasSubstr("cannot write here: expected a file name, found a folder"));
}

TEST(AtomicFile, ReplacesTheTargetOfALinkAndKeepsTheLink) {
  Folder dir("link");
  const fs::path target = dir.path / "target.csv";
  const fs::path link = dir.path / "link.csv";
  std::ofstream(target) << "earlier\n";
  fs::create_symlink(target, link);
  AtomicFile f(link);
  f.stream() << "new\n";
  f.commit();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(contents(target), "new\n");
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(AtomicFile, WritesADeviceInPlace) {
  // Renaming over /dev/null would replace the device with a regular file (as root).
  struct stat before {};
  if (::stat("/dev/null", &before) != 0 || !S_ISCHR(before.st_mode))
    GTEST_SKIP() << "/dev/null is not a character device here";
  {
    AtomicFile f("/dev/null");
    EXPECT_TRUE(f.direct());
    f.stream() << "discarded\n";
    f.commit();
  }
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_rdev, before.st_rdev);
}

}  // namespace airplane::test
