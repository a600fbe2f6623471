#ifndef spatula_file_output_h
#define spatula_file_output_h

#include <stdexcept>
#include <string>

namespace spatula
{
  /**
   * A write of an output file failed (full disk, a file that is not
   * writable): one line naming the file and the operating system's reason.
   * The run stops at once with status failed and exit status 1.
   */
  class OutputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// "cannot write FILE: REASON" with the reason errno gives now.
  OutputError write_failure(const std::string &filename);

  /**
   * Write `bytes` to a temporary file next to `filename` and rename it into
   * place, so that readers see the old file or the whole new one. On failure
   * the temporary file is removed and OutputError thrown.
   */
  void write_atomically(const std::string &filename, const std::string &bytes);
} // namespace spatula

#endif
