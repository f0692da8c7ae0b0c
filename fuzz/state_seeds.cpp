// Writes the `state` target's seeds into the folder given: a dry and a wet bed of a few
// particles, saved before their first step and after ten (with contacts and lists), each as a
// whole file and as its payload alone (which the target seals), prefixed by the byte that picks
// the engine and the form. Run it again when the state format changes:
//   cmake --build BUILD --target fuzz_state_seeds && BUILD/fuzz/fuzz_state_seeds fuzz/corpus/state

#include "state.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace {

template <class Engine>
void write_seed(Engine& engine, char selector, const std::filesystem::path& file) {
    const std::vector<char> image = safire::state_image(engine, safire::law_name_of(engine));
    std::ofstream whole(file, std::ios::binary);
    whole << selector;
    whole.write(image.data(), static_cast<std::streamsize>(image.size()));
    const std::size_t header = safire::detail::header_size, trailer = safire::detail::trailer_size;
    std::ofstream payload(file.string() + "_payload", std::ios::binary);
    payload << static_cast<char>(selector | 2);
    payload.write(image.data() + header,
                  static_cast<std::streamsize>(image.size() - header - trailer));
}

template <class Engine>
void seeds(char selector, const std::string& name, const std::filesystem::path& dir) {
    Engine engine = cohesive_fuzz::make_state_engine<Engine>();
    using Vec = typename Engine::Vec;
    engine.add_particle(Vec{2e-3, 1e-3}, Vec{0.0, 0.0}, 0.5e-3, 2650.0);
    engine.add_particle(Vec{3.05e-3, 1e-3}, Vec{-0.1, 0.0}, 0.5e-3, 2650.0);
    engine.add_particle(Vec{5e-3, 5e-3}, Vec{0.0, -0.2}, 0.5e-3, 2650.0);
    if constexpr (Engine::liquid)
        engine.wet(6);
    write_seed(engine, selector, dir / (name + "_unstepped"));
    for (int k = 0; k < 10; ++k)
        engine.step();
    write_seed(engine, selector, dir / (name + "_stepped"));
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fuzz_state_seeds CORPUS_DIR\n";
        return 2;
    }
    std::filesystem::create_directories(argv[1]);
    seeds<cohesive_fuzz::DryEngine>('\0', "dry", argv[1]);
    seeds<cohesive_fuzz::WetEngine>('\1', "wet", argv[1]);
    return 0;
}
