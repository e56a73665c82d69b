// What the URDF and SRDF loaders share: a model file's text, and urdfdom's parse with its
// error message captured instead of printed.
//
// urdfdom reports parse errors through console_bridge, whose output handler and log level are
// process-wide; parseUrdfModel swaps them under one mutex, so loaders may run on several
// threads (jetddp grid).
//
//   const std::string xml = jetddp::readModelFile("URDF", path);   // "URDF <path>: cannot open the
//   file" std::string why; urdf::ModelInterfaceSharedPtr model = jetddp::parseUrdfModel(xml, why);
//   // null: see `why`
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace jetddp {

// The whole file; InvalidInput "<what> <path>: cannot open the file" when it cannot be read.
std::string readModelFile(const std::string& what, const std::string& path);

// "" when `text` is UTF-8 without NUL bytes (all TinyXML parses safely), else what is wrong
// ("byte 17 is not valid UTF-8").
std::string invalidXmlText(const std::string& text);

// The parsed model, or null with the reason in `error`: the text is not UTF-8, the joints do
// not form a tree (a link its own parent, two parents, a cycle), or urdfdom's first error
// message ("urdfdom: ..."; "" if it gave none).
urdf::ModelInterfaceSharedPtr parseUrdfModel(const std::string& xml, std::string& error);

}  // namespace jetddp
