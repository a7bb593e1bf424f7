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
// Characters of keys and scalar values a check reads at most, aliases expanded: a scenario has a few
// thousand; a long key under an alias repeated a million times would be read a million times.
constexpr std::size_t kMaxVisitedTextBytes = 16'000'000;
// Levels of values inside each other at most: a scenario nests 4 (compare.tolerances.<engine>.<key>).
constexpr std::size_t kMaxDepth = 64;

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

namespace {

// A value the check still has to visit: its node, the entry of the mapping or list holding it, and
// its key there (a mapping's) or index (a list's). Paths are spelled from these links only for a
// message: an alias repeated a million times is a million links, not a million copies of its path.
struct Visit {
  YAML::Node node;
  std::size_t parent;  // index in the visits; npos for the root
  YAML::Node key;      // a mapping's key (keyed), else unused
  std::size_t index;   // a list's index
  bool keyed;          // held by a mapping
  std::size_t depth;
};

std::string PathOf(const std::vector<Visit>& visits, std::size_t at) {
  std::vector<std::string> parts;
  for (std::size_t i = at; i != std::string::npos && visits[i].parent != std::string::npos; i = visits[i].parent) {
    parts.push_back(visits[i].keyed ? visits[i].key.Scalar() : std::to_string(visits[i].index));
  }
  std::string path;
  for (auto part = parts.rbegin(); part != parts.rend(); ++part) path += (path.empty() ? "" : ".") + *part;
  return path;
}

}  // namespace

void CheckYamlDocument(const YAML::Node& root, const std::string& file) {
  std::vector<Visit> visits{{root, std::string::npos, YAML::Node(), 0, false, 0}};
  std::vector<std::size_t> pending{0};
  std::size_t text_bytes = 0;
  auto text_rule = [&](const YAML::Node& node, std::size_t at, const std::string& text) {
    // Every visit of an aliased value reads its text again: bounded in characters as in values.
    text_bytes += text.size();
    if (text_bytes > kMaxVisitedTextBytes) {
      throw InputError(file + ": holds more than " + std::to_string(kMaxVisitedTextBytes) +
                       " characters of keys and values (aliases inside aliases?); a scenario has a few thousand");
    }
    if (!IsUtf8(text)) {
      const std::string path = PathOf(visits, at);
      FailAt(file, node, path.empty() ? "<top level>" : path, "text must be UTF-8 (it is written to the JSON outputs)",
             Shown(text));
    }
  };
  while (!pending.empty()) {
    const std::size_t at = pending.back();
    pending.pop_back();
    if (visits.size() > kMaxVisitedNodes) {
      throw InputError(file + ": holds more than " + std::to_string(kMaxVisitedNodes) +
                       " values (aliases inside aliases?); a scenario has a few hundred");
    }
    const YAML::Node node = visits[at].node;
    const std::size_t depth = visits[at].depth;
    // The parser bounds the nesting of the text; an alias inside its own anchor (`a: &x {b: *x}`)
    // nests without end and is caught here.
    if (depth > kMaxDepth) {
      const std::string path = PathOf(visits, visits[at].parent);
      FailAt(file, node, path.size() > 80 ? path.substr(0, 80) + "..." : path,
             "values nest at most " + std::to_string(kMaxDepth) + " levels deep (a scenario nests 4)",
             "deeper: a value inside itself? (an alias inside its own anchor)");
    }
    if (node.IsScalar()) {
      text_rule(node, at, node.Scalar());
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        visits.push_back({node[i], at, YAML::Node(), i, false, depth + 1});
        pending.push_back(visits.size() - 1);
      }
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Node> seen;
      for (const auto& entry : node) {
        visits.push_back({entry.second, at, entry.first, 0, true, depth + 1});
        const std::size_t child = visits.size() - 1;
        if (!entry.first.IsScalar()) {
          const std::string path = PathOf(visits, at);
          FailAt(file, entry.first, path.empty() ? "<top level>" : path, "a key must be a single word",
                 entry.first.IsSequence() ? "a list" : entry.first.IsMap() ? "a mapping" : "an empty key");
        }
        const std::string& key = entry.first.Scalar();
        text_rule(entry.first, child, key);
        const auto [first, inserted] = seen.emplace(key, entry.first);
        if (!inserted) {
          FailAt(file, entry.first, PathOf(visits, child),
                 "is given twice in one mapping (first at line " + Line(first->second) + "); give it once", "'" + key + "'");
        }
        pending.push_back(child);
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
