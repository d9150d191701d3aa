#pragma once
// Writes YAML text to a fresh temporary case file so each test reads a real file with real marks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/scratch_dir.hpp"

namespace rw::test {

inline std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = scratch_root() / name;
  std::ofstream(path) << text;
  return path;
}

// Runs f, expects an exception of type E whose message contains every fragment.
template <class E, class F>
void expect_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << *fragments.begin();
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "message: " << msg << "\nmissing: " << frag;
  }
}

}  // namespace rw::test
