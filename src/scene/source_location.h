// Where a piece of the scene came from, for diagnostics at parse and render time.
#pragma once

#include <memory>
#include <string>

namespace strale::scene {

struct SourceLocation {
  std::shared_ptr<const std::string> file;  // shared: thousands of objects name the same file
  int line = 0;
  int column = 0;
  std::string str() const {
    return (file ? *file : std::string("<unknown>")) + ":" + std::to_string(line) + ":" +
           std::to_string(column);
  }
};

}  // namespace strale::scene
