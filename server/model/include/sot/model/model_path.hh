// Where a robot model given by name rather than by file is found at run time (`dyn.load hrp2`,
// PatternGenerator's default model): NAME/NAME.urdf in each folder of $SOT_MODEL_PATH
// (':'-separated), then in the source tree's models, then in the install prefix's
// share/sot/models. The first that exists wins.
#pragma once

#include <string>
#include <vector>

namespace sot::model {

// A word without '/' that does not end in ".urdf" names a model ("hrp2"); anything else is a file.
bool isModelName(const std::string& word);
std::vector<std::string> modelFolders();
// The URDF of the named model; throws ModelError listing every path tried.
std::string findModel(const std::string& name);

}  // namespace sot::model
