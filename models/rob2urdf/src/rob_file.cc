#include "rob_file.hh"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sot::tools {
namespace {

using Keywords = std::map<std::string, std::vector<std::string>>;

std::vector<std::string> tokenize(const std::string& line) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
    } else if (line[i] == '"') {
      const std::size_t end = line.find('"', i + 1);
      tokens.push_back(line.substr(i + 1, end - i - 1));
      i = end == std::string::npos ? line.size() : end + 1;
    } else {
      std::size_t end = i;
      while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
      tokens.push_back(line.substr(i, end - i));
      i = end;
    }
  }
  return tokens;
}

Keywords readKeywords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  Keywords keywords;
  std::string line, logical;
  while (std::getline(in, line)) {
    const bool continues = !line.empty() && line.back() == '\\';
    logical += continues ? line.substr(0, line.size() - 1) + " " : line;
    if (continues) continue;
    auto tokens = tokenize(logical);
    logical.clear();
    if (tokens.empty() || tokens.front().starts_with('#')) continue;
    const std::string key = tokens.front();
    tokens.erase(tokens.begin());
    keywords[key] = std::move(tokens);
  }
  return keywords;
}

class KeywordReader {
 public:
  KeywordReader(const std::string& path, Keywords keywords, std::size_t linkCount)
      : path_(path), keywords_(std::move(keywords)), linkCount_(linkCount) {}

  const std::vector<std::string>& values(const std::string& key, std::size_t perLink) const {
    const auto it = keywords_.find(key);
    if (it == keywords_.end()) throw std::runtime_error(path_ + ": missing keyword '" + key + "'");
    if (it->second.size() != perLink * linkCount_) {
      throw std::runtime_error(path_ + ": '" + key + "' has " + std::to_string(it->second.size()) +
                               " values, expected " + std::to_string(perLink * linkCount_));
    }
    return it->second;
  }

  double number(const std::string& key, std::size_t perLink, std::size_t link, std::size_t k) const {
    const std::string& text = values(key, perLink)[link * perLink + k];
    if (text == "inf") return INFINITY;
    if (text == "-inf") return -INFINITY;
    try {
      std::size_t used = 0;
      const double value = std::stod(text, &used);
      if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
    throw std::runtime_error(path_ + ": '" + key + "' value '" + text + "' is not a number");
  }

  template <std::size_t N> std::array<double, N> numbers(const std::string& key, std::size_t link) const {
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = number(key, N, link, k);
    return out;
  }

 private:
  std::string path_;
  Keywords keywords_;
  std::size_t linkCount_;
};

}  // namespace

RobFile readRobFile(const std::string& path) {
  Keywords keywords = readKeywords(path);
  const auto names = keywords.find("links");
  if (names == keywords.end()) throw std::runtime_error(path + ": missing keyword 'links'");
  const std::vector<std::string> linkNames = names->second;
  const KeywordReader reader(path, std::move(keywords), linkNames.size());

  RobFile rob;
  for (std::size_t i = 0; i < linkNames.size(); ++i) {
    RobLink link;
    link.name = linkNames[i];
    link.parent = static_cast<int>(reader.number("parents", 1, i, 0));
    link.axis = reader.numbers<3>("axis", i);
    link.jointType = reader.values("jointtype", 1)[i].at(0);
    const auto transform = reader.numbers<12>("Tparent", i);
    std::copy(transform.begin(), transform.begin() + 9, link.parentRotation.begin());
    std::copy(transform.begin() + 9, transform.end(), link.parentTranslation.begin());
    link.qMinDeg = reader.number("qmindeg", 1, i, 0);
    link.qMaxDeg = reader.number("qmaxdeg", 1, i, 0);
    link.geometry = reader.values("geometry", 1)[i];
    link.mass = reader.number("mass", 1, i, 0);
    link.com = reader.numbers<3>("com", i);
    link.inertia = reader.numbers<9>("inertia", i);
    link.torqueMax = reader.number("torquemax", 1, i, 0);
    link.velocityMax = reader.number("velmax", 1, i, 0);
    if (link.parent >= static_cast<int>(i)) {
      throw std::runtime_error(path + ": link '" + link.name + "' has parent " + std::to_string(link.parent) +
                               ", links must follow their parent");
    }
    rob.links.push_back(std::move(link));
  }
  return rob;
}

}  // namespace sot::tools
