#include "models/string/drill_string.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heavesim {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& rule, double value) {
  std::ostringstream s;
  s << "drill string: " << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(s.str());
}

void requirePositive(const std::string& field, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(field, std::string("> 0 ") + unit, v);
}

void requireNonNegative(const std::string& field, double v, const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(field, std::string(">= 0 ") + unit, v);
}

void validateSection(const std::string& name, const DrillStringSection& s) {
  requireNonNegative(name + ".length", s.length, "m");
  requirePositive(name + ".linear_mass", s.linear_mass, "kg/m");
  requirePositive(name + ".steel_area", s.steel_area, "m^2");
}

}  // namespace

void validate(const DrillStringParams& p) {
  validateSection("drill_pipe", p.drill_pipe);
  validateSection("heavy_weight_pipe", p.heavy_weight_pipe);
  validateSection("drill_collars", p.drill_collars);
  requirePositive("steel_density", p.steel_density, "kg/m^3");
  requireNonNegative("mud_density", p.mud_density, "kg/m^3");
  if (!(p.mud_density < p.steel_density))
    fail("mud_density", "< steel_density (the string would float)", p.mud_density);
  requireNonNegative("top_drive_mass", p.top_drive_mass, "kg");
  requireNonNegative("travelling_block_mass", p.travelling_block_mass, "kg");
  requirePositive("gravity", p.gravity, "m/s^2");
}

DrillStringLoad drillStringLoad(const DrillStringParams& p) {
  validate(p);
  DrillStringLoad l;
  for (const DrillStringSection* s : {&p.drill_pipe, &p.heavy_weight_pipe, &p.drill_collars}) {
    l.string_length += s->length;
    l.string_mass += s->linear_mass * s->length;
  }
  l.steel_volume = l.string_mass / p.steel_density;
  l.buoyancy_factor = 1.0 - p.mud_density / p.steel_density;
  l.air_weight = l.string_mass * p.gravity;
  l.buoyed_weight = l.buoyancy_factor * l.air_weight;
  l.block_mass = p.top_drive_mass + p.travelling_block_mass;
  l.moving_mass = l.string_mass + l.block_mass;
  l.static_load = l.buoyed_weight + l.block_mass * p.gravity;
  return l;
}

}  // namespace heavesim
