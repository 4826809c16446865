#include "cli/Tolerance.h"

#include "mesh/Error.h"

#include <charconv>
#include <cmath>

namespace mrmesh::cli {

Tolerance parseTolerance(const std::string& text, const std::string& optionName) {
    Tolerance t;
    std::string number = text;
    if (!number.empty() && number.back() == '%') {
        t.relative = true;
        number.pop_back();
    }
    const char* end = number.data() + number.size();
    auto [ptr, ec] = std::from_chars(number.data(), end, t.value);
    if (number.empty() || ec != std::errc() || ptr != end || !std::isfinite(t.value) || t.value < 0)
        throw Error(ErrorKind::Usage,
                    optionName + ": '" + text +
                        "' is not a length (a non-negative number, or a percentage like 0.5%)");
    return t;
}

} // namespace mrmesh::cli
