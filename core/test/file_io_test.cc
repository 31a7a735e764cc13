#include "core/file_io.h"

#include <cstdlib>

#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(FileIoTest, AtomicWriteThenReadRoundTrips) {
  const std::string dir = JoinPath(std::getenv("TEST_TMPDIR"), "a/b");
  ASSERT_TRUE(MakeDirs(dir).ok());
  const std::string path = JoinPath(dir, "x.txt");
  ASSERT_TRUE(WriteFileAtomic(path, "hello\n").ok());
  ASSERT_TRUE(WriteFileAtomic(path, "world\n").ok());
  auto text = ReadFileToString(path);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, "world\n");
}

TEST(FileIoTest, MissingFileNamesThePath) {
  auto text = ReadFileToString("/nonexistent/spec.textproto");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(text.status().message().find("/nonexistent/spec.textproto"),
            std::string::npos);
}

TEST(FileIoTest, DirNameAndJoin) {
  EXPECT_EQ(DirName("a/b/c.json"), "a/b");
  EXPECT_EQ(DirName("c.json"), "");
  EXPECT_EQ(JoinPath("a/", "b"), "a/b");
  EXPECT_EQ(JoinPath("a", "/b"), "/b");
}

}  // namespace
}  // namespace aio
