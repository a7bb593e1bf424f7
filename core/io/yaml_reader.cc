#include "core/io/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/base/error.h"

namespace slidelab {

std::string DescribeLocation(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  if (mark.is_null()) return file.empty() ? "--set" : file + ": --set";
  return (file.empty() ? std::string("<scenario>") : file) + ":" + std::to_string(mark.line + 1);
}

std::string LocateKeyInFile(const std::string& file, const std::string& dotted_path) {
  try {
    YAML::Node node = YAML::LoadFile(file);
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = dotted_path.find('.', start);
      const std::string part = dotted_path.substr(start, dot - start);
      if (!node.IsMap() || !node[part].IsDefined()) return file;
      // The key's own node carries the line of its value; the key itself is on the same line.
      node.reset(node[part]);
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    return DescribeLocation(file, node);
  } catch (const YAML::Exception&) {
    return file;
  }
}

void FailAt(const std::string& file, const YAML::Node& node, const std::string& path,
            const std::string& rule, const std::string& value) {
  throw InputError(DescribeLocation(file, node) + ": " + path + ": " + rule + " (got " + value + ")");
}

namespace {

bool ParseDouble(const std::string& text, double* out) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, *out);
  if (error == std::errc() && end == last) return true;
  // YAML's spellings of infinity and NaN parse as numbers so they can be rejected as non-finite.
  if (text == ".inf" || text == "+.inf" || text == ".Inf") *out = HUGE_VAL;
  else if (text == "-.inf" || text == "-.Inf") *out = -HUGE_VAL;
  else if (text == ".nan" || text == ".NaN" || text == "nan" || text == "NaN") *out = NAN;
  else return false;
  return true;
}

// Optimal string alignment distance: Levenshtein plus the swap of two neighbouring letters.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string NearestKnownKey(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;  // more than 2 edits is not a typo
  for (const auto& candidate : known) {
    const std::size_t distance = EditDistance(key, candidate);
    if (distance < best_distance && 2 * distance < key.size()) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string DidYouMean(const std::string& key, const std::vector<std::string>& known) {
  const std::string nearest = NearestKnownKey(key, known);
  return nearest.empty() ? "" : "; did you mean `" + nearest + "`?";
}

MappingReader::MappingReader(YAML::Node node, std::string path, const std::string& file)
    : node_(std::move(node)), path_(std::move(path)), file_(&file) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    FailAt(file, node_, path_.empty() ? "<top level>" : path_, "must be a mapping of keys", "a " +
           std::string(node_.IsSequence() ? "list" : "scalar"));
  }
}

std::string MappingReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool MappingReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void MappingReader::fail(const std::string& key, const std::string& rule, const std::string& value) const {
  YAML::Node at = node_.IsMap() && node_[key].IsDefined() ? node_[key] : node_;
  FailAt(*file_, at, key_path(key), rule, value);
}

void MappingReader::require(bool ok, const std::string& key, const std::string& rule, double value) const {
  if (ok) return;
  char text[64];
  auto [end, error] = std::to_chars(text, text + sizeof text, value);
  fail(key, rule, error == std::errc() ? std::string(text, end) : std::string("?"));
}

void MappingReader::require_item(bool ok, const std::string& key, std::size_t index, const std::string& rule,
                                 double value) const {
  if (ok) return;
  char text[64];
  auto [end, error] = std::to_chars(text, text + sizeof text, value);
  const YAML::Node list = node_.IsMap() ? node_[key] : YAML::Node();
  const YAML::Node item = list.IsSequence() && index < list.size() ? list[index] : list;
  FailAt(*file_, item, key_path(key) + "." + std::to_string(index), rule,
         error == std::errc() ? std::string(text, end) : std::string("?"));
}

YAML::Node MappingReader::scalar_node(const std::string& key) {
  read_.insert(key);
  YAML::Node value = node_[key];
  if (!value.IsScalar()) fail(key, "must be a single value", value.IsSequence() ? "a list" : "a mapping");
  return value;
}

