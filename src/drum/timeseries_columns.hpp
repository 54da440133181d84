#pragma once
// The rows of a timeseries.csv written by an older drumdem, under today's columns: a resumed run
// appends rows in today's layout (docs/scenes.md "The outputs' columns"), so the rows it keeps are
// rewritten first (docs/checkpoint.md "Older checkpoints"), never left under another header.
#include <string>

namespace drumdem::drum {

// `csv` (a header line, then rows) with its columns matched by name to `header_line` (today's,
// without the newline): a column the older file lacks is "nan" in every row; a column today's
// header lacks is dropped. The text comes back unchanged when its header is today's. Throws
// InputError naming `origin` for a row whose field count is not its header's.
std::string in_todays_columns(const std::string& csv, const std::string& header_line, const std::string& origin);

}  // namespace drumdem::drum
