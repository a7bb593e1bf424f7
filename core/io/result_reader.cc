#include "core/io/result_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/base/content_hash.h"
#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/text_split.h"
#include "core/io/scenario_loader.h"
#include "core/model/summary.h"

namespace slidelab {

namespace {

// "line L, column C" (both from 1) of a byte offset in `text`.
std::string LineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// The line (from 1) where a top-level key first appears in the JSON text, for messages about its value.
std::string KeyLocation(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\"");
  return at == std::string::npos ? "1:1" : LineColumn(text, at);
}

const nlohmann::json& Required(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) {
    throw InputError(path + ":1:1: key '" + key + "' is required in a slidelab result (is this a result JSON?)");
  }
  return j.at(key);
}

// The scenario mapping as it stands in the JSON text, preceded by as many newlines as it starts
// lines down, so that the scenario loader's messages give the JSON file's own line numbers. Empty
// when the key is not found as written by result_writer.
std::string ScenarioTextInPlace(const std::string& text) {
  const std::size_t key = text.find("\"scenario\"");
  if (key == std::string::npos) return "";
  const std::size_t open = text.find('{', key);
  if (open == std::string::npos) return "";
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // an escaped character, perhaps a quote
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      const std::size_t lines_before = static_cast<std::size_t>(std::count(text.begin(), text.begin() + open, '\n'));
      return std::string(lines_before, '\n') + text.substr(open, i + 1 - open) + "\n";
    }
  }
  return "";
}

std::string RequiredString(const nlohmann::json& j, const std::string& key, const std::string& path,
                           const std::string& text) {
  const auto& value = Required(j, key, path);
  if (!value.is_string() || value.get<std::string>().empty()) {
    throw InputError(path + ":" + KeyLocation(text, key) + ": key '" + key + "' must be a non-empty string (got " +
                     value.dump() + ")");
  }
  return value.get<std::string>();
}

std::vector<Event> ReadEvents(const nlohmann::json& j, const std::string& path, const std::string& text) {
  std::vector<Event> events;
  if (!j.contains("events")) return events;
  const auto& list = j.at("events");
  const std::string where = path + ":" + KeyLocation(text, "events") + ": ";
  if (!list.is_array()) throw InputError(where + "key 'events' must be a list (got " + list.dump() + ")");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& item = list[i];
    const std::string name = "events." + std::to_string(i);
    if (!item.is_object() || !item.contains("time") || !item["time"].is_number() || !item.contains("kind") ||
        !item["kind"].is_string()) {
      throw InputError(where + name + " must be {time: number, kind: slip_start | slip_end, direction} (got " +
                       item.dump() + ")");
    }
    Event event;
    event.time = item["time"].get<double>();
    const std::string kind = item["kind"].get<std::string>();
    if (kind == "slip_start") {
      event.kind = EventKind::kSlipStart;
    } else if (kind == "slip_end") {
      event.kind = EventKind::kSlipEnd;
    } else {
      throw InputError(where + name + ".kind must be slip_start or slip_end (got '" + kind + "')");
    }
    if (item.contains("direction") && item["direction"].is_number()) {
      // A sign: converting any other number to int could overflow (1e35 did, found by fuzz_result).
      const double direction = item["direction"].get<double>();
      if (direction != -1.0 && direction != 0.0 && direction != 1.0) {
        throw InputError(where + name + ".direction must be -1, 0 or 1 (got " + item["direction"].dump() + ")");
      }
      event.direction = static_cast<int>(direction);
    }
    events.push_back(event);
  }
  return events;
}

