#pragma once
// Engine state files: the settled bed and checkpoints share one binary format (native byte
// order; a file is for restarting on the machine that wrote it):
//   magic (8 bytes: a name and the format "NN") | step (int64) | payload |
//   size of all before (uint64) | FNV-1a 64 checksum of all before (uint64).
// A file is read whole and checked (name, format, size, checksum) before a byte of it is used,
// so a torn, truncated, corrupted or foreign file is refused by name. Files are written to a
// temporary name, flushed to the disk and renamed over the old one, so a crash or a full disk
// mid-write loses nothing. A checkpoint of several files (the particles and the gas) keeps its
// previous generation beside it (checkpoint_files.hpp), so that a run killed between two files
// restarts from the last checkpoint all of whose files are complete.

#include "../dem/errors.hpp"

#include <cohesive/core/history_fields.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace safire {

namespace detail {
// Format 05 records the layout of each part's contact history and writes the histories value by
// value (cohesive/core/history_fields.hpp); 04 added the step after the magic and the
// checksummed trailer; 03 each particle's id (EngineConfig::sort_every renumbers the
// particles); 02 recorded the contact-history size for every law (01: for liquid laws only).
constexpr char state_magic[8] = {'S', 'A', 'F', 'I', 'R', 'E', '0', '5'};

// A contact law's per-contact history (ContactLaw::History), written value by value.
template <class T>
concept ContactHistory = requires(const T& h) {
    h.parts;
};

// FNV-1a, 64 bits (Fowler, Noll and Vo): a checksum against torn and corrupted files, not
// against tampering.
inline std::uint64_t fnv1a(std::span<const char> bytes) {
    std::uint64_t h = 0xcbf29ce484222325u;
    for (const char c : bytes)
        h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3u;
    return h;
}

class StateWriter {
public:
    explicit StateWriter(std::vector<char>& out) : out_(out) {}
    template <class... T>
    void operator()(const T&... values) {
        (put(values), ...);
    }
    // Bytes as they are, with no length before them.
    void raw(std::span<const char> bytes) { out_.insert(out_.end(), bytes.begin(), bytes.end()); }

private:
    template <class T>
    void put(const std::vector<T>& v) {
        put(static_cast<std::uint64_t>(v.size()));
        const char* p = reinterpret_cast<const char*>(v.data());
        out_.insert(out_.end(), p, p + v.size() * sizeof(T));
    }
    template <ContactHistory T>
    void put(const std::vector<T>& v) {
        put(static_cast<std::uint64_t>(v.size()));
        out_.reserve(out_.size() + v.size() * cohesive::saved_history_bytes<T>());
        for (const T& h : v)
            cohesive::for_each_history_value(h, [&](const auto& x) { put(x); });
    }
    template <class T>
    requires std::is_arithmetic_v<T>
    void put(const T& x) {
        const char* p = reinterpret_cast<const char*>(&x);
        out_.insert(out_.end(), p, p + sizeof(T));
    }
    std::vector<char>& out_;
};

class StateReader {
public:
    StateReader(std::span<const char> payload, std::string file)
        : in_(payload), file_(std::move(file)) {}
    template <class... T>
    void operator()(T&... values) {
        (get(values), ...);
    }
    std::size_t left() const { return in_.size() - at_; }

private:
    template <class T>
    void get(std::vector<T>& v) {
        std::uint64_t n = 0;
        get(n);
        // An array longer than the rest of the file is corrupt: refused before it is allocated.
        if (n > left() / sizeof(T))
            throw run_error(file_ + ": corrupt state file (an array of " + std::to_string(n) +
                            " entries, " + std::to_string(left()) + " bytes left)");
        v.resize(n);
        take(v.data(), n * sizeof(T));
    }
    template <ContactHistory T>
    void get(std::vector<T>& v) {
        std::uint64_t n = 0;
        get(n);
        const std::size_t bytes = cohesive::saved_history_bytes<T>();
        if (n > left() / bytes)
            throw run_error(file_ + ": corrupt state file (" + std::to_string(n) +
                            " contact histories, " + std::to_string(left()) + " bytes left)");
        v.assign(n, T{});
        for (T& h : v)
            cohesive::for_each_history_value(h, [&](auto& x) { get(x); });
    }
    template <class T>
    requires std::is_arithmetic_v<T>
    void get(T& x) { take(&x, sizeof(T)); }
    void get(bool& b) { // a byte other than 0 or 1 is not a bool
        unsigned char c = 0;
        take(&c, 1);
        if (c > 1)
            throw run_error(file_ + ": corrupt state file (a flag of value " + std::to_string(c) +
                            ")");
        b = c == 1;
    }
    void take(void* to, std::size_t bytes) {
        if (bytes > left())
            throw run_error(file_ + ": corrupt state file (it ends inside a record)");
        if (bytes > 0)
            std::memcpy(to, in_.data() + at_, bytes);
        at_ += bytes;
    }
    std::span<const char> in_;
    std::size_t at_ = 0;
    std::string file_;
};

inline constexpr std::size_t header_size = 8 + sizeof(std::int64_t);
inline constexpr std::size_t trailer_size = 2 * sizeof(std::uint64_t);

// A file's whole image: magic, step, the payload write(StateWriter&) makes, and the trailer.
template <class Write>
std::vector<char> state_image(const char (&magic)[8], std::int64_t step, Write&& write) {
    std::vector<char> bytes(magic, magic + sizeof magic);
    StateWriter w(bytes);
    w(step);
    write(w);
    const std::uint64_t size = bytes.size(), sum = fnv1a(bytes);
    w(size, sum);
    return bytes;
}

inline void fail_io(const std::string& what, const std::filesystem::path& file) {
    throw run_error(what + " '" + file.string() + "' failed: " + std::strerror(errno));
}

// Flushes a directory's entries (a rename in it) to the disk.
inline void sync_directory(const std::filesystem::path& directory) {
    const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

// Writes bytes to `file`, flushed to the disk; a short write (a full disk) is an error.
inline void write_durably(const std::filesystem::path& file, std::span<const char> bytes) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        fail_io("writing", file);
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            if (n == 0)
                errno = ENOSPC;
            const int e = errno;
            ::close(fd);
            errno = e;
            fail_io("writing", file);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0)
        fail_io("writing", file);
}

