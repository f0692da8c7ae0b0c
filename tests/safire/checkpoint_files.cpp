// State files that cannot be misread, and checkpoints that survive a kill at any moment: a
// torn, truncated, lengthened or corrupted file is refused by name before a byte of it is used,
// and a restart finds the newest checkpoint all of whose files are complete, whichever step of
// commit_checkpoint the writer was killed at (checkpoint_files.hpp).

#include "io/checkpoint_files.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"
#include "io/state_io.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace {
namespace fs = std::filesystem;

constexpr char magic_a[8] = {'T', 'E', 'S', 'T', 'A', 'A', '0', '1'};
constexpr char magic_b[8] = {'T', 'E', 'S', 'T', 'B', 'B', '0', '1'};

// A small state file image of `step` whose payload names it.
std::vector<char> image(const char (&magic)[8], std::int64_t step) {
    return safire::detail::state_image(magic, step, [&](safire::detail::StateWriter& w) {
        const std::vector<double> payload(10, static_cast<double>(step));
        w(payload);
    });
}

std::vector<char> bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

fs::path fresh_directory(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}
} // namespace

TEST_CASE("a state file cut short or lengthened or with any byte changed is refused by name",
          "[checkpoint]") {
    const fs::path dir = fresh_directory("safire_test_torn_state");
    const safire::Scene scene =
        safire::load_scene(fs::path(COHESIVE_SOURCE_DIR) / "examples/safire/scenes/short_wet.toml");
    auto engine = safire::make_engine(scene);
    std::visit(
        [&](auto& e) {
            // Two touching beads (a state file holds at least one particle).
            using Vec = typename std::decay_t<decltype(e)>::Vec;
            Vec x = Vec::Constant(1e-3), v = Vec::Zero();
            e.add_particle(x, v, 0.5e-3, 2500.0);
            x[0] += 1.05e-3;
            v[0] = -0.1;
            e.add_particle(x, v, 0.5e-3, 2500.0);
            const fs::path file = dir / "state";
            const auto good = safire::state_image(e, safire::law_name_of(e));
            write_bytes(file, good);
            CHECK_NOTHROW(safire::load_state(e, safire::law_name_of(e), file));
            // Every length short of the whole: a write torn anywhere.
            for (std::size_t n = 0; n < good.size(); n += 1 + good.size() / 97) {
                INFO("cut to " << n << " of " << good.size() << " bytes");
                write_bytes(file, std::vector<char>(good.begin(), good.begin() + n));
                CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                                  Catch::Contains(file.string()) &&
                                      (Catch::Contains("torn") || Catch::Contains("not a")));
            }
            auto longer = good;
            longer.push_back('x');
            write_bytes(file, longer);
            CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                              Catch::Contains("torn or corrupted"));
            // One byte changed anywhere past the magic (there, the file is another kind).
            for (std::size_t k = 8; k < good.size(); k += 1 + good.size() / 89) {
                INFO("byte " << k << " changed");
                auto bad = good;
                bad[k] = static_cast<char>(bad[k] ^ 0x10);
                write_bytes(file, bad);
                CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                                  Catch::Contains("torn or corrupted"));
            }
            write_bytes(file, image(magic_a, 1));
            CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                              Catch::Contains("not a safire state file"));
            // Any byte of the payload changed and the file sealed again (its size and checksum
            // made to match): a state that passes the engine's checks, or an error naming the
            // file.
            constexpr std::size_t header = 16, trailer = 16; // magic + step; size + checksum
            long refused = 0;
            for (std::size_t k = header; k + trailer < good.size(); ++k) {
                auto bad = good;
                bad[k] = static_cast<char>(bad[k] ^ 0x10);
                const std::size_t body = bad.size() - trailer;
                const std::uint64_t sum =
                    safire::detail::fnv1a(std::span<const char>(bad).first(body));
                std::memcpy(bad.data() + body + 8, &sum, sizeof sum);
                write_bytes(file, bad);
                auto copy = e;
                try {
                    safire::load_state(copy, safire::law_name_of(copy), file);
                } catch (const safire::run_error& error) {
                    INFO("byte " << k << ": " << error.what());
                    CHECK(std::string(error.what()).starts_with(file.string() + ": "));
                    ++refused;
                }
            }
            CHECK(refused > 0);
        },
        engine);
    fs::remove_all(dir);
}

