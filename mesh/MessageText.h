// Input text quoted in messages. A hostile or binary file must not get terminal control
// sequences onto the user's terminal, nor invalid UTF-8 into a message that a JSON report or
// a log viewer then chokes on.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mrmesh {

// `text` with every control character (C0, DEL and the C1 range U+0080-U+009F) written as \t,
// \n, \r or \xNN per byte, and every byte that is not part of well-formed UTF-8 as \xNN; other
// UTF-8 is kept. A backslash is kept as it is, so that escaping is idempotent: mrmesh::Error
// escapes every message once more, whatever its parts were escaped with before.
std::string escapeForMessage(std::string_view text);

// An excerpt of input to quote in a message: escaped, and cut after `maxChars` characters of
// the input (a code point or an invalid byte each) with "..." appended.
std::string excerptForMessage(std::string_view text, std::size_t maxChars = 80);

} // namespace mrmesh