double MappingReader::number(const std::string& key, std::optional<double> fallback) {
  if (!has(key)) {
    read_.insert(key);
    if (fallback) return *fallback;
    fail_required(key, "is required (a number)");
  }
  const std::string text = scalar_node(key).Scalar();
  double value = 0.0;
  if (!ParseDouble(text, &value)) fail(key, "must be a number", "'" + text + "'");
  if (!std::isfinite(value)) fail(key, "must be finite", text);
  return value;
}

int MappingReader::integer(const std::string& key, std::optional<int> fallback) {
  const double value = number(key, fallback ? std::optional<double>(*fallback) : std::nullopt);
  if (value != std::floor(value) || std::abs(value) > 1e9) require(false, key, "must be a whole number", value);
  return static_cast<int>(value);
}

bool MappingReader::boolean(const std::string& key, std::optional<bool> fallback) {
  if (!has(key)) {
    read_.insert(key);
    if (fallback) return *fallback;
    fail_required(key, "is required (true or false)");
  }
  const std::string text = scalar_node(key).Scalar();
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  fail(key, "must be true or false", "'" + text + "'");
}

std::string MappingReader::text(const std::string& key, std::optional<std::string> fallback) {
  if (!has(key)) {
    read_.insert(key);
    if (fallback) return *fallback;
    fail_required(key, "is required");
  }
  return scalar_node(key).Scalar();
}

std::vector<double> MappingReader::numbers(const std::string& key) {
  read_.insert(key);
  std::vector<double> values;
  if (!has(key)) return values;
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) fail(key, "must be a list of numbers", "'" + (list.IsScalar() ? list.Scalar() : "a mapping") + "'");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item_path = key_path(key) + "." + std::to_string(i);
    if (!list[i].IsScalar()) FailAt(*file_, list[i], item_path, "must be a number", "a nested value");
    double value = 0.0;
    if (!ParseDouble(list[i].Scalar(), &value)) FailAt(*file_, list[i], item_path, "must be a number", "'" + list[i].Scalar() + "'");
    if (!std::isfinite(value)) FailAt(*file_, list[i], item_path, "must be finite", list[i].Scalar());
    values.push_back(value);
  }
  return values;
}

MappingReader MappingReader::child(const std::string& key, bool required) {
  read_.insert(key);
  if (!has(key)) {
    if (required) fail_required(key, "is required (a mapping)");
    return MappingReader(YAML::Node(), key_path(key), *file_);
  }
  return MappingReader(node_[key], key_path(key), *file_);
}

std::vector<MappingReader> MappingReader::children(const std::string& key, bool required) {
  read_.insert(key);
  std::vector<MappingReader> items;
  if (!has(key)) {
    if (required) fail_required(key, "is required (a list)");
    return items;
  }
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) fail(key, "must be a list", list.IsScalar() ? "'" + list.Scalar() + "'" : "a mapping");
  for (std::size_t i = 0; i < list.size(); ++i) {
    items.emplace_back(list[i], key_path(key) + "." + std::to_string(i), *file_);
  }
  return items;
}

void MappingReader::reject_unknown() const {
  if (!node_.IsMap()) return;
  const std::vector<std::string> known(read_.begin(), read_.end());
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!read_.contains(key)) {
      const std::string suggestion = DidYouMean(key, known);
      FailAt(*file_, entry.first, key_path(key),
             "is not a known key here" + (suggestion.empty() ? std::string(" (see docs/scenario.md)") : suggestion), "'" + key + "'");
    }
  }
}

void MappingReader::fail_required(const std::string& key, const std::string& rule) const {
  if (node_.IsMap()) {
    for (const auto& entry : node_) {
      const std::string present = entry.first.as<std::string>();
      if (read_.contains(present) || present == key) continue;
      if (NearestKnownKey(present, {key}) == key) {
        FailAt(*file_, entry.first, key_path(present), "is not a known key here; did you mean `" + key + "`?",
               "'" + present + "'");
      }
    }
  }
  fail(key, rule, "nothing");
}

}  // namespace slidelab
