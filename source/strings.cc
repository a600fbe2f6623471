#include <spatula/strings.h>

#include <cstdio>

namespace spatula
{
  namespace
  {
    /// Length of the UTF-8 character at s[i], or 0 if the bytes there are
    /// not one.
    std::size_t utf8_length(const std::string &s, const std::size_t i)
    {
      const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
      const unsigned char c = byte(i);
      std::size_t         n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 :
                                             (c >> 3) == 0x1E ? 4 : 0;
      if (n == 0 || i + n > s.size() || (n == 2 && c < 0xC2))
        return 0;
      for (std::size_t k = 1; k < n; ++k)
        if ((byte(i + k) >> 6) != 0x2)
          return 0;
      return n;
    }

    std::string hex(const unsigned char c, const char *format)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, format, c);
      return buffer;
    }
  } // namespace

  std::string printable(const std::string &text)
  {
    std::string out;
    for (std::size_t i = 0; i < text.size();)
      {
        const unsigned char c = text[i];
        const std::size_t   n = utf8_length(text, i);
        if (c == '\n')
          out += "\\n";
        else if (c == '\t')
          out += "\\t";
        else if (n == 0 || c < 0x20 || c == 0x7F)
          out += hex(c, "\\x%02x");
        else
          out.append(text, i, n);
        i += n == 0 ? 1 : n;
      }
    return out;
  }

  std::string valid_utf8(const std::string &json)
  {
    std::string out;
    for (std::size_t i = 0; i < json.size();)
      {
        const std::size_t n = utf8_length(json, i);
        if (n == 0)
          out += hex(static_cast<unsigned char>(json[i]), "\\u%04x");
        else
          out.append(json, i, n);
        i += n == 0 ? 1 : n;
      }
    return out;
  }

  std::string shell_quoted(const std::string &argument)
  {
    if (!argument.empty() &&
        argument.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                   "0123456789_-./=:,+@%") == std::string::npos)
      return argument;
    std::string quoted = "'";
    for (const char c : argument)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
  }
} // namespace spatula
