// The one error type of sot_model: the message names the file, joint, frame or sizes at fault.
#pragma once

#include <stdexcept>

namespace sot::model {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sot::model
