// tvplan io — tinyxml2's parse errors in words (the scene reader's and the URDF reader's).
#pragma once

#include <tinyxml2.h>

#include <string>

namespace tvplan::io_detail {

/// tinyxml2's error `id` in words; `element` names the element in question ("<robot>").
std::string xml_error_words(tinyxml2::XMLError id, const std::string& element);

}  // namespace tvplan::io_detail
