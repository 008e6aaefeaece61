// Built-in constants, functions and colour keywords of the expression language.
#pragma once

#include "sdl/interpreter.h"

namespace strale::sdl {

// Evaluates the keyword t (already consumed) when it starts a value; false when it does not.
bool builtin_value(Interpreter& in, const Token& t, Value& out);
// Keywords that begin a float expression (for optional floats such as "metallic [amount]").
bool is_float_keyword(Kw k);
// Applies trailing "red F", "filter F", ... items of a colour expression.
void apply_color_modifiers(Interpreter& in, scene::Color& c);

}  // namespace strale::sdl
