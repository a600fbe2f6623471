#ifndef spatula_output_directory_h
#define spatula_output_directory_h

#include <string>

namespace spatula
{
  /**
   * The output directory of a run, held for the run's lifetime: created if
   * missing, checked writable, and locked (flock on .spatula.lock), so that
   * a second run into it is refused instead of mixing its files in. Errors
   * are InputError (exit status 2).
   */
  class OutputDirectory
  {
  public:
    OutputDirectory(const std::string &path, const bool resume);
    ~OutputDirectory();
    OutputDirectory(const OutputDirectory &)            = delete;
    OutputDirectory &operator=(const OutputDirectory &) = delete;

    static bool has_checkpoint(const std::string &path);

    /// A new run: remove what an earlier run left (history, summary, VTU,
    /// PVD, branch, checkpoint, parameters), so that no stale file is read
    /// as this run's, and write `name` with `text` (the parameters used).
    void clear_outputs_and_write(const std::string &name, const std::string &text);

    /// Stopped before the run began: remove the directory if this run made
    /// it, or the file it wrote into it.
    void abandon();

  private:
    /// Removes the lock file and closes it (once).
    void release_lock();

    const std::string path;
    bool              created = false;
    int               lock    = -1;
    std::string       written;
  };
} // namespace spatula

#endif
