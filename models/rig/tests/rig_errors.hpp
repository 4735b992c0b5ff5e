// Shared by the rig tests: constructing a Rig from `p` must throw RigParameterError naming `field`
// with a message containing `text`.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "models/rig/rig.hpp"

namespace heavesim::testutil {

inline void expectRigError(const RigParams& p, const std::string& field, const std::string& text) {
  try {
    Rig rig(p);
    ADD_FAILURE() << "no error for " << field;
  } catch (const RigParameterError& e) {
    EXPECT_EQ(e.field, field);
    EXPECT_NE(e.message.find(text), std::string::npos) << e.what();
  }
}

}  // namespace heavesim::testutil
