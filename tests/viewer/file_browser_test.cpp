// File dialog listing: folders first, mesh files only, hidden entries left out.
#include "file_browser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sww::viewer {
namespace {

namespace fs = std::filesystem;

TEST(FileBrowser, MeshExtensions) {
  EXPECT_TRUE(is_mesh_file("a/bunny.obj"));
  EXPECT_TRUE(is_mesh_file("X.PLY"));
  EXPECT_TRUE(is_mesh_file("m.off"));
  EXPECT_TRUE(is_mesh_file("m.Stl"));
  EXPECT_TRUE(is_mesh_file("m.glb"));
  EXPECT_TRUE(is_mesh_file("m.GLTF"));
  EXPECT_FALSE(is_mesh_file("m.swg"));
  EXPECT_FALSE(is_mesh_file("obj"));
}

TEST(FileBrowser, ListsFoldersThenMeshFiles) {
  const fs::path dir = fs::temp_directory_path() / "sww_file_browser_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "zeta");
  fs::create_directories(dir / "alpha");
  fs::create_directories(dir / ".hidden");
  for (const char* name : {"b.obj", "a.ply", "notes.txt", ".secret.obj"}) {
    std::ofstream(dir / name) << "x";
  }
  Result<std::vector<BrowserEntry>> entries = list_directory(dir.string(), false);
  ASSERT_TRUE(entries.is_ok()) << entries.status().message();
  std::vector<std::string> names;
  for (const BrowserEntry& e : *entries) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"..", "alpha", "zeta", "a.ply", "b.obj"}));
  EXPECT_TRUE((*entries)[1].is_directory);
  EXPECT_EQ((*entries)[3].size_bytes, 1u);
  Result<std::vector<BrowserEntry>> all = list_directory(dir.string(), true);
  ASSERT_TRUE(all.is_ok());
  EXPECT_EQ(all->size(), 6u);  // notes.txt too
  fs::remove_all(dir);
}

TEST(FileBrowser, MissingFolderIsAnError) {
  Result<std::vector<BrowserEntry>> entries = list_directory("/nonexistent/sww/folder", false);
  ASSERT_FALSE(entries.is_ok());
  EXPECT_EQ(entries.status().code(), StatusCode::kIoError);
  EXPECT_NE(entries.status().message().find("/nonexistent/sww/folder"), std::string::npos);
}

}  // namespace
}  // namespace sww::viewer
