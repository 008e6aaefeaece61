// A tiny 5x7 bitmap font (ASCII letters, digits, some punctuation) so PNG figures can carry
// their labels without a font library.
#pragma once

#include <cstdint>

namespace strale::curve_tool {

// Seven rows, top first; bit 4 is the leftmost column. Unknown characters give a box.
// g, p, q and y are drawn two pixels lower by the caller (their last two rows descend).
const std::uint8_t* glyph5x7(char c);

}  // namespace strale::curve_tool
