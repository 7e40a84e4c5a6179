#pragma once
// Asserting that bad input is refused with an InputError naming the right source
// and field.
#include <gtest/gtest.h>

#include <string>

#include "hrlnav/core/error.hpp"

namespace hrlnav::testing {

/// Runs `parse` and expects an InputError for `source` and `field`; `input` is
/// shown when the input was wrongly accepted.
template <typename Parse>
void expect_input_error(const Parse& parse, const std::string& source, const std::string& field,
                        const std::string& input) {
  try {
    parse();
    ADD_FAILURE() << "accepted (expected an error in '" << field << "'):\n" << input;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), source) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

}  // namespace hrlnav::testing
