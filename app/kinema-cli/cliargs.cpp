#include "cliargs.h"

#include <charconv>
#include <cmath>

namespace kinema::cli {

CliArgs::CliArgs(std::vector<std::string> args, std::set<std::string> valueOptions, std::set<std::string> flags)
{
    // Short spellings, for the options that have one by convention. Only a
    // command that takes the long option takes the short one; for the others
    // "-o" stays what it always was, a positional.
    static const std::map<std::string, std::string> shortOptions = {{"-o", "output"}};
    for (size_t i = 0; i < args.size(); ++i) {
        std::string arg = args[i];
        if (const auto it = shortOptions.find(arg); it != shortOptions.end() && valueOptions.count(it->second))
            arg = "--" + it->second;
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
            m_positionals.push_back(arg);
            continue;
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name.resize(eq);
        }
        if (flags.count(name)) {
            if (inlineValue)
                throw UsageError("option --" + name + " takes no value");
            m_flags.insert(name);
        } else if (valueOptions.count(name)) {
            if (!inlineValue) {
                if (i + 1 >= args.size())
                    throw UsageError("option --" + name + " needs a value");
                inlineValue = args[++i];
            }
            m_values.emplace(name, *inlineValue);
        } else {
            throw UsageError("unknown option --" + name);
        }
    }
}

std::string CliArgs::positional(size_t index, const char* what) const
{
    if (index >= m_positionals.size())
        throw UsageError(std::string("missing ") + what);
    return m_positionals[index];
}

void CliArgs::expectPositionals(size_t min, size_t max) const
{
    if (m_positionals.size() < min)
        throw UsageError("too few arguments");
    if (m_positionals.size() > max)
        throw UsageError("unexpected argument '" + m_positionals[max] + "'");
}

std::optional<std::string> CliArgs::value(const std::string& name) const
{
    const auto range = m_values.equal_range(name);
    if (range.first == range.second)
        return std::nullopt;
    if (std::next(range.first) != range.second)
        throw UsageError("option --" + name + " given more than once");
    return range.first->second;
}

std::vector<std::string> CliArgs::values(const std::string& name) const
{
    std::vector<std::string> out;
    const auto range = m_values.equal_range(name);
    for (auto it = range.first; it != range.second; ++it)
        out.push_back(it->second);
    return out;
}

std::optional<double> CliArgs::number(const std::string& name) const
{
    const auto text = value(name);
    if (!text)
        return std::nullopt;
    return parseNumber(*text, "--" + name);
}

std::optional<int> CliArgs::integer(const std::string& name) const
{
    const auto text = value(name);
    if (!text)
        return std::nullopt;
    return parseInteger(*text, "--" + name);
}

void CliArgs::exclusive(const std::vector<std::string>& names) const
{
    std::string seen;
    for (const auto& name : names) {
        if (!has(name))
            continue;
        if (!seen.empty())
            throw UsageError("--" + seen + " and --" + name + " cannot be combined");
        seen = name;
    }
}

double CliArgs::parseNumber(const std::string& text, const std::string& what)
{
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw UsageError(what + ": '" + text + "' is not a number");
    return v;
}

int CliArgs::parseInteger(const std::string& text, const std::string& what)
{
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
        throw UsageError(what + ": '" + text + "' is not a whole number");
    return v;
}

}  // namespace kinema::cli
