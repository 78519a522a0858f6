#include "dpd/parameters.hpp"

#include "core/checks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace biofsi::dpd {

namespace {

void require(bool ok, std::string_view name, double value, std::string_view range) {
  require_in_range(ok, "dpd", name, value, range);
}

}  // namespace

InteractionTable::InteractionTable(int types, double a, double gamma) : types_(types) {
  require(types >= 1 && types <= 64, "types", types, "[1, 64]");
  a_.assign(static_cast<std::size_t>(types) * types, a);
  gamma_.assign(a_.size(), gamma);
}

std::size_t InteractionTable::index(int ti, int tj) const {
  require(ti >= 0 && ti < types_, "type", ti, "[0, types-1]");
  require(tj >= 0 && tj < types_, "type", tj, "[0, types-1]");
  return static_cast<std::size_t>(ti) * types_ + tj;
}

void InteractionTable::set(int ti, int tj, double a, double gamma) {
  require(std::isfinite(a), "a_ij", a, "finite");
  require(gamma >= 0.0, "gamma_ij", gamma, "[0, inf)");
  a_[index(ti, tj)] = a_[index(tj, ti)] = a;
  gamma_[index(ti, tj)] = gamma_[index(tj, ti)] = gamma;
}

void Parameters::validate() const {
  require(cutoff > 0.0, "cutoff", cutoff, "(0, inf)");
  require(kBT >= 0.0, "kBT", kBT, "[0, inf)");
  require(dt > 0.0, "dt", dt, "(0, inf)");
  require(lambda >= 0.0 && lambda <= 1.0, "lambda", lambda, "[0, 1]");
  require(weight_exponent > 0.0, "weight_exponent", weight_exponent, "(0, inf)");
  require(mass > 0.0, "mass", mass, "(0, inf)");
  require(skin >= 0.0, "skin", skin, "[0, inf)");
  require(sort_every >= 0, "sort_every", sort_every, "[0, inf)");
}

}  // namespace biofsi::dpd