inline std::filesystem::path temporary_of(const std::filesystem::path& file) {
    return file.string() + ".tmp";
}

// Writes a file image atomically: to a temporary name, then renamed over `file`.
inline void write_state_file(const std::filesystem::path& file, std::span<const char> image) {
    if (file.has_parent_path())
        std::filesystem::create_directories(file.parent_path());
    write_durably(temporary_of(file), image);
    std::filesystem::rename(temporary_of(file), file);
    sync_directory(file.parent_path());
}

// A state file read whole and checked: its step and its payload.
struct VerifiedState {
    std::int64_t step = 0;
    std::vector<char> bytes;
    std::span<const char> payload() const {
        return std::span<const char>(bytes).subspan(header_size,
                                                    bytes.size() - header_size - trailer_size);
    }
};

// Reads and checks a file written with this magic (its last two characters are the format);
// `kind` names the file in the errors, `remedy` ends the one for a file of another format.
inline VerifiedState read_verified(const std::filesystem::path& file, const char (&magic)[8],
                                   const char* kind, const char* remedy) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw run_error("cannot read " + std::string(kind) + " '" + file.string() + "'");
    VerifiedState s;
    s.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad())
        throw run_error("reading " + std::string(kind) + " '" + file.string() + "' failed");
    constexpr std::size_t name_length = sizeof magic - 2; // the name, then "NN"
    if (s.bytes.size() < sizeof magic || std::memcmp(s.bytes.data(), magic, name_length) != 0)
        throw run_error(file.string() + ": not a " + kind);
    if (std::memcmp(s.bytes.data(), magic, sizeof magic) != 0)
        throw run_error(file.string() + ": a " + kind + " of format " +
                        std::string(s.bytes.data() + name_length, 2) +
                        " (another version of safire); this one reads format " +
                        std::string(magic + name_length, 2) + ": " + remedy);
    const std::string torn = file.string() + ": a torn or corrupted " + kind + " (";
    if (s.bytes.size() < header_size + trailer_size)
        throw run_error(torn + std::to_string(s.bytes.size()) + " bytes, too short)");
    const std::size_t body = s.bytes.size() - trailer_size;
    std::uint64_t size = 0, sum = 0;
    std::memcpy(&size, s.bytes.data() + body, sizeof size);
    std::memcpy(&sum, s.bytes.data() + body + sizeof size, sizeof sum);
    if (size != body)
        throw run_error(torn + std::to_string(s.bytes.size()) + " bytes, not the " +
                        std::to_string(size + trailer_size) + " it was written with)");
    if (sum != fnv1a(std::span<const char>(s.bytes).first(body)))
        throw run_error(torn + "its checksum does not match its contents)");
    std::memcpy(&s.step, s.bytes.data() + sizeof magic, sizeof s.step);
    return s;
}

// Reads a verified file's payload by read(StateReader&), which must take all of it. An error
// of what it read (the engine's checks of a loaded state) names the file.
template <class Read>
void read_payload(const VerifiedState& s, const std::filesystem::path& file, Read&& read) {
    StateReader r(s.payload(), file.string());
    try {
        read(r);
    } catch (const run_error& e) {
        const std::string what = e.what(), name = file.string();
        if (what.starts_with(name))
            throw;
        throw run_error(name + ": " + what);
    }
    if (r.left() != 0)
        throw run_error(file.string() + ": " + std::to_string(r.left()) +
                        " bytes left over after its state (written by another version?)");
}
} // namespace detail

// The image of the engine's state with its dimension and law name.
template <class Engine>
std::vector<char> state_image(const Engine& engine, const std::string& law_name) {
    return detail::state_image(detail::state_magic, engine.steps(), [&](detail::StateWriter& w) {
        const std::int32_t dimension = Engine::dimension;
        std::vector<char> law(law_name.begin(), law_name.end());
        w(dimension, law);
        engine.save(w);
    });
}

// Writes the engine's state with its dimension and law name, atomically.
template <class Engine>
void save_state(const Engine& engine, const std::string& law_name,
                const std::filesystem::path& file) {
    detail::write_state_file(file, state_image(engine, law_name));
}

// Reads a state written by save_state into engine; the dimension and law must match.
template <class Engine>
void load_state(Engine& engine, const std::string& law_name, const std::filesystem::path& file) {
    const auto state = detail::read_verified(file, detail::state_magic, "safire state file",
                                             "run `safire settle` again");
    detail::read_payload(state, file, [&](detail::StateReader& r) {
        std::int32_t dimension = 0;
        std::vector<char> law;
        r(dimension, law);
        const std::string stored(law.begin(), law.end());
        if (dimension != Engine::dimension || stored != law_name)
            throw run_error(file.string() + ": holds a " + std::to_string(dimension) +
                            "D bed of law '" + stored + "', the scene asks for " +
                            std::to_string(Engine::dimension) + "D and '" + law_name + "'");
        engine.load(r);
    });
}

} // namespace safire
