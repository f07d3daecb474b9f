// Named routes (simulator.hpp). "paper" is the seed paper's section 3.2 route.
#include "nav/sim/gait_plan.hpp"
#include "nav/sim/simulator.hpp"

#include <stdexcept>

namespace footnav::sim {

std::vector<std::string> routeNames() { return {"paper", "square", "corridor"}; }

std::vector<Checkpoint> namedRoute(const std::string& name) {
  if (name == "paper") {
    return {{0.0, 2.5, "start"}, {-2.9, 3.5, ""}, {1.04, 5.55, ""}, {0.1, 2.6, "end"}};
  }
  if (name == "square") {
    return {
        {0.0, 0.0, "start"}, {10.0, 0.0, ""}, {10.0, 10.0, ""}, {0.0, 10.0, ""}, {0.0, 0.0, "end"}};
  }
  if (name == "corridor") {
    return {{0.0, 0.0, "start"}, {30.0, 0.0, "turn"}, {0.0, 0.0, "end"}};
  }
  throw std::invalid_argument("unknown route \"" + name +
                              "\" (known routes: " + joinNames(routeNames()) + ")");
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& n : names) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  return known;
}

}  // namespace footnav::sim
