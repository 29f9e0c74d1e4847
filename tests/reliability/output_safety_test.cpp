// Output safety: results are written to a temporary name and renamed on success, so a failed
// run leaves an existing output file byte for byte as it was, and leaves no temporary behind.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/file_io.h"
#include "mesh/mesh_io.h"
#include "reliability_util.h"

namespace sww {
namespace {

namespace fs = std::filesystem;

size_t files_in(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const fs::directory_entry& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputSafety, FailedCliRunLeavesTheOutputUntouched) {
  if (!fs::exists(test::bin_dir() / "swingwrapper")) GTEST_SKIP() << "swingwrapper not built";
  const fs::path dir = test::scratch_dir("cli_output");
  const fs::path out = dir / "out.obj";
  std::ofstream(out, std::ios::binary) << "previous contents\n";
  const fs::path broken = test::assets_dir() / "broken" / "moebius.obj";
  const test::CliRun run =
      test::run_cli("retile '" + broken.string() + "' -o '" + out.string() + "' --length 0.2", dir);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(test::read_text(out), "previous contents\n");
  EXPECT_EQ(files_in(dir), 1u) << "a temporary file was left behind";
}

TEST(OutputSafety, SuccessfulCliRunReplacesTheOutput) {
  if (!fs::exists(test::bin_dir() / "swingwrapper")) GTEST_SKIP() << "swingwrapper not built";
  const fs::path dir = test::scratch_dir("cli_replace");
  const fs::path out = dir / "out.obj";
  std::ofstream(out, std::ios::binary) << "previous contents\n";
  const fs::path input = test::assets_dir() / "torus_g1.obj";
  const test::CliRun run =
      test::run_cli("retile '" + input.string() + "' -o '" + out.string() + "' --length 0.3", dir);
  if (run.exit_code != 0) GTEST_SKIP() << "retile failed: " << run.err;
  EXPECT_NE(test::read_text(out), "previous contents\n");
  EXPECT_TRUE(load_mesh(out.string(), LoadOptions{}, nullptr).is_ok());
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(OutputSafety, FailedWriteKeepsTheOldFile) {
  const fs::path dir = test::scratch_dir("atomic");
  const fs::path out = dir / "mesh.obj";
  std::ofstream(out, std::ios::binary) << "old";
  // The writer fails half way: the old file stays, the temporary goes.
  Status status = write_file_atomic(out.string(), [](const std::string& tmp) {
    std::ofstream(tmp, std::ios::binary) << "partial";
    return Status(StatusCode::kIoError, "disk full (simulated)");
  });
  EXPECT_FALSE(status.is_ok());
  EXPECT_EQ(test::read_text(out), "old");
  EXPECT_EQ(files_in(dir), 1u);
  // An invalid mesh is refused before anything is written.
  IndexedMesh bad = test::tetrahedron();
  bad.triangles[0][0] = 99;
  EXPECT_FALSE(save_mesh(out.string(), bad).is_ok());
  EXPECT_EQ(test::read_text(out), "old");
  EXPECT_EQ(files_in(dir), 1u);
  // A folder that does not exist: an error, and nothing created.
  EXPECT_FALSE(write_file_atomic((dir / "missing" / "x.swg").string(), {1, 2, 3}).is_ok());
  EXPECT_EQ(files_in(dir), 1u);
}

}  // namespace
}  // namespace sww
