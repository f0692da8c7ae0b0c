#pragma once
// One table of a scene file, read and validated: keys outside the table's allowed set are
// rejected up front (a misspelt key is reported as such, not as the missing key it was meant to
// be), and every value is checked as it is read. Each error is a scene_error naming the file,
// the key, the value and what is allowed. Used by the scene's own tables (scene.cpp) and by
// [gas] (gas_scene.cpp).

#include "../dem/errors.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace safire {

// A value as the user wrote it, for error messages.
inline std::string shown(const toml::node& n) {
    std::ostringstream o;
    if (n.is_string())
        o << '"' << n.as_string()->get() << '"';
    else if (n.is_table())
        o << "a table";
    else if (n.is_array())
        o << "an array";
    else
        n.visit([&](const auto& v) { o << v; });
    return o.str();
}

class TableReader {
public:
    // `table` may be null (the table is absent: every key takes its fallback). `name` is the
    // table's dotted name ("contact.liquid").
    TableReader(const toml::table* table, std::string name, std::string file,
                const std::set<std::string>& allowed)
        : table_(table), name_(std::move(name)), file_(std::move(file)) {
        if (!table_)
            return;
        for (const auto& [k, v] : *table_) {
            const std::string key(k.str());
            if (!allowed.count(key)) {
                std::string list;
                for (const auto& a : allowed)
                    list += (list.empty() ? "" : ", ") + a;
                throw scene_error(file_ + ": unknown key '" + name_ + "." + key + "' (" + name_ +
                                  " takes: " + list + ")");
            }
        }
    }

    bool present(const std::string& key) const { return table_ && table_->contains(key); }
    // The key's raw node (null when absent), for values no reader below covers (arrays).
    const toml::node* node(const std::string& key) const {
        return table_ ? table_->get(key) : nullptr;
    }

    // A finite number in [lo, hi] (open at lo when the flag says so); no fallback = required.
    double number(const std::string& key, std::optional<double> fallback, double lo, double hi,
                  bool lo_open = false, const std::string& unit = "") const {
        return number_in(key, fallback, lo, hi, lo_open, std::isinf(hi), unit);
    }
    // A finite number in the open interval (lo, hi).
    double number_open(const std::string& key, std::optional<double> fallback, double lo, double hi,
                       const std::string& unit = "") const {
        return number_in(key, fallback, lo, hi, true, true, unit);
    }

    long integer(const std::string& key, std::optional<long> fallback, long lo, long hi) const {
        const std::string range =
            "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        const toml::node* n = node(key);
        if (!n) {
            if (!fallback)
                missing(key, range);
            return *fallback;
        }
        const auto v = n->is_integer() ? n->value<std::int64_t>() : std::nullopt;
        if (!v || *v < lo || *v > hi)
            fail(key, *n, range);
        return static_cast<long>(*v);
    }

    bool boolean(const std::string& key, bool fallback) const {
        const toml::node* n = node(key);
        if (!n)
            return fallback;
        if (!n->is_boolean())
            fail(key, *n, "true or false");
        return n->as_boolean()->get();
    }

    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed) const {
        const toml::node* n = node(key);
        if (!n)
            return fallback;
        std::string list;
        for (const auto& a : allowed)
            list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
        if (!n->is_string())
            fail(key, *n, "one of " + list);
        const std::string v = n->as_string()->get();
        for (const auto& a : allowed)
            if (v == a)
                return v;
        fail(key, *n, "one of " + list);
    }

    std::string text(const std::string& key, const std::string& fallback) const {
        const toml::node* n = node(key);
        if (!n)
            return fallback;
        if (!n->is_string() || n->as_string()->get().empty())
            fail(key, *n, "a non-empty string");
        return n->as_string()->get();
    }

    // The sub-table [name.key], or null when absent.
    const toml::table* table(const std::string& key) const {
        const toml::node* n = node(key);
        if (n && !n->is_table())
            fail(key, *n, "a table [" + name_ + "." + key + "]");
        return n ? n->as_table() : nullptr;
    }

    // A key that must not appear in this scene (e.g. depth in 2D).
    void forbid(const std::string& key, const std::string& why) const {
        if (const toml::node* n = node(key))
            fail(key, *n, "absent: " + why);
    }

    [[noreturn]] void fail(const std::string& key, const toml::node& n,
                           const std::string& allowed) const {
        throw scene_error(file_ + ": " + name_ + "." + key + " = " + shown(n) +
                          " is invalid (allowed: " + allowed + ")");
    }

    [[noreturn]] void missing(const std::string& key, const std::string& allowed) const {
        throw scene_error(file_ + ": missing key " + name_ + "." + key + " (" + allowed + ")");
    }

private:
    double number_in(const std::string& key, std::optional<double> fallback, double lo, double hi,
                     bool lo_open, bool hi_open, const std::string& unit) const {
        std::ostringstream range;
        range << "a number in " << (lo_open ? "(" : "[") << lo << ", ";
        if (std::isinf(hi))
            range << "inf";
        else
            range << hi;
        range << (hi_open ? ")" : "]");
        if (!unit.empty())
            range << " " << unit;
        const toml::node* n = node(key);
        if (!n) {
            if (!fallback)
                missing(key, range.str());
            return *fallback;
        }
        const std::optional<double> v = n->value<double>();
        if (!(v && std::isfinite(*v) && (lo_open ? *v > lo : *v >= lo) &&
              (hi_open ? *v < hi : *v <= hi)))
            fail(key, *n, range.str());
        return *v;
    }

    const toml::table* table_;
    std::string name_, file_;
};

} // namespace safire
