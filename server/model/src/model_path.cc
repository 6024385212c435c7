#include "sot/model/model_path.hh"

#include "sot/model/model_error.hh"

#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace sot::model {

bool isModelName(const std::string& word) {
  return !word.empty() && word.find('/') == std::string::npos && !word.ends_with(".urdf");
}

std::vector<std::string> modelFolders() {
  std::vector<std::string> folders;
  if (const char* path = std::getenv("SOT_MODEL_PATH")) {
    std::string_view rest(path);
    while (!rest.empty()) {
      const std::size_t colon = rest.find(':');
      const std::string_view folder = rest.substr(0, colon);
      if (!folder.empty()) folders.emplace_back(folder);
      rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    }
  }
  folders.emplace_back(SOT_SOURCE_MODEL_DIR);
  folders.emplace_back(SOT_INSTALL_MODEL_DIR);
  return folders;
}

std::string findModel(const std::string& name) {
  std::string tried;
  for (const std::string& folder : modelFolders()) {
    const std::filesystem::path file = std::filesystem::path(folder) / name / (name + ".urdf");
    std::error_code error;
    if (std::filesystem::is_regular_file(file, error)) return file.string();
    tried += (tried.empty() ? "" : ", ") + file.string();
  }
  throw ModelError("no model named '" + name + "': tried " + tried + " (set SOT_MODEL_PATH, or give a .urdf file)");
}

}  // namespace sot::model
