// The table of integrators. To add one: write it in its own file behind the Integrator
// interface, add a row here, and add it to the convergence tests.
#include <functional>

#include "integrators/integrator.hpp"
#include "integrators/velocity_verlet.hpp"
#include "src/error.hpp"

namespace drumdem {
namespace {
struct Entry {
  const char* name;
  std::function<std::unique_ptr<Integrator>()> make;
};
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {"verlet", [] { return std::make_unique<VelocityVerlet>(); }},
  };
  return table;
}
}  // namespace

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
  std::string names;
  for (const Entry& e : entries()) {
    if (name == e.name) return e.make();
    names += names.empty() ? "" : ", ";
    names += e.name;
  }
  reject("integrator", "\"" + name + "\"", "allowed: " + names);
}

std::vector<IntegratorInfo> available_integrators() {
  std::vector<IntegratorInfo> out;
  for (const Entry& e : entries()) out.push_back(e.make()->info());
  return out;
}

}  // namespace drumdem
