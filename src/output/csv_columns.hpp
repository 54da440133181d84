#pragma once
// Reading the CSV files the plots take: a first line of column names, then rows of numbers (or a
// text field where a column is text). Columns are found by name, so writers may add columns.
// No quoting: names and fields must not contain commas.
#include <cstddef>
#include <string>
#include <vector>

namespace drumdem::output {

// Splits one CSV line on commas, trimming spaces and a trailing '\r'.
std::vector<std::string> split_csv_line(const std::string& line);

// The column names of the CSV at `path`; throws std::runtime_error if it cannot be read or is empty.
std::vector<std::string> read_csv_header(const std::string& path);

// 0-based index of `name` in `header`, or npos.
std::size_t find_column(const std::vector<std::string>& header, const std::string& name);
// As find_column, but throws std::runtime_error naming the file, the column and the columns present.
std::size_t require_column(const std::vector<std::string>& header, const std::string& name, const std::string& path);

}  // namespace drumdem::output
