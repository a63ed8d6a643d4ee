// A CSV file with a header row, read with libcsv: rows addressed by column name.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mechanics {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;  // column name -> field
};

// Reads `path`; throws std::runtime_error naming the file and line for a malformed file, a row
// with the wrong number of fields, or a header that lacks one of `required` columns.
CsvTable read_csv(const std::filesystem::path& path, const std::vector<std::string>& required);

}  // namespace mechanics
