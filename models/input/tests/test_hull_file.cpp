// The hull description file: the shipped example, strict keys, and geometry errors mapped onto
// the file position of the offending key.
#include <gtest/gtest.h>

#include <cmath>

#include "models/input/hull_file.hpp"
#include "models/input/yaml_input.hpp"

using namespace heavesim;

namespace {

const char* kRing = R"(draft: 17
pontoon_height: 6
columns:
  - {name: sw, shape: rounded_square, x: -30, y: -25, width: 12, corner_radius: 3, z_top: 12}
  - {name: se, shape: rounded_square, x: 30, y: -25, width: 12, corner_radius: 3, z_top: 12}
  - {shape: rounded_square, x: 30, y: 25, width: 12, corner_radius: 3, z_top: 12}
  - {shape: rounded_square, x: -30, y: 25, width: 12, corner_radius: 3, z_top: 12}
pontoons:
  - {from: sw, to: se, width: 6}
  - {from: se, to: 2, width: 5}
  - {from: 2, to: 3, width: 6}
  - {from: 3, to: sw, width: 5}
)";

std::string errorOf(const std::string& yaml) {
  try {
    loadHullString(yaml, "h.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(HullFile, ReadsTheRing) {
  const HullFile f = loadHullString(kRing, "ring.yaml");
  ASSERT_EQ(f.hull.columns.size(), 4u);
  ASSERT_EQ(f.hull.pontoons.size(), 4u);
  EXPECT_EQ(f.hull.pontoons[0].from, 0);
  EXPECT_EQ(f.hull.pontoons[0].to, 1);
  EXPECT_EQ(f.hull.pontoons[1].to, 2);
  EXPECT_EQ(f.hull.pontoons[3].to, 0);
  EXPECT_EQ(f.hull.columns[2].shape, SemiColumn::Shape::rounded_square);
  EXPECT_DOUBLE_EQ(f.hull.columns[2].corner_radius, 3.0);
  EXPECT_EQ(f.panel_size, 0.0);
  // four 12 m rounded squares over 17 m, four pontoons 6 m high ending on the flat faces (|t| <= 3 m)
  const double col = 144.0 - (4.0 - M_PI) * 9.0;
  EXPECT_NEAR(semiHullVolume(f.hull), 4 * col * 17.0 + 6.0 * (6.0 * 48.0 * 2 + 5.0 * 38.0 * 2), 1e-6);
}

TEST(HullFile, ShippedExampleBuildsTheVolturnusLikeHull) {
  const char* src = std::getenv("HEAVESIM_SOURCE_DIR");
  const HullFile f = loadHullFile(std::string(src ? src : ".") + "/examples/semi_hull.yaml");
  EXPECT_EQ(f.panel_size, 2.0);
  ASSERT_EQ(f.hull.columns.size(), 4u);
  EXPECT_NEAR(std::hypot(f.hull.columns[2].x, f.hull.columns[2].y), 51.75, 1e-4);
  EXPECT_NEAR(semiHullWaterplaneArea(f.hull), M_PI * (25.0 + 3 * 6.25 * 6.25), 1e-9);
}

TEST(HullFile, ErrorsNameFileLineColumnAndKey) {
  EXPECT_NE(errorOf(replaced(kRing, "draft: 17", "draft: 17\nfreeboard: 3")).find("h.yaml:2:"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kRing, "draft: 17", "draft: 17\nfreeboard: 3")).find("freeboard"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kRing, "width: 12, corner", "widht: 12, corner")).find("h.yaml:4:"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kRing, "draft: 17", "draft: -1")).find("h.yaml:1:8: draft:"), std::string::npos)
      << errorOf(replaced(kRing, "draft: 17", "draft: -1"));
  // geometry: a pontoon wider than the column it joins, reported at the pontoon's width key
  const std::string wide = errorOf(replaced(kRing, "{from: sw, to: se, width: 6}", "{from: sw, to: se, width: 13}"));
  EXPECT_NE(wide.find("h.yaml:9:"), std::string::npos) << wide;
  EXPECT_NE(wide.find("must be less than the width of columns[0]"), std::string::npos) << wide;
  const std::string deep = errorOf(replaced(kRing, "pontoon_height: 6", "pontoon_height: 17"));
  EXPECT_NE(deep.find("h.yaml:2:"), std::string::npos) << deep;
  EXPECT_NE(deep.find("must be less than the draft"), std::string::npos) << deep;
  const std::string nocol = errorOf(replaced(kRing, "{from: 3, to: sw", "{from: 4, to: sw"));
  EXPECT_NE(nocol.find("h.yaml:12:"), std::string::npos) << nocol;
  const std::string circ = errorOf(replaced(kRing, "shape: rounded_square, x: -30, y: -25", "shape: circle, x: -30, y: -25"));
  EXPECT_NE(circ.find("not a key of a circular column"), std::string::npos) << circ;
  const std::string twice = errorOf(replaced(kRing, "{name: se,", "{name: sw,"));
  EXPECT_NE(twice.find("column name 'sw' is used twice"), std::string::npos) << twice;
}
