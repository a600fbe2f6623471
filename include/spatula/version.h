#ifndef spatula_version_h
#define spatula_version_h

#include <string>

namespace spatula
{
  /// The program's version, e.g. "2.0.0".
  std::string version();
  /// The git commit the build was configured from ("unknown" outside git;
  /// "-dirty" with uncommitted changes then).
  std::string git_commit();
  /// The deal.II version the build uses.
  std::string deal_ii_version();
  /// "spatula 2.0.0 (commit abc1234, deal.II 9.4.1)".
  std::string version_line();
} // namespace spatula

#endif
