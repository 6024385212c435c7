#pragma once
// A CSV file with a header row, read back for the integration tests.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::simulator::testing {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  explicit CsvTable(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw std::runtime_error("no file " + path);
    std::string line;
    std::getline(file, line);
    header = split(line);
    while (std::getline(file, line)) {
      std::vector<double> row;
      for (const std::string& field : split(line)) row.push_back(std::stod(field));
      rows.push_back(row);
    }
  }

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error("no column " + name);
  }

  double last(const std::string& name) const { return rows.back()[column(name)]; }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    return fields;
  }
};

}  // namespace sot::simulator::testing
