// Test helper: validate(params) must throw std::invalid_argument whose message names `field`.
#pragma once

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace heavesim::test {

template <class Params>
void expectInvalid(const Params& p, const std::string& field) {
  try {
    validate(p);
    ADD_FAILURE() << "no error for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

/// Runs f(), which must throw Error (std::invalid_argument by default) whose message names `field`.
template <class Error = std::invalid_argument, class F>
void expectInvalidCall(F f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no error for " << field;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace heavesim::test
