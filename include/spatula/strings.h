#ifndef spatula_strings_h
#define spatula_strings_h

#include <string>

namespace spatula
{
  /// One printable line: control characters and bytes that are not UTF-8
  /// shown as escapes (\n, \x1b), so that a message never spans lines or
  /// echoes garbage.
  std::string printable(const std::string &text);

  /// JSON text made valid UTF-8: a byte that does not belong to a UTF-8
  /// character is written as the escape of the code point of that value
  /// (JSON itself only allows UTF-8). Only strings can hold such bytes.
  std::string valid_utf8(const std::string &json);

  /// An argument as a shell would need it quoted.
  std::string shell_quoted(const std::string &argument);
} // namespace spatula

#endif
