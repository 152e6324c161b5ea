// The writer never leaves a file under the final name unless committed, and is byte-reproducible.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "h5file.hpp"

using namespace granular;
namespace fs = std::filesystem;

namespace {
std::string scratch(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("granular-h5-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}
void write(const std::string& path, bool fail_midway) {
  H5File f(path);
  f.provenance("test", {{"seed", std::int64_t{3}}});
  auto g = f.root().group("profiles");
  g.coordinate("time", {0.0, 0.5});
  g.coordinate("x", {0.25, 0.75, 1.25});
  if (fail_midway) throw std::runtime_error("simulated failure");
  g.variable("density", {"time", "x"}, std::vector<double>{1, 2, 3, 4, 5, 6});
  f.commit();
}
std::string bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(H5File, FailingWriterLeavesNothing) {
  const auto path = scratch("failed.h5");
  EXPECT_THROW(write(path, true), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find("failed.h5"), std::string::npos) << e.path();
}

TEST(H5File, CommitRenamesAndIsReproducible) {
  const auto a = scratch("a.h5"), b = scratch("b.h5");
  write(a, false);
  write(b, false);
  ASSERT_TRUE(fs::exists(a));
  EXPECT_FALSE(fs::exists(a + ".tmp-" + std::to_string(::getpid())));
  EXPECT_EQ(bytes(a), bytes(b));
}

TEST(H5File, ShapeMismatchIsAnError) {
  const auto path = scratch("bad.h5");
  H5File f(path);
  auto g = f.root().group("p");
  g.coordinate("x", {0.0, 1.0});
  EXPECT_THROW(g.variable("v", {"x"}, std::vector<double>{1, 2, 3}), std::runtime_error);
  EXPECT_THROW(g.variable("v2", {"y"}, std::vector<double>{1}), std::runtime_error);
}

TEST(H5File, UnwritablePathThrows) { EXPECT_THROW(H5File("/nonexistent/dir/x.h5"), std::runtime_error); }
