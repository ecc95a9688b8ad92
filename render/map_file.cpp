#include "render/map_file.h"

// Declarations only: Debian's libstb already holds the implementation.
#include <stb_image.h>

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <stdexcept>

#include "render/png_chunks.h"
#include "render/png_file.h"
#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/map_pixels.h"
#include "sim/map_text.h"

namespace farlab::render {

FieldMap decode_map_png(std::string_view bytes, std::string_view source) {
  if (const std::optional<PngSize> declared = declared_png_size(bytes, source))
    check_map_image_size(declared->width, declared->height, source);
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width,
                            &height, &channels, 4),
      stbi_image_free);
  if (!pixels) {
    // stb leaves its reason null on some paths through corrupted image data, and fmt refuses a
    // null string.
    const char* reason = stbi_failure_reason();
    throw FileError(std::string(source), "",
                    fmt::format("not a PNG image ({})", reason ? reason : "its image data does not decode"));
  }
  return map_of_pixels(width, height, {pixels.get(), static_cast<std::size_t>(width) * height * 4}, source);
}

std::string encode_map_png(const FieldMap& map) { return encode_png({map.width, map.height, map_pixels(map)}); }

MapFormat map_file_format(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".txt") return MapFormat::Text;
  if (extension == ".png") return MapFormat::Png;
  throw std::invalid_argument(
      fmt::format("{}: a map file ends in .txt (text) or .png (one pixel a cell)", path.string()));
}

Scenario read_map_file(const std::filesystem::path& path, std::string name) {
  const MapFormat format = map_file_format(path);
  const std::string source = path.string(), bytes = read_file_bytes(path);
  const FieldMap map = format == MapFormat::Text ? parse_map_text(bytes, source) : decode_map_png(bytes, source);
  return map_scenario(map, format, source, name.empty() ? path.stem().string() : std::move(name));
}

void write_map_file(const std::filesystem::path& path, const Scenario& scenario) {
  const MapFormat format = map_file_format(path);
  if (auto problem = find_scenario_problem(scenario))
    throw std::invalid_argument(fmt::format("cannot write map: {}: {}", problem->field, problem->message));
  const FieldMap map = scenario_map(scenario);
  write_file_atomically(path, format == MapFormat::Text ? map_text(map) : encode_map_png(map));
}

}  // namespace farlab::render
