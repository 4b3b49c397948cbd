#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinema::cli {

// Thrown for anything the user typed wrong; main() maps it to exit code 64.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A command's arguments: positionals, `--name value` / `--name=value` options
// and `--flag` switches (`-o FILE` is `--output FILE`). Every option a command reads must be declared, so a
// typo is reported instead of silently ignored.
class CliArgs {
public:
    CliArgs(std::vector<std::string> args, std::set<std::string> valueOptions, std::set<std::string> flags);

    const std::vector<std::string>& positionals() const { return m_positionals; }
    std::string positional(size_t index, const char* what) const;
    void expectPositionals(size_t min, size_t max) const;

    bool flag(const std::string& name) const { return m_flags.count(name) > 0; }
    bool has(const std::string& name) const { return m_values.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const;  // a repeatable option
    std::optional<double> number(const std::string& name) const;
    std::optional<int> integer(const std::string& name) const;
    // Of the given options at most one may be present.
    void exclusive(const std::vector<std::string>& names) const;

    static double parseNumber(const std::string& text, const std::string& what);
    static int parseInteger(const std::string& text, const std::string& what);

private:
    std::vector<std::string> m_positionals;
    std::multimap<std::string, std::string> m_values;
    std::set<std::string> m_flags;
};

}  // namespace kinema::cli
