#include <spatula/file_output.h>
#include <spatula/output_directory.h>
#include <spatula/parameters.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace spatula
{
  namespace fs = std::filesystem;

  namespace
  {
    InputError unwritable(const std::string &path, const std::string &why)
    {
      return InputError("entry 'Output/Directory' = '" + path + "' cannot be written (" + why +
                        "); allowed: a directory that can be created and written");
    }
  } // namespace

  bool OutputDirectory::has_checkpoint(const std::string &path)
  {
    std::error_code ec;
    return fs::is_regular_file(path + "/checkpoint.bin", ec);
  }

  OutputDirectory::OutputDirectory(const std::string &path, const bool resume)
    : path(path)
  {
    std::error_code ec;
    if (!fs::exists(path, ec))
      {
        fs::create_directories(path, ec);
        if (ec)
          throw unwritable(path, ec.message());
        created = true;
      }
    if (!fs::is_directory(path, ec))
      throw unwritable(path, "not a directory");
    const std::string file = path + "/.spatula.lock";
    lock                   = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock < 0)
      throw unwritable(path, std::strerror(errno));
    if (::flock(lock, LOCK_EX | LOCK_NB) != 0)
      {
        ::close(lock);
        lock = -1;
        throw InputError("entry 'Output/Directory' = '" + path +
                         "' is in use by another spatula run" +
                         (resume ? "" : " (or the same scene runs twice)") +
                         "; allowed: a directory no other run writes");
      }
    // The lock holds this process's id, for whoever finds it.
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(lock, 0) != 0 || ::write(lock, pid.data(), pid.size()) < 0)
      throw unwritable(path, std::strerror(errno));
  }

  OutputDirectory::~OutputDirectory()
  {
    release_lock();
  }

  void OutputDirectory::release_lock()
  {
    if (lock < 0)
      return;
    std::error_code ignored;
    fs::remove(path + "/.spatula.lock", ignored);
    ::close(lock);
    lock = -1;
  }

  void OutputDirectory::clear_outputs_and_write(const std::string &name, const std::string &text)
  {
    const std::regex ours(
      R"((history\.csv|branch\.csv|summary\.json|checkpoint\.bin|parameters\.prm|solution\.pvd|pad\.pvd|(solution|pad)-\d+\.vtu)(\.part)?)");
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file(ec) &&
          std::regex_match(entry.path().filename().string(), ours))
        fs::remove(entry.path(), ec);
    try
      {
        write_atomically(path + "/" + name, text);
      }
    catch (const OutputError &e)
      {
        throw unwritable(path, e.what());
      }
    written = name;
  }

  void OutputDirectory::abandon()
  {
    std::error_code ignored;
    if (!written.empty())
      fs::remove(path + "/" + written, ignored);
    release_lock();
    if (created)
      fs::remove(path, ignored);
  }
} // namespace spatula
