#include "headless/field_text.h"

#include <algorithm>

namespace farlab::headless {

namespace {

struct Glyph {
  char letter;
  const char* color;  // ANSI SGR
};

Glyph glyph(const Field& f, int i, bool on_path) {
  if (const int poi = f.poi_at(i); poi >= 0) {
    switch (f.pois()[poi].risk) {
      case Risk::High: return {'H', "1;31"};
      case Risk::Moderate: return {'M', "1;34"};
      case Risk::Low: return {'L', "1;32"};
    }
  }
  switch (f.kind(i)) {
    case CellKind::Fire: return {'F', "1;33;41"};
    case CellKind::Obstacle: return {'#', "90"};
    case CellKind::Base: return {'B', "1;97;45"};
    case CellKind::NoFly: return {'X', "2;90"};
    case CellKind::Free: break;
  }
  return on_path ? Glyph{'*', "36"} : Glyph{'.', "2"};
}

}  // namespace

std::string field_text(const Field& f, std::span<const Cell> path, bool color) {
  std::string out;
  for (int y = 0; y < f.height(); ++y) {
    for (int x = 0; x < f.width(); ++x) {
      const bool on_path = std::find(path.begin(), path.end(), Cell{x, y}) != path.end();
      const Glyph g = glyph(f, f.index({x, y}), on_path);
      if (x > 0) out += ' ';
      if (color) out += std::string("\x1b[") + g.color + "m";
      out += g.letter;
      if (color) out += "\x1b[0m";
    }
    out += '\n';
  }
  return out;
}

}  // namespace farlab::headless
