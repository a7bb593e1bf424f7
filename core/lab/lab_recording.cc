#include "core/lab/lab_recording.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/base/content_hash.h"
#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/text_split.h"
#include "core/io/records/record_reader.h"
#include "core/io/yaml_document.h"
#include "core/io/yaml_reader.h"

namespace slidelab {

namespace {

// A unit the sidecar may name: the quantity it measures and its factor to SI.
struct UnitSpec {
  const char* name;
  const char* si_unit;
  double to_si;
};

constexpr UnitSpec kUnits[] = {
    {"s", "s", 1.0},          {"ms", "s", 1e-3},
    {"m/s2", "m/s2", 1.0},    {"g", "m/s2", 9.80665},  {"gal", "m/s2", 0.01},
    {"m/s", "m/s", 1.0},      {"mm/s", "m/s", 1e-3},
    {"m", "m", 1.0},          {"mm", "m", 1e-3},
};

std::string UnitsFor(const std::string& si_unit) {
  std::string names;
  for (const auto& unit : kUnits) {
    if (unit.si_unit == si_unit) names += (names.empty() ? "" : " | ") + std::string(unit.name);
  }
  return names;
}

// A line's cells without the blanks and quotes around them.
std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells = SplitCsvLine(line);
  for (auto& cell : cells) cell = Trim(cell, " \t\"");
  return cells;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

bool IsPlateChannel(const std::string& name, const std::string& suffix) {
  if (name.rfind("plate", 0) != 0 || name.size() <= 5 + suffix.size()) return false;
  if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  const std::string digits = name.substr(5, name.size() - 5 - suffix.size());
  return !digits.empty() && digits[0] != '0' && digits.find_first_not_of("0123456789") == std::string::npos;
}

// What the sidecar says, read before the CSV so its rules apply to the header.
struct Sidecar {
  std::map<std::string, std::pair<std::string, YAML::Node>> rename;  // file column -> (channel, node)
  std::map<std::string, std::pair<std::string, YAML::Node>> units;   // channel -> (unit, node)
  std::map<std::string, YAML::Node> ignore;                          // file columns left out
  double time_offset = 0.0;
  YAML::Node time_offset_node;  // where the sidecar gives it
  std::string description;
  bool synthetic = false;
  std::string csv_hash;  // empty: not given (a rig's sidecar; synth-lab writes one)
  YAML::Node csv_hash_node;
};

Sidecar ReadSidecar(std::string_view text, const std::string& path) {
  Sidecar sidecar;
  const YAML::Node root = LoadYamlDocument(std::string(text), path);
  if (root.IsNull()) return sidecar;
  MappingReader top(root, "", path);
  sidecar.time_offset = top.number("time_offset", 0.0);
  if (root["time_offset"].IsDefined()) sidecar.time_offset_node.reset(root["time_offset"]);
  sidecar.description = top.text("description", "");
  sidecar.synthetic = top.boolean("synthetic", false);
  sidecar.csv_hash = top.text("csv_hash", "");
  if (root["csv_hash"].IsDefined()) sidecar.csv_hash_node.reset(root["csv_hash"]);
  auto string_map = [&](const std::string& key, std::map<std::string, std::pair<std::string, YAML::Node>>* out) {
    if (!top.has(key)) return;
    MappingReader section = top.child(key);
    for (const auto& entry : section.node()) {
      const std::string name = entry.first.as<std::string>();
      if (!entry.second.IsScalar()) FailAt(path, entry.second, key + "." + name, "must be a single name", "a list or mapping");
      (*out)[name] = {entry.second.Scalar(), entry.second};
    }
  };
  string_map("rename", &sidecar.rename);
  string_map("units", &sidecar.units);
  if (top.has("ignore")) {
    const YAML::Node list = root["ignore"];
    if (!list.IsSequence()) FailAt(path, list, "ignore", "must be a list of the file's column names", "a single value or mapping");
    for (const auto& item : list) {
      if (!item.IsScalar()) FailAt(path, item, "ignore", "must be a list of the file's column names", "a list or mapping in it");
      sidecar.ignore[item.Scalar()] = YAML::Node(item);
    }
  }
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "time_offset" && key != "description" && key != "synthetic" && key != "rename" && key != "units" &&
        key != "ignore" && key != "csv_hash") {
      FailAt(path, entry.first, key,
             "is not a sidecar key (units, rename, time_offset, ignore, description, synthetic, csv_hash)",
             "'" + key + "'");
    }
  }
  return sidecar;
}

[[noreturn]] void FailLine(const std::string& path, std::size_t line, const std::string& rule) {
  throw InputError(path + ":" + std::to_string(line) + ": " + rule);
}

}  // namespace

const LabChannel* LabRecording::find(const std::string& name) const {
  for (const auto& channel : channels) {
    if (channel.name == name) return &channel;
  }
  return nullptr;
}

const LabChannel& LabRecording::channel(const std::string& name) const {
  if (const LabChannel* found = find(name)) return *found;
  std::vector<std::string> names;
  for (const auto& channel : channels) names.push_back(channel.name);
  throw InputError(csv_path + ": the recording has no channel '" + name + "' (it has: time, " + Join(names) + ")");
}