// `csv_hash` (empty: the JSON has none, written before slidelab wrote one) must match the CSV's bytes.
void ReadCsv(const std::string& csv_path, const std::string& json_path, const std::string& csv_hash,
             const nlohmann::json& units, Result* result) {
  std::string text;
  try {
    text = ReadTextFile(csv_path, "result CSV");
  } catch (const InputError& error) {
    throw InputError(std::string(error.what()) + " (named by the JSON's 'csv')");
  }
  if (!csv_hash.empty()) {
    const std::string actual = HashHex(Fnv1a(kFnvOffset, text));
    if (actual != csv_hash) {
      throw InputError(csv_path + ": is not the CSV " + json_path + " was written with (its csv_hash is " + csv_hash +
                       ", the CSV's " + actual + "): a run stopped between writing the two, or one was edited; "
                       "run it again");
    }
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv_path + ":1:1: the result CSV is empty (a header line is required)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> names = SplitCsvLine(line);
  std::size_t column_at = 1;
  for (const auto& name : names) {
    if (name.empty()) {
      throw InputError(csv_path + ":1:" + std::to_string(column_at) + ": empty channel name in the header");
    }
    ChannelSpec spec{name, "", ""};
    if (units.is_object() && units.contains(name) && units[name].is_string()) spec.unit = units[name].get<std::string>();
    result->channels.push_back(spec);
    column_at += name.size() + 1;
  }
  if (names.front() != "time") {
    throw InputError(csv_path + ":1:1: the first column must be 'time' (got '" + names.front() + "')");
  }
  result->columns.assign(names.size(), {});
  std::size_t line_number = 1;
  double previous_time = -INFINITY;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != names.size()) {
      throw InputError(csv_path + ":" + std::to_string(line_number) + ":1: the row has " + std::to_string(fields.size()) +
                       " fields, the header names " + std::to_string(names.size()));
    }
    std::size_t column = 1;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& field = fields[c];
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE || !std::isfinite(value)) {
        throw InputError(csv_path + ":" + std::to_string(line_number) + ":" + std::to_string(column) + ": channel " +
                         names[c] + " must be a finite number (got '" + field + "')");
      }
      result->columns[c].push_back(value);
      column += field.size() + 1;
    }
    const double time = result->columns[0].back();
    if (!(time > previous_time)) {
      throw InputError(csv_path + ":" + std::to_string(line_number) + ":1: time must increase from row to row (got " +
                       fields[0] + " after " + std::to_string(previous_time) + ")");
    }
    previous_time = time;
  }
  if (result->rows() < 2) throw InputError(csv_path + ": the result CSV must hold at least two rows of data");
}

// The result JSON's text (into *text) and its keys (Json: ordered_json keeps the file's order).
template <typename Json>
Json ParseResultJson(const std::string& json_path, std::string* text) {
  *text = ReadTextFile(json_path, "result JSON");
  Json j;
  try {
    j = Json::parse(*text);
  } catch (const nlohmann::json::parse_error& error) {
    const std::size_t at = error.byte > 0 ? error.byte - 1 : 0;
    throw InputError(json_path + ":" + LineColumn(*text, at) + ": not valid JSON (" + error.what() + ")");
  } catch (const nlohmann::json::out_of_range& error) {
    // A number past a double's range (1e400): nlohmann names it, without its place; found at its text.
    const std::string what = error.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::size_t at = open != std::string::npos && close > open ? text->find(what.substr(open + 1, close - open - 1))
                                                                      : std::string::npos;
    throw InputError(json_path + ":" + (at == std::string::npos ? std::string("1:1") : LineColumn(*text, at)) +
                     ": not valid JSON (" + what + ")");
  }
  if (!j.is_object()) throw InputError(json_path + ":1:1: a result JSON must be an object of keys (engine, csv, scenario, ...)");
  return j;
}

// A summary key under its name or, in a JSON written before the rename, its old name.
const nlohmann::ordered_json& SummaryKey(const nlohmann::ordered_json& j, const std::string& name, const std::string& path) {
  if (j.contains(name)) return j[name];
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    if (key.name == name && j.contains(key.old_name)) return j[key.old_name];
  }
  std::string old_name;
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    if (key.name == name) old_name = std::string(" (or its old name '") + key.old_name + "')";
  }
  throw InputError(path + ":1:1: key '" + name + "'" + old_name + " is required in a slidelab result's summary");
}

double SummaryNumber(const nlohmann::ordered_json& j, const std::string& name, const std::string& path,
                     const std::string& text) {
  const nlohmann::ordered_json& value = SummaryKey(j, name, path);
  if (!value.is_number()) {
    throw InputError(path + ":" + KeyLocation(text, name) + ": key '" + name + "' must be a number (got " + value.dump() + ")");
  }
  return value.get<double>();
}

std::optional<double> SummaryNumberOrNull(const nlohmann::ordered_json& j, const std::string& name, const std::string& path,
                                          const std::string& text) {
  if (SummaryKey(j, name, path).is_null()) return std::nullopt;
  return SummaryNumber(j, name, path, text);
}

std::vector<std::pair<std::string, double>> SummaryNumbers(const nlohmann::ordered_json& j, const std::string& name,
                                                           const std::string& path, const std::string& text) {
  const nlohmann::ordered_json& value = SummaryKey(j, name, path);
  std::vector<std::pair<std::string, double>> numbers;
  if (value.is_object()) {
    for (const auto& [channel, number] : value.items()) {
      if (!number.is_number()) break;
      numbers.emplace_back(channel, number.get<double>());
    }
  }
  if (!value.is_object() || numbers.size() != value.size()) {
    throw InputError(path + ":" + KeyLocation(text, name) + ": key '" + name +
                     "' must be a mapping of channel names to numbers (got " + value.dump() + ")");
  }
  return numbers;
}

}  // namespace

