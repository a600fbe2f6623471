#ifndef spatula_tests_h
#define spatula_tests_h

// Helpers for the spatula tests: each check prints one line, "OK" or
// "FAILED" with the measured values, and the .output files hold only the
// OK lines, so a test fails exactly when a check does.

#include <spatula/parameters.h>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace testing
{
  inline void check(const bool ok, const std::string &what, const std::string &detail = "")
  {
    std::cout << (ok ? "OK     " : "FAILED ") << what;
    if (!ok && !detail.empty())
      std::cout << "  [" << detail << "]";
    std::cout << std::endl;
  }

  template <typename... T>
  std::string values(const T &...v)
  {
    std::ostringstream s;
    s << std::setprecision(10);
    ((s << v << ' '), ...);
    return s.str();
  }

  /// A scene from overrides of the defaults, quiet, writing to `directory`.
  inline spatula::AllParameters scene(const std::string              &directory,
                                      const std::vector<std::string> &overrides)
  {
    std::vector<std::string> all = {"Output/Verbose=false", "Output/VTU interval=0",
                                    "Output/Directory=" + directory};
    all.insert(all.end(), overrides.begin(), overrides.end());
    return spatula::AllParameters::read("", all);
  }
} // namespace testing

#endif
