// libFuzzer target: the scene parser with --set overrides (io::load_scene). The input is a scene
// file, then any number of overrides, each after a NUL byte: "<toml>\0run.strain=1\0analysis.k=4".
// A scene that loads must be consistent (N >= 1, L and phi > 0), and must read back from its own
// resolved TOML as the same scene (scene_to_toml's promise, io/scene.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "io/scene.hpp"

using namespace thicken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string_view toml = all.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string_view::npos) {
    std::string_view rest = all.substr(nul + 1);
    while (true) {
      const std::size_t next = rest.find('\0');
      sets.emplace_back(rest.substr(0, next));
      if (next == std::string_view::npos) break;
      rest = rest.substr(next + 1);
    }
  }
  const std::string path =
      fuzz::write_input("scene.toml", reinterpret_cast<const std::uint8_t*>(toml.data()), toml.size());
  fuzz::expect_input_error_or_success([&] {
    const Scene s = io::load_scene(path, sets);
    const auto& sys = s.system;
    if (!(sys.N >= 1 && sys.L > 0 && std::isfinite(sys.L) && sys.phi > 0 && sys.phi < 1))
      fuzz::broken("inconsistent system: N " + std::to_string(sys.N) + ", L " + std::to_string(sys.L) + ", phi " +
                   std::to_string(sys.phi));
    const std::string resolved = io::scene_to_toml(s);
    const std::string again_path =
        fuzz::write_input("resolved.toml", reinterpret_cast<const std::uint8_t*>(resolved.data()), resolved.size());
    Scene again;
    try {
      again = io::load_scene(again_path);
    } catch (const InputError& e) {
      fuzz::broken(std::string("the resolved scene does not load again: ") + e.what() + "\n" + resolved);
    }
    // Every key's value, not the text: its header comment names the file it came from.
    const auto a = io::scene_flat(s), b = io::scene_flat(again);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (i >= b.size() || a[i] != b[i])
        fuzz::broken(a[i].first + " = " + a[i].second + " reads back as " + (i < b.size() ? b[i].second : "nothing"));
  });
  return 0;
}
