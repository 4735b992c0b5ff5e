// The note's study 4 on the drilling semi-submersible (issue 14): examples/rig_semi.yaml in
// hydrodynamic mode (hydro/data/scarabeo8, calibrated to the note's 0.1491 m/m heave RAO at 10 s),
// regular waves of 1, 2, 4 and 8 m at 10 s for 600 s each: the `heavesim validate` rows of
// rigSemiNoteStudy. Four long coupled runs: CTest label `slow` (validation/CMakeLists.txt).
//
// Asserted: every row without a known deviation, i.e. what the model reaches (the platform heave of
// the calibrated hull at 1, 2, 4 and 8 m, the efficiency at 1 m, the second-order growth of the pitch's
// mean stroke offset from 1 to 2 m). Printed, DEVIATION in `heavesim validate`: the note's rows the
// model misses (validation/
// README.md, "The note's study 4 on the drilling semi"): the hull's pitch offsets the stroke's mean by
// 0.06 m at 1 m (the derrick top's centripetal acceleration and tilt on the crown block, travelling
// block and top drive; the hanging string moves along the earth vertical), growing with a^2, which
// stiffens the mechanism (efficiency falls with the amplitude) and drives it into the end stops at 8 m.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "validation/check_assertions.hpp"
#include "validation/rig_checks.hpp"

using namespace heavesim;
using namespace heavesim::validation;

TEST(RigSemiValidation, NoteStudy4OnTheDrillingSemi) {
  std::vector<RigSemiStudyRun> runs;
  const CheckRows rows = rigSemiNoteStudy(&runs);
  ASSERT_EQ(runs.size(), 4u);
  for (const RigSemiStudyRun& s : runs)
    std::printf("[ %g m: platform %.5f m, crown block %.5f m, efficiency %.3f %%, mean stroke %.5f m, stroke %.4f .. %.4f m, "
                "%zu end-stop hits, %ld steps ]\n",
                s.amplitude, s.run.platform.amplitude, s.run.crown.amplitude, 100.0 * s.run.efficiency, s.run.stroke.mean,
                s.run.stroke_min, s.run.stroke_max, s.run.end_stop_hits.size(), s.run.stats.steps);
  // every row passes but those carrying a documented known deviation (rigSemiNoteStudy says which)
  int asserted = 0;
  for (const CheckRow& r : rows)
    if (r.deviation.empty()) {
      EXPECT_TRUE(r.pass()) << describe(r);
      ++asserted;
    }
  EXPECT_EQ(asserted, 6) << "platform heave at 1, 2, 4, 8 m, efficiency at 1 m, offset at 2 m";
  for (const CheckRow& r : rows) std::printf("[ check ] %s%s\n", describe(r).c_str(), r.pass()            ? ""
                                                            : r.deviation.empty() ? "  (FAIL)"
                                                                                  : "  (known deviation)");
}
