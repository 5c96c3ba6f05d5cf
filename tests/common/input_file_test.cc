// Inputs that are not regular files (issue 16: /dev/zero or a FIFO as an input read for ever) are refused before a
// byte is read, with the file's name and what it is.
#include "common/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "common/json_fields.h"
#include "tests/temp_dir.h"

namespace locobench {
namespace {

std::string ReadError(const std::string& path) {
  try {
    ReadInputFile(path, "the suite file");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(InputFileTest, ARegularFileIsReadWhole) {
  const std::string path = (testing::UniqueTempDir("input-file") / "a.json").string();
  const std::string bytes("{\"a\": 1}\0tail", 13);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(ReadInputFile(path, "the suite file"), bytes);
  EXPECT_NO_THROW(CheckInputFile(path, "the suite file"));
}

TEST(InputFileTest, AFifoADeviceAndADirectoryAreRefusedWithoutBlocking) {
  const std::filesystem::path dir = testing::UniqueTempDir("input-file");
  const std::string fifo = (dir / "suite.json").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // No writer: a plain open would wait for one for ever.
  EXPECT_EQ(ReadError(fifo), fifo + ": the suite file must be a regular file, not a FIFO");
  EXPECT_EQ(ReadError("/dev/zero"), "/dev/zero: the suite file must be a regular file, not a device");
  EXPECT_EQ(ReadError(dir.string()), dir.string() + ": the suite file must be a regular file, not a directory");
  EXPECT_THROW(CheckInputFile(fifo, "the mesh"), InputError);
  EXPECT_THROW(CheckInputFile("/dev/zero", "the mesh"), InputError);
  // The JSON reader every format uses goes through it.
  try {
    ReadJsonFile("/dev/zero", "the robot file");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "/dev/zero: the robot file must be a regular file, not a device");
  }
}

TEST(InputFileTest, AMissingFileNamesItAndTheReason) {
  const std::string path = (testing::UniqueTempDir("input-file") / "none.json").string();
  EXPECT_EQ(ReadError(path), path + ": cannot open the suite file (No such file or directory)");
}

}  // namespace
}  // namespace locobench
