// User text echoed in messages: cut to a readable length, control bytes shown as \xNN.
#pragma once

#include <string>
#include <string_view>

namespace sot::script {

std::string shownText(std::string_view text, std::size_t limit = 64);

}  // namespace sot::script
