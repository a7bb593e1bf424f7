#pragma once
// Parsing one YAML document (a scenario, a recording's sidecar) and checking what yaml-cpp lets
// through but a reader must not meet: a key that is a list or a mapping, a key given twice in one
// mapping (yaml-cpp keeps both and a lookup finds the first), text that is not UTF-8 (it would
// reach the JSON outputs), and nesting deeper than the parser's guard. Each is an InputError
// naming the file and line.

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <string>

namespace slidelab {

// The document in `text`; `file` names it in messages.
YAML::Node LoadYamlDocument(const std::string& text, const std::string& file);

// The checks above on a document already loaded (an override may have added nodes).
void CheckYamlDocument(const YAML::Node& root, const std::string& file);

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool IsUtf8(const std::string& text);

}  // namespace slidelab
