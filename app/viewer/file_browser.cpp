// Directory listing for the file dialog (see file_browser.h).
#include "file_browser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace sww::viewer {

namespace fs = std::filesystem;

bool is_mesh_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl" || ext == ".glb" ||
         ext == ".gltf";
}

Result<std::vector<BrowserEntry>> list_directory(const std::string& directory, bool show_all) {
  std::error_code ec;
  fs::directory_iterator it(directory, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    return Status(StatusCode::kIoError, directory + ": cannot list folder: " + ec.message());
  }
  std::vector<BrowserEntry> folders, files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code entry_ec;
    if (it->is_directory(entry_ec)) {
      folders.push_back({name, true, 0});
    } else if (show_all || is_mesh_file(name)) {
      const uintmax_t size = it->file_size(entry_ec);
      files.push_back({name, false, entry_ec ? 0 : size});
    }
  }
  const auto by_name = [](const BrowserEntry& a, const BrowserEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  std::vector<BrowserEntry> entries;
  entries.push_back({"..", true, 0});
  entries.insert(entries.end(), folders.begin(), folders.end());
  entries.insert(entries.end(), files.begin(), files.end());
  return entries;
}

}  // namespace sww::viewer
