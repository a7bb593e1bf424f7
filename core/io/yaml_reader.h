#pragma once
// Typed, checked reading of one YAML mapping: every error names the file, line, key path, rule and
// value; keys left unread are reported as unknown. The scenario loader and the section registry use it.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace slidelab {

// Where a node came from: "file:line" or "--set" for a command-line override.
std::string DescribeLocation(const std::string& file, const YAML::Node& node);

// "FILE:LINE" of a dotted key path (compare.lowpass_hz) in a YAML file, for a rule checked after
// loading; just "FILE" when the file does not hold the key (it came from --set or a default) or
// cannot be read again.
std::string LocateKeyInFile(const std::string& file, const std::string& dotted_path);

// Throws InputError "FILE:LINE: PATH: RULE (got VALUE)".
[[noreturn]] void FailAt(const std::string& file, const YAML::Node& node, const std::string& path,
                         const std::string& rule, const std::string& value);

// The known key nearest to `key` by edit distance (insertions, deletions, substitutions and swaps of
// two neighbours each count 1), when it is near enough to be a typo of it: at most 2 edits and
// fewer than half the key's length. "" when none is.
std::string NearestKnownKey(const std::string& key, const std::vector<std::string>& known);

// "; did you mean `body`?" for the nearest known key, or "" when none is near.
std::string DidYouMean(const std::string& key, const std::vector<std::string>& known);

class MappingReader {
 public:
  // `node` may be null or undefined (an absent section): it then reads as an empty mapping.
  MappingReader(YAML::Node node, std::string path, const std::string& file);

  bool has(const std::string& key) const;
  // A finite number; the default applies when the key is absent, else the key is required.
  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  int integer(const std::string& key, std::optional<int> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  std::vector<double> numbers(const std::string& key);  // a sequence of finite numbers
  // One of the named choices, mapped to its value.
  template <typename Enum>
  Enum choice(const std::string& key, std::initializer_list<std::pair<const char*, Enum>> choices,
              std::optional<Enum> fallback = std::nullopt);

  MappingReader child(const std::string& key, bool required = false);
  // The mappings of a sequence, each with its path "key.i".
  std::vector<MappingReader> children(const std::string& key, bool required = false);

  // Rules on a value already read (they fail at the key's line).
  void require(bool ok, const std::string& key, const std::string& rule, double value) const;
  // The same on item `index` of the list at `key`, failing at the item's own line (or at --set).
  void require_item(bool ok, const std::string& key, std::size_t index, const std::string& rule, double value) const;
  [[noreturn]] void fail(const std::string& key, const std::string& rule, const std::string& value) const;

  // Throws for the first key that was never read: it is unknown here (with the nearest key read).
  void reject_unknown() const;
  // Throws "KEY: RULE (got nothing)" for a required key that is absent, unless a key present but
  // not yet read is a typo of it: that one is reported first, as unknown ("did you mean `KEY`?").
  [[noreturn]] void fail_required(const std::string& key, const std::string& rule) const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node scalar_node(const std::string& key);
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  std::set<std::string> read_;
};

template <typename Enum>
Enum MappingReader::choice(const std::string& key,
                           std::initializer_list<std::pair<const char*, Enum>> choices,
                           std::optional<Enum> fallback) {
  std::string names;
  for (const auto& [name, value] : choices) names += (names.empty() ? "" : " | ") + std::string(name);
  if (!has(key)) {
    if (fallback) {
      read_.insert(key);
      return *fallback;
    }
    fail_required(key, "is required (one of " + names + ")");
  }
  const std::string given = text(key);
  for (const auto& [name, value] : choices) {
    if (given == name) return value;
  }
  fail(key, "must be one of " + names, "'" + given + "'");
}

}  // namespace slidelab
