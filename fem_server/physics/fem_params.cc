#include "fem_server/physics/fem_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace femservo::fem {
namespace {

[[noreturn]] void Fail(const std::string& what, double value, const std::string& limit) {
  std::ostringstream os;
  os.precision(17);
  os << "FemParams: " << what << " = " << value << " is invalid (must be " << limit << ")";
  throw std::invalid_argument(os.str());
}

void CheckList(const std::vector<int>& list, const char* name, int num_nodes) {
  for (size_t k = 0; k < list.size(); ++k) {
    if (list[k] < 0 || list[k] >= num_nodes) {
      std::ostringstream os;
      os << "NodePartition: " << name << "[" << k << "] = " << list[k]
         << " is outside [0, " << num_nodes << ")";
      throw std::invalid_argument(os.str());
    }
    if (k > 0 && list[k] <= list[k - 1]) {
      std::ostringstream os;
      os << "NodePartition: " << name << " is not sorted and unique at position " << k
         << " (" << list[k - 1] << " then " << list[k] << ")";
      throw std::invalid_argument(os.str());
    }
  }
}

}  // namespace

void FemParams::Validate() const {
  if (!(young_modulus > 0.0) || !std::isfinite(young_modulus)) {
    Fail("young_modulus E", young_modulus, "finite and > 0 Pa");
  }
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5)) {
    Fail("poisson_ratio nu", poisson_ratio, "in (-1, 0.5)");
  }
  if (!(density > 0.0) || !std::isfinite(density)) Fail("density", density, "finite and > 0 kg/m^3");
  if (!(rayleigh_mass >= 0.0) || !std::isfinite(rayleigh_mass)) {
    Fail("rayleigh_mass alpha_M", rayleigh_mass, "finite and >= 0 1/s");
  }
  if (!(rayleigh_stiffness >= 0.0) || !std::isfinite(rayleigh_stiffness)) {
    Fail("rayleigh_stiffness alpha_K", rayleigh_stiffness, "finite and >= 0 s");
  }
  if (!gravity_W.allFinite()) Fail("gravity_W norm", gravity_W.norm(), "finite");
  if (!(time_step > 0.0) || !std::isfinite(time_step)) Fail("time_step h", time_step, "finite and > 0 s");
}

void NodePartition::Validate(int num_nodes) const {
  CheckList(feature, "feature", num_nodes);
  CheckList(manipulated, "manipulated", num_nodes);
  CheckList(fixed, "fixed", num_nodes);
  std::vector<char> owner(num_nodes, 0);
  const std::vector<int>* lists[3] = {&feature, &manipulated, &fixed};
  const char* names[3] = {"feature", "manipulated", "fixed"};
  for (int l = 0; l < 3; ++l) {
    for (int n : *lists[l]) {
      if (owner[n] != 0) {
        std::ostringstream os;
        os << "NodePartition: node " << n << " is both " << names[owner[n] - 1] << " and " << names[l];
        throw std::invalid_argument(os.str());
      }
      owner[n] = static_cast<char>(l + 1);
    }
  }
  const int num_free = num_nodes - static_cast<int>(manipulated.size() + fixed.size());
  if (num_free <= 0) {
    std::ostringstream os;
    os << "NodePartition: no free node left (" << num_nodes << " nodes, " << manipulated.size()
       << " manipulated, " << fixed.size() << " fixed; need at least 1 free)";
    throw std::invalid_argument(os.str());
  }
}

Eigen::Vector2d LameParameters(double young_modulus, double poisson_ratio) {
  const double e = young_modulus;
  const double nu = poisson_ratio;
  return Eigen::Vector2d(e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu)));
}

}  // namespace femservo::fem
