#include "dyngen/math.hpp"

#include <numbers>

namespace dyngen {
namespace {
// The angle as a whole number of quarter turns, if it is one.
bool quarter_turns(double degrees, long& quarters) {
  const double q = degrees / 90.0;
  if (q != std::nearbyint(q)) return false;
  quarters = static_cast<long>(std::nearbyint(q)) % 4;
  if (quarters < 0) quarters += 4;
  return true;
}
}  // namespace

double sin_deg(double degrees) {
  long k = 0;
  if (quarter_turns(degrees, k)) return k == 1 ? 1.0 : k == 3 ? -1.0 : 0.0;
  return std::sin(degrees * std::numbers::pi / 180.0);
}

double cos_deg(double degrees) {
  long k = 0;
  if (quarter_turns(degrees, k)) return k == 0 ? 1.0 : k == 2 ? -1.0 : 0.0;
  return std::cos(degrees * std::numbers::pi / 180.0);
}

}  // namespace dyngen