TEST_CASE("a checkpoint killed at any stage of its commit leaves a complete one to restart",
          "[checkpoint]") {
    const fs::path dir = fresh_directory("safire_test_checkpoint_stages");
    const fs::path a = dir / "a.state", b = dir / "b.state";
    const std::vector<safire::CheckpointPart> parts{{a, "test file a", &magic_a},
                                                    {b, "test file b", &magic_b}};
    const auto step_of = [&](const fs::path& file, const char(&magic)[8]) {
        return safire::detail::read_verified(file, magic, "test file", "").step;
    };
    const auto restart_step = [&] {
        const auto files = safire::newest_complete_checkpoint(parts);
        REQUIRE(files.size() == 2);
        const auto step = step_of(files[0], magic_a);
        CHECK(step_of(files[1], magic_b) == step);
        return step;
    };
    CHECK_THROWS_WITH(safire::newest_complete_checkpoint(parts),
                      Catch::Contains("no checkpoint at"));
    safire::commit_checkpoint({{a, image(magic_a, 10)}, {b, image(magic_b, 10)}});
    CHECK(restart_step() == 10);
    safire::commit_checkpoint({{a, image(magic_a, 20)}, {b, image(magic_b, 20)}});
    CHECK(restart_step() == 20);

    // commit_checkpoint of step 30, stopped after each of its renames in turn: the temporary
    // files are complete; a.state -> a.state.previous, b.state -> b.state.previous, then the
    // new ones into place.
    namespace d = safire::detail;
    d::write_durably(d::temporary_of(a), image(magic_a, 30));
    write_bytes(d::temporary_of(b), std::vector<char>(20, 'x')); // torn while written
    CHECK(restart_step() == 20);
    d::write_durably(d::temporary_of(b), image(magic_b, 30));
    fs::rename(a, safire::previous_generation(a));
    CHECK(restart_step() == 20); // a's step 20 is now its previous generation
    fs::rename(b, safire::previous_generation(b));
    CHECK(restart_step() == 20);
    fs::rename(d::temporary_of(a), a);
    CHECK(restart_step() == 20); // a is at 30, b only at 20: the pair of 20
    fs::rename(d::temporary_of(b), b);
    CHECK(restart_step() == 30);

    // A current file torn by something else (a disk fault) falls back to the previous pair.
    const auto whole = bytes_of(b);
    write_bytes(b, std::vector<char>(whole.begin(), whole.end() - 3));
    CHECK(restart_step() == 20);
    // With neither generation of b complete, the error names every file and what is wrong.
    write_bytes(safire::previous_generation(b), std::vector<char>(5, 'y'));
    CHECK_THROWS_WITH(safire::newest_complete_checkpoint(parts),
                      Catch::Contains("no complete checkpoint") &&
                          Catch::Contains(b.string() + ": a torn or corrupted") &&
                          Catch::Contains("a.state: complete, step 30"));
    fs::remove_all(dir);
}

TEST_CASE("a state file that cannot be written is an error, and the old one is kept",
          "[checkpoint]") {
    const fs::path dir = fresh_directory("safire_test_unwritable");
    const fs::path file = dir / "kept.state";
    safire::detail::write_state_file(file, image(magic_a, 1));
    // The temporary name taken by a directory: the write fails before the rename.
    fs::create_directories(safire::detail::temporary_of(file));
    CHECK_THROWS_WITH(safire::detail::write_state_file(file, image(magic_a, 2)),
                      Catch::Contains("writing '" + safire::detail::temporary_of(file).string()));
    CHECK(safire::detail::read_verified(file, magic_a, "test file", "").step == 1);
    if (fs::exists("/dev/full")) { // a full disk: every write fails with ENOSPC
        CHECK_THROWS_WITH(safire::detail::write_durably("/dev/full", image(magic_a, 3)),
                          Catch::Contains("No space left on device"));
    }
    fs::remove_all(dir);
}
