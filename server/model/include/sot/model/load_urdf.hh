// Model from a URDF (parsed by urdfdom). The URDF root link becomes the free-flying base;
// revolute and continuous joints become state coordinates in document order; fixed joints
// are merged into their parent body and keep their link as a named frame. Every other
// joint type, a document urdfdom rejects, several roots, a link with two parents, a loop, or
// a mesh file that does not exist is a ModelError naming the file and the element.
#pragma once

#include <string>

#include <sot/model/model.hh>

namespace sot::model {

Model loadUrdf(const std::string& path);

// `sourceName` names the document in messages; meshes with relative paths are checked
// against `meshDirectory`, or not at all when it is empty.
Model loadUrdfString(const std::string& xml, const std::string& sourceName = "<string>",
                     const std::string& meshDirectory = "");

}  // namespace sot::model