Summary ReadSummary(const std::string& json_path) {
  std::string text;
  const nlohmann::ordered_json j = ParseResultJson<nlohmann::ordered_json>(json_path, &text);
  Summary s;
  s.permanent_sliding = SummaryNumber(j, "permanent_sliding_m", json_path, text);
  const nlohmann::ordered_json& ended = SummaryKey(j, "ended_sticking", json_path);
  if (!ended.is_boolean()) {
    throw InputError(json_path + ":" + KeyLocation(text, "ended_sticking") + ": key 'ended_sticking' must be true or false (got " +
                     ended.dump() + ")");
  }
  s.ended_sticking = ended.get<bool>();
  s.max_abs_sliding = SummaryNumber(j, "max_abs_sliding_m", json_path, text);
  s.sliding_peak_to_peak = SummaryNumber(j, "sliding_peak_to_peak_m", json_path, text);
  s.slip_episodes = static_cast<int>(SummaryNumber(j, "slip_episodes", json_path, text));
  s.first_slip_time = SummaryNumberOrNull(j, "first_slip_time_s", json_path, text);
  s.table_acc_at_first_slip = SummaryNumberOrNull(j, "table_acc_at_first_slip_mps2", json_path, text);
  s.rigid_yield_acc = SummaryNumber(j, "rigid_yield_acc_mps2", json_path, text);
  s.peak_abs_acc = SummaryNumbers(j, "peak_abs_acc_mps2", json_path, text);
  s.peak_rod_stress = SummaryNumber(j, "peak_rod_stress_pa", json_path, text);
  s.energy_final = SummaryNumbers(j, "energy_totals_j", json_path, text);
  s.max_abs_residual = SummaryNumber(j, "max_abs_energy_residual_j", json_path, text);
  s.relative_residual = SummaryNumber(j, "relative_energy_residual", json_path, text);
  const nlohmann::ordered_json& frequencies = SummaryKey(j, "natural_frequencies_hz", json_path);
  for (const auto& value : frequencies) {
    if (!value.is_number()) {
      throw InputError(json_path + ":" + KeyLocation(text, "natural_frequencies_hz") +
                       ": key 'natural_frequencies_hz' must be a list of numbers (got " + frequencies.dump() + ")");
    }
    s.natural_frequencies_hz.push_back(value.get<double>());
  }
  return s;
}

Result ReadResult(const std::string& json_path, const ScenarioSections& sections) {
  std::string text;
  const nlohmann::json j = ParseResultJson<nlohmann::json>(json_path, &text);
  Result result;
  result.engine = RequiredString(j, "engine", json_path, text);
  const std::string csv_name = RequiredString(j, "csv", json_path, text);
  const auto& scenario_json = Required(j, "scenario", json_path);
  if (!scenario_json.is_object()) {
    throw InputError(json_path + ":" + KeyLocation(text, "scenario") + ": key 'scenario' must be a mapping (a resolved scenario)");
  }
  const std::filesystem::path folder = std::filesystem::path(json_path).parent_path();
  // Read from the file's own text where possible, so that messages give its line numbers.
  std::string scenario_text = ScenarioTextInPlace(text);
  if (scenario_text.empty()) scenario_text = scenario_json.dump(2);
  result.scenario = std::make_shared<const Scenario>(LoadScenarioFromText(scenario_text, json_path, folder.empty() ? "." : folder.string(), sections));
  result.events = ReadEvents(j, json_path, text);
  if (j.contains("settings") && j["settings"].is_object()) result.engine_info = nlohmann::ordered_json(j["settings"]);
  if (j.contains("wall_time_s") && j["wall_time_s"].is_number()) result.wall_time_s = j["wall_time_s"].get<double>();
  const nlohmann::json units = j.contains("units") ? j["units"] : nlohmann::json::object();
  const std::string csv_hash = j.contains("csv_hash") ? RequiredString(j, "csv_hash", json_path, text) : "";
  ReadCsv((folder / csv_name).string(), json_path, csv_hash, units, &result);
  // Channel docs come from the standard list when the names match it.
  const Body& body = result.scenario->body;
  const int plates = body.kind == BodyKind::kLumped ? static_cast<int>(body.plates.size()) : 0;
  for (const auto& spec : StandardChannels(plates)) {
    const int index = result.channel_index(spec.name);
    if (index >= 0) {
      result.channels[index].doc = spec.doc;
      if (result.channels[index].unit.empty()) result.channels[index].unit = spec.unit;
    }
  }
  for (const char* name : {"table_disp", "sliding_disp", "sticking"}) {
    if (result.channel_index(name) < 0) {
      throw InputError((folder / csv_name).string() + ":1:1: the header has no channel '" + name + "' (a slidelab result has)");
    }
  }
  return result;
}

}  // namespace slidelab
