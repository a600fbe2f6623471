#include <deal.II/base/config.h>

#include <spatula/version.h>

namespace spatula
{
  std::string version()
  {
    return SPATULA_VERSION;
  }

  std::string git_commit()
  {
    return SPATULA_COMMIT;
  }

  std::string deal_ii_version()
  {
    return DEAL_II_PACKAGE_VERSION;
  }

  std::string version_line()
  {
    return "spatula " + version() + " (commit " + git_commit() + ", deal.II " +
           deal_ii_version() + ")";
  }
} // namespace spatula
