// GoogleTest assertions on validation check rows (checks.hpp), for the validation tests.
#pragma once

#include <cstdio>

#include <gtest/gtest.h>

#include "validation/check_row.hpp"

namespace heavesim::validation {

/// Every row passes; a failing row is reported with its figures.
inline void expectAllPass(const CheckRows& rows) {
  EXPECT_FALSE(rows.empty());
  for (const CheckRow& r : rows) {
    EXPECT_TRUE(r.pass()) << describe(r);
    std::printf("[ check ] %s\n", describe(r).c_str());
  }
}

}  // namespace heavesim::validation
