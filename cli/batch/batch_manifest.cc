#include "cli/batch/batch_manifest.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/base/error.h"
#include "core/base/text_split.h"
#include "core/io/records/record_reader.h"
#include "engines/api/engine_registry.h"

namespace slidelab::cli {

namespace {

const std::vector<std::string> kColumns = {"id", "record", "format", "dt", "units", "scale", "polarity",
                                           "ky_g", "engine", "set", "tail"};

// A row's problem, raised while its cells are read and caught per row.
struct RowError {
  std::string message;
};

[[noreturn]] void Reject(const std::string& column, const std::string& rule, const std::string& value) {
  throw RowError{"column '" + column + "': " + rule + " (got '" + value + "')"};
}

double Number(const std::string& column, const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  if (!text.empty() && text[0] == '+') ++first;
  auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    Reject(column, "must be a finite number", text);
  }
  return value;
}

bool ValidId(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

}  // namespace

const char* PolarityName(Polarity polarity) {
  switch (polarity) {
    case Polarity::kNormal: return "normal";
    case Polarity::kInverse: return "inverse";
    case Polarity::kSlammerNormal: return "slammer-normal";
    case Polarity::kSlammerInverse: return "slammer-inverse";
  }
  return "normal";
}

double PolaritySign(Polarity polarity, const std::string& engine) {
  // SLAMMER (ResultsPanel.java) passes the record times +1 ("normal") or -1 ("inverse") to all its
  // routines, but RigidBlock takes a positive value as driving the block downslope (slidelab's
  // -a_g) while Decoupled and Coupled take it as the base's acceleration a_g. Checked by running
  // SLAMMER's own classes (tests/engines/native/slammer_reference_test.cc).
  const double slammer_normal = engine == "newmark" ? -1.0 : 1.0;
  switch (polarity) {
    case Polarity::kNormal: return 1.0;
    case Polarity::kInverse: return -1.0;
    case Polarity::kSlammerNormal: return slammer_normal;
    case Polarity::kSlammerInverse: return -slammer_normal;
  }
  return 1.0;
}

std::string RecordSource::cache_key() const {
  std::ostringstream key;
  key.precision(17);
  if (stochastic) return "stochastic|" + text;
  key << path << '|' << RecordFormatName(format) << '|' << dt << '|' << (units ? static_cast<int>(*units) : -1);
  return key.str();
}

std::string BatchCase::result_key() const { return id + "\t" + PolarityName(polarity); }

std::string BatchCase::series_name() const {
  return id + (polarity == Polarity::kNormal ? std::string() : "-" + std::string(PolarityName(polarity)));
}

void CheckSeriesNames(const Manifest& manifest, const std::string& path) {
  std::map<std::string, const BatchCase*> first;  // "<name>.<engine>" -> the case that writes it
  for (const BatchCase& one : manifest.cases) {
    const std::string file = one.series_name() + "." + one.engine;
    const auto [it, added] = first.emplace(file, &one);
    if (added) continue;
    const BatchCase& other = *it->second;
    throw InputError(path + ":" + std::to_string(one.line) + ": column 'id': id " + one.id + " (polarity " +
                     PolarityName(one.polarity) + ") would write the same --series files " + file +
                     ".csv and .json as id " + other.id + " (polarity " + PolarityName(other.polarity) + ") on line " +
                     std::to_string(other.line) + "; rename one of them");
  }
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

Manifest ParseManifest(const std::string& text, const std::string& path) {
  Manifest manifest;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  // A spreadsheet's "CSV UTF-8" starts with a byte order mark, which is not part of the first column's name.
  const std::string_view bom = "\xEF\xBB\xBF";
  std::istringstream in(text.rfind(bom, 0) == 0 ? text.substr(bom.size()) : text);
  std::string line;
  std::size_t line_number = 0;
  std::map<std::string, std::size_t> column;  // name -> index
  std::map<std::string, std::size_t> first_line_of_id;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (column.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        std::string name = Trim(cells[i]);
        if (name == "yield") name = "ky_g";  // the word for it
        if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end()) {
          std::string known;
          for (const auto& k : kColumns) known += (known.empty() ? "" : ", ") + k;
          throw InputError(path + ":" + std::to_string(line_number) + ": unknown manifest column '" + name +
                           "' (columns: " + known + ")");
        }
        if (column.count(name)) {
          throw InputError(path + ":" + std::to_string(line_number) + ": manifest column '" + name + "' appears twice");
        }
        column[name] = i;
      }
      if (!column.count("id") || !column.count("record")) {
        throw InputError(path + ":" + std::to_string(line_number) +
                         ": the manifest's header must name at least the columns 'id' and 'record'");
      }
      continue;
    }
    const std::size_t row_index = manifest.data_rows++;
    try {
      if (cells.size() > column.size()) {
        throw RowError{"the row has " + std::to_string(cells.size()) + " cells but the header names " +
                       std::to_string(column.size()) + " columns"};
      }
      auto cell = [&](const std::string& name) -> std::string {
        const auto it = column.find(name);
        if (it == column.end() || it->second >= cells.size()) return "";
        return Trim(cells[it->second]);
      };
      BatchCase base;
      base.line = line_number;
      base.row_index = row_index;
      base.id = cell("id");
      if (!ValidId(base.id)) Reject("id", "must be a non-empty word of letters, digits, '_', '-' or '.'", base.id);
      if (first_line_of_id.count(base.id)) {
        Reject("id", "must be unique; line " + std::to_string(first_line_of_id[base.id]) + " has it already", base.id);
      }
      RecordSource& record = base.record;
      record.text = cell("record");
      if (record.text.empty()) Reject("record", "is required: a record file or stochastic:key=value,...", "");
      record.stochastic = record.text.rfind("stochastic:", 0) == 0;
      if (!record.stochastic) {
        const std::filesystem::path file(record.text);
        record.path = file.is_absolute() || dir.empty() ? record.text : (std::filesystem::path(dir) / file).lexically_normal().string();
      }
      const std::string format = cell("format");
      const std::map<std::string, RecordFormat> formats = {
          {"column", RecordFormat::kColumn}, {"time-series", RecordFormat::kTimeSeries}, {"at2", RecordFormat::kAt2},
          {"csv", RecordFormat::kCsv},       {"knet", RecordFormat::kKnet},              {"cosmos", RecordFormat::kCosmos}};
      if (!format.empty()) {
        if (record.stochastic) Reject("format", "is for record files (a stochastic record has none)", format);
        if (!formats.count(format)) Reject("format", "must be one of column | time-series | at2 | csv | knet | cosmos", format);
        record.format = formats.at(format);
      }
      const std::string dt = cell("dt");
      if (!dt.empty()) {
        record.dt = Number("dt", dt);
        if (!(record.dt > 0)) Reject("dt", "must be > 0 s", dt);
      }
      if (!record.stochastic && record.format == RecordFormat::kColumn && record.dt == 0.0) {
        Reject("dt", "a column record needs its time step in s (the file has none)", dt);
      }
      const std::string units = cell("units");
      if (!units.empty()) {
        if (units == "g") record.units = RecordUnits::kG;
        else if (units == "m/s2") record.units = RecordUnits::kMetersPerSecondSquared;
        else if (units == "gal") record.units = RecordUnits::kGal;
        else Reject("units", "must be g, m/s2 or gal", units);
      }
      const std::string scale = cell("scale");
      if (!scale.empty()) {
        base.scale = Number("scale", scale);
        if (base.scale == 0.0) Reject("scale", "must not be 0", scale);
      }
      const std::string ky = cell("ky_g");
      if (!ky.empty()) {
        base.ky_g = Number("ky_g", ky);
        if (*base.ky_g < 0.0) Reject("ky_g", "must be >= 0 g", ky);
      }
      const std::string engine = cell("engine");
      if (!engine.empty()) {
        if (!EngineRegistry::Global().known(engine)) {
          std::string known;
          for (const auto& name : EngineRegistry::Global().names()) known += (known.empty() ? "" : " | ") + name;
          Reject("engine", "must be one of " + known, engine);
        }
        base.engine = engine;
      }
      const std::string tail = cell("tail");
      if (!tail.empty()) {
        base.tail = Number("tail", tail);
        if (base.tail < 0.0) Reject("tail", "must be >= 0 s", tail);
      }
      base.set_text = cell("set");
      std::stringstream sets(base.set_text);
      std::string item;
      while (std::getline(sets, item, ';')) {
        item = Trim(item);
        if (item.empty()) continue;
        if (item.rfind("excitation.", 0) == 0) {
          Reject("set", "cannot change excitation.* (the row's record, scale and tail columns give the excitation)", item);
        }
        try {
          base.overrides.push_back(ParseOverride(item));
        } catch (const InputError&) {
          Reject("set", "each item must be key.path=value, items separated by ';'", item);
        }
      }
      const std::string polarity = cell("polarity");
      std::vector<Polarity> polarities;
      if (polarity.empty() || polarity == "normal") polarities = {Polarity::kNormal};
      else if (polarity == "inverse") polarities = {Polarity::kInverse};
      else if (polarity == "both") polarities = {Polarity::kNormal, Polarity::kInverse};
      else if (polarity == "slammer-normal") polarities = {Polarity::kSlammerNormal};
      else if (polarity == "slammer-inverse") polarities = {Polarity::kSlammerInverse};
      else if (polarity == "slammer-both") polarities = {Polarity::kSlammerNormal, Polarity::kSlammerInverse};
      else Reject("polarity", "must be normal, inverse, both, slammer-normal, slammer-inverse or slammer-both", polarity);
      if (polarity.rfind("slammer-", 0) == 0 && base.engine != "newmark" && base.engine != "decoupled" &&
          base.engine != "coupled") {
        Reject("polarity", "SLAMMER's polarities are defined for its three analyses: engine newmark, decoupled or coupled, not '" +
                               base.engine + "'", polarity);
      }
      first_line_of_id[base.id] = line_number;
      for (Polarity p : polarities) {
        BatchCase one = base;
        one.polarity = p;
        manifest.cases.push_back(std::move(one));
      }
    } catch (const RowError& error) {
      manifest.bad_rows.push_back({line_number, path + ":" + std::to_string(line_number) + ": " + error.message});
    }
  }
  if (column.empty()) throw InputError(path + ": the manifest is empty (it needs a header naming id and record)");
  return manifest;
}

}  // namespace slidelab::cli
