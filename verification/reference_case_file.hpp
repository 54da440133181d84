#pragma once
// Case files whose outputs are drumdem's own 2-D reference solution (tests/data/
// reference_cases_2d.json): written by `drumdem collide --cases IN --write-reference OUT`.
#include <string>

namespace drumdem::verification {

// The case file `json_text` (read from `origin`) with every case's "outputs" replaced by its 2-D
// reference values (verification/reference_2d.hpp) and "about" saying so. Throws InputError as
// load_cases does for a bad file.
std::string with_reference_outputs(const std::string& json_text, const std::string& origin);

}  // namespace drumdem::verification