std::string ChannelSiUnit(const std::string& name) {
  if (name == "time") return "s";
  if (name == "table_acc" || name == "base_acc" || IsPlateChannel(name, "_acc")) return "m/s2";
  if (name == "table_vel" || name == "sliding_vel") return "m/s";
  if (name == "table_disp" || name == "sliding_disp" || IsPlateChannel(name, "_disp")) return "m";
  return "";
}

std::string SidecarPath(const std::string& csv_path) {
  return std::filesystem::path(csv_path).replace_extension(".yaml").string();
}

LabRecording ParseLabRecording(std::string_view csv_text, const std::string& csv_path, std::string_view sidecar_text,
                               const std::string& sidecar_path) {
  LabRecording recording;
  recording.csv_path = csv_path;
  recording.sidecar_path = sidecar_path;
  const Sidecar sidecar = sidecar_path.empty() ? Sidecar{} : ReadSidecar(sidecar_text, sidecar_path);
  recording.time_offset = sidecar.time_offset;
  recording.description = sidecar.description;
  recording.synthetic = sidecar.synthetic;
  // synth-lab writes the CSV's hash into the sidecar: a CSV and a sidecar of two different runs (a
  // stop between the two renames) or a CSV edited since are refused, not read as one recording.
  if (!sidecar.csv_hash.empty()) {
    const std::string actual = HashHex(Fnv1a(kFnvOffset, csv_text));
    if (actual != sidecar.csv_hash) {
      FailAt(sidecar_path, sidecar.csv_hash_node, "csv_hash",
             "is not the hash of " + csv_path + " (its bytes hash to " + actual + "): the two files are not one "
             "synth-lab recording (a run stopped between writing them, or the CSV was edited); make it again, or "
             "remove csv_hash from the sidecar to read an edited CSV",
             "'" + sidecar.csv_hash + "'");
    }
  }

  // A spreadsheet's "CSV UTF-8" starts with a byte order mark, which is not part of the first column's name.
  if (csv_text.starts_with("\xEF\xBB\xBF")) csv_text.remove_prefix(3);
  std::istringstream in{std::string(csv_text)};
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    header = SplitCells(line);
    break;
  }
  if (header.empty()) throw InputError(csv_path + ": the recording has no header line naming its channels");
  const std::size_t header_line = line_number;

  // The sidecar may only name columns and channels the CSV has.
  for (const auto& [column, target] : sidecar.rename) {
    if (std::find(header.begin(), header.end(), column) == header.end()) {
      FailAt(sidecar_path, target.second, "rename." + column, "names a column the CSV lacks (its columns: " + Join(header) + ")",
             "'" + column + "'");
    }
  }
  for (const auto& [column, node] : sidecar.ignore) {
    if (std::find(header.begin(), header.end(), column) == header.end()) {
      FailAt(sidecar_path, node, "ignore", "names a column the CSV lacks (its columns: " + Join(header) + ")", "'" + column + "'");
    }
  }

  // Column -> channel: renamed, checked to be a channel a run writes, at most once.
  std::vector<int> channel_of_column(header.size(), -1);  // -1: ignored; -2: time
  int time_column = -1;
  std::set<std::string> seen;
  std::vector<std::string> channel_names;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& column = header[c];
    if (sidecar.ignore.count(column)) continue;
    const auto renamed = sidecar.rename.find(column);
    const std::string name = renamed == sidecar.rename.end() ? column : renamed->second.first;
    if (name.empty()) FailLine(csv_path, header_line, "column " + std::to_string(c + 1) + " has no name");
    const std::string si_unit = ChannelSiUnit(name);
    if (si_unit.empty()) {
      FailLine(csv_path, header_line,
               "column '" + column + "'" + (name != column ? " (renamed '" + name + "')" : "") +
                   " is not a channel a run writes (time, table_acc, base_acc, plateN_acc, sliding_disp, ...); "
                   "rename it or list it under ignore: in the sidecar");
    }
    if (!seen.insert(name).second) FailLine(csv_path, header_line, "channel '" + name + "' appears twice");
    if (name == "time") {
      time_column = static_cast<int>(c);
      channel_of_column[c] = -2;
      continue;
    }
    channel_of_column[c] = static_cast<int>(recording.channels.size());
    LabChannel channel;
    channel.name = name;
    channel.file_column = column;
    channel.si_unit = si_unit;
    channel.file_unit = si_unit;
    recording.channels.push_back(channel);
    channel_names.push_back(name);
  }
  if (time_column < 0) FailLine(csv_path, header_line, "the recording needs a 'time' column (got: " + Join(header) + ")");
  if (!recording.find("table_acc")) {
    FailLine(csv_path, header_line, "the recording needs a 'table_acc' column, the motion that drives the model (got: " +
                                        Join(header) + ")");
  }

  // Units by channel name, each of the channel's quantity.
  double time_to_si = 1.0;
  for (const auto& [name, unit] : sidecar.units) {
    const std::string si_unit = ChannelSiUnit(name);
    if (!seen.count(name)) {
      FailAt(sidecar_path, unit.second, "units." + name, "names a channel the CSV lacks (its channels: time, " +
             Join(channel_names) + ")", "'" + name + "'");
    }
    const UnitSpec* spec = nullptr;
    for (const auto& candidate : kUnits) {
      if (unit.first == candidate.name && si_unit == candidate.si_unit) spec = &candidate;
    }
    if (!spec) {
      FailAt(sidecar_path, unit.second, "units." + name, "is not a known unit of this channel (one of " + UnitsFor(si_unit) + ")",
             "'" + unit.first + "'");
    }
    if (name == "time") {
      time_to_si = spec->to_si;
      recording.time_unit = spec->name;
      continue;
    }
    for (auto& channel : recording.channels) {
      if (channel.name == name) channel.file_unit = spec->name;
    }
  }
  std::vector<double> factors;
  for (const auto& channel : recording.channels) {
    for (const auto& unit : kUnits) {
      if (channel.file_unit == unit.name && channel.si_unit == unit.si_unit) factors.push_back(unit.to_si);
    }
  }

  // Rows: complete, finite, time strictly increasing.
  double previous_file_time = 0.0;  // s, before time_offset
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != header.size()) {
      FailLine(csv_path, line_number, "expected " + std::to_string(header.size()) + " values (one per column), found " +
                                          std::to_string(cells.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (channel_of_column[c] == -1) continue;
      const std::string& cell = cells[c];
      double value = 0.0;
      const char* first = cell.data() + (!cell.empty() && cell[0] == '+' ? 1 : 0);
      const auto [end, error] = std::from_chars(first, cell.data() + cell.size(), value);
      if (cell.empty()) FailLine(csv_path, line_number, "column '" + header[c] + "' is empty (a recording needs every value)");
      if (error != std::errc() || end != cell.data() + cell.size()) {
        FailLine(csv_path, line_number, "column '" + header[c] + "': not a number: '" + cell + "'");
      }
      if (!std::isfinite(value)) {
        FailLine(csv_path, line_number, "column '" + header[c] + "' holds '" + cell +
                                            "' (NaN or infinite): cut or repair the row; gaps are not interpolated");
      }
      if (channel_of_column[c] == -2) {
        const double file_time = value * time_to_si;
        const double t = file_time - recording.time_offset;
        if (!std::isfinite(file_time)) {
          FailLine(csv_path, line_number, "column '" + header[c] + "': '" + cell + "' " + recording.time_unit +
                                              " is beyond the largest number in s (overflow)");
        }
        if (!recording.time.empty() && !(t > recording.time.back()) && file_time > previous_file_time) {
          // The file's times increase; subtracting the offset rounded them together.
          std::ostringstream rule;
          rule << "time_offset " << recording.time_offset << " s is so large that the times " << previous_file_time << " s and "
               << file_time << " s become equal once it is subtracted (double precision); give an offset near the times";
          FailAt(sidecar_path, sidecar.time_offset_node, "time_offset", rule.str(), std::to_string(recording.time_offset));
        }
        if (!recording.time.empty() && !(t > recording.time.back())) {
          std::ostringstream rule;
          rule << "time must increase: " << cell << " " << recording.time_unit << " follows "
               << (recording.time.back() + recording.time_offset) / time_to_si << " " << recording.time_unit;
          FailLine(csv_path, line_number, rule.str());
        }
        recording.time.push_back(t);
        previous_file_time = file_time;
      } else {
        const int k = channel_of_column[c];
        const double si = value * factors[k];
        if (!std::isfinite(si)) {
          FailLine(csv_path, line_number, "column '" + header[c] + "': '" + cell + "' " + recording.channels[k].file_unit +
                                              " is beyond the largest number in " + recording.channels[k].si_unit + " (overflow)");
        }
        recording.channels[k].values.push_back(si);
      }
    }
  }
  const std::size_t rows = recording.time.size();
  if (rows < 3) throw InputError(csv_path + ": the recording needs at least 3 rows (got " + std::to_string(rows) + ")");
  recording.dt = (recording.time.back() - recording.time.front()) / static_cast<double>(rows - 1);
  for (std::size_t i = 0; i < rows; ++i) {
    const double expected = recording.time.front() + static_cast<double>(i) * recording.dt;
    // Printed times carry rounding; more than 1 % of a step off is not uniform sampling.
    if (std::abs(recording.time[i] - expected) > 0.01 * recording.dt) {
      std::ostringstream rule;
      rule << "time is not uniformly sampled: row " << i + 1 << " is at " << recording.time[i] << " s where a uniform step of "
           << recording.dt << " s puts " << expected << " s (resample the recording)";
      throw InputError(csv_path + ": " + rule.str());
    }
  }
  return recording;
}

LabRecording ReadLabRecording(const std::string& csv_path) {
  const std::string csv = ReadTextFile(csv_path, "recording");
  const std::string sidecar_path = SidecarPath(csv_path);
  if (!std::filesystem::exists(sidecar_path)) return ParseLabRecording(csv, csv_path, "", "");
  return ParseLabRecording(csv, csv_path, ReadTextFile(sidecar_path, "recording sidecar"), sidecar_path);
}

}  // namespace slidelab
