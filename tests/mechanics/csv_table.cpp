#include "csv_table.h"

#include <csv.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mechanics {
namespace {

struct Collector {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
};

void on_field(void* data, size_t len, void* sink) {
  auto* c = static_cast<Collector*>(sink);
  c->record.push_back(data ? std::string(static_cast<const char*>(data), len) : std::string());
}

void on_record(int, void* sink) {
  auto* c = static_cast<Collector*>(sink);
  c->records.push_back(std::move(c->record));
  c->record.clear();
}

}  // namespace

CsvTable read_csv(const std::filesystem::path& path, const std::vector<std::string>& required) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path.string() + ": cannot open");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();

  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0) {
    throw std::runtime_error("libcsv: cannot initialise");
  }
  Collector c;
  const size_t parsed = csv_parse(&parser, text.data(), text.size(), on_field, on_record, &c);
  const bool ok = parsed == text.size() && csv_fini(&parser, on_field, on_record, &c) == 0;
  const std::string error = csv_strerror(csv_error(&parser));
  csv_free(&parser);
  if (!ok) throw std::runtime_error(path.string() + ": " + error);
  if (c.records.empty()) throw std::runtime_error(path.string() + ": no header row");

  CsvTable table;
  table.header = c.records.front();
  for (const std::string& column : required) {
    bool found = false;
    for (const std::string& h : table.header) found = found || h == column;
    if (!found) throw std::runtime_error(path.string() + ": no column '" + column + "'");
  }
  for (size_t i = 1; i < c.records.size(); ++i) {
    if (c.records[i].size() != table.header.size()) {
      throw std::runtime_error(path.string() + ": record " + std::to_string(i + 1) + " has " +
                               std::to_string(c.records[i].size()) + " fields, the header " +
                               std::to_string(table.header.size()));
    }
    std::map<std::string, std::string> row;
    for (size_t f = 0; f < table.header.size(); ++f) row[table.header[f]] = c.records[i][f];
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace mechanics
