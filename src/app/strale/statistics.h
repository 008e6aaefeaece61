// POV-Ray-style statistics blocks on a stream: the parser's object counts and the render totals.
#pragma once

#include <cstdio>

#include "render/render.h"
#include "scene/description.h"

namespace strale::app {

void print_parser_statistics(std::FILE* out, const scene::Stats& stats, double parse_seconds);
void print_render_statistics(std::FILE* out, int width, int height,
                             const render::RenderStats& stats, double seconds, int threads);

}  // namespace strale::app
