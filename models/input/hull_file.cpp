#include "models/input/hull_file.hpp"

#include <map>

#include "hydro/errors.hpp"
#include "models/input/yaml_input.hpp"

namespace heavesim {

namespace {

HullFile parse(const InputNode& root) {
  HullFile f;
  std::map<std::string, std::string> where;  // semi_hull field -> file position prefix
  root.checkKeys({"draft", "pontoon_height", "panel_size", "columns", "pontoons"});
  where["draft"] = root["draft"].where();
  f.hull.draft = root["draft"].asPositive();
  if (auto n = root.optional("pontoon_height")) {
    where["pontoon_height"] = n->where();
    f.hull.pontoon_height = n->asDouble(0.0, 1e6);
  }
  if (auto n = root.optional("panel_size")) f.panel_size = n->asPositive();
  const InputNode cols = root["columns"];
  if (!cols.isSequence() || cols.size() == 0) cols.fail("a list of columns");
  where["columns"] = cols.where();
  std::map<std::string, int> names;
  int i = 0;
  for (const InputNode& c : cols.elements()) {
    c.checkKeys({"name", "shape", "x", "y", "radius", "width", "corner_radius", "z_top"});
    const std::string key = "columns[" + std::to_string(i) + "]";
    where[key] = c.where();
    SemiColumn col;
    if (auto n = c.optional("name")) {
      const std::string name = n->asString();
      if (!names.emplace(name, i).second) n->failMessage("column name '" + name + "' is used twice");
    }
    const std::string shape = c.has("shape") ? c["shape"].asChoice({"circle", "rounded_square"}) : "circle";
    col.x = c["x"].asDouble();
    col.y = c["y"].asDouble();
    if (shape == "circle") {
      col.shape = SemiColumn::Shape::circle;
      for (const char* k : {"width", "corner_radius"})
        if (c.has(k)) c[k].failMessage(std::string("not a key of a circular column (use radius)"));
      where[key + ".radius"] = c["radius"].where();
      col.radius = c["radius"].asPositive();
    } else {
      col.shape = SemiColumn::Shape::rounded_square;
      if (c.has("radius")) c["radius"].failMessage("not a key of a rounded-square column (use width, corner_radius)");
      where[key + ".width"] = c["width"].where();
      col.width = c["width"].asPositive();
      where[key + ".corner_radius"] = c["corner_radius"].where();
      col.corner_radius = c["corner_radius"].asDouble(0.0, 0.5 * col.width);
    }
    where[key + ".z_top"] = c["z_top"].where();
    col.z_top = c["z_top"].asPositive();
    f.hull.columns.push_back(col);
    ++i;
  }
  if (auto ps = root.optional("pontoons")) {
    if (!ps->isSequence()) ps->fail("a list of pontoons");
    int k = 0;
    for (const InputNode& p : ps->elements()) {
      p.checkKeys({"from", "to", "width"});
      const std::string key = "pontoons[" + std::to_string(k) + "]";
      where[key] = p.where();
      SemiPontoon pt;
      auto column = [&](const char* end) {
        const InputNode n = p[end];
        where[key + "." + end] = n.where();
        const std::string s = n.asString();
        if (auto it = names.find(s); it != names.end()) return it->second;
        return static_cast<int>(n.asInt(0, static_cast<long>(f.hull.columns.size()) - 1));
      };
      pt.from = column("from");
      pt.to = column("to");
      where[key + ".width"] = p["width"].where();
      pt.width = p["width"].asPositive();
      f.hull.pontoons.push_back(pt);
      ++k;
    }
  }
  try {
    validateSemiHull(f.hull);
  } catch (const HydroInputError& e) {
    // the message after "hull: field: "
    const std::string what = e.what();
    const std::string msg = what.substr(what.find(e.field) + e.field.size() + 2);
    std::string field = e.field;
    while (!where.count(field) && field.find_last_of(".[") != std::string::npos)
      field = field.substr(0, field.find_last_of(".["));
    const std::string pos = where.count(field) ? where[field] : root.where();
    throw InputError(pos + msg);
  }
  return f;
}

}  // namespace

HullFile loadHullFile(const std::string& path) { return parse(InputNode::loadFile(path)); }
HullFile loadHullString(const std::string& text, const std::string& name) { return parse(InputNode::loadString(text, name)); }

}  // namespace heavesim
