#include <spatula/file_output.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace spatula
{
  OutputError write_failure(const std::string &filename)
  {
    return OutputError("cannot write '" + filename + "': " +
                       (errno ? std::strerror(errno) : "the stream failed"));
  }

  void write_atomically(const std::string &filename, const std::string &bytes)
  {
    const std::string temporary = filename + ".part";
    errno                       = 0;
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), bytes.size());
      out.flush();
      if (out)
        out.close();
      if (!out)
        {
          const OutputError e = write_failure(filename);
          std::remove(temporary.c_str());
          throw e;
        }
    }
    if (std::rename(temporary.c_str(), filename.c_str()) != 0)
      {
        const OutputError e = write_failure(filename);
        std::remove(temporary.c_str());
        throw e;
      }
  }
} // namespace spatula
