#include "io/xml_words.h"

namespace tvplan::io_detail {

/// tinyxml2's error `id` in words. An if chain, not a switch: tinyxml2's error enumeration
/// differs between its versions; codes not named here are a general "not well-formed XML".
std::string xml_error_words(tinyxml2::XMLError id, const std::string& element) {
  using namespace tinyxml2;
  if (id == XML_ERROR_EMPTY_DOCUMENT) return "the document is empty";
  if (id == XML_ERROR_MISMATCHED_ELEMENT) return element + " is not closed by a matching end tag";
  if (id == XML_ERROR_PARSING_ELEMENT) return element + " is malformed or not closed";
  if (id == XML_ERROR_PARSING_ATTRIBUTE) return "an attribute is malformed or repeated";
  if (id == XML_ERROR_PARSING_COMMENT) return "a comment is not closed";
  if (id == XML_ERROR_PARSING_TEXT) return "text is malformed (a stray '<' or '&'?)";
  if (id == XML_ERROR_PARSING_CDATA) return "a CDATA section is not closed";
  if (id == XML_ERROR_PARSING_DECLARATION) return "an <?xml ...?> declaration is malformed";
  if (id == XML_ERROR_PARSING_UNKNOWN) return "a <!...> construct is malformed or not closed";
  if (id == XML_ELEMENT_DEPTH_EXCEEDED) return "elements are nested deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH);
  return "a construct that is not well-formed XML";
}

}  // namespace tvplan::io_detail
