// Case files with the 2-D reference's outputs (verification/reference_case_file.hpp).
#include "verification/reference_case_file.hpp"

#include <nlohmann/json.hpp>

#include "verification/collision_run.hpp"

namespace drumdem::verification {

std::string with_reference_outputs(const std::string& json_text, const std::string& origin) {
  const std::vector<CollisionCase> cases = parse_cases(json_text, origin);  // validates, InputError
  nlohmann::json doc = nlohmann::json::parse(json_text);
  doc["about"] =
      "Collision cases whose outputs were computed by drumdem's own 2-D reference solution "
      "(verification/reference_2d.cpp, GSL rk8pd at eps 1e-13; docs/verification.md), NOT by an independent "
      "solver: they pin the reference (regression) and test the force kernel on kinds of contact that the "
      "independent public files lack. Same schema and geometry as public_cases_2d.json (README \"Case files\"). "
      "Regenerate: drumdem collide --cases FILE --write-reference FILE.";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    CollisionOutcome o;
    attach_reference(cases[k], o);
    nlohmann::json out = nlohmann::json::object();
    for (const char* name : kReferenceOutputs)
      if (o.reference.count(name)) out[name] = o.reference.at(name);
    doc["cases"][k]["outputs"] = out;
  }
  return doc.dump(1) + "\n";
}

}  // namespace drumdem::verification
