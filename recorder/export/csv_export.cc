#include "recorder/export/csv_export.h"

#include <optional>

#include "common/error.h"
#include "recorder/export/idl_types.h"

namespace skyroute {
namespace {

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// How a type's fields map to columns: per field, how many values a row takes from it
// (1 for a scalar, k for a sequence k times the row field's length, 0 when left out).
struct CsvLayout {
  std::optional<std::size_t> row_field;
  std::vector<std::size_t> per_row;
};

std::optional<std::size_t> rowFieldOf(const IdlStruct& type, const std::string& name) {
  std::string sequences;
  for (std::size_t f = 0; f < type.fields.size(); ++f) {
    if (!type.fields[f].sequence) continue;
    if (name.empty() || type.fields[f].name == name) return f;
    sequences += (sequences.empty() ? "" : ", ") + type.fields[f].name;
  }
  if (name.empty()) return std::nullopt;
  throw InputError("--rows: " + type.name + " has no sequence " + name + " (it has: " + sequences +
                   ")");
}

// The layout from the first sample whose row field has elements.
CsvLayout layoutOf(const IdlStruct& type, std::optional<std::size_t> row_field,
                   const std::vector<DecodedField>* sample) {
  CsvLayout layout{row_field, std::vector<std::size_t>(type.fields.size(), 1)};
  if (!row_field || !sample) return layout;
  const std::size_t rows = (*sample)[*row_field].values.size();
  for (std::size_t f = 0; f < type.fields.size(); ++f) {
    const std::size_t n = (*sample)[f].values.size();
    if (!type.fields[f].sequence || n == 0) continue;
    layout.per_row[f] = n % rows == 0 ? n / rows : 0;
  }
  return layout;
}

void writeHeader(const IdlStruct& type, const CsvLayout& layout, std::ostream& out) {
  std::string line;
  for (std::size_t f = 0; f < type.fields.size(); ++f) {
    const std::size_t k = layout.per_row[f];
    for (std::size_t j = 0; j < k; ++j) {
      line += (line.empty() ? "" : ",") + type.fields[f].name +
              (k > 1 ? "[" + std::to_string(j) + "]" : "");
    }
  }
  out << line << "\n";
}

std::uint64_t writeRows(const IdlStruct& type, const CsvLayout& layout,
                        const std::vector<DecodedField>& sample, std::ostream& out) {
  const std::size_t rows = layout.row_field ? sample[*layout.row_field].values.size() : 1;
  for (std::size_t r = 0; r < rows; ++r) {
    std::string line;
    bool first = true;
    for (std::size_t f = 0; f < type.fields.size(); ++f) {
      const std::vector<std::string>& values = sample[f].values;
      const std::size_t k = layout.per_row[f];
      const bool scalar = !type.fields[f].sequence || !layout.row_field;
      for (std::size_t j = 0; j < k; ++j) {
        const std::size_t at = scalar ? j : r * k + j;
        const bool present = scalar ? at < values.size() : values.size() == rows * k;
        line += (first ? "" : ",") + (present ? csvCell(values[at]) : std::string());
        first = false;
      }
    }
    out << line << "\n";
  }
  return rows;
}

}  // namespace

CsvExportSummary exportCsv(const RunReader& run, const std::string& topic,
                           const std::string& row_field, std::ostream& out) {
  std::string type_name;
  for (const TopicSummary& t : run.topics())
    if (t.name == topic) type_name = t.type;
  if (type_name.empty()) throw InputError("the run has no topic " + topic);
  const IdlStruct& type = idlStructOf(type_name);
  CsvExportSummary summary;
  const std::optional<std::size_t> rows = rowFieldOf(type, row_field);
  if (rows) summary.row_field = type.fields[*rows].name;
  const auto decoded = [&](const StoredSample& s) -> std::optional<std::vector<DecodedField>> {
    try {
      return decodeCdr(type, s.payload);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  };
  std::optional<std::vector<DecodedField>> first;
  run.forEach({topic}, 0, INT64_MAX, [&](const StoredSample& s) {
    first = decoded(s);
    return !(first && (!rows || !(*first)[*rows].values.empty()));
  });
  const CsvLayout layout = layoutOf(type, rows, first ? &*first : nullptr);
  for (std::size_t f = 0; f < type.fields.size(); ++f)
    if (layout.per_row[f] == 0) summary.left_out.push_back(type.fields[f].name);
  writeHeader(type, layout, out);
  run.forEach({topic}, 0, INT64_MAX, [&](const StoredSample& s) {
    ++summary.samples;
    const auto sample = decoded(s);
    if (!sample) return ++summary.undecodable, true;  // counted, and left out
    summary.rows += writeRows(type, layout, *sample, out);
    return true;
  });
  return summary;
}

}  // namespace skyroute
