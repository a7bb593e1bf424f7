#include "core/io/yaml_document.h"

#include <map>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/io/yaml_reader.h"

namespace slidelab {

namespace {

// Nodes a check visits at most: an alias repeated inside aliases expands exponentially (a "billion
// laughs" document), and no scenario has near this many values.
constexpr std::size_t kMaxVisitedNodes = 1'000'000;

std::string Line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? std::string("--set") : std::to_string(mark.line + 1);
}

std::string Shown(const std::string& text) {
  std::string shown;
  for (unsigned char c : text.substr(0, 40)) {
    if (c >= 0x20 && c < 0x7f) {
      shown += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      shown += "\\x";
      shown += hex[c >> 4];
      shown += hex[c & 15];
    }
  }
  return "'" + shown + (text.size() > 40 ? "...'" : "'");
}

}  // namespace

bool IsUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned long code = 0, least = 0;
    if ((c & 0xe0) == 0xc0) length = 2, code = c & 0x1f, least = 0x80;
    else if ((c & 0xf0) == 0xe0) length = 3, code = c & 0x0f, least = 0x800;
    else if ((c & 0xf8) == 0xf0) length = 4, code = c & 0x07, least = 0x10000;
    else return false;
    if (i + length > n) return false;
    for (std::size_t k = 1; k < length; ++k) {
      if ((s[i + k] & 0xc0) != 0x80) return false;
      code = (code << 6) | (s[i + k] & 0x3f);
    }
    if (code < least || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += length;
  }
  return true;
}

void CheckYamlDocument(const YAML::Node& root, const std::string& file) {
  std::vector<std::pair<YAML::Node, std::string>> pending{{root, ""}};
  std::size_t visited = 0;
  auto text_rule = [&](const YAML::Node& node, const std::string& path, const std::string& text) {
    if (!IsUtf8(text)) {
      FailAt(file, node, path.empty() ? "<top level>" : path, "text must be UTF-8 (it is written to the JSON outputs)",
             Shown(text));
    }
  };
  while (!pending.empty()) {
    const auto [node, path] = pending.back();
    pending.pop_back();
    if (++visited > kMaxVisitedNodes) {
      throw InputError(file + ": holds more than " + std::to_string(kMaxVisitedNodes) +
                       " values (aliases inside aliases?); a scenario has a few hundred");
    }
    if (node.IsScalar()) {
      text_rule(node, path, node.Scalar());
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) pending.emplace_back(node[i], (path.empty() ? "" : path + ".") + std::to_string(i));
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Node> seen;
      for (const auto& entry : node) {
        if (!entry.first.IsScalar()) {
          FailAt(file, entry.first, path.empty() ? "<top level>" : path, "a key must be a single word",
                 entry.first.IsSequence() ? "a list" : entry.first.IsMap() ? "a mapping" : "an empty key");
        }
        const std::string key = entry.first.Scalar();
        const std::string key_path = path.empty() ? key : path + "." + key;
        text_rule(entry.first, key_path, key);
        const auto [first, inserted] = seen.emplace(key, entry.first);
        if (!inserted) {
          FailAt(file, entry.first, key_path,
                 "is given twice in one mapping (first at line " + Line(first->second) + "); give it once", "'" + key + "'");
        }
        pending.emplace_back(entry.second, key_path);
      }
    }
  }
}

YAML::Node LoadYamlDocument(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& error) {
    throw InputError(file + ":" + std::to_string(error.mark.line + 1) + ": not valid YAML: nested more than " +
                     std::to_string(error.depth() - 1) + " levels deep (a scenario nests 4)");
  } catch (const YAML::Exception& error) {
    throw InputError(file + ":" + std::to_string(error.mark.line + 1) + ": not valid YAML: " + error.msg);
  }
  CheckYamlDocument(root, file);
  return root;
}

}  // namespace slidelab
