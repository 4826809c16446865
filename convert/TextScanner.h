// Tokenizer shared by the text readers (OBJ, ascii PLY, OFF, ascii STL). Tracks the line
// number for error messages and parses numbers with std::from_chars, which is locale-free and
// correctly rounded: a %.17g or shortest-form double written by the exporters reads back
// bit-exactly.
#pragma once

#include "mesh/Error.h"
#include "mesh/MessageText.h"

#include <charconv>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

namespace mrmesh {

class TextScanner {
  public:
    // `commentChar` starts a comment that runs to the end of the line; 0 disables comments.
    // Scanning may start at `offset` (on line `line`), after a header read separately.
    TextScanner(std::span<const std::uint8_t> bytes, const std::string& name, char commentChar = 0,
                std::size_t offset = 0, std::uint64_t line = 1)
        : text_(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name_(name),
          comment_(commentChar), pos_(offset), line_(line) {}

    std::uint64_t line() const { return line_; }
    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return text_.size() - pos_; }
    bool atEnd() const { return pos_ >= text_.size(); }
    const std::string& name() const { return name_; }

    [[noreturn]] void fail(const std::string& what) const { throwParseErrorAtLine(name_, line_, what); }

    // The next token on the current line (comments skipped), or empty at the end of the line.
    std::string_view tokenOnLine() {
        skipBlanks();
        return takeToken();
    }

    // The next token, crossing line ends and comments, or empty at the end of the text.
    std::string_view nextToken() {
        for (;;) {
            skipBlanks();
            if (pos_ < text_.size() && text_[pos_] == '\n') {
                ++pos_;
                ++line_;
                continue;
            }
            return takeToken();
        }
    }

    // Like nextToken() but a missing token is an error naming what was expected.
    std::string_view requireToken(const char* what) {
        std::string_view t = nextToken();
        if (t.empty()) fail(std::string("unexpected end of file, expected ") + what);
        return t;
    }

    // Moves past the next line end (or to the end of the text), ignoring the rest of the line.
    void skipLine() {
        std::size_t nl = text_.find('\n', pos_);
        if (nl == std::string_view::npos) {
            pos_ = text_.size();
        } else {
            pos_ = nl + 1;
            ++line_;
        }
    }

    // The rest of the current line, without the line end, and moves past it.
    std::string_view restOfLine() {
        std::size_t nl = text_.find('\n', pos_);
        std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
        std::string_view rest = text_.substr(pos_, end - pos_);
        if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
        skipLine();
        return rest;
    }

    double parseDouble(std::string_view token, const char* what) const {
        std::string_view t = stripPlus(token);
        double value = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec == std::errc::result_out_of_range)
            fail(std::string(what) + " out of double range: '" + show(token) + "'");
        if (ec != std::errc() || end != t.data() + t.size())
            fail(std::string("bad ") + what + ": '" + show(token) + "'");
        return value;
    }

    std::int64_t parseInt(std::string_view token, const char* what) const {
        std::string_view t = stripPlus(token);
        std::int64_t value = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec == std::errc::result_out_of_range)
            fail(std::string(what) + " out of range: '" + show(token) + "'");
        if (ec != std::errc() || end != t.data() + t.size())
            fail(std::string("bad ") + what + ": '" + show(token) + "'");
        return value;
    }

    // A count from a header: a non-negative integer.
    std::uint64_t parseCount(std::string_view token, const char* what) const {
        std::int64_t v = parseInt(token, what);
        if (v < 0) fail(std::string("negative ") + what + ": " + std::to_string(v));
        return std::uint64_t(v);
    }

    // Quotes a token in a message; hostile input may hold huge or binary tokens.
    static std::string show(std::string_view token) { return excerptForMessage(token); }

  private:
    static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

    void skipBlanks() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (isBlank(c)) {
                ++pos_;
            } else if (comment_ != 0 && c == comment_) {
                std::size_t nl = text_.find('\n', pos_);
                pos_ = nl == std::string_view::npos ? text_.size() : nl;
            } else {
                break;
            }
        }
    }

    std::string_view takeToken() {
        std::size_t start = pos_;
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (isBlank(c) || c == '\n' || (comment_ != 0 && c == comment_)) break;
            ++pos_;
        }
        return text_.substr(start, pos_ - start);
    }

    // from_chars rejects a leading '+', which C's strtod and many writers accept.
    static std::string_view stripPlus(std::string_view t) {
        if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
        return t;
    }

    std::string_view text_;
    std::string name_;
    char comment_;
    std::size_t pos_ = 0;
    std::uint64_t line_;
};

} // namespace mrmesh
