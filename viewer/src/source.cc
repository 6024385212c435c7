#include <sot/viewer/source.hh>

#include <algorithm>
#include <cctype>

namespace sot::viewer {

bool isSignalName(std::string_view name) {
  const auto word = [](std::string_view part) {
    return !part.empty() && !std::isdigit(static_cast<unsigned char>(part[0])) &&
           std::all_of(part.begin(), part.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
  };
  const std::size_t dot = name.find('.');
  return dot != std::string_view::npos && word(name.substr(0, dot)) && word(name.substr(dot + 1));
}

}  // namespace sot::viewer
