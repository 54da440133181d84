#pragma once
// The ways a run can fail, each with its own exit status (README "Exit status", docs/reliability.md):
//  InputError       - the user's input is wrong (scene, case file, flag); exit 2, nothing written.
//  InstabilityError - the numerics broke down during a run (NaN, absurd overlap); exit 3.
//  OutputError      - an output file could not be written (full disk, read-only or missing
//                     folder, a folder where a file should go); exit 4, earlier output intact.
#include <sstream>
#include <stdexcept>
#include <string>

namespace drumdem {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "key = value: what is allowed" — the one shape of every input message.
template <class T>
[[noreturn]] void reject(const std::string& key, const T& value, const std::string& allowed) {
  std::ostringstream os;
  os.precision(12);
  os << key << " = " << value << ": " << allowed;
  throw InputError(os.str());
}

}  // namespace drumdem
