#include <sot/viewer/graph_drawing.hh>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace sot::viewer {

namespace {

std::string messageSvg(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '<')
      escaped += "&lt;";
    else if (c == '>')
      escaped += "&gt;";
    else if (c == '&')
      escaped += "&amp;";
    else
      escaped += c;
  }
  return R"(<svg xmlns="http://www.w3.org/2000/svg" width="400" height="30"><text x="4" y="20">)" + escaped +
         "</text></svg>";
}

}  // namespace

std::string drawGraph(const std::string& dot) {
  // dot reads its graph from a file of ours: mkstemp's template (its X's are the unique part).
  std::string path = (std::filesystem::temp_directory_path() / "sot-viewer-graph-XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) return messageSvg("cannot write the graph for dot");
  close(fd);
  {
    std::ofstream out(path);
    out << dot;
  }
  std::string svg;
  if (FILE* pipe = popen(("dot -Tsvg '" + path + "' 2>/dev/null").c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) svg.append(buffer, n);
    const int status = pclose(pipe);
    if (status != 0) svg.clear();
  }
  std::filesystem::remove(path);
  // dot's output starts with an XML prologue and a DOCTYPE; the page inserts the <svg> element.
  const std::size_t start = svg.find("<svg");
  return start == std::string::npos ? messageSvg("Graphviz's dot could not draw the graph") : svg.substr(start);
}

}  // namespace sot::viewer
