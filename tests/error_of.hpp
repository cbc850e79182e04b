#pragma once
// The message of the std::invalid_argument a call throws, or "(no error)":
// for tests that check bad input is refused by name.

#include <stdexcept>
#include <string>

namespace hbm::test {

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace hbm::test
