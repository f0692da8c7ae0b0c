#pragma once
// The small command-line framework of cohesive-calc and safire: subcommand registry, option
// parsing with one-line errors (exit status 2), and output as a readable table or as JSON.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cohesive_examples {

// A bad command line: printed as one line, exit status 2.
struct usage_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Options of the form --name value, --flag. Every option a subcommand reads is declared, so
// unknown ones are rejected.
class Options {
public:
    Options(std::vector<std::string> args, std::set<std::string> valued,
            std::set<std::string> flags)
        : valued_(std::move(valued)), flags_(std::move(flags)) {
        for (std::size_t i = 0; i < args.size(); ++i) {
            const std::string& a = args[i];
            if (a.rfind("--", 0) != 0)
                throw usage_error("unexpected argument '" + a + "'");
            const std::string name = a.substr(2);
            if (flags_.count(name)) {
                present_.insert(name);
            } else if (valued_.count(name)) {
                if (i + 1 >= args.size())
                    throw usage_error("option --" + name + " needs a value");
                values_[name] = args[++i];
            } else {
                throw usage_error("unknown option '" + a + "'");
            }
        }
    }

    bool flag(const std::string& name) const { return present_.count(name) > 0; }
    bool has(const std::string& name) const { return values_.count(name) > 0; }

    std::string text(const std::string& name, const std::string& fallback) const {
        const auto it = values_.find(name);
        return it == values_.end() ? fallback : it->second;
    }

    // A finite number; the whole value must parse.
    double number(const std::string& name, std::optional<double> fallback = std::nullopt) const {
        const auto it = values_.find(name);
        if (it == values_.end()) {
            if (!fallback)
                throw usage_error("missing required option --" + name);
            return *fallback;
        }
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(it->second, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != it->second.size() || !std::isfinite(v))
            throw usage_error("option --" + name + ": '" + it->second + "' is not a finite number");
        return v;
    }

    // One of a fixed set of words.
    std::string choice(const std::string& name, const std::set<std::string>& allowed,
                       const std::string& fallback) const {
        const std::string v = text(name, fallback);
        if (!allowed.count(v)) {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : "|") + a;
            throw usage_error("option --" + name + ": '" + v + "' is not one of " + list);
        }
        return v;
    }

private:
    std::set<std::string> valued_, flags_, present_;
    std::map<std::string, std::string> values_;
};

// Ordered name/value results printed as a table or as one JSON object. A NaN value prints as
// null in JSON (used for "not defined by this model").
class Report {
public:
    void add(const std::string& key, double value, const std::string& unit = "") {
        entries_.push_back({key, number(value), unit, std::isnan(value)});
    }
    // Every digit (a count, or the liquid's units: a double's 10 digits would round them).
    void add_integer(const std::string& key, std::int64_t value) {
        entries_.push_back({key, std::to_string(value), "", false});
    }
    void add_bool(const std::string& key, bool value) {
        entries_.push_back({key, value ? "true" : "false", "", false});
    }
    void add_text(const std::string& key, const std::string& value) {
        entries_.push_back({key, "\"" + value + "\"", "", false});
    }
    std::string str(bool json) const {
        std::ostringstream o;
        if (json) {
            o << "{";
            for (std::size_t i = 0; i < entries_.size(); ++i)
                o << (i ? ", " : "") << "\"" << entries_[i].key
                  << "\": " << (entries_[i].null ? "null" : entries_[i].value);
            o << "}\n";
        } else {
            std::size_t width = 0;
            for (const auto& e : entries_)
                width = std::max(width, e.key.size());
            for (const auto& e : entries_)
                o << e.key << std::string(width + 2 - e.key.size(), ' ')
                  << (e.null ? std::string("-") : e.value) << (e.unit.empty() ? "" : " ") << e.unit
                  << "\n";
        }
        return o.str();
    }

private:
    struct Entry {
        std::string key, value, unit;
        bool null;
    };
    static std::string number(double v) {
        std::ostringstream o;
        o.precision(10);
        o << v;
        return o.str();
    }
    std::vector<Entry> entries_;
};

// A subcommand: gets its arguments (after the subcommand name), returns the text to print.
struct Command {
    std::string summary;
    std::function<std::string(const std::vector<std::string>&)> run;
};

inline std::map<std::string, Command>& registry() {
    static std::map<std::string, Command> commands;
    return commands;
}

// Used at namespace scope in each subcommand's file:
//   static const bool registered =
//       cohesive_examples::register_command("impact", {"...", run_impact});
inline bool register_command(const std::string& name, Command command) {
    registry()[name] = std::move(command);
    return true;
}

} // namespace cohesive_examples
