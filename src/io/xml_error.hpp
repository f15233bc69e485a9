#pragma once
// The message for an XML document tinyxml2 could not parse, shared by the readers of XML inputs
// (urdf_xml_check, tamp_xml): "not well-formed XML (NAME): details", at doc.ErrorLineNum().
#include <tinyxml2.h>

#include <string>

namespace asymov::io::detail {

inline std::string xmlParseError(const tinyxml2::XMLDocument& doc) {
  // ErrorStr() is "Error=NAME ErrorID=N (0xN) Line number=N: details"; keep the name and details.
  const std::string str = doc.ErrorStr();
  const auto details = str.find(": ", str.find("Line number="));
  return std::string("not well-formed XML (") + doc.ErrorName() + ")" +
         (details == std::string::npos ? "" : ": " + str.substr(details + 2));
}

}  // namespace asymov::io::detail
