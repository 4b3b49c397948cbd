#pragma once

#include "decimal.h"

#include <string>
#include <string_view>

namespace kinema::intern {

// A quoted, printable excerpt of untrusted text for an error message: at most
// a few dozen characters, control and non-ASCII bytes shown as \xNN.
std::string quoted(std::string_view text);

// Tokens of the BVH header with their 1-based line. Tokens are separated by
// blanks and line breaks; '{' and '}' are tokens of their own even when
// written against a word ("{OFFSET"). Everything is bounds-checked: the input
// is untrusted and has no terminating NUL.
class BvhLexer {
public:
    struct Token {
        std::string_view text;  // empty at the end of the input
        int line = 0;
        bool atEnd() const { return text.empty(); }
    };

    explicit BvhLexer(std::string_view text) : m_p(text.data()), m_end(text.data() + text.size()) {}

    Token next()
    {
        skipSpace();
        Token token{{}, m_line};
        if (m_p == m_end)
            return token;
        const char* begin = m_p;
        if (*m_p == '{' || *m_p == '}') {
            ++m_p;
        } else {
            while (m_p != m_end && !isBlank(*m_p) && *m_p != '\n' && *m_p != '{' && *m_p != '}')
                ++m_p;
        }
        token.text = std::string_view(begin, static_cast<size_t>(m_p - begin));
        return token;
    }

    Token peek()
    {
        BvhLexer copy = *this;
        return copy.next();
    }

    // The rest of the current line, trimmed, stopping before a '{' or '}'
    // (joint names may contain spaces in some exporters' files).
    Token restOfLine()
    {
        while (m_p != m_end && isBlank(*m_p))
            ++m_p;
        Token token{{}, m_line};
        const char* begin = m_p;
        while (m_p != m_end && *m_p != '\n' && *m_p != '{' && *m_p != '}')
            ++m_p;
        const char* last = m_p;
        while (last != begin && isBlank(last[-1]))
            --last;
        token.text = std::string_view(begin, static_cast<size_t>(last - begin));
        return token;
    }

    // The first non-blank line from here, as restOfLine() gives it.
    Token nextLine()
    {
        skipSpace();
        return restOfLine();
    }

    // True when only blanks remain before the end of the current line; then
    // moves to the start of the next line.
    bool finishLine()
    {
        while (m_p != m_end && isBlank(*m_p))
            ++m_p;
        if (m_p == m_end)
            return true;
        if (*m_p != '\n')
            return false;
        ++m_p;
        ++m_line;
        return true;
    }

    const char* position() const { return m_p; }
    const char* end() const { return m_end; }
    int line() const { return m_line; }

private:
    void skipSpace()
    {
        while (m_p != m_end) {
            if (*m_p == '\n')
                ++m_line;
            else if (!isBlank(*m_p))
                break;
            ++m_p;
        }
    }

    const char* m_p;
    const char* m_end;
    int m_line = 1;
};

}  // namespace kinema::intern
